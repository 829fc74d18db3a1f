"""Label images as AMCO label ids: read from label files (AMCO index, RUGD index or RUGD colour PNGs), and which
label file belongs to an image.

Both the segmenters (``amco_cli.perception.segmentation``) and the segmenter's training
(``amco_cli.perception.segnet``) read label files, and the first loads the second on demand; the reading sits
here, below both, so neither imports the other to get it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import numpy as np

from amco_cli.core.errors import DataError, UsageError
from amco_cli.core.files import IMAGE_SUFFIXES, read_raw
from amco_cli.core.terrain import NUM_LABELS, RUGD_CLASSES, RUGD_INDEX_TO_LABEL, rugd_colors_to_labels

LabelFormat = Literal["auto", "amco", "rugd-index", "rugd-color"]
LABEL_FORMATS: tuple[str, ...] = ("auto", "amco", "rugd-index", "rugd-color")


def read_labels(path: str | Path, fmt: str = "auto") -> np.ndarray:
    """A label image as AMCO label ids (H×W uint8).

    ``auto``: a single-channel image holds AMCO ids, a colour image is RUGD colour-coded.
    """
    if fmt not in LABEL_FORMATS:
        raise UsageError(f"--label-format {fmt!r}: expected one of {', '.join(LABEL_FORMATS)}")
    raw = read_raw(path)
    if raw.dtype != np.uint8:  # a 16-bit or float TIFF's values are not label ids (issue 45: read as if they were)
        raise DataError(f"{path}: label image of {raw.dtype} pixels, expected 8-bit label ids or RUGD colours")
    if fmt == "auto":
        fmt = "amco" if raw.ndim == 2 else "rugd-color"
    if fmt in ("amco", "rugd-index"):
        if raw.ndim != 2:
            raise DataError(f"{path}: expected a single-channel index image for label format {fmt}")
        limit = NUM_LABELS if fmt == "amco" else len(RUGD_CLASSES)
        if raw.max() >= limit:
            bad = np.unique(raw[raw >= limit])[:5].tolist()
            raise DataError(f"{path}: unknown label ids {bad} (expected 0..{limit - 1} for format {fmt})")
        return raw.astype(np.uint8) if fmt == "amco" else RUGD_INDEX_TO_LABEL[raw]
    if raw.ndim != 3:
        raise DataError(f"{path}: expected an RGB colour-coded image for label format rugd-color")
    labels, unknown = rugd_colors_to_labels(raw)
    if unknown.any():
        colors = np.unique(raw[unknown].reshape(-1, 3), axis=0)[:3].tolist()
        raise DataError(f"{path}: {int(unknown.sum())} pixels with colours that are not RUGD classes, e.g. {colors}")
    return labels


def find_label_file(labels_dir: Path, image: Path) -> Path:
    """The label file of an image: same stem, any image suffix."""
    for suffix in (".png", *IMAGE_SUFFIXES):
        candidate = labels_dir / f"{image.stem}{suffix}"
        if candidate.is_file():
            return candidate
    raise DataError(f"{image}: no label image named {image.stem}.* in {labels_dir}")
