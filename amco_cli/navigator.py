"""The AMCO loop, backend-agnostic: observation → segmentation, reliability, the three maps,
coupling → planner → Command(v, ω, gait). The felt history is kept here; the terrain the robot
stands on comes from its own remembered segmentations (TerrainMemory), never from a simulator."""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from .camera import PinholeCamera
from .config import Config
from .costmaps import CostMapper, CostMapResult
from .features import observation_signals, window_stats
from .memory import TerrainMemory
from .planner import DwaPlanner, obstacle_points
from .proprio import EllipseModel
from .reliability import ReliabilityEstimator
from .segmentation import Segmenter
from .types import Command, Gait, Observation


@dataclass
class Decision:
    """One step of the navigator: the command and what it was decided from."""

    command: Command
    xi: float
    s: float | None
    maps: CostMapResult | None
    distance_to_goal: float


class Navigator:
    """AMCO (and its ablations, through ``cfg.method``) driving toward a goal in the odometry frame."""

    def __init__(
        self,
        cfg: Config,
        model: EllipseModel,
        segmenter: Segmenter,
        reliability: ReliabilityEstimator,
        step_period: float,
    ) -> None:
        m = cfg.method
        self.cfg = cfg
        self.model = model
        self.segmenter = segmenter
        self.mapper = CostMapper(
            cfg.perception, model, reliability, m.use_reliability, m.use_history, m.use_proprio_map
        )
        self.camera = PinholeCamera.from_config(cfg.perception.camera)
        self.planner = DwaPlanner(cfg.planner, self.camera, cfg.perception.grid_n)
        self.memory = TerrainMemory()
        self.period = step_period
        n = max(2, int(round(model.window_s / step_period)))
        self.signals: deque[np.ndarray] = deque(maxlen=n)
        self.maps: CostMapResult | None = None
        self.last_frame_t: float | None = None
        self.command = Command.stop()

    def feel(self, obs: Observation) -> float | None:
        """s = ‖p‖ of the last window of proprioception, once a full window has been seen."""
        self.signals.append(observation_signals(obs, self.model.signals))
        if len(self.signals) < self.signals.maxlen:
            return None
        return float(self.model.s(window_stats(np.stack(self.signals, axis=1), self.model.stats)))

    def act(self, obs: Observation, goal: tuple[float, float]) -> Decision:
        """The command for this observation (goal in the odometry frame)."""
        s = self.feel(obs)
        x, y, yaw = obs.pose
        under = self.memory.at(x, y)
        self.mapper.record_feel(obs.t, under, s)
        if obs.rgb is not None and obs.rgb_t != self.last_frame_t:
            self.last_frame_t = obs.rgb_t
            labels = self.segmenter(obs.rgb)
            self.memory.update(labels, obs.pose, self.camera)
            self.maps = self.mapper(obs.rgb, labels, s, obs.t)
        dx, dy = goal[0] - x, goal[1] - y
        c, sn = math.cos(yaw), math.sin(yaw)
        goal_r = (c * dx + sn * dy, -sn * dx + c * dy)
        gait = self.maps.gait if self.maps is not None else Gait.TROT
        # beams at the sensor's maximum hit nothing; without that number every finite range is an obstacle
        range_max = float(obs.extra.get("range_max", math.inf))  # type: ignore[arg-type]
        obstacles = obstacle_points(obs.ranges, obs.range_angles, range_max)
        plan = self.planner.plan(
            goal_r,
            self.command.v,
            self.command.omega,
            gait,
            self.period,
            obstacles,
            None if self.maps is None else self.maps.c_c,
            (self.camera.height, self.camera.width) if obs.rgb is None else obs.rgb.shape[:2],
        )
        self.command = Command(plan.v, plan.omega, gait)
        xi = self.maps.xi if self.maps is not None else 0.0
        return Decision(self.command, xi, s, self.maps, math.hypot(dx, dy))
