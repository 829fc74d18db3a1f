"""How a gait feels in its steady state, against how the walk began: s (eq. 3's felt reading) of a straight walk
whose first seconds were another gait, beside the fitted typical s that eq. 3 subtracts.

    python tools/probe_gait_start.py [--terrain concrete,sand] [--gait crawl,trot] [--starts auto]
                                     [--controller UNLOAD_DZ=0] [--seconds 26] [--tail 8]

Each run: reset on the single-terrain course, walk a lead gait at its navigation speed for some seconds (0: the gait
from the backend's settle, as `amco collect` starts it; ``--starts auto``: the six starts of docs/method.md's
criterion), then the gait at its navigation speed,
straight (the heading hold of `amco collect`, y = 0), until ``seconds``. Printed: the mean and standard deviation of
s over the last ``tail`` seconds (a 2 s window every 0.05 s, against the gait's own stable reference, as navigation
computes it), the mean knee torques (fl, fr, hl, hr, N·m) over the same tail, and the default model's fitted typical
s of the pair (its collection course: weave, 80–100 % of the speed). The numbers behind docs/method.md "Eq. 3",
"The crawl's steady states" (2026-12-23).
"""

from __future__ import annotations

import argparse
from types import SimpleNamespace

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


class LowPassHold:
    """A probed variant of the collection's heading hold (``--steer lowpass``, not what `amco collect` uses): the same
    law on the pose low-passed over ``tau_s``, so that it answers drift and not the gait's own yaw sway
    (docs/method.md "The crawl's steady states", the withdrawn heading-hold change)."""

    def __init__(self, period_s: float, tau_s: float = 1.0) -> None:
        self.a = period_s / (tau_s + period_s)
        self.y: float | None = None
        self.yaw = 0.0

    def __call__(self, obs: object) -> float:
        _, y, yaw = obs.pose  # type: ignore[attr-defined]
        if self.y is None:
            self.y, self.yaw = float(y), float(yaw)
        self.y += self.a * (float(y) - self.y)
        self.yaw += self.a * (float(yaw) - self.yaw)
        return _heading_hold(SimpleNamespace(pose=(0.0, self.y, self.yaw)))  # type: ignore[arg-type]


def tail_windows(sim: object, model: EllipseModel, terrain: str, gait: Gait, lead: Gait, lead_s: float,
                 seconds: float, tail: float, speeds: dict[Gait, float], steer: str = "hold",
                 ) -> tuple[np.ndarray, np.ndarray]:
    """The 2 s feature windows (one every 0.05 s) and the knee torques of the last ``tail`` seconds of one straight
    walk: ``lead`` for ``lead_s`` seconds, then ``gait``. ``steer``: ``hold`` (the collection's heading hold),
    ``lowpass`` (its law on the pose low-passed over 1 s), ``none`` (ω = 0)."""
    n = int(round(model.window_s / sim.period_s))  # type: ignore[attr-defined]
    every = max(1, int(round(0.05 / sim.period_s)))  # type: ignore[attr-defined]
    obs = sim.reset(f"terrain:{terrain}", 0)  # type: ignore[attr-defined]
    lowpass = LowPassHold(float(sim.period_s))  # type: ignore[attr-defined]
    hold = {"hold": _heading_hold, "lowpass": lowpass, "none": lambda _obs: 0.0}[steer]
    t0, buf, windows, knees, k = obs.t, [], [], [], 0
    while obs.t - t0 < seconds:
        g = lead if obs.t - t0 < lead_s else gait
        obs = sim.step(Command(speeds[g], hold(obs), g))  # type: ignore[attr-defined]
        buf = [*buf[-(n - 1):], observation_signals(obs, model.signals)]
        k += 1
        if obs.t - t0 > seconds - tail and len(buf) == n and k % every == 0:
            windows.append(window_stats(np.stack(buf, axis=1), model.stats))
            knees.append(obs.joint_torque[KNEES])
    return np.stack(windows), np.stack(knees)


def walk(sim: object, model: EllipseModel, terrain: str, gait: Gait, lead: Gait, lead_s: float, seconds: float,
         tail: float, speeds: dict[Gait, float], steer: str = "hold") -> tuple[float, float, np.ndarray]:
    """(mean s, sd of s, mean knee torques) over the last ``tail`` seconds of one walk (``tail_windows``)."""
    windows, knees = tail_windows(sim, model, terrain, gait, lead, lead_s, seconds, tail, speeds, steer)
    ss = model.s(windows, gait)
    return float(np.mean(ss)), float(np.std(ss)), np.mean(knees, axis=0)


def starts_for(gait: Gait, spec: str) -> list[tuple[Gait, float]]:
    """The (lead gait, seconds) of each walk: ``auto`` is the criterion's six (docs/method.md "Eq. 3"): the other
    gait (trot; crawl for the trot) for 0, 0.5, 1, 2, 4 s, then the third gait for 3 s; else ``trot:0,0.5;amble:3``."""
    if spec == "auto":
        other = Gait.CRAWL if gait == Gait.TROT else Gait.TROT
        third = next(g for g in (Gait.TROT, Gait.CRAWL, Gait.AMBLE) if g not in (gait, other))
        return [(other, v) for v in (0.0, 0.5, 1.0, 2.0, 4.0)] + [(third, 3.0)]
    out = []
    for part in spec.split(";"):
        name, _, values = part.partition(":")
        out += [(Gait.parse(name), float(v)) for v in values.split(",")]
    return out


def set_controller(assignments: list[str]) -> None:
    """``NAME=VALUE`` of GaitController class constants, for probing a variant (never the shipped default)."""
    from amco_pybullet.locomotion import GaitController

    for item in assignments:
        name, _, value = item.partition("=")
        if not hasattr(GaitController, name):
            raise SystemExit(f"--controller {item}: GaitController has no {name}")
        current = getattr(GaitController, name)
        setattr(GaitController, name, value.lower() in ("1", "true") if isinstance(current, bool) else float(value))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--terrain", default="concrete")
    ap.add_argument("--gait", default="crawl", help="one or more, comma-separated")
    ap.add_argument("--starts", default="auto", help="auto, or e.g. trot:0,0.5,1;amble:3")
    ap.add_argument("--controller", action="append", default=[], metavar="NAME=VALUE",
                    help="a GaitController constant for a probed variant (repeatable)")
    ap.add_argument("--steer", choices=("hold", "lowpass", "none"), default="hold",
                    help="yaw rate: the collection's heading hold, its law on a low-passed pose, or none")
    ap.add_argument("--seconds", type=float, default=26.0)
    ap.add_argument("--tail", type=float, default=8.0)
    args = ap.parse_args()
    set_controller(args.controller)
    cfg = load_config()
    cfg.backend.pybullet.camera_hz = 0.0  # proprioception only
    model = EllipseModel.load(resource(cfg.perception.ellipses))
    speeds = {g: navigation_speed(cfg.planner, g) for g in (Gait.TROT, Gait.CRAWL, Gait.AMBLE)}
    sim = load_backend("pybullet", cfg)
    print("terrain,gait,lead,lead_s,s_mean,s_sd,typical_s,knee_fl,knee_fr,knee_hl,knee_hr")
    spreads = []
    try:
        for gait in (Gait.parse(g) for g in args.gait.split(",")):
            for terrain in args.terrain.split(","):
                typical = model.typical_s(parse_terrain(terrain), gait)
                values = []
                for lead, lead_s in starts_for(gait, args.starts):
                    s, sd, kn = walk(sim, model, terrain, gait, lead, lead_s, args.seconds, args.tail, speeds,
                                     args.steer)
                    values.append(s)
                    print(f"{terrain},{gait.value},{lead.value},{lead_s:g},{s:.3f},{sd:.3f},{typical:.3f},"
                          + ",".join(f"{v:.2f}" for v in kn), flush=True)
                spreads.append(f"# {gait.value} on {terrain}: spread {max(values) - min(values):.3f} "
                               f"({min(values):.3f}-{max(values):.3f})")
    finally:
        sim.close()
    print("\n".join(spreads))


if __name__ == "__main__":
    main()
