"""One frame's AMCO cost maps (§IV-A, IV-B, IV-D, IV-E): :class:`CostMapper` puts the ellipse model's areas
and the robot's feel into cost units (:class:`CostScales`), runs the layers a method enables
(``amco_cli.mapping.layers``) and couples them by eq. 6; eq. 2's terrain ahead is :func:`predominant_terrain`.

The maps' equations (eq. 1, 3, 5, 6) are ``amco_cli.mapping.equations``, below both this module and the
layers, so the dependency goes one way: the mapper uses the layers, the layers use the equations.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from amco_cli.core.config import PerceptionConfig
from amco_cli.core.datatypes import Gait
from amco_cli.core.terrain import NUM_LABELS, TERRAIN_TYPES, Label
from amco_cli.mapping.equations import (
    COST_MAX,
    TerrainHistory,
    cell_label_counts,
    couple,
    normalized_distance,
    proprio_near,
    proprioception_map,
)
from amco_cli.mapping.layers import (
    MAP_LAYERS,
    GeneralKnowledgeLayer,
    HistoryLayer,
    LayerInput,
    ProprioLayer,
    combine,
)
from amco_cli.perception.camera import PinholeCamera
from amco_cli.perception.proprio import EllipseModel
from amco_cli.perception.reliability import ReliabilityEstimator, ReliabilityResult


# ---- eq. 2's terrain (the gait itself: amco_cli/planning/gaits.py) -------------------------------
def predominant_terrain(labels: np.ndarray, mask: np.ndarray) -> Label | None:
    """The most frequent terrain type among the masked pixels (non-terrain labels ignored)."""
    sel = labels[mask[: labels.shape[0], : labels.shape[1]]] if mask.any() else labels[:0]
    counts = np.bincount(sel.ravel().astype(np.intp), minlength=NUM_LABELS)[: len(TERRAIN_TYPES)]
    if counts.sum() == 0:
        return None
    return Label(int(np.argmax(counts)))


# ---- units --------------------------------------------------------------------------------------
@dataclass(frozen=True)
class CostScales:
    """The factors that put areas and s into cost units, and where each came from."""

    gamma: float  # eq. 1
    kappa: float  # felt and typical cost = κ·s (eq. 3); κ = δ, one scale from s to cost units
    delta: float  # eq. 5
    s_mod: float  # s of a moderate terrain (eq. 5)
    U: float
    alpha: float
    derived: bool
    range_m: float = 4.0  # eq. 5: ground distance at which d reaches 1

    @classmethod
    def derive(cls, model: EllipseModel, cfg: PerceptionConfig) -> CostScales:
        """Re-derive γ and δ from the ellipse model (``rescale_units``) or take the configured ones.

        γ maps the worst terrain's smallest area to 255. s_mod is the midpoint of the terrain types' typical feel
        s̄_τ (``EllipseModel.typical_feel``: each gait's mean s, against its own stable reference, weighted by
        1/area; issue 41 decision 3, so that δ does not jump where two gaits' areas tie), and δ takes C_p from U
        at s_mod to 255 at the least stable type's s̄_τ. κ = δ: the felt and the typical cost of eq. 3 are both
        s in the cost units of eq. 5.
        """
        areas = np.array([model.min_area(t) for t in TERRAIN_TYPES])
        s_typ = np.array([model.typical_feel(t) for t in TERRAIN_TYPES])
        if cfg.rescale_units:
            gamma = COST_MAX / float(areas.max()) if areas.max() > 0 else cfg.gamma
        else:
            gamma = cfg.gamma
        s_mod = float((s_typ.min() + s_typ.max()) / 2.0)
        spread = float(s_typ.max() - s_mod)
        U = cfg.proprio_map.U
        if cfg.rescale_units and spread > 1e-9:
            delta = (COST_MAX - U) / spread
        else:
            delta = cfg.proprio_map.delta
        # α: the paper's 4.5 scales its own units (PCA norms against grayscale areas). Rescaled, felt and typical
        # are already eq. 5's cost units (κ = δ), so the mean difference is a cost as it stands: α = 1 keeps C_h on
        # C_p's scale (a patch that feels like the least stable terrain's typical raises its cells by ~255 − U).
        alpha = 1.0 if cfg.rescale_units else cfg.history.alpha
        return cls(gamma, delta, delta, s_mod, U, alpha, cfg.rescale_units, cfg.proprio_map.range_m)


def label_area_table(model: EllipseModel, scales: CostScales, cfg: PerceptionConfig) -> np.ndarray:
    """Per label: the min-over-gaits area of terrains, and cost/γ for obstacle, water, unknown."""
    table = np.zeros(NUM_LABELS)
    for t in TERRAIN_TYPES:
        table[t] = model.min_area(t)
    g = scales.gamma if scales.gamma > 0 else 1.0
    table[Label.OBSTACLE] = cfg.costs.obstacle / g
    table[Label.WATER] = cfg.costs.water / g
    table[Label.BACKGROUND] = cfg.costs.unknown / g
    return table


# ---- one frame ----------------------------------------------------------------------------------
@dataclass
class CostMapResult:
    """The four maps, ξ and g* of one frame, with what they were computed from."""

    c_g: np.ndarray
    c_h: np.ndarray
    c_p: np.ndarray
    c_c: np.ndarray
    xi: float
    gait: Gait
    terrain_ahead: Label | None
    reliability: ReliabilityResult
    s: float | None


class CostMapper:
    """Turns (image, segmentation, proprioceptive s) into a CostMapResult, keeping the history.

    ``maps``: the layers enabled by name (``method.maps``: general, history, proprio;
    amco_cli/mapping/layers.py), coupled by eq. 6; ``use_reliability`` False: ξ ≡ 1 and the
    reliability detector does not run. The gait is not chosen here (amco_cli/planning/gaits.py).
    """

    def __init__(
        self,
        cfg: PerceptionConfig,
        model: EllipseModel,
        reliability: ReliabilityEstimator | None = None,
        *,
        maps: Sequence[str] = ("general", "history", "proprio"),
        use_reliability: bool = True,
    ) -> None:
        unknown = [m for m in maps if m not in MAP_LAYERS]
        if unknown:
            raise ValueError(f"unknown map layer(s) {unknown} (expected some of: {', '.join(MAP_LAYERS)})")
        self.cfg = cfg
        self.model = model
        self.scales = sc = CostScales.derive(model, cfg)
        self.areas = label_area_table(model, self.scales, cfg)
        r = cfg.reliability
        self.reliability = reliability or ReliabilityEstimator(r.rho, r.lambdas, r.haar_threshold, r.haar_min_zero)
        self.history = TerrainHistory(sc.alpha, cfg.history.window_s, cfg.history.rate_hz)
        self.use_reliability = use_reliability
        every = {
            "general": GeneralKnowledgeLayer(self.areas, sc.gamma, cfg.grid_n),
            "history": HistoryLayer(self.history, cfg.grid_n),
            "proprio": ProprioLayer(sc.U, sc.delta, sc.s_mod),
        }
        self.layers = {name: every[name] for name in MAP_LAYERS if name in maps}
        self.camera = PinholeCamera.from_config(cfg.camera)

    @property
    def use_proprio_map(self) -> bool:
        """Whether C_p is enabled."""
        return "proprio" in self.layers

    def felt_cost(self, s: float) -> float:
        """s in cost units (κ·s)."""
        return self.scales.kappa * s

    def typical_cost(self, terrain: Label | int, gait: Gait) -> float:
        """What the robot is expected to feel on ``terrain`` walking ``gait``: κ·(mean s of that pair's
        windows); NaN if the pair was not fitted."""
        return self.scales.kappa * self.model.typical_s(terrain, gait)

    def distance(self, shape: tuple[int, int], image_hw: tuple[int, int]) -> np.ndarray:
        """d of eq. 5 for the cells of an image of ``image_hw`` pixels (ground distance, cached)."""
        cam = self.camera.resized(image_hw[1], image_hw[0])
        return normalized_distance(cam, shape[0], shape[1], self.cfg.grid_n, self.scales.range_m)

    def proprio(self, shape: tuple[int, int], image_hw: tuple[int, int], s: float | None) -> np.ndarray:
        """C_p (eq. 5) on the image grid; 0 when the method does not use it."""
        if not self.use_proprio_map:
            return np.zeros(shape)
        sc = self.scales
        return proprioception_map(self.distance(shape, image_hw), s, sc.U, sc.delta, sc.s_mod)

    def proprio_near(self, s: float | None) -> float:
        """C_p at the robot (d = 0); 0 when the method does not use it."""
        sc = self.scales
        return proprio_near(s, sc.U, sc.delta, sc.s_mod) if self.use_proprio_map else 0.0

    def record_feel(self, t: float, terrain: Label | None, s: float | None, gait: Gait) -> None:
        """Add the robot's present feel (s against ``gait``'s own reference, ``gait`` the one walked) to
        the history of the terrain it perceives itself on. No sample when that (terrain, gait) pair has
        no ellipse: there is nothing to compare the feel with."""
        if terrain is None or s is None or terrain not in TERRAIN_TYPES:
            return
        typical = self.typical_cost(terrain, gait)
        if math.isfinite(typical):
            self.history.add(t, int(terrain), self.felt_cost(s), typical)

    def blind(self, image_shape: tuple[int, int], s: float | None, gait: Gait) -> CostMapResult:
        """No usable image (none, or too old): ξ = 0, C_g = C_h = 0, proprioception carries the map."""
        n = self.cfg.grid_n
        shape = (image_shape[0] // n, image_shape[1] // n)
        zero = np.zeros(shape)
        c_p = self.proprio(shape, image_shape, s)
        rel = ReliabilityResult(0.0, 0.0, 0.0, 0.0, None, None)
        return CostMapResult(zero, zero, c_p, couple(zero, zero, c_p, 0.0), 0.0, gait, None, rel, s)

    def __call__(
        self, rgb: np.ndarray | None, labels: np.ndarray, s: float | None, t: float,
        gait: Gait = Gait.TROT, terrain_ahead: Label | None = None,
    ) -> CostMapResult:
        """Maps of one frame (labels: H×W AMCO label ids; s: the present feel or None). ``gait`` and
        ``terrain_ahead`` (eq. 2, decided by the caller's gait policy) are recorded with the maps."""
        n = self.cfg.grid_n
        # without reliability ξ ≡ 1, and the detector (and the blur network) need not run at all
        rel = self.reliability(rgb) if self.use_reliability else ReliabilityResult(1.0, 0.0, 0.0, 0.0, None, None)
        xi = rel.xi if self.use_reliability else 1.0
        counts = cell_label_counts(labels, n)
        shape = (counts.shape[0], counts.shape[1])
        inp = LayerInput(labels, counts, self.distance(shape, labels.shape[:2]), s, t)
        values = {name: layer(inp) for name, layer in self.layers.items()}
        zero = np.zeros(shape)
        c_c = combine(values, self.layers, xi, shape)  # type: ignore[arg-type]
        return CostMapResult(
            values.get("general", zero), values.get("history", zero), values.get("proprio", zero), c_c, xi, gait,
            terrain_ahead, rel, s,
        )
