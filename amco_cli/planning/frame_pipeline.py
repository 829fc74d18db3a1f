"""One per-frame perception pipeline, used by the Navigator and by ``amco costmaps``: segmentation →
terrain memory → reliability and the enabled map layers, coupled (eq. 6) → the terrain ahead → the
gait recorded with the maps (the pipeline's ``GaitChooser``, eq. 2 for a map policy); plus the one definition of
the terrain underfoot for eq. 3."""

from __future__ import annotations

import numpy as np

from amco_cli.core.config import PerceptionConfig
from amco_cli.core.datatypes import Gait
from amco_cli.core.terrain import Label
from amco_cli.mapping.costmaps import CostMapper, CostMapResult, predominant_terrain
from amco_cli.perception.camera import PinholeCamera
from amco_cli.perception.proprio import EllipseModel
from amco_cli.perception.reliability import ReliabilityEstimator
from amco_cli.perception.segmentation import Segmenter
from amco_cli.perception.terrain_memory import TerrainMemory
from amco_cli.planning.gaits import GaitChooser, MapGait

Pose = tuple[float, float, float]


class FramePipeline:
    """Everything perception does with one camera frame, and the feel of the terrain underfoot."""

    def __init__(
        self,
        cfg: PerceptionConfig,
        model: EllipseModel,
        segmenter: Segmenter | None = None,
        reliability: ReliabilityEstimator | None = None,
        *,
        maps: tuple[str, ...] | list[str] = ("general", "history", "proprio"),
        use_reliability: bool = True,
        gaits: GaitChooser | None = None,
    ) -> None:
        self.cfg = cfg
        self.segmenter: Segmenter | None = segmenter
        self.mapper = CostMapper(cfg, model, reliability, maps=maps, use_reliability=use_reliability)
        self.camera = PinholeCamera.from_config(cfg.camera)
        self.memory = TerrainMemory()
        #: the gait being walked and its one rule (default: eq. 2's map policy from trot)
        self.gaits: GaitChooser = gaits if gaits is not None else GaitChooser(MapGait(model))
        self._masks: dict[tuple[int, int], np.ndarray] = {}

    # ---- eq. 2's patch ------------------------------------------------------------------------------
    def patch_mask(self, height: int, width: int) -> np.ndarray:
        """Pixels of the 1 m × 1 m gait patch for images of this size (cached)."""
        key = (height, width)
        if key not in self._masks:
            cam = self.camera.resized(width, height)
            self._masks[key] = cam.ground_patch_mask(self.cfg.gait_patch.ahead_m, self.cfg.gait_patch.size_m)
        return self._masks[key]

    def terrain_ahead(self, labels: np.ndarray) -> Label | None:
        """The predominant terrain of the gait patch in this segmentation (None: no terrain in it)."""
        return predominant_terrain(labels, self.patch_mask(*labels.shape[:2]))

    # ---- eq. 3's terrain underfoot ------------------------------------------------------------------
    def underfoot(self, pose: Pose | None, labels: np.ndarray | None = None) -> Label | None:
        """The terrain the robot stands on, from its own segmentation: what was segmented at its odometry
        position (the terrain memory); with no pose (a folder of images), the nearest ground the
        current frame sees — the predominant terrain of its bottom-centre cell."""
        if pose is not None:
            return self.memory.at(pose[0], pose[1])
        if labels is None:
            return None
        n = self.cfg.grid_n
        gh, gw = labels.shape[0] // n, labels.shape[1] // n
        c = gw // 2
        cell = labels[(gh - 1) * n : gh * n, c * n : (c + 1) * n]
        return predominant_terrain(cell, np.ones(cell.shape, dtype=bool))

    def feel(
        self, t: float, s: float | None, gait: Gait, pose: Pose | None, labels: np.ndarray | None = None
    ) -> Label | None:
        """Record the present feel in the history of the terrain underfoot; returns that terrain."""
        terrain = self.underfoot(pose, labels)
        self.mapper.record_feel(t, terrain, s, gait)
        return terrain

    # ---- one frame ----------------------------------------------------------------------------------
    def segment(self, rgb: np.ndarray) -> np.ndarray:
        """The robot's segmentation of a frame."""
        if self.segmenter is None:
            raise ValueError("this pipeline has no segmenter: pass the frame's labels")
        return self.segmenter(rgb)

    def frame(
        self, rgb: np.ndarray | None, t: float, s: float | None, *,
        pose: Pose | None = None, labels: np.ndarray | None = None,
    ) -> tuple[CostMapResult, np.ndarray]:
        """Maps of one frame (segmented here unless ``labels`` are given) and its labels. With a pose the
        labels are remembered on the ground. The gait recorded with the maps is the chooser's for this frame
        (:meth:`GaitChooser.at_frame`: the map policy's, eq. 2, else the one being walked)."""
        if labels is None:
            labels = self.segment(rgb)  # type: ignore[arg-type]
        if pose is not None:
            self.memory.update(labels, pose, self.camera)
        terrain = self.terrain_ahead(labels)
        gait = self.gaits.at_frame(terrain)
        return self.mapper(rgb, labels, s, t, gait, terrain), labels

    def blind(self, image_hw: tuple[int, int], s: float | None) -> CostMapResult:
        """No usable image: ξ = 0, proprioception carries the map, the gait stays."""
        return self.mapper.blind(image_hw, s, self.gaits.gait)
