"""``amco spot-emulator``: the command this backend adds to the AMCO CLI."""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Annotated

import typer

from amco_cli.core.config import check_seed, load_config
from amco_cli.core.errors import UsageError


def spot_emulator_cmd(
    port: Annotated[int, typer.Option("--port", help="Port on 127.0.0.1 (0: a free one).")] = 0,
    cert_dir: Annotated[
        Path | None, typer.Option("--cert-dir", help="Where the test CA and robot certificate go (default: temp).")
    ] = None,
    username: Annotated[
        str | None, typer.Option("--username", envvar="BOSDYN_CLIENT_USERNAME", help="Accepted user name.")
    ] = None,
    scenario: Annotated[str, typer.Option("--scenario", help="Scenario of the simulated body.")] = "flat",
    seed: Annotated[int, typer.Option("--seed", help="Seed of the simulated body's scenario.")] = 0,
    config: Annotated[Path | None, typer.Option("--config", help="YAML file overriding configs/default.yaml.")] = None,
    set_: Annotated[list[str] | None, typer.Option("--set", help="Override one key (repeatable).")] = None,
) -> None:
    """A Spot robot on 127.0.0.1: the real Spot gRPC API (TLS, test CA) with the PyBullet simulator as its body.

    The password comes from BOSDYN_CLIENT_PASSWORD or a hidden prompt, never from an argument (ps shows those).
    """
    from .emulator import serve

    check_seed(seed)
    cfg = load_config(config, set_ or [])
    password = os.environ.get("BOSDYN_CLIENT_PASSWORD")
    if not password and username and sys.stdin.isatty():
        password = typer.prompt("password for the emulated robot", hide_input=True)
    if not username or not password:
        raise UsageError("spot-emulator needs a user and password: BOSDYN_CLIENT_USERNAME (or --username) and "
                         "BOSDYN_CLIENT_PASSWORD")
    serve(cfg, port=port, cert_dir=cert_dir, username=username, password=password, scenario=scenario, seed=seed)
