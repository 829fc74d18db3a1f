"""PyBullet quadruped simulator: terrains, camera, proprioception and scenarios."""

from __future__ import annotations

from amco_cli.errors import NotImplementedYet

STATUS = "not implemented yet (issue 3)"


def create(config: object) -> object:
    """The simulator backend; not built yet."""
    raise NotImplementedYet("the pybullet backend", "issue 3")
