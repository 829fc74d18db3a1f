"""Where a simulated second's CPU goes, against its floors, measured side by side in one process (issue 31).

    python benchmarks/bench_floors.py [--scenario scenario1] [--seconds 20] [--frames 20]

Runs two real episodes through the episode loop on a soil scenario (scenario1: concrete, then sand and wet
sand, so the foot-soil law works from x = 3 m on; a `flat` run would let it return early): Inbuilt (no
camera: physics, controller, soil, lidar, stereo, planner) and AMCO (camera at 10 Hz, segmenter and blur
net on every frame). For each it prints CPU-s per simulated second and beside it the floors measured in the
same process:

- raw stepping: the CPU time inside ``p.stepSimulation`` during that very episode (the same robot on the
  same ground, contacts and forces; what Bullet itself costs), 500 steps a simulated second;
- one render: the body camera's raw capture (TinyRenderer, 320×240), median of ``--frames``;
- the two networks: the segmenter and the blur regressor on one of those frames, median of ``--frames``.

Camera-less target ≤ 2.5× raw stepping; AMCO ≤ 1.3× (raw stepping + 10 renders + 10 × both networks) per
simulated second (the issue's targets; a lower rate would not be a speed-up). One torch thread, as an eval
worker runs. The headline (issue 40): the simulator's own step() against raw stepping (camera-less), with the
navigator's planning per act() call beside it — planning is not simulation.
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from dataclasses import dataclass  # noqa: E402

import pybullet as p  # noqa: E402

from amco_cli.core.config import load_config, method_config_path  # noqa: E402
from amco_cli.core.plugins import load_backend  # noqa: E402
from amco_cli.planning.navigator import Navigator  # noqa: E402
from amco_cli.runtime.episode import run_episode  # noqa: E402


@dataclass
class EpisodeCost:
    """CPU of one episode: all of it, and the part inside Bullet's stepSimulation."""

    method: str
    sim_s: float
    cpu_s: float
    step_cpu_s: float
    steps: int
    x_end: float
    sim_cpu_s: float  # inside the backend's step() (physics, controller, soil, sensors, render), reset excluded
    nav_cpu_s: float  # inside the navigator's act() (perception, maps, route, DWA)
    nav_calls: int = 0  # act() calls

    @property
    def sim_per_sim_s(self) -> float:
        return self.sim_cpu_s / self.sim_s

    @property
    def nav_per_sim_s(self) -> float:
        return self.nav_cpu_s / self.sim_s

    @property
    def per_sim_s(self) -> float:
        return self.cpu_s / self.sim_s

    @property
    def raw_per_sim_s(self) -> float:
        """Raw stepping's CPU per simulated second at the physics rate."""
        return self.step_cpu_s / self.steps * (self.steps / self.sim_s)


def _cpu_ms(fn, n: int) -> float:
    fn()
    times = []
    for _ in range(n):
        c0 = time.process_time()
        fn()
        times.append(time.process_time() - c0)
    return 1e3 * statistics.median(times)


def episode(method: str, scenario: str, seconds: float, frames: int) -> tuple[EpisodeCost, dict[str, float]]:
    """One episode of ``method``; for a method that looks, the render and network floors as well (ms)."""
    cfg = load_config([method_config_path(method)], ["run.seed=0", "run.threads=1"])
    sim = load_backend("pybullet", cfg)
    real_step = p.stepSimulation
    acc = {"cpu": 0.0, "n": 0}

    def timed_step(*args, **kwargs):
        c0 = time.process_time()
        real_step(*args, **kwargs)
        acc["cpu"] += time.process_time() - c0
        acc["n"] += 1

    floors: dict[str, float] = {}
    parts = {"sim": 0.0, "nav": 0.0, "sim_n": 0, "nav_n": 0}

    def timed(fn, key):
        def wrapper(*args, **kwargs):
            c0 = time.process_time()
            try:
                return fn(*args, **kwargs)
            finally:
                parts[key] += time.process_time() - c0
                parts[key + "_n"] += 1
        return wrapper

    try:
        nav = Navigator.from_config(cfg, float(sim.period_s), sim)
        # the gate's own step (the clip is part of a step's cost); the gate forwards plain assignments to its backend
        object.__setattr__(sim, "step", timed(sim.step, "sim"))
        nav.act = timed(nav.act, "nav")
        p.stepSimulation = timed_step
        try:
            c0 = time.process_time()
            result = run_episode(sim, nav, nav.model, cfg.episode, scenario=scenario, seed=0, time_limit_s=seconds)
            cpu = time.process_time() - c0
        finally:
            p.stepSimulation = real_step
        steps = acc["n"] - int(0.5 / sim.dt)  # less the reset's settling steps, which the episode time excludes
        settle_cpu = acc["cpu"] * (int(0.5 / sim.dt) / acc["n"])
        cost = EpisodeCost(method, result.metrics["duration_s"], cpu, acc["cpu"] - settle_cpu, steps,
                           result.steps[-1].x, parts["sim"], parts["nav"], int(parts["nav_n"]))
        if nav.vision:
            st = getattr(sim, "_state", None) or sim.robot.read_state()  # (read_state: before issue 31)
            cam = sim.camera
            rgb = sim.frame.rgb
            floors["render"] = _cpu_ms(lambda: cam.capture(st.base_pos, st.base_quat, sim.lut), frames)
            floors["segmenter"] = _cpu_ms(lambda: nav.segmenter(rgb), frames)
            blur = nav.mapper.reliability.blur_model
            floors["blur net"] = _cpu_ms(lambda: blur(rgb), frames) if blur is not None else 0.0
    finally:
        sim.close()
    return cost, floors


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default="scenario1")
    ap.add_argument("--seconds", type=float, default=20.0, help="simulated seconds per episode")
    ap.add_argument("--frames", type=int, default=20, help="repeats of each floor's timing")
    args = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores; {args.scenario}, "
          f"{args.seconds:g} simulated s per episode; CPU time of this process")
    blind, _ = episode("inbuilt", args.scenario, args.seconds, args.frames)
    amco, floors = episode("amco", args.scenario, args.seconds, args.frames)
    step_us = 1e6 * blind.step_cpu_s / blind.steps
    # the headline (issue 40): the simulator's own step against raw stepping, camera-less; planning is not simulation
    print(f"\nheadline: inbuilt's simulator step() {blind.sim_per_sim_s:.3f} CPU-s per sim-s ÷ raw stepping "
          f"{blind.raw_per_sim_s:.3f} = {blind.sim_per_sim_s / blind.raw_per_sim_s:.2f}× (target ≤ 2.5×); planning "
          f"beside it: inbuilt {1e3 * blind.nav_cpu_s / max(blind.nav_calls, 1):.1f} ms, amco "
          f"{1e3 * amco.nav_cpu_s / max(amco.nav_calls, 1):.1f} ms per act() call")
    print(f"\nraw stepping (inside stepSimulation, during the episodes): inbuilt {step_us:.0f} µs, "
          f"amco {1e6 * amco.step_cpu_s / amco.steps:.0f} µs per physics step")
    for name, value in floors.items():
        print(f"{name}: {value:.1f} ms per frame (CPU, median of {args.frames})")
    print(f"\n{'method':>8} | reached x | CPU-s per sim-s | floor CPU-s per sim-s | ratio | target")
    ratio = blind.per_sim_s / blind.raw_per_sim_s
    print(f"{'inbuilt':>8} | {blind.x_end:7.2f} m | {blind.per_sim_s:15.3f} | {blind.raw_per_sim_s:21.3f} | "
          f"{ratio:4.2f}× | ≤ 2.5×")
    floor = amco.raw_per_sim_s + 10 * sum(floors.values()) / 1e3
    print(f"{'amco':>8} | {amco.x_end:7.2f} m | {amco.per_sim_s:15.3f} | {floor:21.3f} | "
          f"{amco.per_sim_s / floor:4.2f}× | ≤ 1.3×")
    print(f"  (amco's floor: raw stepping {amco.raw_per_sim_s:.3f} + 10 × ({' + '.join(floors)}) "
          f"{10 * sum(floors.values()) / 1e3:.3f})")
    print("\nwhere it goes, CPU-s per sim-s (the rest: reset, episode loop, records):")
    print(f"{'method':>8} | simulator step() | of it raw stepping | navigator act() | simulator ÷ raw")
    for c in (blind, amco):
        print(f"{c.method:>8} | {c.sim_per_sim_s:16.3f} | {c.raw_per_sim_s:18.3f} | {c.nav_per_sim_s:15.3f} | "
              f"{c.sim_per_sim_s / c.raw_per_sim_s:5.2f}×")


if __name__ == "__main__":
    main()
