"""Per value × method of a sweep: successes, failures by kind, where each failure ended, seconds in named regions.

    python tools/sweep_table.py DIR [--regions deep-mud] [--methods amco,ganav]

DIR is a sweep directory (`amco eval sweep --out DIR`) or a published one (episodes.jsonl or episodes.jsonl.gz
beside sweep.yaml). Prints one markdown table: the value, the method, successes out of trials, each failure kind
with its count, the x (m) at which the failed trials ended (min–max), the seconds spent in each ``--regions``
region (min–max over the trials; the region names of the scenario's patches), and IMU energy per metre (mean over
the successful trials, as sweep.csv). The numbers the sweep READMEs in docs/results/sweeps/ quote.
"""

from __future__ import annotations

import argparse
import gzip
import json
from collections import Counter, defaultdict
from pathlib import Path

import yaml


def read_records(folder: Path) -> list[dict]:
    """The latest record of each (method, scenario, seed) in the sweep's episodes file."""
    path = folder / "episodes.jsonl"
    opener = open
    if not path.exists():
        path, opener = folder / "episodes.jsonl.gz", gzip.open  # type: ignore[assignment]
    latest: dict[tuple, dict] = {}
    with opener(path, "rt") as f:
        for line in f:
            r = json.loads(line)
            latest[(r["method"], r["scenario"], r["seed"])] = r
    return list(latest.values())


def span(values: list[float], digits: int = 1) -> str:
    """min–max (or the one value), '—' for none."""
    if not values:
        return "—"
    lo, hi = min(values), max(values)
    return f"{lo:.{digits}f}" if round(lo, digits) == round(hi, digits) else f"{lo:.{digits}f}–{hi:.{digits}f}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=Path)
    ap.add_argument("--regions", default="", help="comma-separated region names to report seconds in")
    ap.add_argument("--methods", default="", help="comma-separated methods, in this order (default: all)")
    args = ap.parse_args()
    sweep = yaml.safe_load((args.folder / "sweep.yaml").read_text())["sweep"]
    value_of = {Path(s["file"]).name: s["text"] for s in sweep["scenarios"]}
    regions = [r for r in args.regions.split(",") if r]
    groups: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for r in read_records(args.folder):
        groups[(value_of[Path(r["scenario"]).name], r["method"])].append(r)
    methods = [m for m in args.methods.split(",") if m] or sorted({m for _, m in groups})
    order = [s["text"] for s in sweep["scenarios"]]
    head = ["value", "method", "success", "failures", "x at failure (m)"]
    head += [f"s in {g}" for g in regions] + ["IMU/m (successes)"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for value in order:
        for m in methods:
            rs = sorted(groups.get((value, m), []), key=lambda r: r["seed"])
            if not rs:
                continue
            ok = [r for r in rs if r["success"]]
            kinds = Counter(r["failure"] or r.get("error") or "?" for r in rs if not r["success"])
            failed_x = [r["track"]["x"][-1] for r in rs if not r["success"] and r.get("track")]
            cells = [value, m, f"{len(ok)}/{len(rs)}", ", ".join(f"{k} {n}" for k, n in sorted(kinds.items())) or "—",
                     span(failed_x)]
            cells += [span([float((r.get("ground") or {}).get(g, {}).get("s", 0.0)) for r in rs]) for g in regions]
            imu = [r["imu_energy_per_metre"] for r in ok if r.get("imu_energy_per_metre") is not None]
            cells.append(f"{sum(imu) / len(imu):,.0f}" if imu else "—")
            print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
