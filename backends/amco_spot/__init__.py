"""Boston Dynamics Spot through bosdyn-client (optional extra ``spot``)."""

from __future__ import annotations

from amco_cli.errors import NotImplementedYet

STATUS = "not implemented yet (issue 7)"


def create(config: object) -> object:
    """The Spot backend; not built yet."""
    raise NotImplementedYet("the spot backend", "issue 7")
