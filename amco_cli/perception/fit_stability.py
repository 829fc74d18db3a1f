"""How stable an ellipse fit is under its own data: the pool refitted without each log in turn (leave-one-log-out;
leave-one-seed-out when the logs are named by seed, as ``amco collect`` names them), and a verdict against the
criterion of issue 41, decided before the refit it judges (docs/method.md "The reference's recipe"):

- γ, δ and every terrain type's price γ·A_min within ``TOLERANCE`` (15 %) of the pooled fit's in every fold;
- g* the same in every fold for every type, except a *declared tie*: the pool's two smallest areas of a type within
  15 % of each other, reported as a tie (a fold's g* must then be one of the two).

The tie is information for the user; ProNav's gait policy and eq. 2 are unchanged by it.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from amco_cli.core.datatypes import GAITS, Gait
from amco_cli.core.terrain import TERRAIN_TYPES, Label
from amco_cli.perception.features import Windows
from amco_cli.perception.proprio import EllipseModel

#: relative spread allowed for γ, δ and each price, and the areas' ratio under which two gaits tie
TOLERANCE = 0.15
_SEED = re.compile(r"_s(\d+)\.csv$", re.IGNORECASE)

#: (windows) → the fit and its (γ, δ): the caller's fit, so that every fold is fitted exactly as the pool was
Refit = Callable[[Windows], tuple[EllipseModel, float, float]]


@dataclass(frozen=True)
class FitReading:
    """What one fit says: γ, δ, and per type its g*, every gait's area and the price γ·A_min."""

    name: str
    gamma: float
    delta: float
    best: dict[Label, Gait]
    areas: dict[tuple[Label, Gait], float]
    price: dict[Label, float]

    @classmethod
    def of(cls, name: str, model: EllipseModel, gamma: float, delta: float) -> FitReading:
        """The reading of a fitted model whose cost scales are (γ, δ)."""
        best = {t: model.best_gait(t) for t in TERRAIN_TYPES}
        areas = {(t, g): model.area(t, g) for t in TERRAIN_TYPES for g in model.gaits_for(t)}
        price = {t: min(255.0, gamma * model.min_area(t)) for t in TERRAIN_TYPES}
        return cls(name, float(gamma), float(delta), best, areas, price)


@dataclass(frozen=True)
class Tie:
    """A type's two smallest areas in the pool, within ``TOLERANCE`` of each other."""

    terrain: Label
    gaits: tuple[Gait, Gait]
    ratio: float  # larger area / smaller


@dataclass
class Stability:
    """The pooled fit, its leave-one-out folds, and the criterion's verdict."""

    pooled: FitReading
    folds: list[FitReading]
    ties: dict[Label, Tie] = field(default_factory=dict)
    tolerance: float = TOLERANCE

    def spread(self, value: Callable[[FitReading], float]) -> float:
        """max over folds of |fold − pool| / pool (0 when the pool's value is 0 and every fold's too)."""
        ref = value(self.pooled)
        dev = max(abs(value(f) - ref) for f in self.folds)
        return dev / abs(ref) if ref != 0 else (0.0 if dev == 0 else float("inf"))

    def gait_ok(self, terrain: Label) -> bool:
        """Every fold's g* is the pool's, or one of the two gaits of a declared tie."""
        allowed = set(self.ties[terrain].gaits) if terrain in self.ties else {self.pooled.best[terrain]}
        return all(f.best[terrain] in allowed for f in self.folds)

    def failures(self) -> list[str]:
        """Each part of the criterion that fails, in words with its number; empty when the fit passes."""
        tol = self.tolerance
        out = []
        for name, fn in (("γ", lambda r: r.gamma), ("δ", lambda r: r.delta)):
            if self.spread(fn) > tol:
                out.append(f"{name} moves {self.spread(fn):.0%}")
        for t in TERRAIN_TYPES:
            sp = self.spread(lambda r, t=t: r.price[t])
            if sp > tol:
                out.append(f"the price of {_name(t)} moves {sp:.0%}")
            if not self.gait_ok(t):
                picks = ", ".join(sorted({f.best[t].value for f in self.folds}))
                out.append(f"g* on {_name(t)} is not one gait (folds: {picks})")
        return out

    @property
    def passed(self) -> bool:
        """Whether the fit meets the criterion."""
        return not self.failures()

    def verdict(self) -> str:
        """One line: passes or fails, with the numbers."""
        n = len(self.folds)
        ties = "; ".join(
            f"tie on {_name(t)}: {tie.gaits[0].value} / {tie.gaits[1].value} areas within {tie.ratio - 1:.0%}"
            for t, tie in self.ties.items()
        )
        prices = max(self.spread(lambda r, t=t: r.price[t]) for t in TERRAIN_TYPES)
        head = (f"stability over {n} leave-one-out folds: "
                f"γ ±{self.spread(lambda r: r.gamma):.0%}, δ ±{self.spread(lambda r: r.delta):.0%}, "
                f"prices ±{prices:.0%} (criterion ±{self.tolerance:.0%})")
        tail = f" ({ties})" if ties else ""
        if self.passed:
            return f"{head} — passes{tail}"
        return f"{head} — fails: {'; '.join(self.failures())}{tail}"

    def rows(self) -> list[list[str]]:
        """The table: per type, g* of each fold (how many folds chose each gait), the areas' spread per gait, the
        price and its spread; then γ and δ with their spreads."""
        rows = []
        for t in TERRAIN_TYPES:
            picks = [f.best[t].value for f in self.folds]
            counted = ", ".join(f"{g} {picks.count(g)}" for g in dict.fromkeys(picks))
            best = self.pooled.best[t].value
            tie = self.ties.get(t)
            gstar = f"tie {tie.gaits[0].value}/{tie.gaits[1].value}" if tie else best
            areas = ", ".join(
                f"{g.value} {self.pooled.areas[(t, g)]:.3g} ±{self.spread(lambda r, k=(t, g): r.areas[k]):.0%}"
                for g in GAITS if (t, g) in self.pooled.areas and all((t, g) in f.areas for f in self.folds))
            price = f"{self.pooled.price[t]:.1f} ±{self.spread(lambda r, t=t: r.price[t]):.0%}"
            rows.append([_name(t), gstar, counted, areas, price, "yes" if self.gait_ok(t) else "no"])
        return rows

    def markdown(self, source: str = "") -> str:
        """The table and the verdict as a Markdown page (written beside the model)."""
        lines = ["# Fit stability (leave one log out)", ""]
        if source:
            lines += [f"Pool: {source}", ""]
        lines += [
            f"Folds: {', '.join(f.name for f in self.folds)}. Criterion (issue 41): γ, δ and every type's price "
            f"γ·A_min within {self.tolerance:.0%} of the pool's in every fold; g* the same in every fold except a "
            f"declared tie (the pool's two smallest areas within {self.tolerance:.0%}).",
            "",
            "| type | g* (pool) | g* of the folds | area (pool) ± spread | price γ·A_min ± spread | g* stable |",
            "|---|---|---|---|---|---|",
        ]
        lines += ["| " + " | ".join(r) + " |" for r in self.rows()]
        lines += [
            "",
            f"γ = {self.pooled.gamma:.1f} ±{self.spread(lambda r: r.gamma):.0%}, "
            f"δ = κ = {self.pooled.delta:.1f} ±{self.spread(lambda r: r.delta):.0%} "
            f"(folds: γ {', '.join(f'{f.gamma:.1f}' for f in self.folds)}; "
            f"δ {', '.join(f'{f.delta:.1f}' for f in self.folds)})",
            "",
            "Verdict: " + self.verdict(),
            "",
        ]
        return "\n".join(lines)


def _name(t: Label) -> str:
    return t.name.lower().replace("_", " ")


def declared_ties(reading: FitReading, tolerance: float = TOLERANCE) -> dict[Label, Tie]:
    """Per type, the two smallest areas when within ``tolerance`` of each other."""
    out = {}
    for t in TERRAIN_TYPES:
        ranked = sorted((a, g) for (tt, g), a in reading.areas.items() if tt == t)
        if len(ranked) >= 2 and ranked[0][0] > 0:
            ratio = ranked[1][0] / ranked[0][0]
            if ratio <= 1.0 + tolerance:
                out[t] = Tie(t, (ranked[0][1], ranked[1][1]), float(ratio))
    return out


def fold_keys(windows: Windows) -> tuple[np.ndarray, list[str]] | str:
    """Each window's fold (an index into the returned names): the seed of its log when every log is named
    ``…_s<seed>.csv`` (leave one seed out), else the log's rank among the logs of its (terrain, gait) pair. A str
    instead says why there are no folds (a pair with fewer than two logs)."""
    sources = windows.source.astype(str)
    names = sorted(set(sources))
    seeds = {s: _SEED.search(s) for s in names}
    pairs = sorted(set(zip(windows.terrain.tolist(), windows.gait.tolist(), strict=True)))
    key = np.empty(len(sources), dtype=object)
    thin = []
    for t, g in pairs:
        sel = (windows.terrain == t) & (windows.gait == g)
        logs = sorted(set(sources[sel]))
        if len(logs) < 2:
            thin.append(f"({_name(Label(int(t)))}, {g})")
        for rank, log in enumerate(logs):
            m = sel & (sources == log)
            key[m] = f"seed {int(seeds[log].group(1))}" if all(seeds.values()) else f"log {rank + 1}"
    if thin:
        return f"no stability table: {len(thin)} pair(s) with one log only, e.g. {', '.join(thin[:3])}"
    labels = sorted(set(key.tolist()), key=lambda k: (k.split()[0], int(k.split()[1])))
    index = {k: i for i, k in enumerate(labels)}
    return np.array([index[k] for k in key], dtype=int), labels


def fit_stability(windows: Windows, refit: Refit) -> Stability | str:
    """The pooled fit and one fit without each fold; a str says why no table (a pair with one log)."""
    folds = fold_keys(windows)
    if isinstance(folds, str):
        return folds
    fold, names = folds
    model, gamma, delta = refit(windows)
    pooled = FitReading.of("pool", model, gamma, delta)
    readings = []
    for k, name in enumerate(names):
        keep = fold != k
        sub = Windows(*(np.asarray(getattr(windows, f))[keep] for f in
                        ("features", "terrain", "gait", "t_end", "source")))
        m, g, d = refit(sub)
        readings.append(FitReading.of(f"without {name}", m, g, d))
    return Stability(pooled, readings, declared_ties(pooled))


def write_stability(stability: Stability, path: Path, source: str = "") -> None:
    """The Markdown page (the caller stages it with the model)."""
    path.write_text(stability.markdown(source), encoding="utf-8")
