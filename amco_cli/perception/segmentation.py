"""Segmentations as AMCO label images: the simulator's true labels (oracle) or predicted by a trained
segmenter (``amco_cli.perception.segnet``, loaded on demand). Label files are read by
``amco_cli.perception.label_files``."""

from __future__ import annotations

from typing import Protocol

import numpy as np

from amco_cli.core.errors import DataError, UsageError


class Segmenter(Protocol):
    """RGB image (H×W×3 uint8) → AMCO label ids (H×W)."""

    def __call__(self, rgb: np.ndarray) -> np.ndarray: ...


class OracleSegmenter:
    """The simulator's true label mask of the last frame — for debugging and ablations only.

    Never a default: every output of a run that uses it must say ``oracle`` (``self.oracle``).
    """

    oracle = True

    def __init__(self, backend: object) -> None:
        if not hasattr(backend, "truth"):
            raise UsageError("the oracle segmenter needs a simulator backend (one with truth())")
        self.backend = backend

    def __call__(self, rgb: np.ndarray) -> np.ndarray:
        """The true labels of the frame the backend rendered last."""
        labels = self.backend.truth().labels  # type: ignore[attr-defined]
        if labels is None or labels.shape != rgb.shape[:2]:
            raise DataError("oracle segmenter: the simulator has no label mask for this frame")
        return labels


def make_segmenter(spec: str, backend: object | None = None) -> Segmenter:
    """A segmenter from a config spec: a checkpoint path (*.pt), or ``oracle`` with a simulator."""
    if spec == "labels":
        raise UsageError("segmenter 'labels' reads label images: pass --labels DIR")
    if spec == "oracle":
        if backend is None:
            raise UsageError(
                "the oracle segmenter reads a simulator's label mask; it works only with a simulator backend"
            )
        return OracleSegmenter(backend)
    if str(spec).endswith(".pt"):
        from amco_cli.perception.segnet import load_segmenter  # torch loads only when a checkpoint is asked for

        return load_segmenter(spec)
    raise UsageError(f"segmenter {spec!r}: expected a checkpoint path (*.pt) or oracle")
