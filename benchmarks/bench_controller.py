"""What the gait controller costs per physics step, per gait, beside what the rest of the step costs (issue 40).

    python benchmarks/bench_controller.py [--seconds 10] [--ground concrete]

Walks each gait straight at its navigation speed on one ground (the camera off) and times, per physics step, the
controller's ``torques`` call and the whole physics step around it (controller, soil, Bullet's step, state read),
median and mean over the walk. The trot and the amble share one law with the crawl's predecessor, so the crawl's
cost against the trot's in the same run is the figure that travels between machines; run it on two checkouts one
after the other to compare controllers (docs/performance.md).
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

from amco_pybullet.backend import PybulletBackend  # noqa: E402

from amco_cli.app.collect import _heading_hold  # noqa: E402
from amco_cli.core.config import load_config  # noqa: E402
from amco_cli.core.datatypes import Command, Gait  # noqa: E402
from amco_cli.planning.planner import navigation_speed  # noqa: E402


def walk(sim: PybulletBackend, ground: str, gait: str, seconds: float) -> tuple[list[float], list[float]]:
    """Per physics step: the controller's CPU time and the whole step's (µs), after a 2 s start."""
    scenario = {"name": "bench", "bounds": [-2.0, 40.0, -3.0, 3.0], "base": ground, "start": [0.0, 0.0, 0.0],
                "goal": None, "time_limit_s": 1e9, "stuck_s": 100.0, "patches": [], "obstacles": []}
    obs = sim.reset(scenario, 0)
    ctrl, inner = sim.controller, sim._physics_step
    torques = ctrl.torques
    ctl_us: list[float] = []
    step_us: list[float] = []
    clock = time.perf_counter

    def timed_torques(*args, **kwargs):
        t0 = clock()
        out = torques(*args, **kwargs)
        ctl_us.append((clock() - t0) * 1e6)
        return out

    def timed_step(*args, **kwargs):
        t0 = clock()
        inner(*args, **kwargs)
        step_us.append((clock() - t0) * 1e6)

    ctrl.torques = timed_torques
    sim._physics_step = timed_step
    v = navigation_speed(sim.cfg.planner, gait)
    while obs.t < seconds:
        obs = sim.step(Command(v, _heading_hold(obs), Gait(gait)))
    skip = int(2.0 / sim.dt)
    return ctl_us[skip:], step_us[skip:]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--ground", default="concrete")
    args = ap.parse_args()
    sim = PybulletBackend(load_config(overrides=["backend.pybullet.camera_hz=0"]))
    print(f"load average {os.getloadavg()[0]:.2f}; {args.ground}, {args.seconds:g} s a gait")
    print("| gait | controller µs per physics step, median / mean | whole physics step µs, median / mean "
          "| controller ÷ trot's (mean) |")
    print("|---|---|---|---|")
    rows = {g: walk(sim, args.ground, g, args.seconds) for g in ("trot", "amble", "crawl")}
    trot = statistics.fmean(rows["trot"][0])
    for g, (ctl, step) in rows.items():
        print(f"| {g} | {statistics.median(ctl):.0f} / {statistics.fmean(ctl):.0f} | "
              f"{statistics.median(step):.0f} / {statistics.fmean(step):.0f} | {statistics.fmean(ctl) / trot:.2f} |")
    sim.close()


if __name__ == "__main__":
    main()
