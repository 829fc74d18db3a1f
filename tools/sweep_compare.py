"""One figure of a sweep and an earlier run of the same sweep: each method's new line solid, its earlier line dashed
in the same colour (issue 44: old and new curves on one figure).

    python tools/sweep_compare.py NEW OLD [--out NEW/figures/sweep-vs-earlier.png] [--new-label …] [--old-label …]

NEW and OLD are sweep directories (`amco eval sweep --out DIR`) over the same parameter and values; each is read
from its sweep.csv (the success rate with its Wilson interval and the IMU energy per metre of the successful trials
with its Student-t interval, per value × method) and the axis is named from NEW's sweep.yaml (sweep_axis.py).
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

import yaml

from amco_cli.evaluation.figures import SweepLine, plot_sweep
from amco_cli.evaluation.results_table import SHORT_NAMES
from amco_cli.evaluation.sweep_axis import axis_label

COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink")


def _f(x: str) -> float:
    try:
        return float(x)
    except ValueError:
        return math.nan


def _err(mean: list[float], low: list[float], high: list[float]) -> tuple[list[float], list[float]]:
    below = [m - lo if math.isfinite(m - lo) else 0.0 for m, lo in zip(mean, low, strict=True)]
    above = [hi - m if math.isfinite(hi - m) else 0.0 for m, hi in zip(mean, high, strict=True)]
    return below, above


def sweep_lines(folder: Path, suffix: str, dashed: bool, colours: dict[str, str]) -> list[SweepLine]:
    """One line per method of a sweep directory's sweep.csv."""
    with open(folder / "sweep.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    lines = []
    for m in dict.fromkeys(r["method"] for r in rows):
        mine = [r for r in rows if r["method"] == m]
        rate = [_f(r["success_rate"]) for r in mine]
        epm = [_f(r["imu_energy_per_metre_mean"]) for r in mine]
        colours.setdefault(m, COLOURS[len(colours) % len(COLOURS)])
        lines.append(SweepLine(
            label=f"{SHORT_NAMES.get(m, m)} ({suffix})", x=[_f(r["value"]) for r in mine], rate=rate,
            rate_err=_err(rate, [_f(r["success_ci_low"]) for r in mine], [_f(r["success_ci_high"]) for r in mine]),
            epm=epm, epm_err=_err(epm, [_f(r["imu_energy_per_metre_ci_low"]) for r in mine],
                                  [_f(r["imu_energy_per_metre_ci_high"]) for r in mine]),
            dashed=dashed, color=colours[m]))
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("new", type=Path)
    ap.add_argument("old", type=Path)
    ap.add_argument("--out", type=Path, default=None, help="default NEW/figures/sweep-vs-earlier.png")
    ap.add_argument("--new-label", default="this run")
    ap.add_argument("--old-label", default="earlier")
    args = ap.parse_args()
    sweep = yaml.safe_load((args.new / "sweep.yaml").read_text(encoding="utf-8"))["sweep"]
    colours: dict[str, str] = {}
    lines = sweep_lines(args.new, args.new_label, False, colours) + sweep_lines(args.old, args.old_label, True, colours)
    axis = axis_label(sweep["params"])
    out = args.out or args.new / "figures" / "sweep-vs-earlier.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    plot_sweep(lines, out, xlabel=axis, title=f"{sweep['scenario']}: {axis} swept, {args.new_label} against "
               f"{args.old_label}")
    print(out)


if __name__ == "__main__":
    main()
