"""Boston Dynamics Spot through bosdyn-client (optional extra ``spot``), with a Spot emulator for tests."""

from __future__ import annotations

STATUS = "available"


def create(config: object) -> object:
    """The Spot backend for a configuration (``backend.spot``; credentials from the environment)."""
    from .backend import SpotBackend

    return SpotBackend(config)  # type: ignore[arg-type]
