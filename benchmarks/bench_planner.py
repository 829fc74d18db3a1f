"""The vectorized DWA planner against a straightforward per-sample Python loop of the same objective,
and the loop rate of the whole navigator (perception → maps → planner) without and with the networks.

    python benchmarks/bench_planner.py [--repeat 50] [--no-navigator]

Both planners score the same (v, ω) samples on the same cost map and obstacles; the script checks
that they choose the same action and prints the time of each and their ratio. The navigator part
records 4 s of scenario 1 from the simulator once (50 Hz observations, 10 Hz frames) and feeds the
same readings to each navigator, timing only ``Navigator.act``.
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"

import argparse  # noqa: E402
import math  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from amco_cli.core.config import load_config  # noqa: E402
from amco_cli.core.datatypes import Command, Gait  # noqa: E402
from amco_cli.mapping.ground_grid import GroundGrid  # noqa: E402
from amco_cli.planning.planner import OBS_HORIZON, ROBOT_RADIUS, V_PATH_MIN, DwaPlanner, GroundView  # noqa: E402


def loop_plan(planner: DwaPlanner, goal, v_now, w_now, gait, period, obstacles, surface: GroundView):
    """One sample at a time, one rollout step at a time: the plain reading of eq. 7–9."""
    c = planner.cfg
    V, W = planner.window(v_now, w_now, gait, period, planner.reachable_speed(goal))
    grid = surface.grid
    px, py, yaw = surface.pose
    cy, sy = math.cos(yaw), math.sin(yaw)
    best, best_j = (0.0, 0.0), math.inf
    dt = planner.step(gait)
    steps = int(round(planner.horizon(gait) / dt))
    horizon = steps * dt
    for v, w in zip(V, W, strict=True):
        xs, ys = [], []
        for k in range(1, steps + 1):
            t = k * dt
            if abs(w) < 1e-9:
                xs.append(v * t)
                ys.append(0.0)
            else:
                xs.append(v / w * math.sin(w * t))
                ys.append(v / w * (1 - math.cos(w * t)))
        clearance, s_hit = math.inf, None
        if any(math.hypot(x - ox, y - oy) < ROBOT_RADIUS  # eq. 9: the ΔT rollout drops a sample that hits
               for x, y in zip(xs, ys, strict=True) for ox, oy in obstacles):
            continue
        total, count, fade = 0.0, 0, 0.0
        for k in range(1, steps + 1):  # the path: equal arc length up to the gait's path length
            arc = k * planner.path_length(gait) / steps
            kap = w / max(v, V_PATH_MIN)
            if abs(kap) < 1e-9:
                x, y = arc, 0.0
            else:
                x, y = math.sin(kap * arc) / kap, (1 - math.cos(kap * arc)) / kap
            wx, wy = px + cy * x - sy * y, py + sy * x + cy * y
            ix = math.floor(wx / grid.cell) - grid.origin[0]
            iy = math.floor(wy / grid.cell) - grid.origin[1]
            if 0 <= ix < grid.n and 0 <= iy < grid.n and not math.isnan(grid.values[ix, iy]):
                total += grid.values[ix, iy]
                count += 1
            fade += 1.0 - min(math.hypot(x, y) / surface.c_p_range_m, 1.0)
            for ox, oy in obstacles:
                d = math.hypot(x - ox, y - oy)
                clearance = min(clearance, d)
                if d < ROBOT_RADIUS and s_hit is None:
                    s_hit = arc  # the path's first point within the robot radius
        sur = (total / count if count else 0.0) + surface.c_p_near * fade / steps  # the test scene is all known
        ex, ey = goal[0] - xs[-1], goal[1] - ys[-1]
        err = abs((math.atan2(ey, ex) - w * horizon + math.pi) % (2 * math.pi) - math.pi)
        goal_term = math.hypot(ex, ey) + c.heading_weight * err
        obs_term = (max(0.0, OBS_HORIZON - clearance) if s_hit is None
                    else (OBS_HORIZON - ROBOT_RADIUS) + (planner.path_length(gait) - s_hit))
        J = c.beta_goal * goal_term + c.beta_obs * obs_term + c.beta_sur * sur
        if J < best_j:
            best, best_j = (float(v), float(w)), J
    return best, best_j


def timeit(fn, repeat: int, batches: int = 5) -> float:
    """Seconds per call: the best of ``batches`` batches of ``repeat`` calls (the least disturbed by
    whatever else shares the cores)."""
    fn()
    best = math.inf
    for _ in range(batches):
        t0 = time.perf_counter()
        for _ in range(repeat):
            fn()
        best = min(best, (time.perf_counter() - t0) / repeat)
    return best


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=50)
    ap.add_argument("--no-navigator", action="store_true", help="Only the planner comparison.")
    args = ap.parse_args()
    cfg = load_config()
    planner = DwaPlanner(cfg.planner)
    rng = np.random.default_rng(0)
    pl = cfg.planner
    grid = GroundGrid(pl.grid_cell_m, pl.grid_size_m, pl.view_range_m)
    grid.fill_world(lambda wx, wy: rng.uniform(0, 300, wx.shape))  # every cell known
    pose = (1.0, 0.5, 0.3)
    grid.recentre(pose[0], pose[1])
    surface = GroundView(grid, pose, 120.0, cfg.perception.proprio_map.range_m)
    ang = np.linspace(-math.pi, math.pi, 72, endpoint=False)
    scenes = {
        "sparse (one obstacle ahead)": np.where(np.abs(ang) < 0.5, 1.5 + 0.3 * np.cos(5 * ang), 6.0),
        "cluttered (every beam hits)": 1.2 + 3.0 * rng.random(72),
    }
    k = cfg.planner.v_samples * cfg.planner.omega_samples
    for name, ranges, gait in [(n, r, g) for n, r in scenes.items() for g in (Gait.TROT, Gait.CRAWL)]:
        print(f"{name}, {gait.value}: {k} samples × {round(planner.horizon(gait) / planner.step(gait))} rollout steps, "
              "one thread")
        obstacles = np.stack([ranges * np.cos(ang), ranges * np.sin(ang)], axis=1)[ranges < 6.0]
        args_ = ((6.0, 1.0), 0.4 if gait == Gait.TROT else 0.2, 0.0, gait, 1.0, obstacles, surface)
        p = planner.plan(*args_)
        (v, w), j = loop_plan(planner, *args_)
        assert (p.v, p.omega) == pytest_approx((v, w)), ((p.v, p.omega), (v, w))
        vec = timeit(lambda args_=args_: planner.plan(*args_), args.repeat)
        loop = timeit(lambda args_=args_: loop_plan(planner, *args_), max(1, args.repeat // 25))
        print(
            f"  {len(obstacles)} obstacle points: both choose (v, ω) = ({p.v:.3f}, {p.omega:.3f}), "
            f"J = {p.cost:.4f} / {j:.4f}"
        )
        print(f"  vectorized {vec * 1e3:.2f} ms | per-sample loop {loop * 1e3:.1f} ms | {loop / vec:.0f}× faster")
    bench_route(grid, pose, scenes["sparse (one obstacle ahead)"], ang, args.repeat)
    if not args.no_navigator:
        bench_navigator()


def bench_route(grid: GroundGrid, pose: tuple[float, float, float], ranges: np.ndarray, ang: np.ndarray,
                repeat: int) -> None:
    """One replan of the route layer (planning/route.py) on the 12 m ground grid, every cell known."""
    from amco_cli.planning.route import RoutePlanner

    cfg = load_config()
    pl = cfg.planner
    obstacles = np.stack([ranges * np.cos(ang), ranges * np.sin(ang)], axis=1)[ranges < 6.0]
    router = RoutePlanner(pl.route_cell_m, pl.beta_sur / pl.beta_goal)
    m = grid.n // round(pl.route_cell_m / grid.cell)
    for where, goal in (("goal inside the grid", (5.0, 2.0)), ("goal beyond the grid", (30.0, 3.0))):
        t = timeit(lambda goal=goal: router.plan(grid, pose, goal, obstacles), max(1, repeat // 5))
        r = router.route
        print(f"route replan, {m} × {m} cells of {pl.route_cell_m:g} m, {len(obstacles)} obstacle points, {where}: "
              f"{t * 1e3:.2f} ms (target ≤ 3 ms; {len(r.xy)} route points, cost {r.cost:.1f} m-equivalents)")


class LabelsOf:
    """A segmenter that returns the simulator's label mask of a recorded frame: perception without networks."""

    def __init__(self, table: dict[int, np.ndarray]) -> None:
        self.table = table

    def __call__(self, rgb: np.ndarray) -> np.ndarray:
        return self.table[id(rgb)]


def bench_navigator() -> None:
    from amco_cli import load_backend
    from amco_cli.core.resources import resource
    from amco_cli.perception.proprio import EllipseModel
    from amco_cli.perception.reliability import ReliabilityEstimator, estimator_from_config
    from amco_cli.perception.segmentation import make_segmenter
    from amco_cli.planning.navigator import Navigator

    cfg = load_config()
    sim = load_backend("pybullet", cfg)
    obs = sim.reset("scenario1", 0)
    readings, labels = [], {}
    command = Command(0.4, 0.05, Gait.TROT)
    while obs.t < 4.0:
        readings.append(obs)
        if obs.rgb is not None and id(obs.rgb) not in labels:
            labels[id(obs.rgb)] = sim.truth().labels.copy()
        obs = sim.step(command)
    sim.close()
    frames = len({r.rgb_t for r in readings})
    model = EllipseModel.load(resource(cfg.perception.ellipses))
    r = cfg.perception.reliability
    plain = ReliabilityEstimator(r.rho, r.lambdas, r.haar_threshold, r.haar_min_zero)
    variants = {
        "inbuilt (ranges only)": (load_config([resource("configs/methods/inbuilt.yaml")]), None, None),
        "amco, no networks (label masks, Haar ξ)": (cfg, LabelsOf(labels), plain),
        "amco, segmenter + blur network": (
            cfg, make_segmenter(str(resource(cfg.perception.segmenter))), estimator_from_config(r)),
        "amco, segmenter + blur network, planner.route=none": (
            load_config(overrides=["planner.route=none"]), make_segmenter(str(resource(cfg.perception.segmenter))),
            estimator_from_config(r)),
    }
    print(f"navigator on {len(readings)} recorded observations ({frames} camera frames), one thread")
    for name, (c, seg, rel) in variants.items():
        nav = Navigator(c, model, seg, rel, 1 / cfg.backend.pybullet.step_hz)
        t0 = time.perf_counter()
        for o in readings:
            nav.act(o, (16.0, 0.0))
        dt = time.perf_counter() - t0
        print(f"  {name}: {dt / len(readings) * 1e3:.2f} ms per step on average, {len(readings) / dt:.0f} steps/s "
              f"({dt / 4.0:.2f} s of compute per simulated 4 s)")


def pytest_approx(pair):
    """Tuple compare within float noise."""

    class _Near(tuple):
        def __eq__(self, other):
            return all(abs(a - b) < 1e-9 for a, b in zip(self, other, strict=True))

    return _Near(pair)


if __name__ == "__main__":
    main()
