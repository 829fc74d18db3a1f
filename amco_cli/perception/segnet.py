"""The terrain segmenter (paper §III-D): a compact encoder–decoder CNN that gives each pixel an AMCO label.

Training reads folders of (RGB, label) pairs, simulator layout (``rgb/`` + ``labels/``, AMCO ids) or
RUGD layout (images + colour-coded annotations), and writes ``last.pt`` / ``best.pt`` checkpoints
that ``load_segmenter`` turns into a :class:`~amco_cli.perception.segmentation.Segmenter`.

Why one module of ~650 lines: the network, its checkpoint format and its training loop are one unit
(the checkpoint's fields are written by the training and checked by the loader, and the training's
crops and normalization are what inference must repeat); split, each half would only make sense with
the other open beside it.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from amco_cli.core.errors import DataError, UsageError, short_repr
from amco_cli.core.files import (
    atomic_path,
    commit_files,
    discard_stage,
    list_images,
    new_stage,
    read_rgb,
    refuse_existing,
)
from amco_cli.core.terrain import NUM_LABELS, Label
from amco_cli.perception.label_files import find_label_file, read_labels

FORMAT = "amco-segnet"
FORMAT_VERSION = 1
ARCH = "amco-unet-s"
CLASS_NAMES: tuple[str, ...] = tuple(label.name.lower() for label in Label)
#: Normalization of the network input: (rgb / 255 - mean) / std, per channel (RGB).
MEAN: tuple[float, float, float] = (0.45, 0.45, 0.45)
STD: tuple[float, float, float] = (0.25, 0.25, 0.25)
DEFAULT_INPUT_HW: tuple[int, int] = (120, 160)

#: Progress callback: (done, total) in optimisation steps, like ``collect.Progress``.
Progress = Callable[[float, float], None]


# --------------------------------------------------------------------------------------------- network


@dataclass(frozen=True)
class SegNetConfig:
    """Widths of the encoder stages (strides 2, 4, 8, 16) and decoder stages (strides 8, 4, 2)."""

    enc: tuple[int, int, int, int] = (16, 32, 64, 96)
    dec: tuple[int, int, int] = (64, 40, 24)
    num_classes: int = NUM_LABELS

    def to_dict(self) -> dict[str, Any]:
        """Plain data for the checkpoint's metadata."""
        return {"name": ARCH, "enc": list(self.enc), "dec": list(self.dec), "num_classes": self.num_classes}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SegNetConfig:
        """The config of a checkpoint's ``arch`` entry."""
        if data.get("name") != ARCH:
            raise ValueError(f"architecture {data.get('name')!r} (expected {ARCH})")
        enc, dec = tuple(int(v) for v in data["enc"]), tuple(int(v) for v in data["dec"])
        if not (1 <= len(enc) <= 8 and 1 <= len(dec) <= 8 and all(1 <= c <= 1024 for c in enc + dec)):
            raise ValueError("layer widths outside 1..1024 channels or more than 8 stages")  # sizes from a file
        return cls(enc, dec, int(data["num_classes"]))  # type: ignore[arg-type]


def _cbr(cin: int, cout: int, stride: int = 1, dilation: int = 1) -> nn.Sequential:
    """3×3 convolution, batch norm, ReLU."""
    return nn.Sequential(
        nn.Conv2d(cin, cout, 3, stride, padding=dilation, dilation=dilation, bias=False),
        nn.BatchNorm2d(cout),
        nn.ReLU(inplace=True),
    )


class SegNet(nn.Module):
    """A small U-Net: 4 stride-2 encoder stages, dilated + global context at 1/16, 3 skip decoders, logits at 1/2.

    Input: normalized RGB plus a row-coordinate channel (the horizon and sky sit high in the image).
    """

    def __init__(self, cfg: SegNetConfig = SegNetConfig()) -> None:
        super().__init__()
        e1, e2, e3, e4 = cfg.enc
        d3, d2, d1 = cfg.dec
        self.enc1 = nn.Sequential(_cbr(4, e1, 2), _cbr(e1, e1))
        self.enc2 = nn.Sequential(_cbr(e1, e2, 2), _cbr(e2, e2))
        self.enc3 = nn.Sequential(_cbr(e2, e3, 2), _cbr(e3, e3))
        self.enc4 = nn.Sequential(_cbr(e3, e4, 2), _cbr(e4, e4, dilation=2))
        self.context = nn.Sequential(nn.Conv2d(e4, e4, 1), nn.ReLU(inplace=True))
        self.dec3 = _cbr(e4 + e3, d3)
        self.dec2 = _cbr(d3 + e2, d2)
        self.dec1 = _cbr(d2 + e1, d1)
        self.head = nn.Conv2d(d1, cfg.num_classes, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Logits at half the input resolution (B×classes×H/2×W/2)."""
        b, _, h, w = x.shape
        rows = torch.linspace(-1.0, 1.0, h, dtype=x.dtype, device=x.device).view(1, 1, h, 1).expand(b, 1, h, w)
        f1 = self.enc1(torch.cat([x, rows], dim=1))
        f2 = self.enc2(f1)
        f3 = self.enc3(f2)
        f4 = self.enc4(f3)
        f4 = f4 + self.context(f4.mean(dim=(2, 3), keepdim=True))
        y = self.dec3(torch.cat([_up(f4, f3), f3], dim=1))
        y = self.dec2(torch.cat([_up(y, f2), f2], dim=1))
        y = self.dec1(torch.cat([_up(y, f1), f1], dim=1))
        return self.head(y)


def _up(x: torch.Tensor, like: torch.Tensor) -> torch.Tensor:
    return F.interpolate(x, size=like.shape[-2:], mode="bilinear", align_corners=False)


def _to_input(rgbs: Sequence[np.ndarray], input_hw: tuple[int, int]) -> torch.Tensor:
    """RGB uint8 images → the normalized network input at ``input_hw`` (area resampling)."""
    h, w = input_hw
    small = np.stack([cv2.resize(im, (w, h), interpolation=cv2.INTER_AREA) for im in rgbs])
    x = torch.from_numpy(small).permute(0, 3, 1, 2).float().div_(255.0)
    return _normalize(x)


def _normalize(x: torch.Tensor) -> torch.Tensor:
    mean = torch.tensor(MEAN).view(1, 3, 1, 1)
    std = torch.tensor(STD).view(1, 3, 1, 1)
    return (x - mean) / std


def _predict(net: SegNet, rgbs: Sequence[np.ndarray], input_hw: tuple[int, int]) -> np.ndarray:
    """Label ids (B×H×W uint8) of same-size images: logits upsampled bilinearly to the input size, argmax."""
    h, w = rgbs[0].shape[:2]
    with torch.inference_mode():
        logits = net(_to_input(rgbs, input_hw))
        logits = F.interpolate(logits, size=(h, w), mode="bilinear", align_corners=False)
        return logits.numpy().argmax(axis=1).astype(np.uint8)  # numpy's argmax over channels is ~4× torch's here


# ------------------------------------------------------------------------------------------ inference


@dataclass
class SegmenterModel:
    """A loaded segmenter: RGB H×W×3 uint8 → AMCO label ids H×W uint8 (eval mode, no grad, deterministic)."""

    net: SegNet
    input_hw: tuple[int, int]
    meta: dict[str, Any] = field(default_factory=dict)
    path: Path | None = None

    def __call__(self, rgb: np.ndarray) -> np.ndarray:
        """The label image of one RGB image, the same size as the image."""
        if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
            raise DataError(f"segmenter input: expected an H×W×3 uint8 RGB image, got {rgb.dtype} {rgb.shape}")
        return _predict(self.net, [rgb], self.input_hw)[0]


#: The largest network input side a checkpoint may ask for (a 100000² input would allocate tens of GB).
MAX_INPUT_SIDE = 2048


def check_finite_weights(state: dict[str, Any], path: str | Path, what: str) -> None:
    """DataError naming the file and the first tensor when a checkpoint's weights hold NaN or inf (issue 45: a
    segmenter with NaN weights loaded and called every pixel one class; a blur network's said ξ = 0 throughout)."""
    for name, tensor in state.items():
        if isinstance(tensor, torch.Tensor) and tensor.is_floating_point():
            bad = int((~torch.isfinite(tensor)).sum())
            if bad:
                raise DataError(f"{path}: {what} weight '{name}' holds {bad} NaN or infinite value(s) (a diverged "
                                "training or a damaged file): not loaded")


def is_exactly(value: object, expected: str | int) -> bool:
    """``value`` is ``expected``, of its very type (a tensor, a bool or a float never equals a format's name or
    version: comparing one would give a tensor, or a True for 1.0)."""
    return type(value) is type(expected) and value == expected


def load_segmenter(path: str | Path) -> SegmenterModel:
    """A segmenter from a checkpoint written by :func:`train_segmenter`; any problem is a DataError naming the file."""
    path = Path(path)
    if not path.is_file():
        raise DataError(f"{path}: segmenter checkpoint not found")
    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many kinds for a file that is not a checkpoint
        raise DataError(f"{path}: not a segmenter checkpoint ({type(exc).__name__})") from None
    # each entry's type is checked before its value is compared (issue 45 fuzz: a tensor `version` made `!=` a
    # tensor, and `if` on it a RuntimeError traceback; `classes: 5` was `list(5)`'s TypeError)
    if not isinstance(ckpt, dict) or not is_exactly(ckpt.get("format"), FORMAT):
        raise DataError(f"{path}: not an AMCO segmenter checkpoint (format is not {FORMAT!r})")
    if not is_exactly(ckpt.get("version"), FORMAT_VERSION):
        raise DataError(
            f"{path}: segmenter checkpoint version {short_repr(ckpt.get('version'), 40)} (this AMCO reads "
            f"{FORMAT_VERSION})"
        )
    classes = ckpt.get("classes")
    if not isinstance(classes, list | tuple) or len(classes) != len(CLASS_NAMES) \
            or not all(is_exactly(c, n) for c, n in zip(classes, CLASS_NAMES, strict=True)):
        raise DataError(f"{path}: checkpoint classes {short_repr(classes, 80)} do not match the AMCO labels "
                        f"{list(CLASS_NAMES)}")
    try:
        cfg = SegNetConfig.from_dict(ckpt["arch"])
        input_hw = (int(ckpt["input_hw"][0]), int(ckpt["input_hw"][1]))
        if not all(16 <= v <= MAX_INPUT_SIDE for v in input_hw):  # a size read from a file is bounded
            raise ValueError(f"input_hw {input_hw} outside 16..{MAX_INPUT_SIDE} pixels")
        net = SegNet(cfg)
        net.load_state_dict(ckpt["state_dict"], strict=True)
        check_finite_weights(ckpt["state_dict"], path, "segmenter")
    except (KeyError, TypeError, ValueError, IndexError, RuntimeError, AttributeError, OverflowError) as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise DataError(f"{path}: segmenter weights do not match the architecture ({first[:160]})") from None
    net.eval()
    meta = {k: v for k, v in ckpt.items() if k != "state_dict"}
    return SegmenterModel(net, input_hw, meta, path)


# ------------------------------------------------------------------------------------------------ data


@dataclass(frozen=True)
class LabelledImage:
    """One training pair: an RGB file, its label file, and the label format to read it with."""

    image: Path
    labels: Path
    label_format: str


def _pairs_of(images_dir: Path, labels_dir: Path, fmt: str) -> list[LabelledImage]:
    return [LabelledImage(im, find_label_file(labels_dir, im), fmt) for im in list_images(images_dir)]


def _rugd_labels_dir(folder: Path) -> Path | None:
    """The annotation folder of a RUGD frames folder: RUGD_frames-with-annotations/<seq> → RUGD_annotations/<seq>."""
    parts = folder.parts
    if "RUGD_frames-with-annotations" in parts:
        k = parts.index("RUGD_frames-with-annotations")
        return Path(*parts[:k], "RUGD_annotations", *parts[k + 1 :])
    return None


def find_pairs(data: Sequence[str | Path]) -> list[LabelledImage]:
    """Every (RGB, label) pair of the data specs, sorted per folder (layouts: docs/segmenter.md).

    A spec is ``IMAGES:LABELS`` (label format auto), a simulator folder (``rgb/`` + ``labels/``, AMCO ids),
    a RUGD folder (``images/`` + ``annotations/``, or a sequence under ``RUGD_frames-with-annotations/``
    beside ``RUGD_annotations/``; colour-coded), ``images/`` + ``labels/`` (format auto), or a folder
    holding such folders at any depth.
    """
    pairs: list[LabelledImage] = []
    for spec in data:
        text = str(spec)
        if ":" in text and not Path(text).exists():
            images, labels = (Path(p) for p in text.split(":", 1))
            if not labels.is_dir():
                raise UsageError(f"--data {text}: {labels} is not a directory of label images")
            pairs += _pairs_of(images, labels, "auto")
            continue
        root = Path(text)
        if not root.is_dir():
            raise UsageError(f"--data {root}: not a directory")
        found = _layout_pairs(root)
        if found is None:
            found = []
            for sub in sorted(p for p in root.rglob("*") if p.is_dir()):
                hidden = any(part.startswith(".") for part in sub.relative_to(root).parts)  # e.g. staging dirs
                if not hidden and sub.name not in ("rgb", "labels", "images", "annotations"):
                    found += _layout_pairs(sub) or []
        if not found:
            raise UsageError(
                f"--data {root}: no rgb/+labels/ (simulator) or images/+annotations/ (RUGD) folders found in it"
            )
        pairs += found
    return pairs


def _layout_pairs(folder: Path) -> list[LabelledImage] | None:
    """The pairs of one folder if it is a simulator or RUGD layout, else None."""
    if (folder / "rgb").is_dir() and (folder / "labels").is_dir():
        return _pairs_of(folder / "rgb", folder / "labels", "amco")
    if (folder / "images").is_dir() and (folder / "annotations").is_dir():
        return _pairs_of(folder / "images", folder / "annotations", "rugd-color")
    if (folder / "images").is_dir() and (folder / "labels").is_dir():
        return _pairs_of(folder / "images", folder / "labels", "auto")
    rugd = _rugd_labels_dir(folder)
    if rugd is not None and rugd.is_dir() and any(p.suffix.lower() == ".png" for p in folder.iterdir()):
        return _pairs_of(folder, rugd, "rugd-color")
    return None


def _load_pair(pair: LabelledImage) -> tuple[np.ndarray, np.ndarray]:
    rgb = read_rgb(pair.image)
    labels = read_labels(pair.labels, pair.label_format)
    if labels.shape != rgb.shape[:2]:
        raise DataError(
            f"{pair.labels}: label image is {labels.shape[1]}×{labels.shape[0]}, its RGB image {pair.image} "
            f"is {rgb.shape[1]}×{rgb.shape[0]}"
        )
    return rgb, labels


def split_pairs(
    pairs: Sequence[LabelledImage], val_fraction: float, seed: int
) -> tuple[list[LabelledImage], list[LabelledImage]]:
    """A seeded split by file into (train, held-out); both non-empty when there are two files or more."""
    if not 0.0 <= val_fraction < 1.0:
        raise UsageError(f"val_fraction {val_fraction}: expected 0 <= f < 1")
    order = np.random.default_rng(seed).permutation(len(pairs))
    n_val = int(round(val_fraction * len(pairs)))
    if val_fraction > 0 and len(pairs) >= 2:
        n_val = min(max(n_val, 1), len(pairs) - 1)
    val = sorted(int(i) for i in order[:n_val])
    train = sorted(int(i) for i in order[n_val:])
    return [pairs[i] for i in train], [pairs[i] for i in val]


# --------------------------------------------------------------------------------------------- metrics


@dataclass
class SegMetrics:
    """Per-class IoU (None where a class is in neither truth nor prediction), mIoU and pixel accuracy."""

    iou: dict[str, float | None]
    miou: float
    pixel_accuracy: float
    pixels: int

    @classmethod
    def from_confusion(cls, conf: np.ndarray) -> SegMetrics:
        """Metrics of a confusion matrix (rows truth, columns prediction); mIoU over classes seen in the truth."""
        tp = np.diag(conf).astype(float)
        truth = conf.sum(axis=1).astype(float)
        union = truth + conf.sum(axis=0) - tp
        iou = np.where(union > 0, tp / np.maximum(union, 1), np.nan)
        present = truth > 0
        miou = float(np.mean(iou[present])) if present.any() else float("nan")
        total = float(conf.sum())
        return cls(
            {n: (None if math.isnan(v) else round(float(v), 4)) for n, v in zip(CLASS_NAMES, iou, strict=True)},
            round(miou, 4),
            round(float(tp.sum() / max(total, 1.0)), 4),
            int(total),
        )


def confusion(truth: np.ndarray, pred: np.ndarray) -> np.ndarray:
    """The NUM_LABELS × NUM_LABELS confusion matrix of two label images (rows truth)."""
    idx = truth.astype(np.int64).ravel() * NUM_LABELS + pred.astype(np.int64).ravel()
    return np.bincount(idx, minlength=NUM_LABELS * NUM_LABELS).reshape(NUM_LABELS, NUM_LABELS)


def evaluate_segmenter(
    segmenter: Callable[[np.ndarray], np.ndarray],
    data: Sequence[str | Path] | Sequence[LabelledImage],
    perturb: Callable[[np.ndarray], np.ndarray] | None = None,
) -> SegMetrics:
    """Metrics of a segmenter on labelled images (folders as for training), optionally perturbing each RGB first."""
    pairs = list(data) if data and isinstance(data[0], LabelledImage) else find_pairs(data)  # type: ignore[arg-type]
    conf = np.zeros((NUM_LABELS, NUM_LABELS), dtype=np.int64)
    for pair in pairs:
        rgb, labels = _load_pair(pair)  # type: ignore[arg-type]
        conf += confusion(labels, segmenter(perturb(rgb) if perturb else rgb))
    return SegMetrics.from_confusion(conf)


def motion_blur(rgb: np.ndarray, length: int = 15, angle_deg: float = 0.0) -> np.ndarray:
    """The image blurred with a ``length``-pixel line kernel (the held-out blur test)."""
    k = np.zeros((length, length), dtype=np.float32)
    k[length // 2, :] = 1.0
    rot = cv2.getRotationMatrix2D(((length - 1) / 2, (length - 1) / 2), angle_deg, 1.0)
    k = cv2.warpAffine(k, rot, (length, length))
    return cv2.filter2D(rgb, -1, k / k.sum(), borderType=cv2.BORDER_REFLECT)


# -------------------------------------------------------------------------------------------- training


@dataclass
class SegReport:
    """What a training run reached on its held-out split, and how long it took."""

    iou: dict[str, float | None]
    miou: float
    pixel_accuracy: float
    best_epoch: int
    epochs: int
    train_files: int
    val_files: int
    train_seconds: float
    seconds_per_epoch: float
    inference_ms: float
    class_weights: list[float]
    history: list[dict[str, float]] = field(default_factory=list)
    last_path: str = ""
    best_path: str = ""

    def to_dict(self) -> dict[str, Any]:
        """Plain data (YAML / checkpoint metadata)."""
        return asdict(self)


def _hue_saturation_matrices(hue: torch.Tensor, sat: torch.Tensor) -> torch.Tensor:
    """Per-sample 3×3 RGB matrices: rotation by ``hue`` (rad) about the grey axis, then saturation scaling."""
    b = hue.shape[0]
    eye = torch.eye(3).expand(b, 3, 3)
    ones = torch.full((3, 3), 1.0 / 3.0).expand(b, 3, 3)
    cross = torch.tensor([[0.0, -1.0, 1.0], [1.0, 0.0, -1.0], [-1.0, 1.0, 0.0]]) / math.sqrt(3.0)
    c, s = torch.cos(hue).view(b, 1, 1), torch.sin(hue).view(b, 1, 1)
    rot = c * eye + (1 - c) * ones + s * cross
    luma = torch.tensor([0.299, 0.587, 0.114]).expand(3, 3)
    sat = sat.view(b, 1, 1)
    satm = sat * eye + (1 - sat) * luma
    return satm @ rot


def _color_jitter(x: torch.Tensor, gen: torch.Generator) -> torch.Tensor:
    """Ordinary lighting variation only: brightness ±20 %, contrast ±15 %, saturation ±10 %, hue ±0.02 turn."""
    b = x.shape[0]
    u = torch.rand(b, 4, generator=gen)
    bright = 0.8 + 0.4 * u[:, 0]
    contrast = 0.85 + 0.3 * u[:, 1]
    sat = 0.9 + 0.2 * u[:, 2]
    hue = (u[:, 3] - 0.5) * 0.04 * 2 * math.pi
    x = torch.einsum("bij,bjhw->bihw", _hue_saturation_matrices(hue, sat), x)
    mean = x.mean(dim=(1, 2, 3), keepdim=True)
    x = (x - mean) * contrast.view(b, 1, 1, 1) + mean
    return (x * bright.view(b, 1, 1, 1)).clamp_(0.0, 1.0)


def _crop_resize(
    rgb: np.ndarray, labels: np.ndarray, input_hw: tuple[int, int], rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    """A random crop of 80–100 % of the image (aspect kept), resized to ``input_hw``, flipped half the time."""
    h, w = labels.shape
    s = rng.uniform(0.8, 1.0)
    ch, cw = max(1, round(h * s)), max(1, round(w * s))
    y0, x0 = int(rng.integers(0, h - ch + 1)), int(rng.integers(0, w - cw + 1))
    oh, ow = input_hw
    im = cv2.resize(rgb[y0 : y0 + ch, x0 : x0 + cw], (ow, oh), interpolation=cv2.INTER_AREA)
    lb = cv2.resize(labels[y0 : y0 + ch, x0 : x0 + cw], (ow, oh), interpolation=cv2.INTER_NEAREST)
    if rng.random() < 0.5:
        im, lb = im[:, ::-1], lb[:, ::-1]
    return im, lb


def class_weights(counts: np.ndarray, max_ratio: float = 10.0) -> np.ndarray:
    """Loss weights ∝ 1/√frequency with pixel-weighted mean 1, capped at ``max_ratio`` × the smallest."""
    freq = counts / max(counts.sum(), 1)
    present = freq > 0
    w = np.ones(len(counts))
    w[present] = 1.0 / np.sqrt(freq[present])
    w = np.minimum(w, w[present].min() * max_ratio)
    w[~present] = w[present].max() if present.any() else 1.0
    return w / float((freq * w).sum() or 1.0)


def _checkpoint(
    net: SegNet, cfg: SegNetConfig, input_hw: tuple[int, int], epoch: int, extra: dict[str, Any]
) -> dict[str, Any]:
    return {
        "format": FORMAT,
        "version": FORMAT_VERSION,
        "arch": cfg.to_dict(),
        "classes": list(CLASS_NAMES),
        "input_hw": [int(input_hw[0]), int(input_hw[1])],
        "normalization": {
            "scale": 1.0 / 255.0,
            "mean": list(MEAN),
            "std": list(STD),
            "resize": "area",
            "extra_channels": ["row coordinate, -1 top .. 1 bottom"],
        },
        "output": "logits at input_hw/2, bilinear to the image size, argmax",
        "epoch": int(epoch),
        **extra,
        "state_dict": {k: v.detach().clone() for k, v in net.state_dict().items()},
    }


def _save(ckpt: dict[str, Any], path: Path) -> None:
    with atomic_path(path) as tmp:
        torch.save(ckpt, tmp)


def _evaluate_loaded(net: SegNet, val: list[tuple[np.ndarray, np.ndarray]], input_hw: tuple[int, int]) -> SegMetrics:
    """Held-out metrics at each image's own resolution (as :class:`SegmenterModel` predicts), batched by size."""
    net.eval()
    conf = np.zeros((NUM_LABELS, NUM_LABELS), dtype=np.int64)
    for k in range(0, len(val), 16):
        chunk = val[k : k + 16]
        groups: dict[tuple[int, int], list[int]] = {}
        for i, (rgb, _) in enumerate(chunk):
            groups.setdefault(rgb.shape[:2], []).append(i)
        for idx in groups.values():
            pred = _predict(net, [chunk[i][0] for i in idx], input_hw)
            for j, i in enumerate(idx):
                conf += confusion(chunk[i][1], pred[j])
    return SegMetrics.from_confusion(conf)


def _checked_output(out: Path, force: bool, epochs: int, batch_size: int, input_hw: tuple[int, int]) -> tuple[int, int]:
    """The input size as two ints, after refusing bad settings and an existing model, before any data is read."""
    if epochs < 1:
        raise UsageError(f"epochs {epochs}: expected at least 1")
    if batch_size < 1:
        raise UsageError(f"batch_size {batch_size}: expected at least 1")
    if not force:  # a trained model is never replaced unasked
        refuse_existing([out / "last.pt", out / "best.pt"], "--force replaces it")
    input_hw = (int(input_hw[0]), int(input_hw[1]))
    if min(input_hw) < 16:
        raise UsageError(f"input_hw {input_hw}: expected at least 16×16 pixels")
    return input_hw


def _training_split(
    data: list[Path], val_fraction: float, seed: int
) -> tuple[list[tuple[np.ndarray, np.ndarray]], list[tuple[np.ndarray, np.ndarray]]]:
    """(train, validation) (RGB, labels) pairs split by file; with too few files to hold any out, the validation
    metrics are those of the training files."""
    train_pairs, val_pairs = split_pairs(find_pairs(data), val_fraction, seed)
    if not val_pairs:
        val_pairs = train_pairs  # too few files to hold any out: report on the training files
    return [_load_pair(p) for p in train_pairs], [_load_pair(p) for p in val_pairs]


def _train_class_weights(train: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """The loss's class weights from the pixel frequency of each label in the training split."""
    counts = np.zeros(NUM_LABELS, dtype=np.int64)
    for _, lb in train:
        counts += np.bincount(lb.ravel(), minlength=NUM_LABELS)[:NUM_LABELS]
    return class_weights(counts)


@dataclass
class _SegTraining:
    """One training run's network, optimiser, schedule and random streams, advanced one batch at a time."""

    net: SegNet
    opt: torch.optim.Optimizer
    sched: torch.optim.lr_scheduler.LRScheduler
    loss_fn: nn.Module
    gen: torch.Generator
    rng: np.random.Generator
    input_hw: tuple[int, int]
    batch_size: int
    steps_per_epoch: int
    total: int
    progress: Progress | None
    done: int = 0

    @classmethod
    def start(
        cls, arch: SegNetConfig, weights: np.ndarray, seed: int, lr: float, epochs: int, n_train: int,
        batch_size: int, input_hw: tuple[int, int], progress: Progress | None,
    ) -> _SegTraining:
        """A seeded start: the seeds first, then the initial weights, so the whole run follows ``seed``."""
        torch.manual_seed(seed)
        gen = torch.Generator().manual_seed(seed)
        rng = np.random.default_rng(seed)
        net = SegNet(arch)
        steps_per_epoch = math.ceil(n_train / batch_size)
        total = epochs * steps_per_epoch
        opt = torch.optim.AdamW(net.parameters(), lr=lr, weight_decay=1e-4)
        sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=lr, total_steps=total, pct_start=0.15)
        loss_fn = nn.CrossEntropyLoss(weight=torch.tensor(weights, dtype=torch.float32))
        return cls(net, opt, sched, loss_fn, gen, rng, input_hw, batch_size, steps_per_epoch, total, progress)

    def epoch(self, train: list[tuple[np.ndarray, np.ndarray]]) -> float:
        """One pass over the training images in a seeded order; the sum of its batches' losses."""
        self.net.train()
        order = self.rng.permutation(len(train))
        loss_sum = 0.0
        for k in range(self.steps_per_epoch):
            loss_sum += self._step(train, order[k * self.batch_size : (k + 1) * self.batch_size])
        return loss_sum

    def _step(self, train: list[tuple[np.ndarray, np.ndarray]], idx: np.ndarray) -> float:
        """One optimisation step on augmented crops of the images ``idx``; its loss."""
        input_hw = self.input_hw
        crops = [_crop_resize(*train[i], input_hw, self.rng) for i in idx]
        x = torch.from_numpy(np.stack([c[0] for c in crops])).permute(0, 3, 1, 2).float().div_(255.0)
        y = torch.from_numpy(np.stack([c[1] for c in crops]).astype(np.int64))
        x = _normalize(_color_jitter(x, self.gen))
        logits = F.interpolate(self.net(x), size=input_hw, mode="bilinear", align_corners=False)
        loss = self.loss_fn(logits, y)
        self.opt.zero_grad(set_to_none=True)
        loss.backward()
        self.opt.step()
        self.sched.step()
        self.done += 1
        if self.progress:
            self.progress(self.done, self.total)
        return float(loss.detach())


def _training_meta(
    data: list[Path], seed: int, epochs: int, batch_size: int, lr: float, val_fraction: float,
    n_train: int, n_val: int, weights: np.ndarray,
) -> dict[str, Any]:
    """What every checkpoint of the run records of how it was trained."""
    return {
        "train": {
            "seed": seed,
            "epochs": epochs,
            "batch_size": batch_size,
            "lr": lr,
            "val_fraction": val_fraction,
            "data": [str(d) for d in data],
            "train_files": n_train,
            "val_files": n_val,
            "class_weights": [round(float(w), 4) for w in weights],
            "augment": "crop 80-100 %, h-flip, brightness ±20 %, contrast ±15 %, saturation ±10 %, hue ±0.02 turn",
        }
    }


def _inference_ms(path: Path) -> float:
    """Milliseconds the saved model takes on one 320×240 frame (after one warm-up), for the report."""
    model = load_segmenter(path)
    probe = np.zeros((240, 320, 3), dtype=np.uint8)
    model(probe)
    t0 = time.perf_counter()
    for _ in range(5):
        model(probe)
    return (time.perf_counter() - t0) / 5 * 1000.0


def train_segmenter(
    data: list[Path],
    out: Path,
    epochs: int,
    seed: int = 0,
    input_hw: tuple[int, int] = DEFAULT_INPUT_HW,
    batch_size: int = 16,
    val_fraction: float = 0.2,
    progress: Progress | None = None,
    lr: float = 3e-3,
    arch: SegNetConfig = SegNetConfig(),
    force: bool = False,
) -> SegReport:
    """Train the segmenter on labelled folders, writing ``out/last.pt`` (each epoch) and ``out/best.pt`` (best mIoU).

    Seeded and deterministic: the split by file, the initial weights, the crops, flips and colour jitter
    all follow ``seed``. Loss: cross-entropy with class weights ∝ 1/√(pixel frequency of the train split).
    """
    out = Path(out)
    input_hw = _checked_output(out, force, epochs, batch_size, input_hw)
    train, val = _training_split(data, val_fraction, seed)
    weights = _train_class_weights(train)
    run = _SegTraining.start(arch, weights, seed, lr, epochs, len(train), batch_size, input_hw, progress)
    meta = _training_meta(data, seed, epochs, batch_size, lr, val_fraction, len(train), len(val), weights)
    history: list[dict[str, float]] = []
    best: tuple[float, int, SegMetrics] | None = None
    t_start = time.perf_counter()
    # every checkpoint is written into a stage beside ``out`` and the pair moved in together once the run is done:
    # a run stopped part-way (SIGTERM at 3 s) leaves no best.pt without its last.pt (issue 45)
    stage = new_stage(out)
    try:
        for epoch in range(1, epochs + 1):
            loss_sum = run.epoch(train)
            metrics = _evaluate_loaded(run.net, val, input_hw)
            history.append(
                {
                    "epoch": epoch,
                    "loss": round(loss_sum / run.steps_per_epoch, 4),
                    "val_miou": metrics.miou,
                    "val_pixel_accuracy": metrics.pixel_accuracy,
                }
            )
            score = -1.0 if math.isnan(metrics.miou) else metrics.miou
            extra = {**meta, "metrics": asdict(metrics), "history": list(history)}
            ckpt = _checkpoint(run.net, arch, input_hw, epoch, extra)
            _save(ckpt, stage / "last.pt")
            if best is None or score > best[0]:
                best = (score, epoch, metrics)
                _save(ckpt, stage / "best.pt")
        train_seconds = time.perf_counter() - t_start
        assert best is not None
        _, best_epoch, best_metrics = best
        inference_ms = _inference_ms(stage / "best.pt")
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise DataError(f"{out}: cannot create it ({exc.strerror or exc})") from None
        commit_files(stage, [("last.pt", out / "last.pt"), ("best.pt", out / "best.pt")])
    finally:
        discard_stage(stage, stage)
    return SegReport(
        iou=best_metrics.iou,
        miou=best_metrics.miou,
        pixel_accuracy=best_metrics.pixel_accuracy,
        best_epoch=best_epoch,
        epochs=epochs,
        train_files=len(train),
        val_files=len(val),
        train_seconds=round(train_seconds, 2),
        seconds_per_epoch=round(train_seconds / epochs, 2),
        inference_ms=round(inference_ms, 2),
        class_weights=[round(float(w), 4) for w in weights],
        history=history,
        last_path=str(out / "last.pt"),
        best_path=str(out / "best.pt"),
    )


# ------------------------------------------------------------------------------------------ entry point


def main(argv: Sequence[str] | None = None) -> None:
    """``python -m amco_cli.perception.segnet train|eval …``: train or evaluate until ``amco train-seg`` exists."""
    import argparse
    import json

    ap = argparse.ArgumentParser(prog="python -m amco_cli.perception.segnet", description=__doc__)
    sub = ap.add_subparsers(dest="cmd", required=True)
    tr = sub.add_parser("train", help="train on labelled folders; writes OUT/last.pt, OUT/best.pt, OUT/report.json")
    tr.add_argument("--data", action="append", required=True)
    tr.add_argument("--out", required=True, type=Path)
    tr.add_argument("--epochs", type=int, default=25)
    tr.add_argument("--seed", type=int, default=0)
    tr.add_argument("--threads", type=int, default=1)
    ev = sub.add_parser("eval", help="metrics of a checkpoint on labelled folders (JSON on stdout)")
    ev.add_argument("--model", required=True, type=Path)
    ev.add_argument("--data", action="append", required=True)
    ev.add_argument("--blur", type=int, default=0, help="blur each RGB with a line kernel this long (pixels)")
    ev.add_argument("--threads", type=int, default=1)
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    if args.cmd == "train":
        last = [0.0]

        def report(done: float, total: float) -> None:
            if done - last[0] >= total / 20 or done == total:
                last[0] = done
                print(f"step {int(done)}/{int(total)}", flush=True)

        rep = train_segmenter([Path(d) for d in args.data], args.out, args.epochs, args.seed, progress=report)
        text = json.dumps(rep.to_dict(), indent=1)
        with atomic_path(args.out / "report.json") as tmp:
            tmp.write_text(text, encoding="utf-8")
        print(text)
    else:
        model = load_segmenter(args.model)
        perturb = (lambda im: motion_blur(im, args.blur)) if args.blur else None
        print(json.dumps(asdict(evaluate_segmenter(model, args.data, perturb))))


if __name__ == "__main__":
    main()
