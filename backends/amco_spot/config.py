"""The ``backend.spot`` config section (defaults: defaults.yaml beside this file; credentials come from the
environment only, docs/spot.md), with the hard limits no config can lift (limits.LIMITS, docs/safety.md)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from amco_cli.core.errors import UsageError

from .limits import LIMITS

#: End time of a velocity command (s): a client that dies leaves its robot walking at most this long.
COMMAND_TIMEOUT_MAX_S = 2.0
#: Control period bounds (s): faster floods the robot's command service, slower than 1 s is not control.
PERIOD_MIN_S = 0.01
PERIOD_MAX_S = 1.0
#: RobotState staleness threshold (s): at most this long on an old state before zero velocity is sent.
STALE_MAX_S = 2.0
#: Per-RPC timeout during a run (s): a hung call blocks step() and close() at most this long.
RPC_TIMEOUT_MAX_S = 5.0
#: Connect / authenticate / time-sync / power on / stand (s).
CONNECT_TIMEOUT_MAX_S = 120.0


@dataclass
class SpotConfig:
    """The Boston Dynamics Spot backend."""

    hostname: str
    port: int | None
    ca_cert: str | None
    image_source: str | None
    external_camera: str | int | None
    period_s: float
    command_timeout_s: float
    rpc_timeout_s: float
    connect_timeout_s: float
    stale_s: float
    v_max: float
    omega_max: float
    power_off_on_close: bool

    def __post_init__(self) -> None:
        self.validate()

    def validate(self) -> None:
        """Raise a one-line UsageError naming the key and its bound for a value outside the hard limits.

        Runs when the config is loaded (so every command refuses it, exit code 2) and again when the
        backend is made, in case a program changed the section in between.
        """
        p = "backend.spot."

        def need(ok: bool, key: str, what: str) -> None:
            if not ok:
                raise UsageError(f"config key '{p}{key}': expected {what}")

        def bounded(key: str, value: float, lo: float, hi: float, unit: str, lo_open: bool = True) -> None:
            ok = isinstance(value, int | float) and math.isfinite(value) and value <= hi
            ok = ok and (value > lo if lo_open else value >= lo)
            need(ok, key, f"a finite value in {'(' if lo_open else '['}{lo:g}, {hi:g}] {unit}, got {value!r:.20}")

        bounded("v_max", self.v_max, 0.0, LIMITS.v_max, "m/s (Spot's top speed, spec sheet)")
        bounded("omega_max", self.omega_max, 0.0, LIMITS.omega_max, "rad/s (AMCO's yaw-rate bound for Spot)")
        bounded("command_timeout_s", self.command_timeout_s, 0.0, COMMAND_TIMEOUT_MAX_S, "s")
        bounded("period_s", self.period_s, PERIOD_MIN_S, PERIOD_MAX_S, "s", lo_open=False)
        bounded("stale_s", self.stale_s, 0.0, STALE_MAX_S, "s")
        bounded("rpc_timeout_s", self.rpc_timeout_s, 0.0, RPC_TIMEOUT_MAX_S, "s")
        bounded("connect_timeout_s", self.connect_timeout_s, 0.0, CONNECT_TIMEOUT_MAX_S, "s")
        need(
            self.command_timeout_s >= self.period_s,
            "command_timeout_s",
            f"at least period_s ({self.period_s:g} s), or the robot stops between two commands",
        )
        need(self.stale_s >= self.period_s, "stale_s", f"at least period_s ({self.period_s:g} s)")
        need(self.port is None or 0 < self.port < 65536, "port", "a port in 1..65535 or null")
        need(
            not (self.image_source and self.external_camera is not None),
            "image_source",
            "image_source or external_camera, not both",
        )
