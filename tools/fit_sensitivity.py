"""How much the default ellipse fit depends on its one 30 s log per gait–terrain pair: the same collection as
tools/make_sample_data.sh, repeated on other seeds, each fitted alone, and all of them pooled.

    python tools/fit_sensitivity.py --seeds 1,2,3,4 [--seconds 30] [--work runs/fit_sensitivity]

For every seed it runs `amco collect` (the four materials × three gaits, `--features-only`, into WORK/sN; kept, so a
second call reuses the logs) and `amco fit-ellipses` (WORK/sN.yaml). Seed 0 is the shipped data
(datasets/sim_proprio, refitted into WORK/s0.yaml, which must equal models/ellipses/default.yaml's areas). "pooled"
fits every seed's logs together; `--leave-one-out` adds the pool without each seed in turn. Printed, one markdown
table per reading: each terrain type's best gait g* (eq. 2) and its price γ·A_min (GA-Nav's cost, eq. 1 with γ
re-derived so that the dearest type costs 255); the scales γ and δ = κ; each pair's typical s (eq. 3's subtrahend); and
each pair's area relative to its terrain's smallest. The numbers behind docs/method.md "The fit's sensitivity to its
one log per pair".
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

import numpy as np

from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Gait
from amco_cli.core.resources import resource
from amco_cli.core.terrain import TERRAIN_TYPES
from amco_cli.mapping.costmaps import CostScales
from amco_cli.perception.proprio import EllipseModel

MATERIALS = ["concrete", "sand", "rocks", "grass"]  # one material per terrain type, as tools/make_sample_data.sh
GAITS = [Gait.TROT, Gait.CRAWL, Gait.AMBLE]


def run(args: list[str]) -> None:
    """Run one `amco` command; stop with its output if it fails."""
    done = subprocess.run(["amco", *args], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"amco {' '.join(args)} failed:\n{done.stdout[-2000:]}{done.stderr[-2000:]}")


def collect(seed: int, seconds: float, folder: Path) -> None:
    """The sample data's collection on ``seed`` into ``folder`` (skipped if its 12 logs are there)."""
    if len(list(folder.glob("*.csv"))) == len(MATERIALS) * len(GAITS):
        return
    terrains = [a for m in MATERIALS for a in ("--terrain", m)]
    gaits = [a for g in GAITS for a in ("--gait", g.value)]
    run(["collect", *terrains, *gaits, "--seconds", str(seconds), "--seed", str(seed), "--features-only",
         "--out", str(folder), "--force"])


def fit(folders: list[Path], out: Path) -> EllipseModel:
    """`amco fit-ellipses` on ``folders``; the model it wrote."""
    data = [a for f in folders for a in ("--data", str(f))]
    run(["fit-ellipses", *data, "--out", str(out), "--force"])
    return EllipseModel.load(out)


def table(title: str, header: list[str], rows: list[list[str]]) -> None:
    """Print one markdown table."""
    print(f"\n{title}\n")
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for r in rows:
        print("| " + " | ".join(r) + " |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="1,2,3,4", help="collection seeds besides the shipped seed 0")
    ap.add_argument("--seconds", type=float, default=30.0, help="logged seconds per pair (the shipped data: 30)")
    ap.add_argument("--work", type=Path, default=Path("runs/fit_sensitivity"))
    ap.add_argument("--leave-one-out", action="store_true", help="also fit the pool without each seed in turn")
    a = ap.parse_args()
    seeds = [int(s) for s in a.seeds.split(",") if s.strip()]
    a.work.mkdir(parents=True, exist_ok=True)
    cfg = load_config().perception

    models: dict[str, EllipseModel] = {"0": fit([resource("datasets/sim_proprio")], a.work / "s0.yaml")}
    shipped = EllipseModel.load(resource("models/ellipses/default.yaml"))
    for key, e in shipped.ellipses.items():
        if not np.isclose(e.area(shipped.k2), models["0"].area(*key), rtol=1e-9):
            sys.exit(f"seed 0's refit differs from the shipped model at {key}: the shipped data is not what it fits")
    folders = []
    for seed in seeds:
        folder = a.work / f"s{seed}"
        collect(seed, a.seconds, folder)
        folders.append(folder)
        models[str(seed)] = fit([folder], a.work / f"s{seed}.yaml")
    if seeds:
        every = [resource("datasets/sim_proprio"), *folders]
        models["pooled"] = fit(every, a.work / "pooled.yaml")
        if a.leave_one_out:
            for k, seed in enumerate([0, *seeds]):
                models[f"pooled − {seed}"] = fit(every[:k] + every[k + 1 :], a.work / f"pooled-without-s{seed}.yaml")

    scales = {k: CostScales.derive(m, cfg) for k, m in models.items()}
    names = [t.name.lower() for t in TERRAIN_TYPES]
    table(
        "g* and γ·A_min per terrain type (the general layer's price), by collection seed",
        ["seed", "γ", "δ = κ", *names],
        [
            [k, f"{scales[k].gamma:,.1f}", f"{scales[k].delta:.1f}"]
            + [f"{m.best_gait(t).value} {scales[k].gamma * m.min_area(t):.1f}" for t in TERRAIN_TYPES]
            for k, m in models.items()
        ],
    )
    table(
        "typical s of each pair (eq. 3's subtrahend; the best gait's marked *)",
        ["seed", *[f"{t} {g.value}" for t in names for g in GAITS]],
        [
            [k]
            + [
                f"{m.typical_s(t, g):.3f}{'*' if m.best_gait(t) is g else ''}"
                for t in TERRAIN_TYPES
                for g in GAITS
            ]
            for k, m in models.items()
        ],
    )
    table(
        "each pair's area over its terrain's smallest (1.00 = g*)",
        ["seed", *[f"{t} {g.value}" for t in names for g in GAITS]],
        [
            [k] + [f"{m.area(t, g) / m.min_area(t):.2f}" for t in TERRAIN_TYPES for g in GAITS]
            for k, m in models.items()
        ],
    )


if __name__ == "__main__":
    main()
