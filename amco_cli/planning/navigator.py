"""The navigation loop's decision, backend-agnostic: observation → segmentation, reliability, the
three maps, coupling → planner → Command(v, ω, gait). Every method of §V-B is this one loop; the
method config says which perception feeds the planner and how the gait is picked. The felt history
is kept here; the terrain the robot stands on comes from its own remembered segmentations
(TerrainMemory), never from a simulator."""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, replace

import numpy as np

from amco_cli.core.config import Config
from amco_cli.core.datatypes import Command, Gait, Observation
from amco_cli.core.resources import resource
from amco_cli.core.terrain import NUM_LABELS
from amco_cli.mapping.costmaps import COST_MAX, CostMapper, CostMapResult
from amco_cli.mapping.ground_grid import GroundGrid
from amco_cli.perception.camera import PinholeCamera
from amco_cli.perception.features import observation_signals, window_stats
from amco_cli.perception.proprio import EllipseModel
from amco_cli.perception.reliability import ReliabilityEstimator, estimator_from_config
from amco_cli.perception.segmentation import Segmenter, make_segmenter
from amco_cli.perception.terrain_memory import TerrainMemory
from amco_cli.planning.frame_pipeline import FramePipeline
from amco_cli.planning.gaits import GaitChooser, GaitPolicy, first_gait, make_gait_policy
from amco_cli.planning.planner import ROBOT_RADIUS, DwaPlanner, GroundView, obstacle_points
from amco_cli.planning.route import Route, RoutePlanner, to_world


@dataclass
class Decision:
    """One step of the navigator: the command and what it was decided from."""

    command: Command
    xi: float  # NaN for methods that do not look
    s: float | None
    maps: CostMapResult | None
    distance_to_goal: float
    new_frame: bool = False  # a camera frame was segmented and mapped in this step
    labels: np.ndarray | None = None  # that frame's segmentation
    route: Route | None = None  # the route the DWA follows (planner.route: grid), odometry frame
    target: tuple[float, float] | None = None  # the point of it the DWA aimed at (odometry frame)
    #: the DWA's collision-free samples this step (0: an obstacle blocks every arc); None: the rotate rule turned
    feasible: int | None = None


@dataclass(frozen=True)
class RotateState:
    """The route layer's rotate rule at the last step: the bearing of the route's point from the heading, the
    threshold beyond which the robot turns on the spot (planner.route_rotate_deg, or the bearing beyond which going
    forward no longer lowers the DWA's goal term, whichever is smaller), and whether it did."""

    bearing_deg: float
    threshold_deg: float
    active: bool


class RotateRule:
    """The route layer's turn on the spot (docs/method.md "Routes"): the robot turns towards the route's point when
    it lies beyond :meth:`DwaPlanner.rotate_threshold` off the heading, and a turn begun keeps its side until the
    rule lets go (a point near 180° changes sides as the robot turns; "Five planner fixes", 5)."""

    def __init__(self, planner: DwaPlanner) -> None:
        self.planner = planner
        self.side: float | None = None  # +1 / −1: the way the rule is turning (None: not turning)

    def check(self, goal_r: tuple[float, float]) -> RotateState:
        """The rule's state for the point ``goal_r`` (robot frame), the side taken when a turn begins."""
        off = abs(math.atan2(goal_r[1], goal_r[0]))  # the point's bearing from the heading
        limit = self.planner.rotate_threshold(math.hypot(*goal_r))
        rotating = off > limit
        if not rotating:
            self.side = None
        elif self.side is None:
            self.side = 1.0 if goal_r[1] >= 0.0 else -1.0
        return RotateState(math.degrees(off), math.degrees(limit), rotating)


def uses_vision(cfg: Config) -> bool:
    """Whether the method looks at images at all (cost map in the planner, or gait from the map)."""
    return cfg.method.surface or cfg.method.gait == "map"


class Navigator:
    """One method of §V-B (``cfg.method``) driving toward a goal in the odometry frame."""

    def __init__(
        self,
        cfg: Config,
        model: EllipseModel,
        segmenter: Segmenter | None,
        reliability: ReliabilityEstimator | None,
        step_period: float,
    ) -> None:
        m = cfg.method
        self.cfg = cfg
        self.model = model
        self.vision = uses_vision(cfg)
        if self.vision and segmenter is None:
            raise ValueError(f"method {m.name} looks at images and needs a segmenter")
        self.segmenter = segmenter
        self.policy: GaitPolicy = make_gait_policy(m, model, cfg.run.seed)
        #: the one place the gait is chosen: at each new frame (map and fixed policies) or per hop (proprioceptive)
        self.gaits = GaitChooser(self.policy, first_gait(m), model.window_s, model.hop_s)
        self.pipeline = FramePipeline(
            cfg.perception, model, segmenter, reliability, maps=m.maps, use_reliability=m.use_reliability,
            gaits=self.gaits,
        )
        self.camera = PinholeCamera.from_config(cfg.perception.camera)
        self.planner = DwaPlanner(cfg.planner)
        pl = cfg.planner
        self.ground = GroundGrid(pl.grid_cell_m, pl.grid_size_m, pl.view_range_m)
        # the route layer over the same grid (Nav2's planner server; the DWA is its controller): planner.route
        self.router = (RoutePlanner(pl.route_cell_m, pl.beta_sur / pl.beta_goal, ROBOT_RADIUS, pl.route_hysteresis,
                                    pl.route_inflation_m, pl.route_inflation_scaling)
                       if pl.route == "grid" else None)
        #: control steps between route replans (planner.route_hz), counted, not timed: a replay's timestamps differ
        #: from the simulator's in the last bit, and a replan one step later is another route
        self._route_every = max(1, round(1.0 / (pl.route_hz * step_period)))
        self._route_age = self._route_every
        self.period = step_period
        n = max(2, int(round(model.window_s / step_period)))
        self.signals: deque[np.ndarray] = deque(maxlen=n)
        self.poses: deque[tuple[float, float, float]] = deque(maxlen=n)  # where each of those samples was felt
        self.maps: CostMapResult | None = None
        self.last_frame_t: float | None = None
        self.command = Command.stop()
        self._last_t: float | None = None
        self.rotate_state: RotateState | None = None  # None: no route layer
        self.rotate_rule = RotateRule(self.planner)

    @property
    def gait(self) -> Gait:
        """The gait being walked (the chooser's)."""
        return self.gaits.gait

    @property
    def mapper(self) -> CostMapper:
        """The map layers and the felt history (the pipeline's)."""
        return self.pipeline.mapper

    @property
    def memory(self) -> TerrainMemory:
        """What the robot has segmented on the ground (the pipeline's)."""
        return self.pipeline.memory

    @classmethod
    def from_config(cls, cfg: Config, step_period: float, backend: object | None = None) -> Navigator:
        """Load what the method needs (ellipses; segmenter and blur net only if it looks)."""
        model = EllipseModel.load(resource(cfg.perception.ellipses))
        seg = rel = None
        if uses_vision(cfg):
            if cfg.run.threads > 0:
                import torch

                torch.set_num_threads(cfg.run.threads)
            spec = cfg.perception.segmenter
            seg = make_segmenter(spec if spec == "oracle" else str(resource(spec)), backend)
            if cfg.method.use_reliability:
                rel = estimator_from_config(cfg.perception.reliability)
        return cls(cfg, model, seg, rel, step_period)

    def feel(self, obs: Observation) -> np.ndarray | None:
        """Window features of the last window_s of proprioception, once a full window has been seen."""
        self.signals.append(observation_signals(obs, self.model.signals))
        self.poses.append(obs.pose)
        if len(self.signals) < self.signals.maxlen:
            return None
        return window_stats(np.stack(self.signals, axis=1), self.model.stats)

    def _look(self, obs: Observation, s: float | None) -> tuple[bool, np.ndarray | None]:
        """Segment and map a new camera frame; with no usable frame, ξ = 0 (proprioception carries the map)."""
        fresh = (
            obs.rgb is not None
            and obs.rgb_t is not None
            and obs.t - obs.rgb_t <= self.cfg.perception.image_timeout_s
        )
        if fresh and obs.rgb_t != self.last_frame_t:
            self.last_frame_t = obs.rgb_t
            m, labels = self.pipeline.frame(obs.rgb, obs.t, s, pose=obs.pose)
            self.maps = m
            if self.cfg.method.surface:  # the image's share of eq. 6 onto the planner's ground grid
                pixels, carried = None, None
                if self.router is not None:  # what the route re-prices at plan time: each ground cell's own pixel,
                    pixels = {"label": labels}  # projected through the camera as the body carries it (reading 4)
                    if obs.attitude is not None and math.isfinite(obs.attitude[1]):
                        carried = replace(self.camera, pitch_deg=self.camera.pitch_deg + math.degrees(obs.attitude[1]))
                self.ground.update(obs.pose, m.c_c - m.c_p, labels.shape[:2], self.camera, self.cfg.perception.grid_n,
                                   pixels=pixels, pixel_camera=carried)
            return True, labels
        if not fresh:
            shape = (self.camera.height, self.camera.width) if obs.rgb is None else obs.rgb.shape[:2]
            self.maps = self.pipeline.blind(shape, s)  # type: ignore[arg-type]
        return False, None

    def act(self, obs: Observation, goal: tuple[float, float]) -> Decision:
        """The command for this observation (goal in the odometry frame)."""
        # the dynamic window spans the real time since the last reading (a slow loop still accelerates)
        period = self.period
        if self._last_t is not None and obs.t > self._last_t:
            period = min(max(obs.t - self._last_t, self.period), 5 * self.period)
        self._last_t = obs.t
        features = self.feel(obs)
        # s against the stable reference of the gait being walked (a window just after a switch still
        # holds the old gait: the gait policies wait for a clean window before deciding again)
        s = None if features is None else float(self.model.s(features, self.gait))
        x, y, yaw = obs.pose
        new_frame, labels = False, None
        if self.vision:
            # the window's feel belongs to the ground walked during it: the terrain at its middle
            self.pipeline.feel(obs.t, s, self.gait, self.poses[len(self.poses) // 2])
            new_frame, labels = self._look(obs, s)
        self.gaits.at_step(obs.t, features)  # a proprioceptive policy's hop (a map policy chose with the frame)
        # beams at the sensor's maximum hit nothing; without that number every finite range is an obstacle
        ranges, range_max = obs.ranges, float(obs.extra.get("range_max", math.inf))  # type: ignore[arg-type]
        if self.cfg.method.obstacles == "stereo" and "stereo_ranges" in obs.extra:  # a backend without it: ranges
            ranges, range_max = obs.extra["stereo_ranges"], float(obs.extra["stereo_range_max"])  # type: ignore[arg-type]
        obstacles = obstacle_points(ranges, obs.range_angles, range_max)
        target, route = self._target(obs, goal, obstacles)
        dx, dy = target[0] - x, target[1] - y
        c, sn = math.cos(yaw), math.sin(yaw)
        goal_r = (c * dx + sn * dy, -sn * dx + c * dy)
        surface = None
        if self.cfg.method.surface:
            surface = GroundView(self.ground, obs.pose, self.mapper.proprio_near(s), self.mapper.scales.range_m)
        # the route's point where no forward arc gains on it (the freezes of issue 42 stood at 81° and 88° from a point
        # 1.9 m away, and at 73° by a band): turn on the spot, the same way until the rule lets go
        rotating = False
        if route is not None:
            self.rotate_state = self.rotate_rule.check(goal_r)
            rotating = self.rotate_state.active
        else:
            self.rotate_rule.side = None
        if rotating:
            plan = self.planner.rotate(goal_r, self.command.v, self.command.omega, period, self.rotate_rule.side)
        else:
            plan = self.planner.plan(goal_r, self.command.v, self.command.omega, self.gait, period, obstacles, surface)
        self.command = Command(plan.v, plan.omega, self.gait)
        xi = self.maps.xi if (self.vision and self.maps is not None) else math.nan
        distance = math.hypot(goal[0] - x, goal[1] - y)
        return Decision(self.command, xi, s, self.maps, distance, new_frame, labels, route, target,
                        None if rotating else plan.feasible)

    def explain(self, obs: Observation, goal: tuple[float, float], decision: Decision,
                radius_m: float = 3.0, samples: int = 5) -> dict[str, object]:
        """The planner's view now, as a freeze's explanation file holds it (issue 42): the route (its cost and
        points), the ground grid's cost within ``radius_m`` of the robot (rows along x, NaN: never seen), the
        ``samples`` best DWA samples with each term of J, and the rotate rule's state. Built once, when asked."""
        x, y, yaw = (float(v) for v in obs.pose)
        route = decision.route
        g = self.ground
        k = max(1, int(round(radius_m / g.cell)))
        ix, iy = math.floor(x / g.cell) - g.origin[0], math.floor(y / g.cell) - g.origin[1]
        lo_x, lo_y = max(ix - k, 0), max(iy - k, 0)
        crop = g.values[lo_x:ix + k + 1, lo_y:iy + k + 1]
        ev = self.planner.last
        c = self.cfg.planner
        rot = self.rotate_state
        return {
            "t": float(obs.t), "pose": [x, y, yaw], "goal": [float(goal[0]), float(goal[1])],
            "target": None if decision.target is None else [float(v) for v in decision.target],
            "distance_to_goal_m": float(decision.distance_to_goal),
            "method": self.cfg.method.name, "gait": self.gait.value,
            "command": {"v": float(decision.command.v), "omega": float(decision.command.omega)},
            "weights": {"beta_goal": c.beta_goal, "beta_obs": c.beta_obs, "beta_sur": c.beta_sur,
                        "heading_weight": c.heading_weight},
            "route": None if route is None else {
                "cost": float(route.cost), "reaches_goal": bool(route.reaches_goal),
                "xy": np.round(route.xy, 3).tolist()},
            "ground": {
                "cell_m": g.cell, "corner": [(g.origin[0] + lo_x) * g.cell, (g.origin[1] + lo_y) * g.cell],
                "layout": "values[i][j]: the cell whose lower corner is corner + (i, j) · cell_m; null: never seen",
                "values": np.round(crop, 2).tolist()},
            "dwa": None if ev is None else {
                "evaluated": decision.feasible is not None, "samples": int(len(ev.v)),
                "feasible": int((~ev.collide).sum()), "best": ev.best(samples)},
            "rotate": None if rot is None else {"bearing_deg": rot.bearing_deg, "threshold_deg": rot.threshold_deg,
                                                "active": rot.active},
        }

    def _route_costs(self, t: float) -> np.ndarray | None:
        """The ground grid's vision cost as of now, cell by cell, at the pixels' resolution: each ground cell's label
        (the pixel its centre projected to when last seen) priced by eq. 1 and eq. 3 on that pixel,
        ξ·clip(γ·A_min(τ) + H_τ, 0, 255), with the history H_τ and ξ of the present, so that cells seen at
        different times are priced alike and a far image cell's mix of terrains does not spread over metres of
        ground (docs/method.md "Routes", reading 1). None: nothing written (a method that does not look)."""
        label = self.ground.pixels.get("label")
        if label is None:
            return None
        maps = self.cfg.method.maps
        per_label = np.zeros(NUM_LABELS)
        if "general" in maps:
            per_label = per_label + self.mapper.scales.gamma * self.mapper.areas
        if "history" in maps:
            per_label = per_label + self.mapper.history.per_terrain(t)
        xi = self.maps.xi if self.maps is not None else 1.0
        priced = xi * np.clip(per_label, 0.0, COST_MAX)
        known = np.isfinite(label)
        return np.where(known, priced[np.where(known, label, 0).astype(np.intp)], np.nan)

    def _target(self, obs: Observation, goal: tuple[float, float],
                obstacles: np.ndarray) -> tuple[tuple[float, float], Route | None]:
        """Where the DWA aims (odometry frame): the goal itself (planner.route: none, or the goal nearer than the
        look-ahead), else the look-ahead point of the route, replanned at planner.route_hz."""
        if self.router is None:
            return goal, None
        pl = self.cfg.planner
        x, y, _ = obs.pose
        if math.hypot(goal[0] - x, goal[1] - y) <= pl.route_lookahead_m:
            return goal, self.router.route
        self._route_age += 1
        if self._route_age >= self._route_every or self.router.route is None:
            self.ground.recentre(x, y)  # the costs below are laid out on the grid as the route will read it
            self.router.plan(self.ground, obs.pose, goal, obstacles, self._route_costs(obs.t))
            self._route_age = 0
        route = self.router.route
        if route is None or not math.isfinite(route.cost) or len(route.xy) < 2:
            return goal, route  # no way through the grid: the DWA alone, as without a route
        # in line of sight: the straight line to a point past a bend round an obstacle cuts its corner
        return route.visible_lookahead(x, y, pl.route_lookahead_m, to_world(obstacles, obs.pose),
                                       self.router.reach), route
