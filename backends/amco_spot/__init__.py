"""Boston Dynamics Spot through bosdyn-client (optional extra ``spot``), with a Spot emulator for tests."""

from __future__ import annotations

from pathlib import Path

from amco_cli.core.backend import BackendPlugin

from .config import SpotConfig
from .limits import LIMITS


def create(config: object) -> object:
    """The Spot backend for a configuration (``backend.spot``; credentials from the environment)."""
    from .backend import SpotBackend

    return SpotBackend(config)  # type: ignore[arg-type]


def _commands() -> dict[str, object]:
    from .commands import spot_emulator_cmd

    return {"spot-emulator": spot_emulator_cmd}


PLUGIN = BackendPlugin(
    name="spot",
    create=create,  # type: ignore[arg-type]
    description=(__doc__ or "").strip().splitlines()[0],
    config_class=SpotConfig,
    defaults=Path(__file__).with_name("defaults.yaml"),
    requires=("bosdyn.client", "cryptography"),
    extra="amco[spot]",
    commands=_commands(),  # type: ignore[arg-type]
    # Spot's spec sheet and our yaw-rate bound (limits.py): the bounds SpotConfig.validate applies to backend.spot
    # and SpotBackend clips every command to itself (it enforces_limits: load_backend's gate leaves it as it is)
    limits=LIMITS,
)
