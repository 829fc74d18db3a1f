"""A complete backend on one page: a kinematic point robot that moves exactly as commanded (docs/backends.md).

Copy it into a package of your own and declare it in that package's pyproject.toml::

    [project.entry-points."amco.backends"]
    point = "amco_mybot.point_backend:PLUGIN"

It uses nothing of AMCO but the public contract: ``BackendBase``, ``BackendPlugin``, ``MotionLimits`` and
``ScenarioInfo`` from ``amco_cli.core.backend``, ``Command``, ``Gait`` and ``Observation`` from
``amco_cli.core.datatypes`` and ``UsageError`` from ``amco_cli.core.errors``. It brings its own config section
(``backend.point``), knows one scenario (``open``: a goal 3 m ahead) and has a lidar that sees no obstacle.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from amco_cli.core.backend import BackendBase, BackendPlugin, MotionLimits, ScenarioInfo
from amco_cli.core.datatypes import Command, Gait, Observation
from amco_cli.core.errors import UsageError

BEAMS = np.linspace(-math.pi, math.pi, 36, endpoint=False)  # the lidar's bearings (rad, robot frame)
RANGE_MAX = 5.0  # m: a beam that hits nothing reads this (and says so in extra["range_max"])


@dataclass
class PointConfig:
    """``backend.point``: the control rate and the crawl's share of the commanded speed."""

    step_hz: float
    crawl_speed_factor: float


def describe(name: str) -> ScenarioInfo:
    """What the backend knows of a scenario without starting (goal, time limit); UsageError for any other name."""
    if name != "open":
        raise UsageError(f"unknown point scenario {name!r} (known: open)")
    return ScenarioInfo("open", goal=(3.0, 0.0), time_limit_s=30.0)


class PointBackend(BackendBase):
    """Integrates (v, ω) for one period per step: a unicycle with no dynamics, on open flat ground."""

    def __init__(self, config: Any) -> None:
        self.cfg: PointConfig = config.backend.point
        self.period_s = 1.0 / self.cfg.step_hz
        self.pose, self.t = (0.0, 0.0, 0.0), 0.0
        self.info: ScenarioInfo | None = None

    def reset(self, scenario: str | None, seed: int, options: Mapping[str, Any] | None = None) -> Observation:
        """None (``amco navigate --backend point`` without ``--scenario``): the backend's own, ``open``."""
        self.info = describe(scenario or "open")
        self.pose, self.t = (0.0, 0.0, 0.0), 0.0
        return self._observe()

    def step(self, command: Command) -> Observation:
        factor = self.cfg.crawl_speed_factor if command.gait is Gait.CRAWL else 1.0
        x, y, yaw = self.pose
        yaw += command.omega * self.period_s
        v = command.v * factor
        self.pose = (x + v * math.cos(yaw) * self.period_s, y + v * math.sin(yaw) * self.period_s, yaw)
        self.t += self.period_s
        return self._observe()

    def scenario_info(self) -> ScenarioInfo | None:
        return self.info

    def _observe(self) -> Observation:
        """The required fields (t, joints, feet, battery, pose) and the optional lidar; no camera, no IMU."""
        z = np.zeros(12)
        return Observation(self.t, z, z, z, np.ones(4, dtype=bool), 2.0, 24.0, self.pose,
                           ranges=np.full(len(BEAMS), RANGE_MAX), range_angles=BEAMS.copy(),
                           extra={"range_max": RANGE_MAX})


PLUGIN = BackendPlugin(
    name="point",
    create=PointBackend,
    description="A kinematic point robot (the example backend of docs/backends.md).",
    config_class=PointConfig,
    defaults={"step_hz": 20.0, "crawl_speed_factor": 0.5},
    scenario=describe,
    limits=MotionLimits(v_max=1.0, omega_max=1.5, source="amco_cli.examples.point_backend"),
)
