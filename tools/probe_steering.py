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

    python tools/probe_steering.py --sanity [--model models/ellipses/default.yaml] [--pool datasets/sim_proprio]
                                   [--held-out DIR | --seeds 10-14] [--seconds 30]

The history sanity read of issue 41 (decided before the refit): each (terrain, gait) pair's navigation-like walks on
seeds not in the fit (``--held-out``: logs of `amco collect --steer nav`; without it they are walked now, ``--seeds``)
read as eq. 3 reads them: κ·(s − s̄), s the mean over the walks' windows, s̄ the pair's fitted typical s, κ derived
from the model. Printed per pair with the fit's own windows' standard deviation of s (from ``--pool``, the logs the
model was fitted on) and whether the held-back mean lies within one of it (criterion 1); then the verdict: the median
over the pairs of |κ·(s − s̄)| ≤ 10 and the crawl on concrete ≤ 10. A walk that fell wrote no log and is named.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
from pathlib import Path

from probe_gait_start import tail_windows  # tools/ is on sys.path when this script runs

from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Gait
from amco_cli.core.plugins import load_backend
from amco_cli.core.resources import resource
from amco_cli.core.terrain import parse_terrain
from amco_cli.mapping.costmaps import CostScales
from amco_cli.perception.proprio import EllipseModel, collect_windows, log_files
from amco_cli.planning.planner import DwaPlanner, navigation_speed

SANITY_LIMIT = 10.0  # cost units: issue 41's bound on the median |κ·(s − s̄)| and on the crawl on concrete


def sanity(args: argparse.Namespace) -> None:
    """The history sanity read (the module's docstring)."""
    from amco_cli.app.collect import WalkEnded, collect_proprio
    from amco_cli.app.console import seed_list

    cfg = load_config()
    cfg.backend.pybullet.camera_hz = 0.0
    model = EllipseModel.load(resource(args.model))
    kappa = CostScales.derive(model, cfg.perception).kappa
    pool = collect_windows(log_files([args.pool]), model.signals, model.stats, model.window_s, model.hop_s)
    held_dir, ended = args.held_out, []
    tmp = None
    if held_dir is None:
        tmp = tempfile.TemporaryDirectory()
        held_dir = tmp.name
        sim = load_backend("pybullet", cfg)
        try:
            for seed in seed_list(args.seeds, "--seeds"):
                for terrain in args.terrain.split(","):
                    for gait in (Gait.parse(g) for g in args.gait.split(",")):
                        try:
                            collect_proprio(sim, terrain, gait, args.seconds, held_dir, seed,
                                            navigation_speed(cfg.planner, gait), columns=model.signals,
                                            steer="nav", planner=DwaPlanner(cfg.planner))
                        except WalkEnded as exc:
                            ended.append(str(exc))
        finally:
            sim.close()
    held = collect_windows(log_files([held_dir]), model.signals, model.stats, model.window_s, model.hop_s)
    print(f"κ = {kappa:.1f}; held-back logs: {len(set(held.source.tolist()))} in {args.held_out or 'a walk now'}")
    print("| terrain type | gait | s̄ (fit) | sd of the fit's windows | held-back s | within 1 sd | κ·(s − s̄) |")
    print("|---|---|---|---|---|---|---|")
    readings, crawl_concrete = [], None
    for (t, g), e in sorted(model.ellipses.items(), key=lambda kv: (int(kv[0][0]), kv[0][1].value)):
        fit = (pool.terrain == int(t)) & (pool.gait == g.value)
        sel = (held.terrain == int(t)) & (held.gait == g.value)
        if not sel.any():
            print(f"| {t.name.lower()} | {g.value} | {e.s_mean:.3f} | – | no held-back walk | – | – |")
            continue
        sd = float(model.s(pool.features[fit], g).std())
        s = float(model.s(held.features[sel], g).mean())
        reading = kappa * (s - e.s_mean)
        readings.append(abs(reading))
        if t == parse_terrain("concrete") and g == Gait.CRAWL:
            crawl_concrete = reading
        ok = "yes" if abs(s - e.s_mean) <= sd else "no"
        print(f"| {t.name.lower()} | {g.value} | {e.s_mean:.3f} | {sd:.3f} | {s:.3f} | {ok} | {reading:+.1f} |")
    med = statistics.median(readings)
    cc = "n/a" if crawl_concrete is None else f"{crawl_concrete:+.1f}"
    passed = med <= SANITY_LIMIT and crawl_concrete is not None and abs(crawl_concrete) <= SANITY_LIMIT
    print(f"\nmedian |κ·(s − s̄)| over {len(readings)} pairs: {med:.1f}; the crawl on concrete: {cc} "
          f"(criterion ≤ {SANITY_LIMIT:g} each) — {'passes' if passed else 'fails'}")
    for line in ended:
        print(f"no log: {line}")
    if tmp is not None:
        tmp.cleanup()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", default="models/ellipses/default.yaml", help="comma-separated ellipse models")
    ap.add_argument("--terrain", default="concrete,sand,rocks,grass")
    ap.add_argument("--gait", default="crawl,trot,amble")
    ap.add_argument("--steer", default="hold,none", help="comma-separated: hold, lowpass, none")
    ap.add_argument("--seconds", type=float, default=26.0)
    ap.add_argument("--tail", type=float, default=8.0)
    ap.add_argument("--sanity", action="store_true", help="the history sanity read of issue 41 (see the docstring)")
    ap.add_argument("--model", default="models/ellipses/default.yaml", help="--sanity: the model read")
    ap.add_argument("--pool", default="datasets/sim_proprio", help="--sanity: the logs the model was fitted on")
    ap.add_argument("--held-out", default=None, help="--sanity: logs of seeds not in the fit (default: walk them)")
    ap.add_argument("--seeds", default="10-14", help="--sanity without --held-out: the seeds walked")
    args = ap.parse_args()
    if args.sanity:
        if args.seconds == 26.0:
            args.seconds = 30.0
        sanity(args)
        return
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
