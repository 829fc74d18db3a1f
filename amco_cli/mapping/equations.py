"""The equations of the four AMCO cost maps (eq. 1, 3, 5, 6), in one cost unit (0–255, higher is worse), on the
image grid of n×n-pixel cells.

- C_g, general knowledge (eq. 1): per cell, γ/n² · Σ over its pixels of the smallest ellipse
  area of the pixel's terrain.
- C_h, history (eq. 3, bounded): per terrain walked on, α times the windowed sum of
  (felt cost − typical cost), both κ·s: felt with the gait walked, typical = the mean s of that
  (terrain, gait) pair's own windows; spread over cells by the terrain's share of their pixels.
- C_p, proprioception (eq. 5, sign fixed): clip(U + δ·(s − s_mod), 0, 255)·(1 − d), d the ground
  distance of the cell from the robot through the camera, over ``range_m``.
- C_c, coupling (eq. 6): ξ·clip(C_g + C_h, 0, 255) + C_p.

Each map as a function of its inputs; ``amco_cli.mapping.layers`` wraps them as layers and
``amco_cli.mapping.costmaps.CostMapper`` runs the enabled layers on a frame.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping
from functools import lru_cache

import numpy as np

from amco_cli.core.terrain import NUM_LABELS, Label
from amco_cli.perception.camera import PinholeCamera, pixels_to_ground

COST_MAX = 255.0


# ---- eq. 1 --------------------------------------------------------------------------------------
@lru_cache(maxsize=16)
def _cell_index(h: int, w: int, n: int) -> np.ndarray:
    """Cell number of every pixel of the cropped (h, w) image, row-major over (h//n, w//n) cells."""
    rows = np.arange(h) // n
    cols = np.arange(w) // n
    idx = rows[:, None] * (w // n) + cols[None, :]
    idx.setflags(write=False)
    return idx


def cell_label_counts(labels: np.ndarray, n: int) -> np.ndarray:
    """(H//n, W//n, NUM_LABELS) pixel counts per cell and label; the image is cropped to whole cells."""
    if labels.ndim != 2:
        raise ValueError(f"labels must be an H×W array, got shape {labels.shape}")
    gh, gw = labels.shape[0] // n, labels.shape[1] // n
    if gh == 0 or gw == 0:
        raise ValueError(f"labels of {labels.shape[0]}×{labels.shape[1]} are smaller than one {n}×{n} cell")
    lab = labels[: gh * n, : gw * n]
    if lab.min() < 0 or lab.max() >= NUM_LABELS:
        bad = np.unique(lab[(lab < 0) | (lab >= NUM_LABELS)])
        raise ValueError(f"unknown label ids {bad.tolist()} (expected 0..{NUM_LABELS - 1})")
    flat = _cell_index(gh * n, gw * n, n) * NUM_LABELS + lab.astype(np.intp)
    counts = np.bincount(flat.ravel(), minlength=gh * gw * NUM_LABELS)
    return counts.reshape(gh, gw, NUM_LABELS)


def _table(values: Mapping[int, float] | np.ndarray, present: np.ndarray) -> np.ndarray:
    """A per-label lookup table; labels present in the image must have a value."""
    if isinstance(values, Mapping):
        table = np.full(NUM_LABELS, np.nan)
        for k, v in values.items():
            table[int(k)] = float(v)
    else:
        table = np.asarray(values, dtype=float)
        if table.shape != (NUM_LABELS,):
            raise ValueError(f"per-label table must have {NUM_LABELS} entries")
    missing = [int(k) for k in np.flatnonzero(present) if not np.isfinite(table[k])]
    if missing:
        names = [Label(k).name.lower() for k in missing]
        raise ValueError(f"no min-area value for label(s) {names} present in the segmentation")
    return np.nan_to_num(table)


def general_knowledge_map(
    labels: np.ndarray,
    min_area: Mapping[int, float] | np.ndarray,
    n: int,
    gamma: float,
    counts: np.ndarray | None = None,
) -> np.ndarray:
    """Eq. 1: C_g(i, j) = γ/n² · Σ_{pixels of cell (i, j)} min_g Ar(E(τ_pixel, g)).

    ``min_area`` maps a label id to its min-over-gaits ellipse area (labels that are not terrain
    carry the area-equivalent of their fixed cost). Result: (H//n, W//n).
    """
    counts = cell_label_counts(labels, n) if counts is None else counts
    table = _table(min_area, counts.sum(axis=(0, 1)) > 0)
    return (gamma / (n * n)) * (counts @ table)


# ---- eq. 3 --------------------------------------------------------------------------------------
class TerrainHistory:
    """Recent (felt − typical) cost samples of each terrain, in a window of fixed length and rate.

    The paper sums over all the time spent on a terrain, which grows without bound; here the
    sum runs over at most N = window_s·rate_hz samples and is divided by N, so it grows while the
    robot keeps walking on a terrain and saturates at α·(mean difference) once the window is full.
    """

    def __init__(self, alpha: float, window_s: float, rate_hz: float) -> None:
        self.alpha = alpha
        self.window_s = window_s
        self.period = 1.0 / rate_hz
        self.capacity = max(1, round(window_s * rate_hz))
        self._samples: dict[int, deque[tuple[float, float]]] = {}
        self._last_t: float | None = None

    def add(self, t: float, terrain: int, felt_cost: float, typical_cost: float) -> bool:
        """Record one sample of the terrain under the robot; False if dropped by the rate limit."""
        if not (math.isfinite(felt_cost) and math.isfinite(typical_cost)):
            raise ValueError("history samples must be finite")
        if self._last_t is not None and t - self._last_t < self.period - 1e-9:
            return False
        self._last_t = t
        q = self._samples.setdefault(int(terrain), deque(maxlen=self.capacity))
        q.append((t, felt_cost - typical_cost))
        return True

    def per_terrain(self, t_now: float) -> np.ndarray:
        """(NUM_LABELS,) history cost of each label; 0 for terrains never walked on recently."""
        out = np.zeros(NUM_LABELS)
        for terrain, q in self._samples.items():
            while q and q[0][0] < t_now - self.window_s:
                q.popleft()
            if q:
                out[terrain] = self.alpha * sum(d for _, d in q) / self.capacity
        return out

    def walked(self) -> set[int]:
        """Terrains with samples in the window (Γ of eq. 3)."""
        return {k for k, q in self._samples.items() if q}


def history_map(counts: np.ndarray, per_terrain: np.ndarray, n: int) -> np.ndarray:
    """Eq. 3 spread over cells: Σ_τ (share of the cell's pixels of terrain τ) · H_τ."""
    return (counts @ per_terrain) / (n * n)


# ---- eq. 5 --------------------------------------------------------------------------------------
def ground_fade(x: np.ndarray, y: np.ndarray, range_m: float) -> np.ndarray:
    """1 − d with d = min(ground distance from the robot (body centre) / range_m, 1)."""
    return 1.0 - np.minimum(np.hypot(x, y) / range_m, 1.0)


@lru_cache(maxsize=16)
def _cell_fade(cam: PinholeCamera, gh: int, gw: int, n: int, range_m: float) -> np.ndarray:
    u = (np.arange(gw) + 0.5) * n
    v = (np.arange(gh) + 0.5) * n
    gx, gy, hit = pixels_to_ground(cam, u[None, :] * np.ones((gh, 1)), v[:, None] * np.ones((1, gw)))
    fade = np.where(hit, ground_fade(gx, gy, range_m), 0.0)
    fade.setflags(write=False)
    return fade


def normalized_distance(cam: PinholeCamera, gh: int, gw: int, n: int, range_m: float) -> np.ndarray:
    """d(i, j) of eq. 5: ground distance from the robot of the point the centre of cell (i, j) sees,
    over ``range_m``, clipped to 1 (1 for cells above the horizon). ``cam`` must match the image size."""
    return 1.0 - _cell_fade(cam, gh, gw, n, range_m)


def proprio_near(s: float | None, U: float, delta: float, s_mod: float) -> float:
    """C_p at the robot (d = 0): clip(U + δ·(s − s_mod), 0, 255); 0 without a reading."""
    return 0.0 if s is None else min(COST_MAX, max(0.0, U + delta * (s - s_mod)))


def proprioception_map(d: np.ndarray, s: float | None, U: float, delta: float, s_mod: float) -> np.ndarray:
    """Eq. 5 with the sign that makes it a cost: clip(U + δ·(s − s_mod), 0, 255)·(1 − d).

    U is the cost of a moderate terrain, felt when s = s_mod; a robot that feels worse than that
    raises the cost near it. ``d``: the cells' normalized ground distance (``normalized_distance``).
    Without a proprioceptive reading (``s is None``) the map is 0.
    """
    return proprio_near(s, U, delta, s_mod) * (1.0 - np.asarray(d, dtype=float))


# ---- eq. 6 --------------------------------------------------------------------------------------
def vision_part(c_g: np.ndarray, c_h: np.ndarray, xi: float) -> np.ndarray:
    """The image's share of eq. 6: ξ·clip(C_g + C_h, 0, 255) (what the planner's ground grid holds)."""
    return xi * np.clip(c_g + c_h, 0.0, COST_MAX)


def couple(c_g: np.ndarray, c_h: np.ndarray, c_p: np.ndarray, xi: float) -> np.ndarray:
    """Eq. 6: C_c = ξ·(C_g + C_h) + C_p, with the vision part clipped to [0, 255] first."""
    return vision_part(c_g, c_h, xi) + c_p
