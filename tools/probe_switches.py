"""Gait switches while turning and changing speed, as the navigation planner makes them: falls and the attitude peak.

    python tools/probe_switches.py                          # the full table (markdown)
    python tools/probe_switches.py --materials concrete --pairs crawl:amble --omegas 0.2 --seeds 0

Each run: a flat course of one material (tools/probe_terrain.py's courses, wider; ``sand>concrete``: sand up to
x = 1 m, then concrete, so that the feet leave the sand's holes for the concrete's edge around the switch), the
camera off, a scripted
command at 50 Hz as a DWA planner gives it: gait A at v 0.2 m/s, a speed step to 0.6 m/s at 2.5 s, the switch to
gait B at the first step after 3 s at which gait A's clock has passed seed / 3 of its cycle (so the seeds switch at
three phases of the gait), a step down to 0.3 m/s 0.5 s later, every speed clipped to the planner's v_max of the
gait in effect (configs/default.yaml); the yaw rate ω all along; ``--seconds`` in all. Reported per ordered pair
of gaits and ω, over the seeds: falls (Truth.failure == "fallen"),
and the largest |roll| and |pitch| (deg) after the switch.
"""

from __future__ import annotations

import argparse
import itertools
import math
import os
import sys
import time

import pybullet as p

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

sys.path.insert(0, os.path.dirname(__file__))
from amco_pybullet.backend import PybulletBackend  # noqa: E402
from amco_pybullet.limits import LIMITS  # noqa: E402
from probe_terrain import course  # noqa: E402

from amco_cli import Command, Gait  # noqa: E402
from amco_cli.core.config import load_config  # noqa: E402
from amco_cli.core.motion_gate import limit_motion  # noqa: E402

GAITS = ("trot", "amble", "crawl")
MATERIALS = ("concrete", "sand", "grass", "sand>concrete")
EDGE_X = 1.0  # m, where sand>concrete changes material (the robot is near it at the switch)
SWITCH_S = 3.0
# (from t, v) before clipping to the gait's v_max; the last one's t counts from the switch
SPEEDS = ((0.0, 0.2), (2.5, 0.6), (0.5, 0.3))


def wide_course(material: str) -> dict:
    """probe_terrain's course of one material, 24 m wide, so that a turning walk stays on it; ``a>b``: material a
    up to x = EDGE_X, b beyond."""
    first, _, second = material.partition(">")
    c = course(first)
    c["bounds"] = [-12.0, 32.0, -12.0, 12.0]
    c["patches"][0]["rect"] = [-12.0, EDGE_X if second else 32.0, -12.0, 12.0]
    if second:
        c["base"] = second
    return c


def run(sim: PybulletBackend, vmax: dict, material: str, a: str, b: str, omega: float, seed: int,
        seconds: float) -> dict:
    """One scripted walk; the failure and the attitude peaks (deg) after the switch."""
    sim.reset(wide_course(material), seed)
    roll_pk = pitch_pk = 0.0
    failure = None
    phase = (seed / 3.0) % 1.0
    t_sw, last = math.inf, 0.0
    for k in range(round(seconds * 50)):
        t = k / 50.0
        now = (sim.controller.clock - phase) % 1.0
        if t >= SWITCH_S and t_sw == math.inf and now < last:  # the clock passed the phase
            t_sw = t
        last = now
        gait = a if t < t_sw else b
        v = SPEEDS[0][1] if t < SPEEDS[1][0] else SPEEDS[1][1] if t < t_sw + SPEEDS[2][0] else SPEEDS[2][1]
        sim.step(Command(min(v, vmax[gait]), omega, Gait(gait)))
        if t >= t_sw:
            roll, pitch, _ = p.getEulerFromQuaternion(sim.robot.read_state().base_quat)
            roll_pk = max(roll_pk, abs(math.degrees(roll)))
            pitch_pk = max(pitch_pk, abs(math.degrees(pitch)))
        failure = sim.truth().failure
        if failure:
            break
    return {"failure": failure, "roll": roll_pk, "pitch": pitch_pk, "t": t}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--materials", nargs="+", default=list(MATERIALS))
    ap.add_argument("--pairs", nargs="+", default=[f"{a}:{b}" for a, b in itertools.permutations(GAITS, 2)],
                    help="from:to gait pairs (default: the 6 ordered pairs)")
    ap.add_argument("--omegas", nargs="+", type=float, default=[-0.2, 0.0, 0.2])
    ap.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    ap.add_argument("--seconds", type=float, default=7.0)
    args = ap.parse_args()
    cfg = load_config(overrides=["backend.pybullet.camera_hz=0"])
    pl = cfg.planner
    vmax = {"trot": pl.v_max, "amble": pl.v_max_amble, "crawl": pl.v_max_crawl}
    sim = limit_motion(PybulletBackend(cfg), LIMITS)  # commands held to the A1's limits, as load_backend does
    t0 = time.perf_counter()
    total = 0
    print("| material | switch | ω (rad/s) | falls | max roll after (deg) | max pitch after (deg) |")
    print("|---|---|---|---|---|---|")
    for material in args.materials:
        for pair in args.pairs:
            a, b = pair.split(":")
            for omega in args.omegas:
                rs = [run(sim, vmax, material, a, b, omega, s, args.seconds) for s in args.seeds]
                falls = [r for r in rs if r["failure"] == "fallen"]
                total += len(falls)
                when = ", ".join(f"s{s} at {r['t']:.1f} s" for s, r in zip(args.seeds, rs, strict=True)
                                 if r["failure"])
                when = f" ({when})" if when else ""
                print(f"| {material} | {a} → {b} | {omega:+.1f} | {len(falls)}/{len(rs)}{when} "
                      f"| {max(r['roll'] for r in rs):.1f} | {max(r['pitch'] for r in rs):.1f} |", flush=True)
    n = len(args.materials) * len(args.pairs) * len(args.omegas) * len(args.seeds)
    print(f"\n{total} falls in {n} runs of {args.seconds:g} s; {time.perf_counter() - t0:.0f} s wall", file=sys.stderr)
    sim.close()


if __name__ == "__main__":
    main()
