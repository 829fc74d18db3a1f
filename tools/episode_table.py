"""Per scenario × method of an eval or sweep directory: outcomes, paths and gaits from the records' tracks.

    python tools/episode_table.py DIR [--regions bog-2]    # the table of run READMEs (+ seconds in each region)
    python tools/episode_table.py DIR --lateral 12,15,2    # trials off the line: max |y| > 2 m over x 12–15
    python tools/episode_table.py DIR --falls              # each failed trial: where, and how long after a switch
    python tools/episode_table.py DIR --paired-with OTHER  # the same episodes in two runs: reached in both, one, none

DIR holds episodes.jsonl or episodes.jsonl.gz. The table: successes of 10, the failed seeds, the mean duration,
the mean of each trial's max and min y, the crawl's share of the track's samples, the IMU energy per metre over the
successful trials and the mean ξ (blank for the methods that do not look). ``--lateral X0,X1,Y``: per scenario ×
method, of the trials whose track reached x0, how many had max |y| > Y over x0 ≤ x ≤ x1. ``--falls``: per failed
trial its x, the gait it ended in, the last switch and the seconds from it to the end. ``--paired-with OTHER``: over
the (method, scenario, seed) both directories ran, how many reached the goal in both, only in DIR, only in OTHER, in
neither, with McNemar's exact p, and the gait switches each run's tracks hold.
"""

from __future__ import annotations

import argparse
import math
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np
from sweep_table import read_records, span

from amco_cli.evaluation.episode_log import record_key
from amco_cli.evaluation.paired import mcnemar_exact_p, paired_ratio
from amco_cli.evaluation.results_table import METHOD_ORDER


def _groups(records: list[dict[str, Any]]) -> dict[tuple[str, str], list[dict[str, Any]]]:
    groups: dict[tuple[str, str], list[dict[str, Any]]] = defaultdict(list)
    for r in records:
        groups[(Path(r["scenario"]).name.removesuffix(".yaml"), r["method"])].append(r)
    order = {m: k for k, m in enumerate(METHOD_ORDER)}
    return dict(sorted(groups.items(), key=lambda kv: (kv[0][0], order.get(kv[0][1], len(order)), kv[0][1])))


def _crawl_share(r: dict[str, Any]) -> float:
    gaits = r["track"]["gait"]
    return sum(g == "crawl" for g in gaits) / len(gaits) if gaits else math.nan


def table(groups: dict[tuple[str, str], list[dict[str, Any]]], regions: list[str]) -> list[str]:
    out = ["| scenario | method | success | failures | duration s | max y | min y | crawl share | IMU/m | ξ |"
           + "".join(f" s in {g} |" for g in regions),
           "|---|---|---|---|---|---|---|---|---|---|" + "---|" * len(regions)]
    for (scenario, method), rs in groups.items():
        rs = sorted(rs, key=lambda r: r["seed"])
        ok = [r for r in rs if r["success"]]
        fails = ",".join(f"s{r['seed']}" for r in rs if not r["success"]) or "—"
        imu = [r["imu_energy_per_metre"] for r in ok if r.get("imu_energy_per_metre") is not None]
        xi = [r["xi_mean"] for r in rs if r.get("xi_mean") is not None]
        out.append(f"| {scenario} | {method} | {len(ok)}/{len(rs)} | {fails} "
                   f"| {np.mean([r['duration_s'] for r in rs]):.1f} "
                   f"| {np.mean([max(r['track']['y']) for r in rs]):+.2f} "
                   f"| {np.mean([min(r['track']['y']) for r in rs]):+.2f} "
                   f"| {np.mean([_crawl_share(r) for r in rs]):.2f} "
                   f"| {np.mean(imu) if imu else math.nan:,.0f} | {np.mean(xi) if xi else math.nan:.2f} |"
                   + "".join(f" {span([float((r.get('ground') or {}).get(g, {}).get('s', 0.0)) for r in rs])} |"
                             for g in regions))
    return out


def lateral(groups: dict[tuple[str, str], list[dict[str, Any]]], x0: float, x1: float, y: float) -> list[str]:
    out = [f"| scenario | method | off the line (max \\|y\\| > {y:g} m over x {x0:g}–{x1:g}) "
           f"| of the trials reaching x {x0:g} |", "|---|---|---|---|"]
    for (scenario, method), rs in groups.items():
        spans = []
        for r in rs:
            x, yy = np.asarray(r["track"]["x"]), np.abs(np.asarray(r["track"]["y"]))
            inside = (x >= x0) & (x <= x1)
            if inside.any():
                spans.append(float(yy[inside].max()))
        out.append(f"| {scenario} | {method} | {sum(s > y for s in spans)} | {len(spans)} |")
    return out


def falls(groups: dict[tuple[str, str], list[dict[str, Any]]]) -> list[str]:
    out = ["| scenario | method | seed | failure | x | gait at the end | last switch | s after it |",
           "|---|---|---|---|---|---|---|---|"]
    for (scenario, method), rs in groups.items():
        for r in sorted(rs, key=lambda r: r["seed"]):
            if r["success"]:
                continue
            t, g = r["track"]["t"], r["track"]["gait"]
            last = max((i for i in range(1, len(g)) if g[i] != g[i - 1]), default=None)
            switch = f"{g[last - 1]} → {g[last]}" if last is not None else "—"
            since = f"{t[-1] - t[last]:.1f}" if last is not None else "—"
            out.append(f"| {scenario} | {method} | {r['seed']} | {r['failure']} | {r['track']['x'][-1]:.1f} | {g[-1]} "
                       f"| {switch} | {since} |")
    return out


#: the costs that --paired-with compares episode by episode, where both runs reached the goal
PAIRED_METRICS = ("imu_energy_per_metre", "vibration_cost", "duration_s")


def paired(records: list[dict[str, Any]], other: list[dict[str, Any]]) -> list[str]:
    a = {record_key(r): r for r in records}
    b = {record_key(r): r for r in other}
    keys = sorted(set(a) & set(b))
    both = sum(a[k]["success"] and b[k]["success"] for k in keys)
    only_a = sum(a[k]["success"] and not b[k]["success"] for k in keys)
    only_b = sum(b[k]["success"] and not a[k]["success"] for k in keys)

    def switches(run: dict) -> int:
        return sum(sum(g[i] != g[i - 1] for i in range(1, len(g))) for g in (run[k]["track"]["gait"] for k in keys))

    lines = [f"{len(keys)} episodes in both: reached in both {both}, only in DIR {only_a}, only in OTHER {only_b}, "
             f"in neither {len(keys) - both - only_a - only_b} "
             f"(McNemar exact p {mcnemar_exact_p(only_a, only_b):.2g}); "
             f"failures {len(keys) - both - only_a} in DIR, {len(keys) - both - only_b} in OTHER; gait switches "
             f"{switches(a)} in DIR, {switches(b)} in OTHER"]
    reached = [k for k in keys if a[k]["success"] and b[k]["success"]]
    for method in sorted({k[0] for k in reached}):
        mine = [k for k in reached if k[0] == method]
        for metric in PAIRED_METRICS:
            r = paired_ratio({k: a[k].get(metric) for k in mine}, {k: b[k].get(metric) for k in mine})
            lines.append(f"{method} {metric}: DIR / OTHER ×{r.ratio:.3f} [{r.low:.3f}, {r.high:.3f}] over {r.n} "
                         f"episodes reached in both (paired log-ratio t interval, p {r.p:.2g})")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=Path)
    ap.add_argument("--lateral", default="", help="X0,X1,Y: trials with max |y| > Y over X0 ≤ x ≤ X1")
    ap.add_argument("--regions", default="", help="comma-separated region names: seconds spent in each (min–max)")
    ap.add_argument("--falls", action="store_true", help="each failed trial and the switch before it")
    ap.add_argument("--paired-with", type=Path, default=None, help="another run of the same episodes")
    args = ap.parse_args()
    records = [r for r in read_records(args.folder) if r.get("error") is None]
    groups = _groups(records)
    if args.paired_with:
        print("\n".join(paired(records, [r for r in read_records(args.paired_with) if r.get("error") is None])))
    elif args.lateral:
        x0, x1, y = (float(v) for v in args.lateral.split(","))
        print("\n".join(lateral(groups, x0, x1, y)))
    elif args.falls:
        print("\n".join(falls(groups)))
    else:
        print("\n".join(table(groups, [g for g in args.regions.split(",") if g])))


if __name__ == "__main__":
    main()
