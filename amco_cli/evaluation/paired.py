"""Comparisons of two methods paired by seed (issue 44's claims page): every method runs the same seeds on the same
ground, so the seed is the pair and the tests use the within-seed difference.

- Success: the difference of rates with Newcombe's paired interval (method 10 of Newcombe 1998, built on the Wilson
  intervals of both rates) and McNemar's exact test on the discordant seeds.
- A cost metric (IMU energy per metre, IMU energy density, vibration cost): the ratio of the two, as the geometric
  mean of the per-seed ratios with its Student-t interval (the mean of log a/b, exponentiated), and its p.
- The seeds a tie would need: a paired test at α 0.05 with power 0.8 resolves a mean difference d of per-seed spread
  s with n = ((z₀.₉₇₅ + z₀.₈) · s / d)² seeds (the normal approximation).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from amco_cli.evaluation.results_table import wilson_interval

Z_ALPHA = 1.959963984540054  # two-sided α = 0.05
Z_POWER = 0.8416212335729143  # power 0.8


@dataclass(frozen=True)
class PairedSuccess:
    """Method a against method b on the seeds both ran: counts, the difference of rates, its interval and p."""

    n: int
    both: int  # seeds where both reached the goal
    only_a: int
    only_b: int
    neither: int
    difference: float  # rate(a) − rate(b)
    low: float
    high: float
    p: float  # McNemar's exact two-sided p
    seeds_needed: int | None  # seeds a paired test would need to resolve this difference (None: no difference seen)


@dataclass(frozen=True)
class PairedRatio:
    """Method a's metric over method b's on the seeds where both have a value: geometric-mean ratio, interval, p."""

    n: int
    ratio: float
    low: float
    high: float
    p: float
    seeds_needed: int | None

    @property
    def change_percent(self) -> float:
        """(ratio − 1) in per cent: negative where a is lower than b."""
        return 100.0 * (self.ratio - 1.0)


def seeds_needed(differences: list[float] | np.ndarray) -> int | None:
    """Seeds a paired test (α 0.05, power 0.8) needs to resolve the mean of these per-seed differences."""
    d = np.asarray(differences, dtype=float)
    if len(d) < 2 or d.mean() == 0.0:
        return None
    s = float(d.std(ddof=1))  # 0 where every seed differs alike: two seeds would show it
    return max(2, math.ceil(((Z_ALPHA + Z_POWER) * s / abs(float(d.mean()))) ** 2))


def mcnemar_exact_p(only_a: int, only_b: int) -> float:
    """Two-sided exact McNemar p: the binomial(only_a + only_b, ½) tail at the smaller count, doubled (≤ 1)."""
    m = only_a + only_b
    if m == 0:
        return 1.0
    k = min(only_a, only_b)
    tail = sum(math.comb(m, i) for i in range(k + 1)) / 2.0**m
    return min(1.0, 2.0 * tail)


def paired_success(a: dict[int, bool], b: dict[int, bool]) -> PairedSuccess:
    """Success of a against b on the seeds both hold (Newcombe's method 10 interval, McNemar's exact p)."""
    seeds = sorted(set(a) & set(b))
    n = len(seeds)
    both = sum(1 for s in seeds if a[s] and b[s])
    only_a = sum(1 for s in seeds if a[s] and not b[s])
    only_b = sum(1 for s in seeds if b[s] and not a[s])
    neither = n - both - only_a - only_b
    if n == 0:
        return PairedSuccess(0, 0, 0, 0, 0, math.nan, math.nan, math.nan, 1.0, None)
    p1, p2 = (both + only_a) / n, (both + only_b) / n
    l1, u1 = wilson_interval(both + only_a, n)
    l2, u2 = wilson_interval(both + only_b, n)
    margins = [both + only_a, only_b + neither, both + only_b, only_a + neither]
    phi = 0.0 if 0 in margins else (both * neither - only_a * only_b) / math.sqrt(math.prod(margins))
    below = math.sqrt(max(0.0, (p1 - l1) ** 2 - 2 * phi * (p1 - l1) * (u2 - p2) + (u2 - p2) ** 2))
    above = math.sqrt(max(0.0, (u1 - p1) ** 2 - 2 * phi * (u1 - p1) * (p2 - l2) + (p2 - l2) ** 2))
    d = p1 - p2
    diffs = [float(a[s]) - float(b[s]) for s in seeds]
    return PairedSuccess(n, both, only_a, only_b, neither, d, max(-1.0, d - below), min(1.0, d + above),
                         mcnemar_exact_p(only_a, only_b), seeds_needed(diffs))


def paired_ratio(a: dict[int, float | None], b: dict[int, float | None]) -> PairedRatio:
    """a's metric over b's on the seeds where both are finite and positive (log-ratio t interval and p)."""
    from scipy.stats import t, ttest_1samp

    seeds = [s for s in sorted(set(a) & set(b))
             if a[s] is not None and b[s] is not None and math.isfinite(a[s]) and math.isfinite(b[s])  # type: ignore[arg-type]
             and a[s] > 0 and b[s] > 0]  # type: ignore[operator]
    logs = np.array([math.log(a[s] / b[s]) for s in seeds])  # type: ignore[operator]
    n = len(logs)
    if n == 0:
        return PairedRatio(0, math.nan, math.nan, math.nan, math.nan, None)
    mean = float(logs.mean())
    if n < 2:
        return PairedRatio(1, math.exp(mean), math.nan, math.nan, math.nan, None)
    sd = float(logs.std(ddof=1))
    if sd == 0.0:
        return PairedRatio(n, math.exp(mean), math.exp(mean), math.exp(mean), 1.0 if mean == 0 else 0.0,
                           seeds_needed(logs))
    half = float(t.ppf(0.975, n - 1)) * sd / math.sqrt(n)
    p = float(ttest_1samp(logs, 0.0).pvalue)
    return PairedRatio(n, math.exp(mean), math.exp(mean - half), math.exp(mean + half), p, seeds_needed(logs))
