"""The numbers of an eval: confidence intervals, tests, per scenario × method aggregation, results.csv."""

from __future__ import annotations

import csv
import io
import math
import warnings
from collections import Counter
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from amco_cli.core.datatypes import FAILURES as PHYSICAL_FAILURES
from amco_cli.core.datatypes import FROZEN
from amco_cli.core.datatypes import GAIT_NAMES as GAIT_NAMES
from amco_cli.evaluation.episode_log import latest_records
from amco_cli.evaluation.plan import EvalPlan

#: Failure kinds the report counts (anything else is "other"): the simulator's physical failures, a freeze (from
#: issue 42 on: earlier records counted a freeze as the timeout it ran into), then the time limit.
FAILURES = (*PHYSICAL_FAILURES, FROZEN, "timeout")


#: The paper's methods, in Table II's spirit: AMCO, its ablations, then the baselines.
METHOD_ORDER = ("amco", "amco-no-reliability", "amco-no-history", "ganav", "pronav", "rfc", "inbuilt")


METHOD_LABELS = {
    "amco": "AMCO",
    "amco-no-reliability": "AMCO w/o reliability",
    "amco-no-history": "AMCO w/o history",
    "ganav": "GA-Nav (vision only)",
    "pronav": "ProNav (proprio only)",
    "rfc": "RFC (proprio only)",
    "inbuilt": "Inbuilt",
}


SHORT_NAMES = {"amco": "AMCO", "amco-no-reliability": "AMCO w/o reliability", "amco-no-history": "AMCO w/o history",
               "ganav": "GA-Nav", "pronav": "ProNav", "rfc": "RFC", "inbuilt": "Inbuilt"}


ABLATIONS = ("amco-no-reliability", "amco-no-history")


PROPRIO_ONLY = ("pronav", "rfc")


ALPHA = 0.05  # significance level of the comparisons in words


def _z(confidence: float) -> float:
    from scipy.stats import norm

    return float(norm.ppf(1.0 - (1.0 - confidence) / 2.0))


def wilson_interval(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson score interval of a proportion k/n; (nan, nan) for n = 0."""
    if n <= 0:
        return (math.nan, math.nan)
    z = _z(confidence)
    p = k / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z / denom * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    low = 0.0 if k == 0 else max(0.0, centre - half)  # exactly 0 and 1 at the ends, not 1 - 1e-16
    high = 1.0 if k == n else min(1.0, centre + half)
    return (low, high)


@dataclass
class Stat:
    """A mean with its confidence interval over n values (interval NaN for n < 2, all NaN for n = 0)."""

    mean: float
    low: float
    high: float
    n: int
    values: list[float] = field(default_factory=list, repr=False)

    @property
    def half(self) -> float:
        return (self.high - self.low) / 2.0


def t_interval(values: list[float] | np.ndarray, confidence: float = 0.95) -> Stat:
    """Mean and Student-t interval mean ± t(1-α/2, n-1)·s/√n of the finite values."""
    from scipy.stats import t

    v = np.asarray([x for x in values if x is not None and math.isfinite(x)], dtype=float)
    n = len(v)
    if n == 0:
        return Stat(math.nan, math.nan, math.nan, 0, [])
    mean = float(v.mean())
    if n < 2:
        return Stat(mean, math.nan, math.nan, 1, v.tolist())
    half = float(t.ppf(1.0 - (1.0 - confidence) / 2.0, n - 1)) * float(v.std(ddof=1)) / math.sqrt(n)
    return Stat(mean, mean - half, mean + half, n, v.tolist())


def fisher_p(k1: int, n1: int, k2: int, n2: int) -> float:
    """Two-sided Fisher exact p of two success counts (1 when either side has no trial)."""
    if n1 == 0 or n2 == 0:
        return 1.0
    from scipy.stats import fisher_exact

    return float(fisher_exact([[k1, n1 - k1], [k2, n2 - k2]])[1])


def welch_p(a: Stat, b: Stat) -> float:
    """Two-sided Welch t-test p of two samples (nan when either has fewer than 2 values)."""
    if a.n < 2 or b.n < 2:
        return math.nan
    from scipy.stats import ttest_ind

    if np.std(a.values) == 0 and np.std(b.values) == 0:  # two constant samples: no spread to test against
        return 1.0 if a.mean == b.mean else 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # nearly identical samples: scipy's precision note
        p = float(ttest_ind(a.values, b.values, equal_var=False).pvalue)
    return 1.0 if math.isnan(p) else p


@dataclass
class Row:
    """One scenario × method of results.csv."""

    scenario: str
    method: str
    n: int  # valid trials (no error)
    errors: int
    successes: int
    success_low: float
    success_high: float
    metrics: dict[str, Stat]  # every numeric metric of the records by its metrics.json name (see METRIC_TRIALS)
    failures: dict[str, int]
    gaits: dict[str, float]  # share of the recorded path in each gait, all valid trials
    xi_mean: float
    wall_s: float  # mean wall-clock seconds per episode
    cpu_s: float = math.nan  # mean CPU seconds per episode (the worker process's; NaN in records before issue 31)
    time_limit_s: float | None = None  # the episodes' limit (None: the scenario's own)
    #: per region of ground (a simulator's truth, runtime/ground.py), all valid trials: "s" (mean seconds per
    #: trial), "sinkage_m", "slip_mps" and "gait_share" (time-weighted over the trials)
    ground: dict[str, dict[str, Any]] = field(default_factory=dict)

    @property
    def rate(self) -> float:
        return self.successes / self.n if self.n else math.nan

    def stat(self, name: str) -> Stat:
        """A metric's statistics (an empty Stat when no record had it)."""
        return self.metrics.get(name) or t_interval([])

    @property
    def ntl(self) -> Stat:
        return self.stat("normalized_trajectory_length")

    @property
    def imu(self) -> Stat:
        return self.stat("imu_energy_density")

    @property
    def vib(self) -> Stat:
        return self.stat("vibration_cost")

    @property
    def duration(self) -> Stat:
        return self.stat("duration_s")


#: Metrics the paper reads over successful trials only (§V-C: the cost of getting there); every other numeric
#: metric (normalized trajectory length, path length, distance left, …) is read over all valid trials.
SUCCESS_ONLY = ("imu_energy_density", "imu_energy_per_metre", "vibration_cost", "vibration_cost_trot_reference",
                "duration_s")
#: Numbers in a record that are bookkeeping, not metrics of the episode.
NOT_METRICS = ("seed", "wall_s", "cpu_s", "time_limit_s", "steps", "frames", "xi_mean")


def metric_names(records: list[dict[str, Any]]) -> list[str]:
    """The numeric metrics the records carry, the paper's first, in a stable order."""
    seen: dict[str, None] = {}
    for r in records:
        for k, v in r.items():
            if k not in NOT_METRICS and isinstance(v, int | float) and not isinstance(v, bool):
                seen[k] = None
    first = ["normalized_trajectory_length", *SUCCESS_ONLY]
    return [k for k in first if k in seen] + sorted(k for k in seen if k not in first)


def _num(r: dict[str, Any], key: str) -> float:
    v = r.get(key)
    return float(v) if isinstance(v, int | float) and not isinstance(v, bool) else math.nan


def ground_of(records: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """The records' ``ground`` summaries pooled per region: mean seconds per record, sinkage, slip and gait
    shares weighted by the time each record spent there, IMU energy per metre as Σ energy / Σ metres there;
    regions by time spent."""
    acc: dict[str, dict[str, Any]] = {}
    for r in records:
        for region, g in (r.get("ground") or {}).items():
            if not isinstance(g, dict):
                continue
            t = _num(g, "s")
            if not math.isfinite(t) or t <= 0:
                continue
            a = acc.setdefault(region, {"s": 0.0, "sink": 0.0, "slip": 0.0, "share": Counter(), "m": 0.0, "e": 0.0})
            metres, epm = _num(g, "m"), _num(g, "imu_energy_per_metre")
            if math.isfinite(metres) and math.isfinite(epm) and metres > 0:
                a["m"] += metres
                a["e"] += metres * epm
            a["s"] += t
            sink, slip = _num(g, "sinkage_m"), _num(g, "slip_mps")
            a["sink"] += t * (sink if math.isfinite(sink) else 0.0)
            a["slip"] += t * (slip if math.isfinite(slip) else 0.0)
            for gait, share in (g.get("gait_share") or {}).items():
                if isinstance(share, int | float):
                    a["share"][gait] += t * float(share)
    n = max(len(records), 1)
    return {
        region: {"s": a["s"] / n, "sinkage_m": a["sink"] / a["s"], "slip_mps": a["slip"] / a["s"],
                 "gait_share": {gait: a["share"].get(gait, 0.0) / a["s"] for gait in GAIT_NAMES},
                 "imu_energy_per_metre": a["e"] / a["m"] if a["m"] > 0 else math.nan}
        for region, a in sorted(acc.items(), key=lambda kv: -kv[1]["s"])
    }


def _ordered(names: set[str] | list[str], preferred: list[str]) -> list[str]:
    """``names`` in the order of ``preferred`` (duplicates there are ignored), then the rest sorted."""
    first = [m for m in dict.fromkeys(preferred) if m in names]
    return first + sorted(set(names) - set(first))


def aggregate(
    records: list[dict[str, Any]], plan: EvalPlan | None = None, confidence: float | None = None
) -> list[Row]:
    """Rows per scenario × method from the last record of each (method, scenario, seed)."""
    conf = confidence if confidence is not None else (plan.confidence if plan else 0.95)
    latest = list(latest_records(records).values())
    scenarios = _ordered({r["scenario"] for r in latest}, plan.scenarios if plan else [])
    methods = _ordered({r["method"] for r in latest}, [*(plan.methods if plan else []), *METHOD_ORDER])
    names = metric_names([r for r in latest if r.get("error") is None])
    for required in ("normalized_trajectory_length", "imu_energy_density", "vibration_cost", "duration_s"):
        if required not in names:
            names.append(required)
    rows = []
    for sc in scenarios:
        for m in methods:
            group = [r for r in latest if r["scenario"] == sc and r["method"] == m]
            if not group:
                continue
            valid = [r for r in group if r.get("error") is None]
            ok = [r for r in valid if r.get("success")]
            k, n = len(ok), len(valid)
            low, high = wilson_interval(k, n, conf)
            fails = Counter(str(r.get("failure")) for r in valid if not r.get("success"))
            failures = {f: fails.pop(f, 0) for f in FAILURES}
            failures["other"] = sum(fails.values())
            gait_counts: Counter[str] = Counter()
            for r in valid:
                gait_counts.update((r.get("track") or {}).get("gait") or [])
            steps = sum(gait_counts.values())
            gaits = {g: gait_counts.get(g, 0) / steps if steps else math.nan for g in GAIT_NAMES}
            xis = [_num(r, "xi_mean") for r in valid]
            xis = [x for x in xis if math.isfinite(x)]
            walls = [_num(r, "wall_s") for r in group]
            walls = [w for w in walls if math.isfinite(w)]
            cpus = [c for c in (_num(r, "cpu_s") for r in group) if math.isfinite(c)]
            limits = [_num(r, "time_limit_s") for r in valid]
            limits = [x for x in limits if math.isfinite(x)]
            rows.append(Row(
                scenario=sc, method=m, n=n, errors=len(group) - n, successes=k, success_low=low, success_high=high,
                metrics={k: t_interval([_num(r, k) for r in (ok if k in SUCCESS_ONLY else valid)], conf)
                         for k in names},
                failures=failures, gaits=gaits,
                xi_mean=float(np.mean(xis)) if xis else math.nan,
                wall_s=float(np.mean(walls)) if walls else math.nan,
                cpu_s=float(np.mean(cpus)) if cpus else math.nan,
                time_limit_s=max(limits) if limits else None,
                ground=ground_of(valid),
            ))
    return rows


def _g(v: float) -> str:
    return "" if v is None or not math.isfinite(v) else f"{v:.6g}"


def results_csv(rows: list[Row]) -> str:
    """results.csv: one line per scenario × method; every metric as ``<name>_mean``, ``_ci_low``, ``_ci_high``, ``_n``
    (the paper's cost metrics over successful trials, the others over all valid trials)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    stats = list(dict.fromkeys(k for r in rows for k in r.metrics))
    header = ["scenario", "method", "n", "errors", "successes", "success_rate", "success_ci_low", "success_ci_high"]
    for s in stats:
        header += [f"{s}_{x}" for x in ("mean", "ci_low", "ci_high", "n")]
    header += [f"failures_{f}" for f in (*FAILURES, "other")]
    header += [f"gait_share_{g}" for g in GAIT_NAMES]
    header += ["xi_mean", "wall_s_mean", "cpu_s_mean"]
    w.writerow(header)
    for r in rows:
        line: list[Any] = [r.scenario, r.method, r.n, r.errors, r.successes, _g(r.rate), _g(r.success_low),
                           _g(r.success_high)]
        for s in stats:
            st = r.stat(s)
            line += [_g(st.mean), _g(st.low), _g(st.high), st.n]
        line += [r.failures[f] for f in (*FAILURES, "other")]
        line += [_g(r.gaits[g]) for g in GAIT_NAMES]
        line += [_g(r.xi_mean), _g(r.wall_s), _g(r.cpu_s)]
        w.writerow(line)
    return buf.getvalue()


def label(method: str) -> str:
    """The method's name in tables (with what it perceives)."""
    return METHOD_LABELS.get(method, method)


def short(method: str) -> str:
    """The method's name in sentences."""
    return SHORT_NAMES.get(method, method)


def _fmt(x: float) -> str:
    if x is None or not math.isfinite(x):
        return "—"
    a = abs(x)
    if a >= 1000:
        return f"{x:,.0f}"
    if a >= 100:
        return f"{x:.0f}"
    if a >= 10:
        return f"{x:.1f}"
    return f"{x:.2f}"


def fmt_stat(s: Stat) -> str:
    if s.n == 0:
        return "—"
    if s.n < 2:
        return f"{_fmt(s.mean)} (n=1)"
    return f"{_fmt(s.mean)} ± {_fmt(s.half)}"


def _pct(x: float) -> str:
    return "—" if not math.isfinite(x) else f"{100 * x:.0f} %"


def fmt_success(r: Row) -> str:
    if r.n == 0:
        return "—"
    return f"{r.successes}/{r.n} = {_pct(r.rate)} [{_pct(r.success_low)}, {_pct(r.success_high)}]"


def failures_text(r: Row) -> str:
    parts = [f"{v} {k}" for k, v in r.failures.items() if v]
    return ", ".join(parts) if parts else "none"


def _gaits_text(r: Row) -> str:
    if not any(math.isfinite(v) for v in r.gaits.values()):
        return "—"
    return " / ".join(f"{100 * r.gaits[g]:.0f}" for g in GAIT_NAMES)

