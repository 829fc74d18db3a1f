"""Gait choice, in one place: one protocol (``GaitPolicy``) and its implementations.

- ``MapGait`` — AMCO (eq. 2): the predominant terrain of the ground patch ahead, as the robot's own
  segmentation sees it, walks its argmin-area gait.
- ``PcaGait`` — ProNav: the terrain whose ellipse (for the gait being walked) is nearest to the
  present PCA point, in Mahalanobis terms, walks its best gait.
- ``ForestGait`` — RFC: a random forest on (window features, gait walked) names the terrain type.
- ``FixedGait`` — one gait always (GA-Nav-like, inbuilt).

``make_gait_policy`` builds the one a method's config names (``method.gait``; the names are
``config.METHOD_GAITS``). Every policy keeps the gait being walked when it has nothing to decide
from (no terrain in view, no full window yet).

``GaitChooser`` is where a policy is asked, and the only place the walked gait changes: at each new camera
frame for the policies that decide from what the robot sees (the gait recorded with that frame's maps), once
per hop of proprioception for those that decide from what it feels. The navigator and ``amco costmaps`` both
walk through it (the frame pipeline holds it).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Protocol

import numpy as np
from sklearn.ensemble import RandomForestClassifier

from amco_cli.core.datatypes import GAITS, Gait
from amco_cli.core.resources import resource
from amco_cli.core.terrain import TERRAIN_TYPES, Label
from amco_cli.perception.proprio import EllipseModel, collect_windows, log_files
from amco_cli.planning.config import MethodConfig


@dataclass(frozen=True)
class GaitInput:
    """What a gait policy may decide from."""

    walking: Gait  # the gait being walked now
    features: np.ndarray | None = None  # window features of the last window_s of proprioception
    terrain_ahead: Label | None = None  # predominant terrain of the gait patch in the latest frame


class GaitPolicy(Protocol):
    """Picks the gait to walk. ``from_proprio``: it decides from proprioceptive windows, so the caller
    decides once per hop and, after a switch, waits for a window that holds only the new gait."""

    from_proprio: bool

    def __call__(self, inp: GaitInput) -> Gait: ...


class MapGait:
    """Eq. 2: g* = argmin_g Ar(E(τ_pred, g)) for the predominant terrain ahead; keeps the gait when none."""

    from_proprio = False

    def __init__(self, model: EllipseModel) -> None:
        self.model = model

    def __call__(self, inp: GaitInput) -> Gait:
        return inp.walking if inp.terrain_ahead is None else self.model.best_gait(inp.terrain_ahead)


class FixedGait:
    """One gait, whatever the robot sees or feels."""

    from_proprio = False

    def __init__(self, gait: Gait | str) -> None:
        self.gait = Gait.parse(gait)

    def __call__(self, inp: GaitInput) -> Gait:
        return self.gait


class PcaGait:
    """ProNav: the terrain whose ellipse (for the gait being walked) is nearest to p, in Mahalanobis terms."""

    from_proprio = True

    def __init__(self, model: EllipseModel) -> None:
        self.model = model
        self.inv = {key: np.linalg.inv(e.cov) for key, e in model.ellipses.items()}

    def terrain(self, features: np.ndarray, walking: Gait) -> Label:
        """The terrain type the present window feels like."""
        p = self.model.project(features)
        best, best_d = TERRAIN_TYPES[0], np.inf
        for t in TERRAIN_TYPES:
            key = (t, walking)
            if key not in self.inv:
                continue
            d = p - self.model.ellipses[key].mean
            m2 = float(d @ self.inv[key] @ d)
            if m2 < best_d:
                best, best_d = t, m2
        return best

    def __call__(self, inp: GaitInput) -> Gait:
        if inp.features is None:
            return inp.walking
        return self.model.best_gait(self.terrain(inp.features, inp.walking))


@lru_cache(maxsize=4)
def _forest(paths: tuple[str, ...], signals: tuple[str, ...], stats: tuple[str, ...], window_s: float,
            hop_s: float, trees: int, seed: int) -> RandomForestClassifier:
    """Train once per process: the forest is a pure function of the logs and the seed."""
    w = collect_windows(log_files(list(paths)), list(signals), list(stats), window_s, hop_s)
    keep = np.isin(w.terrain, [int(t) for t in TERRAIN_TYPES])
    x = np.concatenate([w.features[keep], _gait_onehot(w.gait[keep])], axis=1)
    forest = RandomForestClassifier(n_estimators=trees, random_state=seed, n_jobs=1, min_samples_leaf=2)
    return forest.fit(x, w.terrain[keep])


def _gait_onehot(gaits: np.ndarray) -> np.ndarray:
    return np.stack([np.asarray(gaits) == g.value for g in GAITS], axis=1).astype(float)


class ForestGait:
    """RFC: a random forest on (window features, gait walked) classifying the 4 terrain types → best gait."""

    from_proprio = True

    def __init__(self, model: EllipseModel, data: list[str | Path], trees: int = 100, seed: int = 0) -> None:
        self.model = model
        self.forest = _forest(
            tuple(str(p) for p in data), tuple(model.signals), tuple(model.stats), model.window_s, model.hop_s,
            trees, seed,
        )

    def terrain(self, features: np.ndarray, walking: Gait) -> Label:
        """The terrain type the forest reads from the present window."""
        x = np.concatenate([features, _gait_onehot(np.array([walking.value]))[0]])[None, :]
        return Label(int(self.forest.predict(x)[0]))

    def __call__(self, inp: GaitInput) -> Gait:
        if inp.features is None:
            return inp.walking
        return self.model.best_gait(self.terrain(inp.features, inp.walking))


class GaitChooser:
    """The gait being walked and the one rule that changes it. A policy that decides from the map (or a fixed
    gait) is asked at every new frame (:meth:`at_frame`, eq. 2: the terrain ahead in that frame); one that
    decides from proprioception is asked at a step (:meth:`at_step`) once a full window has been felt, then once
    per hop, and after a switch only when a window holds the new gait alone (``window_s`` later)."""

    def __init__(self, policy: GaitPolicy, first: Gait = Gait.TROT, window_s: float = 0.0, hop_s: float = 0.0) -> None:
        self.policy = policy
        self.gait = first  # the gait being walked (and recorded with the latest frame's maps)
        self.window_s, self.hop_s = window_s, hop_s
        self._next_t = window_s  # the first proprioceptive decision waits for a full window

    def at_frame(self, terrain_ahead: Label | None) -> Gait:
        """The gait to record with a new frame's maps and walk from now on (unchanged for a proprioceptive policy)."""
        if not self.policy.from_proprio:
            self.gait = self.policy(GaitInput(self.gait, None, terrain_ahead))
        return self.gait

    def at_step(self, t: float, features: np.ndarray | None) -> Gait:
        """The gait to walk at time ``t`` given the present window's features (None: no full window yet)."""
        if not self.policy.from_proprio or features is None or t < self._next_t:
            return self.gait
        gait = self.policy(GaitInput(self.gait, features))
        self._next_t = t + (self.window_s if gait != self.gait else self.hop_s)
        self.gait = gait
        return gait


def make_gait_policy(method: MethodConfig, model: EllipseModel, seed: int = 0) -> GaitPolicy:
    """The policy ``method.gait`` names: map | pca | rfc | trot | crawl | amble."""
    if method.gait == "map":
        return MapGait(model)
    if method.gait == "pca":
        return PcaGait(model)
    if method.gait == "rfc":
        return ForestGait(model, [resource(p) for p in method.rfc_data], method.rfc_trees, seed)
    return FixedGait(method.gait)


def first_gait(method: MethodConfig) -> Gait:
    """The gait a method starts in: trot for the policies that decide, the fixed one otherwise."""
    return Gait.TROT if method.gait in ("map", "pca", "rfc") else Gait.parse(method.gait)
