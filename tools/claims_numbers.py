"""The numbers of docs/results/claims.md: per scenario, each method's figures and AMCO against each, paired by seed.

    python tools/claims_numbers.py DIR [DIR ...] [--against amco] [--scenarios scenario1,scenario2]

DIR is an eval directory (episodes.jsonl or episodes.jsonl.gz). Prints, per scenario, one markdown table of every
method (success with its Wilson 95 % interval; over the successful trials the mean IMU energy per metre, the mean
IMU energy density (the paper's literal sum) and the mean vibration cost; the IMU energy density over every trial,
failed ones included, as the paper's Table II caption averages it), then one table of the reference method
(``--against``, AMCO) against each other method: the difference of success rates with Newcombe's paired interval,
McNemar's exact p and the seeds a paired test would need; the ratio of IMU energy per metre, of IMU energy density
over the seeds where both succeeded and over every seed, and of the vibration cost, each as a geometric-mean ratio
with its 95 % interval and p (amco_cli/evaluation/paired.py).
"""

from __future__ import annotations

import argparse
import math
from collections import defaultdict
from pathlib import Path
from typing import Any

from sweep_table import read_records  # the same episodes file, plain or gzipped, its latest records

from amco_cli.evaluation.paired import PairedRatio, paired_ratio, paired_success
from amco_cli.evaluation.results_table import METHOD_ORDER, SHORT_NAMES, t_interval, wilson_interval


def _num(x: Any) -> float | None:
    return float(x) if x is not None and math.isfinite(float(x)) else None


def _mean(values: list[float | None]) -> str:
    s = t_interval([v for v in values if v is not None])
    if s.n == 0:
        return "—"
    return f"{s.mean:,.0f}" if s.n < 2 else f"{s.mean:,.0f} [{s.low:,.0f}, {s.high:,.0f}]"


def _ratio(r: PairedRatio) -> str:
    if r.n < 2:
        return "—" if r.n == 0 else f"{r.change_percent:+.0f} % (1 seed)"
    need = "" if r.p < 0.05 or r.seeds_needed is None else f"; needs {r.seeds_needed}"
    return (f"{r.change_percent:+.1f} % [{100 * (r.low - 1):+.1f}, {100 * (r.high - 1):+.1f}] "
            f"p {r.p:.2g} (n {r.n}{need})")


def _metric(ref: dict[int, dict[str, Any]], other: dict[int, dict[str, Any]], key: str,
            seeds: list[int]) -> PairedRatio:
    return paired_ratio({k: _num(ref[k][key]) for k in seeds}, {k: _num(other[k][key]) for k in seeds})


def scenario_tables(scenario: str, records: list[dict[str, Any]], against: str) -> str:
    """The two tables of one scenario."""
    by: dict[str, dict[int, dict[str, Any]]] = defaultdict(dict)
    for r in records:
        if r.get("error") is None:
            by[r["method"]][int(r["seed"])] = r
    methods = [m for m in METHOD_ORDER if m in by] + sorted(m for m in by if m not in METHOD_ORDER)
    out = [f"### {scenario}", "",
           "| method | success [Wilson 95 %] | IMU/m (successes) | IMU density (successes) | IMU density (all) "
           "| vibration (successes) |", "|---|---|---|---|---|---|"]
    for m in methods:
        rs = list(by[m].values())
        k, n = sum(bool(r["success"]) for r in rs), len(rs)
        lo, hi = wilson_interval(k, n)
        ok = [r for r in rs if r["success"]]
        out.append(f"| {SHORT_NAMES.get(m, m)} | {k}/{n} [{lo:.2f}, {hi:.2f}] "
                   f"| {_mean([_num(r['imu_energy_per_metre']) for r in ok])} "
                   f"| {_mean([_num(r['imu_energy_density']) for r in ok])} "
                   f"| {_mean([_num(r['imu_energy_density']) for r in rs])} "
                   f"| {_mean([_num(r['vibration_cost']) for r in ok])} |")
    if against in by:
        ref = by[against]
        out += ["", f"{SHORT_NAMES.get(against, against)} against each (paired by seed; success: difference, "
                "Newcombe 95 %, McNemar p; cost: geometric-mean change, 95 %, paired t p):", "",
                "| method | success difference | IMU/m (both succeeded) | IMU density (both succeeded) "
                "| IMU density (all seeds) | vibration (both succeeded) |", "|---|---|---|---|---|---|"]
        for m in methods:
            if m == against:
                continue
            other = by[m]
            s = paired_success({k: bool(v["success"]) for k, v in ref.items()},
                               {k: bool(v["success"]) for k, v in other.items()})
            need = "" if s.p < 0.05 or s.seeds_needed is None else f"; needs {s.seeds_needed}"
            both = [k for k in ref if k in other and ref[k]["success"] and other[k]["success"]]

            every = [k for k in ref if k in other]
            out.append(f"| {SHORT_NAMES.get(m, m)} | {100 * s.difference:+.0f} pp "
                       f"[{100 * s.low:+.0f}, {100 * s.high:+.0f}] p {s.p:.2g}{need} "
                       f"| {_ratio(_metric(ref, other, 'imu_energy_per_metre', both))} "
                       f"| {_ratio(_metric(ref, other, 'imu_energy_density', both))} "
                       f"| {_ratio(_metric(ref, other, 'imu_energy_density', every))} "
                       f"| {_ratio(_metric(ref, other, 'vibration_cost', both))} |")
    return "\n".join(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folders", type=Path, nargs="+")
    ap.add_argument("--against", default="amco", help="the reference method (default amco)")
    ap.add_argument("--scenarios", default="", help="comma-separated scenarios, in this order (default: all)")
    args = ap.parse_args()
    groups: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for folder in args.folders:
        for r in read_records(folder):
            groups[Path(r["scenario"]).name.removesuffix(".yaml")].append(r)
    names = [s for s in args.scenarios.split(",") if s] or sorted(groups)
    print("\n\n".join(scenario_tables(s, groups[s], args.against) for s in names if s in groups))


if __name__ == "__main__":
    main()
