"""DWA-style local planner (paper eq. 7–9): sample (v, ω) in the dynamic window, roll every sample
out over ΔT at once (numpy), drop rollouts that hit obstacles, and minimize
J = β1·goal + β2·obs + β3·sur.

- ΔT per gait: at least ``horizon_s`` and long enough that the gait's top speed covers ``horizon_m``
  (a 2 s crawl would end before any ground it has seen matters).
- goal: distance of the rollout's end to the goal plus ``heading_weight`` × the angle between the
  end heading and the direction from the end to the goal (DWA's heading term).
- obs and sur (eq. 8) are scored on the *path* the sample commits to — its arc of curvature ω/v
  over the gait's path length v_max(g)·ΔT(g) (= ``horizon_m``), which holds every rollout of the
  window — not on the ΔT rollout: scored over ΔT, slowing down shortened the rollout and looked like
  a way around costly ground or a near obstacle (a slower robot crosses the same cells), and a
  stopped robot stayed stopped.
- Collisions (eq. 9, Fox et al. 1997's admissible actions): a sample whose *ΔT rollout* passes within the robot radius
  of an obstacle point is dropped; a standing or slow sample does not travel its path in ΔT. obs prices the path:
  (OBS_HORIZON − clearance)⁺ where it clears the radius, (OBS_HORIZON − radius) + (L − s_hit) where it comes within
  it at arc length s_hit, so a path that hits later scores less (docs/method.md "Five planner fixes").
- sur reads the robot-centred ground grid (``GroundView``): the vision part ξ·clip(C_g + C_h)
  back-projected with memory, plus C_p at each point's ground distance from the robot.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from amco_cli.core.config import PlannerConfig
from amco_cli.core.datatypes import Gait
from amco_cli.mapping.equations import ground_fade
from amco_cli.mapping.ground_grid import GroundGrid

ROBOT_RADIUS = 0.35  # m: a rollout point closer than this to an obstacle point collides
OBS_HORIZON = 2.0  # m: clearance beyond this costs nothing


@dataclass(frozen=True)
class Plan:
    """The chosen action and what it was chosen from."""

    v: float
    omega: float
    cost: float
    feasible: int  # rollouts that did not collide
    samples: int


@dataclass(frozen=True)
class Evaluation:
    """The DWA's last look at its window, term by term (kept by :class:`DwaPlanner` as ``last``; the arrays are the
    ones J was computed from, so keeping them costs nothing): what a freeze's explanation shows (issue 42)."""

    v: np.ndarray  # (K,) the samples' speeds (m/s)
    omega: np.ndarray  # (K,) their yaw rates (rad/s)
    goal_m: np.ndarray  # (K,) distance of the rollout's end to the goal (m)
    heading_rad: np.ndarray  # (K,) |heading error| at the rollout's end (rad)
    obs_m: np.ndarray  # (K,) obs: intrusion into the obstacle horizon, or past a hit its path left (m)
    sur: np.ndarray  # (K,) mean cost along the path (cost units)
    total: np.ndarray  # (K,) J (collisions included: the mask says which)
    collide: np.ndarray  # (K,) bool
    weights: tuple[float, float, float, float]  # β_goal, β_obs, β_sur, heading_weight

    def best(self, count: int = 5) -> list[dict[str, float | bool]]:
        """The ``count`` samples of least J (collision-free first), each with every term of J: its raw value and its
        share β·term, so that which term holds the robot reads off one row."""
        b_goal, b_obs, b_sur, hw = self.weights
        order = np.lexsort((self.total, self.collide))[:count]
        return [{
            "v": float(self.v[k]), "omega": float(self.omega[k]), "J": float(self.total[k]),
            "collides": bool(self.collide[k]),
            "goal_m": float(self.goal_m[k]), "heading_rad": float(self.heading_rad[k]),
            "obs_m": float(self.obs_m[k]), "sur": float(self.sur[k]),
            "J_goal": float(b_goal * self.goal_m[k]), "J_heading": float(b_goal * hw * self.heading_rad[k]),
            "J_obs": float(b_obs * self.obs_m[k]), "J_sur": float(b_sur * self.sur[k]),
        } for k in order]


@dataclass(frozen=True)
class GroundView:
    """What sur reads: the ground grid at the robot's odometry pose, and C_p (eq. 5) as it is now."""

    grid: GroundGrid
    pose: tuple[float, float, float]
    c_p_near: float = 0.0  # C_p at the robot (d = 0)
    c_p_range_m: float = 4.0  # C_p fades to 0 at this ground distance


def _arcs(scale: np.ndarray, turn: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points of circular arcs from the origin heading +x: x = scale·sin(turn·p)/turn,
    y = scale·(1 − cos(turn·p))/turn (a straight line scale·p where turn = 0); (K,) × (T,) → (K, T)."""
    straight = np.abs(turn) < 1e-9
    ts = np.where(straight, 1.0, turn)
    th = ts[:, None] * p
    f = (scale / ts)[:, None]
    x = f * np.sin(th)
    y = f * (1.0 - np.cos(th))
    if straight.any():
        x[straight] = scale[straight, None] * p
        y[straight] = 0.0
    return x, y


def rollouts(v: np.ndarray, w: np.ndarray, horizon: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Unicycle rollouts from the robot's pose (x forward, y left), exact arcs: (K, T) x and y."""
    t = np.arange(1, int(round(horizon / dt)) + 1) * dt
    return _arcs(np.asarray(v, dtype=float), np.asarray(w, dtype=float), t)


def _point_clearance(x: np.ndarray, y: np.ndarray, obs: np.ndarray) -> np.ndarray:
    """(K, T) distance of every point of ``x``, ``y`` to its nearest obstacle point of ``obs`` (M, 2), as one matrix
    product, |p − o|² = |p|² − 2 p·o + |o|², laid out (M × K·T) and reduced over the obstacles."""
    xf, yf = x.ravel(), y.ravel()
    d2 = (obs @ np.stack([xf, yf])) * -2.0
    d2 += (obs[:, 0] * obs[:, 0] + obs[:, 1] * obs[:, 1])[:, None]
    near = d2.min(axis=0) + (xf * xf + yf * yf)
    return np.sqrt(np.maximum(near, 0.0)).reshape(x.shape)


def obstacle_term(clear: np.ndarray, length: float) -> np.ndarray:
    """obs (m) of paths from their (K, T) point clearances at equal arc length up to ``length``: the intrusion into
    the obstacle horizon, (OBS_HORIZON − min clearance)⁺, for a path that keeps the robot radius; for one that comes
    within it at arc length s_hit, (OBS_HORIZON − ROBOT_RADIUS) + (length − s_hit): continuous at a graze, and less
    the later it hits (Fox et al. 1997's distance along the curvature; the robot replans long before a late hit), so
    where every path goes in the term still says which way is out."""
    base = np.clip(OBS_HORIZON - clear.min(axis=1), 0.0, None)
    inside = clear < ROBOT_RADIUS
    s_hit = (np.argmax(inside, axis=1) + 1) * (length / clear.shape[1])
    return np.where(inside.any(axis=1), (OBS_HORIZON - ROBOT_RADIUS) + (length - s_hit), base)


def forward_gain_bearing(distance: float, heading_weight: float) -> float:
    """The bearing (rad) of a goal beyond which going straight ahead no longer lowers the DWA's goal term: a step ds
    forward changes distance + heading_weight·|heading error| by (−cos b + heading_weight·sin b / r)·ds, which is
    negative only while tan b < r / heading_weight (r the goal's distance). Beyond it, every slow forward sample
    scores worse than standing, and only a rotation gains (the freezes of issue 42, docs/method.md "Routes")."""
    return math.atan2(max(distance, 0.0), heading_weight) if heading_weight > 0 else math.pi / 2


#: Slowest speed a path's curvature is taken at (m/s): a sample slower than this (standing, turning in
#: place) is scored on the path of curvature ω/V_PATH_MIN, so stopping is no way around a path's cost.
V_PATH_MIN = 0.1


def arc_points(v: np.ndarray, w: np.ndarray, length: float, count: int) -> tuple[np.ndarray, np.ndarray]:
    """``count`` points at equal arc length up to ``length`` along each sample's path, the arc of
    curvature ω/max(v, V_PATH_MIN): (K, count) x and y."""
    v = np.maximum(np.asarray(v, dtype=float), V_PATH_MIN)
    return _arcs(np.ones_like(v), np.asarray(w, dtype=float) / v, np.arange(1, count + 1) * (length / count))


def obstacle_points(ranges: np.ndarray | None, angles: np.ndarray | None, max_range: float) -> np.ndarray:
    """(M, 2) obstacle points in the robot frame from ranges shorter than the sensor's maximum."""
    if ranges is None or angles is None:
        return np.zeros((0, 2))
    hit = np.asarray(ranges) < max_range - 1e-6
    r, a = np.asarray(ranges)[hit], np.asarray(angles)[hit]
    return np.stack([r * np.cos(a), r * np.sin(a)], axis=1)


def navigation_speed(cfg: PlannerConfig, gait: Gait | str) -> float:
    """Top speed the planner lets a gait walk (crawl and amble are slower): the speed its references are
    fitted at (``amco collect``)."""
    g = Gait.parse(gait)
    return cfg.v_max_crawl if g == Gait.CRAWL else cfg.v_max_amble if g == Gait.AMBLE else cfg.v_max


#: Slowest speed limit the goal's reachability sets (m/s): the robot still creeps while it turns.
V_REACH_MIN = 0.1


class DwaPlanner:
    """Vectorized DWA over the coupled cost map."""

    def __init__(self, cfg: PlannerConfig) -> None:
        self.cfg = cfg
        #: the last window :meth:`objective` scored, term by term (None before the first)
        self.last: Evaluation | None = None

    def v_max(self, gait: Gait) -> float:
        """Speed limit of a gait (crawl is slower)."""
        return navigation_speed(self.cfg, gait)

    def step(self, gait: Gait) -> float:
        """Rollout step of a gait (s): ``dt`` at v_max, longer in proportion for a slower gait, so every
        gait's rollouts hold the same points per metre (crawl: 0.3 s, 6 cm at its 0.2 m/s)."""
        return self.cfg.dt * self.cfg.v_max / self.v_max(gait)

    def horizon(self, gait: Gait) -> float:
        """ΔT of the rollouts for a gait (s): max(horizon_s, horizon_m / v_max(gait)), whole steps."""
        c = self.cfg
        t = max(c.horizon_s, c.horizon_m / self.v_max(gait))
        dt = self.step(gait)
        return math.ceil(t / dt - 1e-9) * dt

    def path_length(self, gait: Gait) -> float:
        """Length (m) of the path obs and sur score: v_max(gait)·ΔT(gait), at least ``horizon_m``, so the
        path holds every rollout of the window."""
        return self.v_max(gait) * self.horizon(gait)

    def reachable_speed(self, goal: tuple[float, float]) -> float:
        """The fastest v at which ω_max still turns onto the goal: ω_max times the radius of the arc
        tangent to the heading through the goal. Faster, the goal lies inside every reachable turn and
        a rollout-end objective orbits it; a goal straight ahead sets no limit."""
        gx, gy = goal
        if abs(gy) < 1e-9:
            return math.inf if gx >= 0 else V_REACH_MIN
        radius = (gx * gx + gy * gy) / (2.0 * abs(gy))
        return max(V_REACH_MIN, self.cfg.omega_max * radius)

    def window(
        self, v_now: float, w_now: float, gait: Gait, period: float, v_cap: float = math.inf
    ) -> tuple[np.ndarray, np.ndarray]:
        """(v, ω) samples of the dynamic window inside [0, min(v_max(gait), v_cap)] × [−ω_max, ω_max]."""
        c = self.cfg
        vmax = min(self.v_max(gait), v_cap)
        v_lo, v_hi = max(0.0, v_now - c.accel_v * period), min(vmax, v_now + c.accel_v * period)
        if v_lo > v_hi:  # above the new gait's limit: slow down as fast as allowed
            v_lo = v_hi = min(vmax, max(0.0, v_now - c.accel_v * period))
        w_lo = max(-c.omega_max, w_now - c.accel_omega * period)
        w_hi = min(c.omega_max, w_now + c.accel_omega * period)
        vs = np.linspace(v_lo, v_hi, c.v_samples)
        ws = np.linspace(w_lo, w_hi, c.omega_samples)
        V, W = np.meshgrid(vs, ws, indexing="ij")
        return V.ravel(), W.ravel()

    def surface_cost(self, x: np.ndarray, y: np.ndarray, view: GroundView) -> np.ndarray:
        """sur (eq. 8): per rollout, the mean over its points of ξ·clip(C_g + C_h) from the ground grid
        plus C_p at the point's ground distance.

        Unknown cells (never seen) take the mean of the rollout's known points; a rollout with none
        takes the mean over every rollout's known points (0 if nothing is known): unknown ground
        neither attracts nor repels.
        """
        vals = view.grid.lookup(view.pose, x, y)
        known = np.isfinite(vals)
        count = known.sum(axis=1)
        total = np.where(known, vals, 0.0).sum(axis=1)
        fill = float(total.sum() / count.sum()) if count.sum() else 0.0
        vision = np.where(count > 0, total / np.maximum(count, 1), fill)
        if view.c_p_near == 0.0:
            return vision
        return vision + view.c_p_near * ground_fade(x, y, view.c_p_range_m).mean(axis=1)

    @staticmethod
    def goal_terms(x: np.ndarray, y: np.ndarray, W: np.ndarray, T: float,
                   goal: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
        """The goal term's two parts: distance of the rollout's end to the goal (m), |heading error| there (rad)."""
        gx, gy = goal
        ex, ey = gx - x[:, -1], gy - y[:, -1]
        err = np.arctan2(ey, ex) - W * T  # the end heading of an arc is ω·ΔT
        err = np.abs((err + np.pi) % (2.0 * np.pi) - np.pi)
        return np.hypot(ex, ey), err

    def goal_cost(self, x: np.ndarray, y: np.ndarray, W: np.ndarray, T: float, goal: tuple[float, float]) -> np.ndarray:
        """goal (m): distance of the rollout's end to the goal + heading_weight·|heading error| there."""
        dist, err = self.goal_terms(x, y, W, T, goal)
        return dist + self.cfg.heading_weight * err

    def objective(
        self,
        V: np.ndarray,
        W: np.ndarray,
        goal: tuple[float, float],
        obstacles: np.ndarray,
        surface: GroundView | None,
        gait: Gait,
    ) -> tuple[np.ndarray, np.ndarray]:
        """J for every sample and a mask of the rollouts that collide."""
        c = self.cfg
        dt = self.step(gait)
        x, y = rollouts(V, W, self.horizon(gait), dt)
        dist, heading = self.goal_terms(x, y, W, x.shape[1] * dt, goal)
        goal_term = dist + c.heading_weight * heading
        # obstacles and surface are scored on the path each sample commits to (its arc over the gait's
        # path length, which holds every rollout of the window), so that neither depends on the speed
        length = self.path_length(gait)
        px, py = arc_points(V, W, length, x.shape[1])
        if len(obstacles):
            # only obstacle points within reach of the paths can collide or intrude
            obs = obstacles[np.hypot(obstacles[:, 0], obstacles[:, 1]) < length + OBS_HORIZON]
        else:
            obs = obstacles
        if len(obs):
            obs_term = obstacle_term(_point_clearance(px, py, obs), length)
            # a sample collides where its ΔT rollout (not the path it is priced on) passes within the robot radius
            collide = _point_clearance(x, y, obs).min(axis=1) < ROBOT_RADIUS
        else:
            obs_term = np.zeros(len(V))
            collide = np.zeros(len(V), dtype=bool)
        sur = np.zeros(len(V)) if surface is None else self.surface_cost(px, py, surface)
        total = c.beta_goal * goal_term + c.beta_obs * obs_term + c.beta_sur * sur
        self.last = Evaluation(V, W, dist, heading, obs_term, sur, total, collide,
                               (c.beta_goal, c.beta_obs, c.beta_sur, c.heading_weight))
        return total, collide

    def rotate_threshold(self, distance: float) -> float:
        """The bearing (rad) of the route's point beyond which the rotate rule turns the robot on the spot:
        ``route_rotate_deg`` (Nav2's 45°), or sooner where going forward no longer lowers the goal term (a point
        nearer than 0.5 m; docs/method.md "Routes", fix 6: at the forward-gain bearing itself the DWA stands)."""
        return min(math.radians(self.cfg.route_rotate_deg), forward_gain_bearing(distance, self.cfg.heading_weight))

    def rotate(self, goal: tuple[float, float], v_now: float, w_now: float, period: float,
               side: float | None = None) -> Plan:
        """Turn on the spot towards ``goal`` (robot frame): the speed brought down and the yaw rate taken towards
        ±ω_max, each at its acceleration limit (the route layer's turn when its point lies beyond
        :meth:`rotate_threshold`, docs/method.md "Routes"); ``side`` (+1 left, −1 right) keeps a turn already begun
        going the same way, else the goal's side picks it."""
        c = self.cfg
        v = max(0.0, v_now - c.accel_v * period)
        if side is None:
            side = 1.0 if goal[1] >= 0.0 else -1.0
        target = math.copysign(c.omega_max, side)
        dw = c.accel_omega * period
        w = min(max(target, w_now - dw), w_now + dw)
        return Plan(v, float(np.clip(w, -c.omega_max, c.omega_max)), math.nan, 1, 1)

    def plan(
        self,
        goal: tuple[float, float],
        v_now: float,
        w_now: float,
        gait: Gait,
        period: float,
        obstacles: np.ndarray,
        surface: GroundView | None = None,
    ) -> Plan:
        """Eq. 9: the feasible (v, ω) of least J; stop (0, 0) when every rollout collides.

        ``goal`` is in the robot frame (x forward, y left). Units, as the paper's weights imply:
        goal and obs in metres, sur in cost units (0–255 per map), so with β = 2.4, 3.2, 0.05 a
        rollout may trade about 1 m of goal distance for 48 cost units of terrain.
        """
        V, W = self.window(v_now, w_now, gait, period, self.reachable_speed(goal))
        J, collide = self.objective(V, W, goal, obstacles, surface, gait)
        J = np.where(collide, np.inf, J)
        k = int(np.argmin(J))
        if not np.isfinite(J[k]):
            return Plan(0.0, 0.0, math.inf, 0, len(V))
        return Plan(float(V[k]), float(W[k]), float(J[k]), int((~collide).sum()), len(V))
