"""How each ellipse fit reads a walk steered like navigation against one steered like the collection: for every
(terrain, gait) pair, s (eq. 3's felt reading) and the history's reading κ·(s − typical s) under each given model.

    python tools/probe_steering.py [--models models/ellipses/default.yaml,runs/fit_sensitivity/pooled.yaml]
                                   [--terrain concrete,sand,rocks,grass] [--gait crawl,trot,amble]
                                   [--steer hold,none] [--seconds 26] [--tail 8]

Each walk: reset on the single-terrain course (seed 0), the gait from the backend's settle (as `amco collect`
starts it) at its navigation speed, straight along y = 0, steered by ``hold`` (the collection's heading hold on the
raw pose) or ``none`` (ω = 0: navigation's DWA commands ω with a standard deviation of 0.004 rad/s on a straight
line, and replaying AMCO's own commands read as ω = 0 did, docs/method.md "The crawl's steady states"). The walk's
2 s windows over the last ``tail`` seconds (one every 0.05 s) are read by every model: printed per pair and model,
the mean s, the model's typical s of the pair, and κ·(s − typical) with κ re-derived from that model as navigation
does (`CostScales.derive`). No method and no map is involved. The numbers behind docs/method.md "What a
navigation-like walk reads under each fit".
"""

from __future__ import annotations

import argparse
from pathlib import Path

from probe_gait_start import tail_windows  # tools/ is on sys.path when this script runs

from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Gait
from amco_cli.core.plugins import load_backend
from amco_cli.core.resources import resource
from amco_cli.core.terrain import parse_terrain
from amco_cli.mapping.costmaps import CostScales
from amco_cli.perception.proprio import EllipseModel
from amco_cli.planning.planner import navigation_speed


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", default="models/ellipses/default.yaml", help="comma-separated ellipse models")
    ap.add_argument("--terrain", default="concrete,sand,rocks,grass")
    ap.add_argument("--gait", default="crawl,trot,amble")
    ap.add_argument("--steer", default="hold,none", help="comma-separated: hold, lowpass, none")
    ap.add_argument("--seconds", type=float, default=26.0)
    ap.add_argument("--tail", type=float, default=8.0)
    args = ap.parse_args()
    cfg = load_config()
    cfg.backend.pybullet.camera_hz = 0.0  # proprioception only
    models = {Path(p).stem: EllipseModel.load(resource(p)) for p in args.models.split(",")}
    kappa = {name: CostScales.derive(m, cfg.perception).kappa for name, m in models.items()}
    first = next(iter(models.values()))
    for m in models.values():
        if (m.signals, m.stats, m.window_s) != (first.signals, first.stats, first.window_s):
            raise SystemExit("--models: every model must read the same signals, statistics and window")
    speeds = {g: navigation_speed(cfg.planner, g) for g in (Gait.TROT, Gait.CRAWL, Gait.AMBLE)}
    sim = load_backend("pybullet", cfg)
    print("| terrain | gait | steer | " + " | ".join(f"{k}: s, typical, κ·(s − typical)" for k in models) + " |")
    print("|---|---|---|" + "---|" * len(models))
    try:
        for gait in (Gait.parse(g) for g in args.gait.split(",")):
            for terrain in args.terrain.split(","):
                for steer in args.steer.split(","):
                    x, _ = tail_windows(sim, first, terrain, gait, gait, 0.0, args.seconds, args.tail, speeds, steer)
                    cells = []
                    for name, m in models.items():
                        s = float(m.s(x, gait).mean())
                        typ = m.typical_s(parse_terrain(terrain), gait)
                        cells.append(f"{s:.3f}, {typ:.3f}, {kappa[name] * (s - typ):+.1f}")
                    print(f"| {terrain} | {gait.value} | {steer} | " + " | ".join(cells) + " |", flush=True)
    finally:
        sim.close()


if __name__ == "__main__":
    main()
