"""The maps as layers (Nav2's layered costmap as the model): general knowledge (eq. 1), history
(eq. 3) and proprioception (eq. 5), each one small object with one interface, that a method's
config enables by name (``method.maps``). Coupling (eq. 6) is the one combination rule:
C_c = ξ·clip(Σ of the layers under ξ, 0, 255) + Σ of the others — general and history are what
the image says (under ξ), proprioception is what the robot feels (not)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from amco_cli.core.config import MAP_LAYERS as CONFIG_MAP_LAYERS
from amco_cli.mapping.equations import (
    COST_MAX,
    TerrainHistory,
    general_knowledge_map,
    history_map,
    proprioception_map,
)

#: The layer names a method's ``maps`` may list, in the order of eq. 6's terms (validated in config).
MAP_LAYERS: tuple[str, ...] = CONFIG_MAP_LAYERS


@dataclass(frozen=True)
class LayerInput:
    """What a layer sees of one frame."""

    labels: np.ndarray  # (H, W) AMCO label ids
    counts: np.ndarray  # (H//n, W//n, NUM_LABELS) pixels per cell and label
    distance: np.ndarray  # (H//n, W//n) d of eq. 5: normalized ground distance of each cell
    s: float | None  # the present feel (None: no full window yet)
    t: float  # time of the frame (s)


class MapLayer(Protocol):
    """One cost map on the image grid, in cost units. ``under_xi``: scaled by ξ in eq. 6."""

    name: str
    under_xi: bool

    def __call__(self, inp: LayerInput) -> np.ndarray: ...


class GeneralKnowledgeLayer:
    """Eq. 1: γ/n² · Σ over a cell's pixels of the min-over-gaits ellipse area of their terrain."""

    name = "general"
    under_xi = True

    def __init__(self, area_table: np.ndarray, gamma: float, n: int) -> None:
        self.areas, self.gamma, self.n = area_table, gamma, n

    def __call__(self, inp: LayerInput) -> np.ndarray:
        return general_knowledge_map(inp.labels, self.areas, self.n, self.gamma, counts=inp.counts)


class HistoryLayer:
    """Eq. 3 (bounded): each cell's share of every walked terrain times that terrain's H_τ."""

    name = "history"
    under_xi = True

    def __init__(self, history: TerrainHistory, n: int) -> None:
        self.history, self.n = history, n

    def __call__(self, inp: LayerInput) -> np.ndarray:
        return history_map(inp.counts, self.history.per_terrain(inp.t), self.n)


class ProprioLayer:
    """Eq. 5 (sign fixed): clip(U + δ·(s − s_mod), 0, 255)·(1 − d), d the ground distance."""

    name = "proprio"
    under_xi = False

    def __init__(self, U: float, delta: float, s_mod: float) -> None:
        self.U, self.delta, self.s_mod = U, delta, s_mod

    def __call__(self, inp: LayerInput) -> np.ndarray:
        return proprioception_map(inp.distance, inp.s, self.U, self.delta, self.s_mod)


def combine(
    values: dict[str, np.ndarray], layers: dict[str, MapLayer], xi: float, shape: tuple[int, int]
) -> np.ndarray:
    """Eq. 6 over whatever layers are enabled: ξ·clip(Σ under ξ, 0, 255) + Σ the rest."""
    vision = np.zeros(shape)
    felt = np.zeros(shape)
    for name, v in values.items():
        if layers[name].under_xi:
            vision = vision + v
        else:
            felt = felt + v
    return xi * np.clip(vision, 0.0, COST_MAX) + felt
