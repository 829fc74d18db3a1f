"""How a gait feels in its steady state, against how the walk began: s (eq. 3's felt reading) of a straight walk
whose first seconds were another gait, beside the fitted typical s that eq. 3 subtracts.

    python tools/probe_gait_start.py [--terrain concrete,sand] [--gait crawl] [--lead trot] [--lead-s 0,0.5,1,2,4]
                                     [--seconds 26] [--tail 8]

Each run: reset on the single-terrain course, walk the lead gait at its navigation speed for ``lead-s`` seconds
(0: the gait from the backend's settle, as `amco collect` starts it), then the gait at its navigation speed,
straight (the heading hold of `amco collect`, y = 0), until ``seconds``. Printed: the mean and standard deviation of
s over the last ``tail`` seconds (a 2 s window every 0.05 s, against the gait's own stable reference, as navigation
computes it), the mean knee torques (fl, fr, hl, hr, N·m) over the same tail, and the default model's fitted typical
s of the pair (its collection course: weave, 80–100 % of the speed). The numbers behind docs/method.md "Eq. 3",
"The crawl's steady states" (2026-12-23).
"""

from __future__ import annotations

import argparse

import numpy as np

from amco_cli.app.collect import _heading_hold
from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Command, Gait
from amco_cli.core.plugins import load_backend
from amco_cli.core.resources import resource
from amco_cli.core.terrain import parse_terrain
from amco_cli.perception.features import observation_signals, window_stats
from amco_cli.perception.proprio import EllipseModel
from amco_cli.planning.planner import navigation_speed

KNEES = [2, 5, 8, 11]  # the kn joints in Spot order


def walk(sim: object, model: EllipseModel, terrain: str, gait: Gait, lead: Gait, lead_s: float, seconds: float,
         tail: float, speeds: dict[Gait, float]) -> tuple[float, float, np.ndarray]:
    """(mean s, sd of s, mean knee torques) over the last ``tail`` seconds of one walk."""
    n = int(round(model.window_s / sim.period_s))  # type: ignore[attr-defined]
    every = max(1, int(round(0.05 / sim.period_s)))  # type: ignore[attr-defined]
    obs = sim.reset(f"terrain:{terrain}", 0)  # type: ignore[attr-defined]
    t0, buf, ss, knees, k = obs.t, [], [], [], 0
    while obs.t - t0 < seconds:
        g = lead if obs.t - t0 < lead_s else gait
        obs = sim.step(Command(speeds[g], _heading_hold(obs), g))  # type: ignore[attr-defined]
        buf = [*buf[-(n - 1):], observation_signals(obs, model.signals)]
        k += 1
        if obs.t - t0 > seconds - tail and len(buf) == n and k % every == 0:
            ss.append(float(model.s(window_stats(np.stack(buf, axis=1), model.stats), gait)))
            knees.append(obs.joint_torque[KNEES])
    return float(np.mean(ss)), float(np.std(ss)), np.mean(knees, axis=0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--terrain", default="concrete")
    ap.add_argument("--gait", default="crawl")
    ap.add_argument("--lead", default="trot")
    ap.add_argument("--lead-s", default="0,0.5,1,2,4")
    ap.add_argument("--seconds", type=float, default=26.0)
    ap.add_argument("--tail", type=float, default=8.0)
    args = ap.parse_args()
    cfg = load_config()
    cfg.backend.pybullet.camera_hz = 0.0  # proprioception only
    model = EllipseModel.load(resource(cfg.perception.ellipses))
    gait, lead = Gait.parse(args.gait), Gait.parse(args.lead)
    speeds = {g: navigation_speed(cfg.planner, g) for g in (gait, lead)}
    sim = load_backend("pybullet", cfg)
    print("terrain,gait,lead,lead_s,s_mean,s_sd,typical_s,knee_fl,knee_fr,knee_hl,knee_hr")
    try:
        for terrain in args.terrain.split(","):
            typical = model.typical_s(parse_terrain(terrain), gait)
            for lead_s in (float(v) for v in args.lead_s.split(",")):
                s, sd, kn = walk(sim, model, terrain, gait, lead, lead_s, args.seconds, args.tail, speeds)
                print(f"{terrain},{gait.value},{lead.value},{lead_s:g},{s:.3f},{sd:.3f},{typical:.3f},"
                      + ",".join(f"{v:.2f}" for v in kn), flush=True)
    finally:
        sim.close()


if __name__ == "__main__":
    main()
