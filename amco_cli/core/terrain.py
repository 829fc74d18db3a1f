"""Terrain types and segmentation labels (paper Table III), and the RUGD → AMCO mapping."""

from __future__ import annotations

from enum import IntEnum

import numpy as np


class Label(IntEnum):
    """Labels of a segmentation: the four AMCO terrain types, then what is not terrain."""

    STABLE = 0  # concrete, asphalt
    GRANULAR = 1  # sand, dirt, gravel, mulch
    POOR_FOOTHOLD = 2  # rocks, rock-bed
    HIGH_RESISTANCE = 3  # grass, bush
    OBSTACLE = 4  # trees, poles, buildings, vehicles, ...
    WATER = 5
    BACKGROUND = 6  # sky, void: no ground seen there


#: The terrain types that ellipses exist for, in label order.
TERRAIN_TYPES: tuple[Label, ...] = (
    Label.STABLE,
    Label.GRANULAR,
    Label.POOR_FOOTHOLD,
    Label.HIGH_RESISTANCE,
)
NUM_LABELS = len(Label)

TERRAIN_NAMES: dict[str, Label] = {label.name.lower(): label for label in Label}

#: Materials (the simulator's and RUGD's class names) → AMCO label.
MATERIALS: dict[str, Label] = {
    "concrete": Label.STABLE,
    "asphalt": Label.STABLE,
    "bridge": Label.STABLE,
    "sand": Label.GRANULAR,
    "dirt": Label.GRANULAR,
    "gravel": Label.GRANULAR,
    "mulch": Label.GRANULAR,
    "mud": Label.GRANULAR,
    "snow": Label.GRANULAR,
    "rocks": Label.POOR_FOOTHOLD,
    "rock": Label.POOR_FOOTHOLD,
    "rock-bed": Label.POOR_FOOTHOLD,
    "grass": Label.HIGH_RESISTANCE,
    "bush": Label.HIGH_RESISTANCE,
    "vegetation": Label.HIGH_RESISTANCE,
    "water": Label.WATER,
}


def class_name(label: Label, materials: bool = True) -> str:
    """A label in words with the materials behind it: ``poor foothold (rocks, rock, rock-bed)``."""
    name = Label(label).name.lower().replace("_", " ")
    behind = [m for m, lab in MATERIALS.items() if lab == label]
    return f"{name} ({', '.join(behind)})" if materials and behind else name


def parse_terrain(name: str) -> Label:
    """A terrain type from its AMCO name (``granular``) or a material name (``sand``)."""
    key = str(name).strip().lower().replace(" ", "_")
    if key in TERRAIN_NAMES and TERRAIN_NAMES[key] in TERRAIN_TYPES:
        return TERRAIN_NAMES[key]
    if key.replace("_", "-") in MATERIALS and MATERIALS[key.replace("_", "-")] in TERRAIN_TYPES:
        return MATERIALS[key.replace("_", "-")]
    known = ", ".join(t.name.lower() for t in TERRAIN_TYPES)
    raise ValueError(f"unknown terrain {name!r} (expected one of {known} or a material such as sand)")


#: Colours of the segmentation panels (paper Fig. 4: stable green, vegetation red,
#: granular yellow, poor foothold orange), RGB.
LABEL_COLORS = np.array(
    [
        (40, 170, 60),  # stable
        (235, 210, 40),  # granular
        (240, 130, 20),  # poor foothold
        (200, 30, 30),  # high resistance
        (70, 70, 70),  # obstacle
        (30, 90, 220),  # water
        (180, 210, 240),  # background
    ],
    dtype=np.uint8,
)

# RUGD classes in index order (void = 0), their annotation colours, and their AMCO label.
RUGD_CLASSES: tuple[tuple[str, tuple[int, int, int], Label], ...] = (
    ("void", (0, 0, 0), Label.BACKGROUND),
    ("dirt", (108, 64, 20), Label.GRANULAR),
    ("sand", (255, 229, 204), Label.GRANULAR),
    ("grass", (0, 102, 0), Label.HIGH_RESISTANCE),
    ("tree", (0, 255, 0), Label.OBSTACLE),
    ("pole", (0, 153, 153), Label.OBSTACLE),
    ("water", (0, 128, 255), Label.WATER),
    ("sky", (0, 0, 255), Label.BACKGROUND),
    ("vehicle", (255, 255, 0), Label.OBSTACLE),
    ("container", (255, 0, 127), Label.OBSTACLE),
    ("asphalt", (64, 64, 64), Label.STABLE),
    ("gravel", (255, 128, 0), Label.GRANULAR),
    ("building", (255, 0, 0), Label.OBSTACLE),
    ("mulch", (153, 76, 0), Label.GRANULAR),
    ("rock-bed", (102, 102, 0), Label.POOR_FOOTHOLD),
    ("log", (102, 0, 0), Label.OBSTACLE),
    ("bicycle", (0, 255, 128), Label.OBSTACLE),
    ("person", (204, 153, 255), Label.OBSTACLE),
    ("fence", (102, 0, 204), Label.OBSTACLE),
    ("bush", (255, 153, 204), Label.HIGH_RESISTANCE),
    ("sign", (0, 102, 102), Label.OBSTACLE),
    ("rock", (153, 204, 255), Label.POOR_FOOTHOLD),
    ("bridge", (102, 255, 255), Label.STABLE),
    ("concrete", (101, 101, 11), Label.STABLE),
    ("picnic-table", (114, 85, 47), Label.OBSTACLE),
)

#: RUGD class index → AMCO label, as a lookup table.
RUGD_INDEX_TO_LABEL = np.array([c[2] for c in RUGD_CLASSES], dtype=np.uint8)


def _pack_rgb(rgb: np.ndarray) -> np.ndarray:
    rgb = rgb.astype(np.uint32)
    return (rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2]


_RUGD_PACKED = _pack_rgb(np.array([c[1] for c in RUGD_CLASSES], dtype=np.uint8))
_RUGD_ORDER = np.argsort(_RUGD_PACKED)
_RUGD_SORTED = _RUGD_PACKED[_RUGD_ORDER]


def rugd_colors_to_labels(rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Map a RUGD colour-coded annotation (H×W×3, RGB) to AMCO labels.

    Returns the label image and a boolean mask of pixels whose colour is not a RUGD class.
    """
    packed = _pack_rgb(rgb)
    pos = np.clip(np.searchsorted(_RUGD_SORTED, packed), 0, len(_RUGD_SORTED) - 1)
    known = _RUGD_SORTED[pos] == packed
    rugd_index = _RUGD_ORDER[pos]
    labels = RUGD_INDEX_TO_LABEL[rugd_index]
    labels[~known] = Label.BACKGROUND
    return labels, ~known


def colorize(labels: np.ndarray) -> np.ndarray:
    """An RGB picture of a label image, with the panel colours."""
    return LABEL_COLORS[np.clip(labels, 0, NUM_LABELS - 1)]
