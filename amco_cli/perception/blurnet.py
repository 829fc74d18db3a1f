"""Motion-blur regressor of §IV-C: a (narrow) ResNet that predicts how much of an image is motion-blur corruption.

The label of a sample is the length L (in pixels, at the network input size) of the linear motion-blur kernel that
corrupted it: corruption % = 100·(L − 1)/(L_max − 1), so L = 1 (no blur) is 0 % and L = L_max is 100 %. The network
regresses that percentage; :class:`BlurRegressor` returns the SHARPNESS % = 100 − corruption %, the O term of ξ.

Why one module of ~670 lines: the ResNet, the corruption that makes its labels, its checkpoint format and its
resumable training loop are one unit (the label definition, the input size and the crops are written into the
checkpoint by the training and must be repeated exactly at inference).
"""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch
from scipy.stats import spearmanr
from torch import nn

from amco_cli.core.errors import DataError, UsageError, short_repr
from amco_cli.core.files import IMAGE_SUFFIXES, atomic_path, read_rgb, refuse_existing

#: a user's value for an error line, cut to 40 characters
_short = functools.partial(short_repr, limit=40)

#: Checkpoint format name and version, stored in every file this module writes.
FORMAT_NAME = "amco-blurnet"
FORMAT_VERSION = 1
#: Default longest kernel (pixels at the network input size): the 100 % corruption level.
DEFAULT_L_MAX = 25.0
#: Share of training samples that are exactly sharp (L = 1), so the 0 % end is anchored.
SHARP_SHARE = 0.1
LABEL_DEFINITION = (
    "corruption % = 100*(L-1)/(L_max-1) for a linear motion-blur kernel of L pixels (any angle) applied at the "
    "network input size; L = 1 is 0 %, L >= L_max is 100 %; sharpness % = 100 - corruption %"
)
ARCHS: dict[str, tuple[str, tuple[int, int, int, int]]] = {
    "resnet18": ("basic", (2, 2, 2, 2)),
    "resnet34": ("basic", (3, 4, 6, 3)),
    "resnet50": ("bottleneck", (3, 4, 6, 3)),
}
_MEAN = np.array([0.485, 0.456, 0.406], dtype=np.float32) * 255.0
_STD = np.array([0.229, 0.224, 0.225], dtype=np.float32) * 255.0


# ----------------------------------------------------------------------------------------------- labels and kernels


def corruption_percent(length: float | np.ndarray, l_max: float = DEFAULT_L_MAX) -> float | np.ndarray:
    """The label of a kernel of ``length`` pixels: 100·(L − 1)/(L_max − 1), clipped to [0, 100]."""
    pct = np.clip(100.0 * (np.asarray(length, dtype=np.float64) - 1.0) / (l_max - 1.0), 0.0, 100.0)
    return float(pct) if np.ndim(pct) == 0 else pct


def kernel_length_for(percent: float | np.ndarray, l_max: float = DEFAULT_L_MAX) -> float | np.ndarray:
    """Inverse of :func:`corruption_percent`: the kernel length that gives ``percent``."""
    length = 1.0 + np.clip(np.asarray(percent, dtype=np.float64), 0.0, 100.0) / 100.0 * (l_max - 1.0)
    return float(length) if np.ndim(length) == 0 else length


def motion_kernel(length: float, angle: float, size: int | None = None) -> np.ndarray:
    """A normalised linear motion-blur kernel: a segment of ``length`` px at ``angle`` rad, anti-aliased.

    The segment's end points are ±(L − 1)/2 from the centre, so L = 1 is the identity (a single 1) and the
    kernel's second moment along the segment is (L − 1)²/12, as for a uniform line of L pixels.
    """
    if length < 1.0:
        raise ValueError(f"kernel length must be ≥ 1 px, got {length}")
    size = size or 2 * math.ceil((length - 1.0) / 2.0) + 3
    c = (size - 1) / 2.0
    kernel = np.zeros((size, size), dtype=np.float64)
    n = max(1, math.ceil(4.0 * (length - 1.0)) + 1)
    t = np.linspace(-(length - 1.0) / 2.0, (length - 1.0) / 2.0, n) if n > 1 else np.zeros(1)
    x, y = c + t * math.cos(angle), c - t * math.sin(angle)
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    fx, fy = x - x0, y - y0
    for dx, dy, w in ((0, 0, (1 - fx) * (1 - fy)), (1, 0, fx * (1 - fy)), (0, 1, (1 - fx) * fy), (1, 1, fx * fy)):
        np.add.at(kernel, (np.clip(y0 + dy, 0, size - 1), np.clip(x0 + dx, 0, size - 1)), w)
    return (kernel / kernel.sum()).astype(np.float32)


def kernel_length(kernel: np.ndarray) -> float:
    """The length L of a linear kernel measured from its weights: 1 + √(12·λ_max) of its second-moment matrix."""
    k = np.asarray(kernel, dtype=np.float64)
    k = k / k.sum()
    ys, xs = np.mgrid[: k.shape[0], : k.shape[1]]
    mx, my = (k * xs).sum(), (k * ys).sum()
    cxx, cyy, cxy = (k * (xs - mx) ** 2).sum(), (k * (ys - my) ** 2).sum(), (k * (xs - mx) * (ys - my)).sum()
    lam = 0.5 * (cxx + cyy) + math.sqrt(0.25 * (cxx - cyy) ** 2 + cxy**2)
    # The bilinear splat adds a variance of at most 1/6 px² along the segment; take it out, bounded at L = 1.
    return 1.0 + math.sqrt(12.0 * max(0.0, lam - _splat_variance(k)))


def _splat_variance(k: np.ndarray) -> float:
    """Variance that anti-aliasing adds: what the minor axis shows (a line has none of its own across it)."""
    ys, xs = np.mgrid[: k.shape[0], : k.shape[1]]
    mx, my = (k * xs).sum(), (k * ys).sum()
    cxx, cyy, cxy = (k * (xs - mx) ** 2).sum(), (k * (ys - my) ** 2).sum(), (k * (xs - mx) * (ys - my)).sum()
    return max(0.0, 0.5 * (cxx + cyy) - math.sqrt(0.25 * (cxx - cyy) ** 2 + cxy**2))


# ------------------------------------------------------------------------------------------------------ data set


def expand_images(paths: Sequence[str | Path]) -> list[Path]:
    """Image files named by ``paths``: files as given, folders expanded to their images (sorted), duplicates once."""
    out: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            files = sorted(f for f in p.iterdir() if f.is_file() and f.suffix.lower() in IMAGE_SUFFIXES)
            if not files:
                raise UsageError(f"{p}: no images found (expected {', '.join(IMAGE_SUFFIXES)})")
            out.extend(files)
        elif p.is_file():
            out.append(p)
        else:
            raise UsageError(f"{p}: no such image or directory")
    seen: set[Path] = set()
    return [p for p in out if not (p.resolve() in seen or seen.add(p.resolve()))]


def split_by_source(sources: Sequence[Path], val_fraction: float = 0.2, seed: int = 0) -> tuple[list[Path], list[Path]]:
    """Seeded split of the SOURCE images into (train, val); no source is in both, each side has one if n ≥ 2."""
    sources = list(sources)
    if len(sources) < 2:
        raise UsageError(f"need at least 2 source images to split into train and validation, got {len(sources)}")
    order = np.random.default_rng(seed).permutation(len(sources))
    n_val = min(len(sources) - 1, max(1, round(val_fraction * len(sources))))
    val = sorted((sources[i] for i in order[:n_val]), key=str)
    train = sorted((sources[i] for i in order[n_val:]), key=str)
    return train, val


def blur_sample(
    rgb: np.ndarray, length: float, angle: float, input_size: int, rng: np.random.Generator, l_max: float
) -> np.ndarray:
    """One input_size² training image: a random square crop (scale ≥ 1:1), resized down, then blurred by the kernel.

    The crop is taken with a margin of ⌈L_max/2⌉ px and cut back after blurring, so no border effect leaks in;
    crops are never upscaled unless the source is smaller than the padded input (then the whole image is used).
    """
    pad = math.ceil(l_max / 2.0)
    t = input_size + 2 * pad
    h, w = rgb.shape[:2]
    short = min(h, w)
    side = short if short <= t else int(round(t * math.exp(rng.uniform(0.0, math.log(short / t)))))
    y0, x0 = int(rng.integers(0, h - side + 1)), int(rng.integers(0, w - side + 1))
    crop = rgb[y0 : y0 + side, x0 : x0 + side]
    interp = cv2.INTER_AREA if side >= t else cv2.INTER_LINEAR
    img = cv2.resize(crop, (t, t), interpolation=interp)
    if rng.random() < 0.5:
        img = img[:, ::-1]
    if length > 1.0:
        img = cv2.filter2D(np.ascontiguousarray(img), -1, motion_kernel(length, angle), borderType=cv2.BORDER_REFLECT)
    return np.ascontiguousarray(img[pad : pad + input_size, pad : pad + input_size])


def sample_levels(n: int, rng: np.random.Generator, sharp_share: float = SHARP_SHARE) -> np.ndarray:
    """n corruption levels in [0, 100], stratified so that every level appears and ~sharp_share are exactly 0."""
    lo = -sharp_share / (1.0 - sharp_share)
    u = lo + (1.0 - lo) * (np.arange(n) + rng.random(n)) / n
    return 100.0 * np.clip(rng.permutation(u), 0.0, 1.0)


def make_batch(
    images: Sequence[np.ndarray],
    n: int,
    input_size: int,
    rng: np.random.Generator,
    l_max: float = DEFAULT_L_MAX,
    levels: np.ndarray | None = None,
    source_index: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """(n×S×S×3 uint8 images, n corruption % labels) drawn from ``images`` with random kernels, crops and flips."""
    levels = sample_levels(n, rng) if levels is None else np.asarray(levels, dtype=np.float64)
    src = rng.integers(0, len(images), n) if source_index is None else np.asarray(source_index)
    angles = rng.uniform(0.0, math.pi, n)
    lengths = kernel_length_for(levels, l_max)
    x = np.stack(
        [
            blur_sample(images[s], float(L), float(a), input_size, rng, l_max)
            for s, L, a in zip(src, lengths, angles, strict=True)
        ]
    )
    return x, levels.astype(np.float32)


def export_blur_dataset(
    images: Sequence[str | Path],
    out: str | Path,
    per_image: int = 20,
    input_size: int = 128,
    l_max: float = DEFAULT_L_MAX,
    seed: int = 0,
) -> Path:
    """Write a labelled data set to ``out`` (PNG samples + labels.csv: file, source, corruption %), for inspection."""
    sources = expand_images(images)
    rng = np.random.default_rng(seed)
    out = Path(out)
    rows = ["file,source,length_px,corruption_pct"]
    for i, src in enumerate(sources):
        x, y = make_batch([read_rgb(src)], per_image, input_size, rng, l_max, source_index=np.zeros(per_image, int))
        for j, (img, lab) in enumerate(zip(x, y, strict=True)):
            name = f"{i:04d}_{j:03d}.png"
            ok, buf = cv2.imencode(".png", cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
            with atomic_path(out / name) as tmp:
                tmp.write_bytes(buf.tobytes())
            rows.append(f"{name},{src},{kernel_length_for(float(lab), l_max):.3f},{lab:.3f}")
    with atomic_path(out / "labels.csv") as tmp:
        tmp.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return out / "labels.csv"


# -------------------------------------------------------------------------------------------------------- network


class BasicBlock(nn.Module):
    """ResNet-18/34 block: two 3×3 convolutions and an identity (or 1×1 projection) shortcut."""

    expansion = 1

    def __init__(self, cin: int, planes: int, stride: int) -> None:
        super().__init__()
        self.conv1 = nn.Conv2d(cin, planes, 3, stride, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(planes)
        self.conv2 = nn.Conv2d(planes, planes, 3, 1, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(planes)
        nn.init.zeros_(self.bn2.weight)
        self.down = _shortcut(cin, planes, stride)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """The block's output relu(F(x) + shortcut(x))."""
        y = torch.relu(self.bn1(self.conv1(x)))
        return torch.relu(self.bn2(self.conv2(y)) + (x if self.down is None else self.down(x)))


class Bottleneck(nn.Module):
    """ResNet-50 block: 1×1 reduce, 3×3, 1×1 expand (×4), with a shortcut."""

    expansion = 4

    def __init__(self, cin: int, planes: int, stride: int) -> None:
        super().__init__()
        cout = planes * self.expansion
        self.conv1 = nn.Conv2d(cin, planes, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(planes)
        self.conv2 = nn.Conv2d(planes, planes, 3, stride, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(planes)
        self.conv3 = nn.Conv2d(planes, cout, 1, bias=False)
        self.bn3 = nn.BatchNorm2d(cout)
        nn.init.zeros_(self.bn3.weight)
        self.down = _shortcut(cin, cout, stride)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """The block's output relu(F(x) + shortcut(x))."""
        y = torch.relu(self.bn1(self.conv1(x)))
        y = torch.relu(self.bn2(self.conv2(y)))
        return torch.relu(self.bn3(self.conv3(y)) + (x if self.down is None else self.down(x)))


def _shortcut(cin: int, cout: int, stride: int) -> nn.Module | None:
    """A 1×1 projection when the shape changes, else None (identity)."""
    if stride == 1 and cin == cout:
        return None
    return nn.Sequential(nn.Conv2d(cin, cout, 1, stride, bias=False), nn.BatchNorm2d(cout))


class BlurResNet(nn.Module):
    """ResNet-18/34/50 (He et al. 2016) with channel widths × ``width`` and a sigmoid·100 regression head."""

    def __init__(self, arch: str = "resnet18", width: float = 0.25) -> None:
        super().__init__()
        if arch not in ARCHS:
            raise UsageError(f"unknown blur architecture {arch!r} (choose {', '.join(ARCHS)})")
        if not 0.0 < width <= 4.0:
            raise UsageError(f"blur network width must be in (0, 4], got {width}")
        kind, layers = ARCHS[arch]
        block = BasicBlock if kind == "basic" else Bottleneck
        chans = [max(4, round(c * width)) for c in (64, 128, 256, 512)]
        self.stem = nn.Sequential(
            nn.Conv2d(3, chans[0], 7, 2, 3, bias=False),
            nn.BatchNorm2d(chans[0]),
            nn.ReLU(inplace=True),
            nn.MaxPool2d(3, 2, 1),
        )
        stages: list[nn.Module] = []
        cin = chans[0]
        for i, (planes, n) in enumerate(zip(chans, layers, strict=True)):
            blocks = []
            for j in range(n):
                blocks.append(block(cin, planes, 2 if (i > 0 and j == 0) else 1))
                cin = planes * block.expansion
            stages.append(nn.Sequential(*blocks))
        self.stages = nn.Sequential(*stages)
        self.head = nn.Linear(cin, 1)
        for m in self.modules():
            if isinstance(m, nn.Conv2d):
                nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Corruption % in [0, 100] for a batch of normalised N×3×S×S images."""
        f = self.stages(self.stem(x)).mean(dim=(2, 3))
        return 100.0 * torch.sigmoid(self.head(f).squeeze(1))


def to_tensor(batch: np.ndarray) -> torch.Tensor:
    """N×H×W×3 uint8 RGB → normalised N×3×H×W float32 (ImageNet mean/std)."""
    x = (batch.astype(np.float32) - _MEAN) / _STD
    return torch.from_numpy(np.ascontiguousarray(x.transpose(0, 3, 1, 2)))


# ------------------------------------------------------------------------------------------------ model / loading


class BlurRegressor:
    """A trained blur network as ξ uses it: RGB image of any size → sharpness % (100 − predicted corruption %).

    The image is resized (area interpolation) so that its SHORT side equals the input size S, which is the scale at
    which the label is defined; up to three S×S crops (start, centre, end of the long side) are averaged.
    """

    def __init__(self, net: BlurResNet, meta: dict[str, Any], path: Path | None = None) -> None:
        self.net = net.eval()
        self.meta = meta
        self.path = path
        self.input_size = int(meta["input_size"])
        self.l_max = float(meta["l_max"])

    def crops(self, rgb: np.ndarray) -> np.ndarray:
        """The k×S×S×3 crops that are scored for one image (k = 1 for a square image, else 3)."""
        if rgb.ndim != 3 or rgb.shape[2] != 3:
            raise ValueError(f"expected an H×W×3 RGB image, got shape {rgb.shape}")
        s = self.input_size
        h, w = rgb.shape[:2]
        scale = s / min(h, w)
        nh, nw = max(s, round(h * scale)), max(s, round(w * scale))
        img = cv2.resize(
            np.ascontiguousarray(rgb), (nw, nh), interpolation=cv2.INTER_AREA if scale < 1 else cv2.INTER_LINEAR
        )
        if nh == nw:
            return img[None, :s, :s]
        long = max(nh, nw)
        starts = sorted({0, (long - s) // 2, long - s})
        if nh > nw:
            return np.stack([img[o : o + s, :s] for o in starts])
        return np.stack([img[:s, o : o + s] for o in starts])

    @torch.no_grad()
    def corruption(self, batch: np.ndarray) -> np.ndarray:
        """Predicted corruption % of N×S×S×3 uint8 images already at the input size."""
        return self.net(to_tensor(batch)).double().numpy()

    def __call__(self, rgb: np.ndarray) -> float:
        """Sharpness % of one H×W×3 uint8 RGB image: 100 − mean predicted corruption % of its crops."""
        return float(100.0 - self.corruption(self.crops(rgb)).mean())


def _meta_error(path: Path, what: str) -> DataError:
    return DataError(f"{path}: {what}")


def load_checkpoint(path: str | Path) -> dict[str, Any]:
    """The checkpoint dict of a blur-network file (weights_only); DataError naming the file if it is not one."""
    path = Path(path)
    if not path.is_file():
        raise DataError(f"{path}: blur model not found")
    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for a bad file: all mean "not a checkpoint"
        first = str(exc).strip().splitlines()[0][:120] if str(exc).strip() else type(exc).__name__
        raise DataError(f"{path}: not a readable torch checkpoint ({first})") from None
    from amco_cli.perception.segnet import is_exactly  # an entry of the very type expected (a tensor never compares)

    if not isinstance(ckpt, dict) or not is_exactly(ckpt.get("format"), FORMAT_NAME):
        raise _meta_error(path, f"not a blur-network checkpoint (no format '{FORMAT_NAME}')")
    if not is_exactly(ckpt.get("version"), FORMAT_VERSION):
        raise _meta_error(
            path, f"blur checkpoint version {_short(ckpt.get('version'))} unsupported (expected {FORMAT_VERSION})"
        )
    meta = ckpt.get("meta")
    if not isinstance(meta, dict) or not isinstance(ckpt.get("model"), dict):
        raise _meta_error(path, "blur checkpoint lacks its 'meta' or 'model' entry")
    for key, typ in (("arch", str), ("width", float), ("input_size", int), ("l_max", float)):
        value = meta.get(key)
        if isinstance(value, bool) or not isinstance(value, typ | int if typ is float else typ):
            raise _meta_error(path, f"blur checkpoint metadata '{key}' missing or not {typ.__name__}")
        if typ is float and not math.isfinite(value):  # inf passed the range check below (inf > 1)
            raise _meta_error(path, f"blur checkpoint metadata '{key}' is {value} (expected a finite number)")
    if meta["arch"] not in ARCHS:
        raise _meta_error(path, f"unknown blur architecture {_short(meta['arch'])} (expected {', '.join(ARCHS)})")
    if not (0.0 < float(meta["width"]) <= 4.0 and 16 <= int(meta["input_size"]) <= 1024 and float(meta["l_max"]) > 1):
        raise _meta_error(path, "blur checkpoint metadata out of range (width, input_size or l_max)")
    return ckpt


def _build(path: Path, ckpt: dict[str, Any]) -> BlurResNet:
    """The network of a checkpoint with its weights loaded; a shape or key mismatch is a DataError."""
    meta = ckpt["meta"]
    net = BlurResNet(meta["arch"], float(meta["width"]))
    try:
        net.load_state_dict(ckpt["model"], strict=True)
    except (RuntimeError, KeyError, TypeError, ValueError, AttributeError) as exc:
        msg = " ".join(str(exc).split())[:160]
        raise DataError(f"{path}: weights do not match {meta['arch']} width {meta['width']} ({msg})") from None
    from amco_cli.perception.segnet import check_finite_weights

    check_finite_weights(ckpt["model"], path, "blur network")
    return net


def load_blur_model(path: str | Path) -> BlurRegressor:
    """A :class:`BlurRegressor` from a checkpoint written by :func:`train_blur` (eval mode, CPU)."""
    path = Path(path)
    ckpt = load_checkpoint(path)
    return BlurRegressor(_build(path, ckpt), dict(ckpt["meta"]), path)


# ------------------------------------------------------------------------------------------------------- training


@dataclass
class EpochStats:
    """What one finished epoch reports to ``progress``: losses, validation metrics and timings."""

    epoch: int
    epochs: int
    lr: float
    train_loss: float
    train_mae: float
    val_mae: float
    val_spearman: float
    seconds: float
    best: bool


@dataclass
class TrainReport:
    """Outcome of :func:`train_blur`: final and best validation metrics, epochs run and their timings."""

    arch: str
    width: float
    input_size: int
    l_max: float
    epochs: int
    start_epoch: int
    best_epoch: int
    val_mae: float
    val_spearman: float
    best_val_mae: float
    best_val_spearman: float
    train_seconds: float
    epoch_seconds: list[float]
    n_params: int
    train_sources: list[str]
    val_sources: list[str]
    last_path: str
    best_path: str
    history: list[dict[str, float]] = field(default_factory=list)


@dataclass(frozen=True)
class EvalReport:
    """Blur regression quality on a set of images: MAE (percentage points) and Spearman ρ, true vs predicted."""

    n: int
    mae: float
    spearman: float


def _metrics(pred: np.ndarray, true: np.ndarray) -> tuple[float, float]:
    """(MAE, Spearman ρ) of predicted vs true corruption %."""
    mae = float(np.mean(np.abs(pred - true)))
    rho = float(spearmanr(pred, true).statistic) if np.ptp(pred) > 0 and np.ptp(true) > 0 else 0.0
    return mae, rho


def validation_set(
    images: Sequence[np.ndarray], per_image: int, input_size: int, l_max: float, seed: int
) -> tuple[np.ndarray, np.ndarray]:
    """A fixed validation batch: per source, ``per_image`` samples at evenly spaced levels 0…100 %."""
    rng = np.random.default_rng([seed, 7919])
    levels = np.tile(np.linspace(0.0, 100.0, per_image), len(images))
    src = np.repeat(np.arange(len(images)), per_image)
    return make_batch(images, len(levels), input_size, rng, l_max, levels=levels, source_index=src)


def _predict(net: nn.Module, x: np.ndarray, batch_size: int = 64) -> np.ndarray:
    """Corruption % of many input-size images, in eval mode without gradients."""
    net.eval()
    with torch.no_grad():
        return np.concatenate(
            [net(to_tensor(x[i : i + batch_size])).double().numpy() for i in range(0, len(x), batch_size)]
        )


def evaluate_blur(
    model: BlurRegressor, images: Sequence[str | Path], per_image: int = 21, seed: int = 12345
) -> EvalReport:
    """MAE and Spearman ρ of ``model`` on blurred crops of ``images`` (levels 0…100 % evenly, at its input size)."""
    arrays = [read_rgb(p) for p in expand_images(images)]
    x, y = validation_set(arrays, per_image, model.input_size, model.l_max, seed)
    mae, rho = _metrics(_predict(model.net, x), y.astype(np.float64))
    return EvalReport(len(y), mae, rho)


def _save(path: Path, obj: dict[str, Any]) -> None:
    """torch.save through a temporary file, so a crash never leaves a half-written checkpoint."""
    with atomic_path(path) as tmp:
        torch.save(obj, tmp)


def _lr_at(epoch: int, epochs: int, base: float) -> float:
    """Cosine learning rate of an epoch (0-based), a pure function so that resuming reproduces it."""
    return base * 0.5 * (1.0 + math.cos(math.pi * epoch / max(1, epochs)))


def _check_blur_settings(
    out: Path, resume: bool, force: bool, epochs: int, batch_size: int, samples_per_epoch: int, input_size: int
) -> None:
    """Refuse an existing model (unless resumed or forced) and impossible settings before any image is read."""
    if not resume and not force:  # a trained model is never replaced unasked
        refuse_existing([out / "last.pt", out / "best.pt"], "--resume continues from last.pt, --force replaces them")
    if epochs < 1 or batch_size < 1 or samples_per_epoch < 1:
        raise UsageError(
            f"epochs, batch_size and samples_per_epoch must be ≥ 1 (got {epochs}, {batch_size}, {samples_per_epoch})"
        )
    if not 16 <= input_size <= 1024:  # what a blur checkpoint's loader accepts (issue 45: a huge one was OpenCV's
        raise UsageError(f"--input-size {input_size}: expected 16 to 1024 px")  # "Insufficient memory" traceback)


@dataclass(frozen=True)
class _BlurSchedule:
    """The settings every epoch of one blur training run draws its samples and steps with."""

    epochs: int
    seed: int
    lr: float
    samples_per_epoch: int
    batch_size: int
    input_size: int
    l_max: float


@dataclass
class _BlurState:
    """Where a blur training run stands: the first epoch still to run, the history and the best epoch so far."""

    start: int = 0
    history: list[dict[str, float]] = field(default_factory=list)
    best_mae: float = math.inf
    best_rho: float = 0.0
    best_epoch: int = 0


def _blur_model(
    arch: str, width: float, seed: int, meta: dict[str, Any], resume: bool, last_path: Path, lr: float,
    weight_decay: float,
) -> tuple[BlurResNet, torch.optim.AdamW, _BlurState]:
    """The seeded network and optimiser of a new run, or those of ``last_path`` with its progress when resuming
    (UsageError when the run it holds was trained with other settings)."""
    torch.manual_seed(seed)
    net = BlurResNet(arch, width)
    opt = torch.optim.AdamW(net.parameters(), lr=lr, weight_decay=weight_decay)
    if not resume:
        return net, opt, _BlurState()
    ckpt = load_checkpoint(last_path)
    old = ckpt["meta"]
    for key in ("arch", "width", "input_size", "l_max", "seed", "train_sources", "val_sources", "batch_size"):
        if old.get(key) != meta[key]:
            raise UsageError(f"{last_path}: cannot resume, '{key}' differs ({old.get(key)!r} vs {meta[key]!r})")
    net = _build(last_path, ckpt)
    opt = torch.optim.AdamW(net.parameters(), lr=lr, weight_decay=weight_decay)
    if "optimizer" not in ckpt:
        raise DataError(f"{last_path}: no optimizer state to resume from")
    try:
        opt.load_state_dict(ckpt["optimizer"])
    except (ValueError, KeyError, TypeError) as exc:
        raise DataError(f"{last_path}: optimizer state does not match the network ({exc})") from None
    return net, opt, _resume_state(old, last_path, int(meta["epochs"]))


def _resume_state(old: dict[str, Any], last_path: Path, epochs: int) -> _BlurState:
    """Where the checkpoint's run stands, each field checked (issue 45: a missing ``epoch`` was a KeyError, and one
    claiming epoch 10¹² trained nothing and reported a best.pt that was never written)."""
    for key in ("epoch", "best_val_mae", "best_val_spearman", "best_epoch"):
        if key not in old:
            raise DataError(f"{last_path}: cannot resume: no '{key}' in its meta (not a checkpoint train-blur wrote)")
    done, best = old["epoch"], old["best_epoch"]
    if not all(isinstance(v, int) and not isinstance(v, bool) for v in (done, best)) or not 0 <= best <= done:
        raise DataError(f"{last_path}: cannot resume: epoch {short_repr(done)} and best_epoch {short_repr(best)} "
                        "are not epoch counts (0 ≤ best_epoch ≤ epoch)")
    if done >= epochs:
        raise UsageError(f"{last_path}: cannot resume: its run has already trained {short_repr(done)} epochs of "
                         f"--epochs {epochs} (give more --epochs to train on)")
    history = old.get("history", [])
    if not isinstance(history, list):
        raise DataError(f"{last_path}: cannot resume: its history is not a list")
    try:
        return _BlurState(done, list(history), float(old["best_val_mae"]), float(old["best_val_spearman"]), best)
    except (TypeError, ValueError):
        raise DataError(f"{last_path}: cannot resume: best_val_mae and best_val_spearman must be numbers") from None


def _blur_epoch(
    net: BlurResNet, opt: torch.optim.AdamW, train_imgs: list[np.ndarray], epoch: int, sch: _BlurSchedule
) -> tuple[float, float, float, int]:
    """(learning rate, summed loss, summed absolute error, samples) of one epoch on fresh samples seeded by
    (seed, epoch), so that a resumed run draws what the interrupted one would have."""
    rng = np.random.default_rng([sch.seed, epoch])
    torch.manual_seed(sch.seed * 100003 + epoch)
    cur_lr = _lr_at(epoch, sch.epochs, sch.lr)
    for g in opt.param_groups:
        g["lr"] = cur_lr
    net.train()
    tot_loss, tot_abs, seen = 0.0, 0.0, 0
    for b in range(0, sch.samples_per_epoch, sch.batch_size):
        n = min(sch.batch_size, sch.samples_per_epoch - b)
        x, y = make_batch(train_imgs, n, sch.input_size, rng, sch.l_max)
        target = torch.from_numpy(y)
        pred = net(to_tensor(x))
        loss = nn.functional.smooth_l1_loss(pred / 100.0, target / 100.0, beta=0.05)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        tot_loss += float(loss.detach()) * n
        tot_abs += float((pred.detach() - target).abs().sum())
        seen += n
    return cur_lr, tot_loss, tot_abs, seen


def _save_blur_epoch(
    net: BlurResNet, opt: torch.optim.AdamW, meta_now: dict[str, Any], is_best: bool, last_path: Path, best_path: Path
) -> None:
    """Write last.pt (with the optimiser, to resume from) and, for a new best epoch, best.pt."""
    weights = {k: v.detach().clone() for k, v in net.state_dict().items()}
    if is_best:
        _save(best_path, {"format": FORMAT_NAME, "version": FORMAT_VERSION, "meta": meta_now, "model": weights})
    _save(
        last_path,
        {
            "format": FORMAT_NAME,
            "version": FORMAT_VERSION,
            "meta": meta_now,
            "model": weights,
            "optimizer": opt.state_dict(),
        },
    )


def _blur_report(
    meta: dict[str, Any], state: _BlurState, val_mae: float, val_rho: float, epoch_seconds: list[float],
    n_params: int, last_path: Path, best_path: Path,
) -> TrainReport:
    """The run's report: its settings, the last and the best epoch's metrics, and the time each epoch took."""
    history = state.history
    return TrainReport(
        arch=meta["arch"],
        width=meta["width"],
        input_size=meta["input_size"],
        l_max=meta["l_max"],
        epochs=int(history[-1]["epoch"]) if history else 0,
        start_epoch=state.start,
        best_epoch=state.best_epoch,
        val_mae=float(val_mae),
        val_spearman=float(val_rho),
        best_val_mae=float(state.best_mae),
        best_val_spearman=float(state.best_rho),
        train_seconds=float(sum(epoch_seconds)),
        epoch_seconds=[float(s) for s in epoch_seconds],
        n_params=n_params,
        train_sources=meta["train_sources"],
        val_sources=meta["val_sources"],
        last_path=str(last_path),
        best_path=str(best_path),
        history=history,
    )


def train_blur(
    images: list[Path],
    out: Path,
    arch: str = "resnet18",
    epochs: int = 10,
    resume: bool = False,
    seed: int = 0,
    input_size: int = 128,
    width: float = 0.25,
    batch_size: int = 32,
    progress: Callable[[EpochStats], None] | None = None,
    *,
    samples_per_epoch: int = 2048,
    val_fraction: float = 0.2,
    val_per_image: int = 21,
    l_max: float = DEFAULT_L_MAX,
    lr: float = 2e-3,
    weight_decay: float = 1e-4,
    force: bool = False,
) -> TrainReport:
    """Train the blur regressor on blurred crops of ``images`` (files or folders); write out/last.pt and out/best.pt.

    Sources are split into train/validation by image; every epoch draws ``samples_per_epoch`` fresh samples from
    a generator seeded by (seed, epoch), so a resumed run (``resume=True``, from out/last.pt with its optimizer
    state) continues exactly where the interrupted one stopped. best.pt is the epoch with the lowest val MAE.
    """
    out = Path(out)
    _check_blur_settings(out, resume, force, epochs, batch_size, samples_per_epoch, input_size)
    sources = expand_images(images)
    train_src, val_src = split_by_source(sources, val_fraction, seed)
    last_path, best_path = out / "last.pt", out / "best.pt"
    meta: dict[str, Any] = {
        "arch": arch,
        "width": float(width),
        "input_size": int(input_size),
        "l_max": float(l_max),
        "label": LABEL_DEFINITION,
        "inference": "resize short side to input_size (INTER_AREA), mean over up to 3 crops along the long side",
        "sharp_share": SHARP_SHARE,
        "seed": int(seed),
        "epochs": int(epochs),
        "batch_size": int(batch_size),
        "samples_per_epoch": int(samples_per_epoch),
        "lr": float(lr),
        "train_sources": [str(p) for p in train_src],
        "val_sources": [str(p) for p in val_src],
    }
    net, opt, state = _blur_model(arch, width, seed, meta, resume, last_path, lr, weight_decay)
    sch = _BlurSchedule(epochs, seed, lr, samples_per_epoch, batch_size, input_size, l_max)
    train_imgs = [read_rgb(p) for p in train_src]
    val_x, val_y = validation_set([read_rgb(p) for p in val_src], val_per_image, input_size, l_max, seed)
    val_true = val_y.astype(np.float64)
    n_params = sum(p.numel() for p in net.parameters())
    history = state.history
    epoch_seconds = [h["seconds"] for h in history]
    val_mae, val_rho = (history[-1]["val_mae"], history[-1]["val_spearman"]) if history else (math.nan, math.nan)
    for epoch in range(state.start, epochs):
        t0 = time.perf_counter()
        cur_lr, tot_loss, tot_abs, seen = _blur_epoch(net, opt, train_imgs, epoch, sch)
        val_mae, val_rho = _metrics(_predict(net, val_x), val_true)
        is_best = val_mae < state.best_mae
        if is_best:
            state.best_mae, state.best_rho, state.best_epoch = val_mae, val_rho, epoch + 1
        secs = time.perf_counter() - t0
        stats = EpochStats(epoch + 1, epochs, cur_lr, tot_loss / seen, tot_abs / seen, val_mae, val_rho, secs, is_best)
        history.append({k: v for k, v in asdict(stats).items() if k not in ("epochs", "best")})
        epoch_seconds.append(secs)
        meta_now = {**meta, "epoch": epoch + 1, "val_mae": val_mae, "val_spearman": val_rho,
                    "best_epoch": state.best_epoch, "best_val_mae": state.best_mae,
                    "best_val_spearman": state.best_rho, "n_params": int(n_params), "history": history}
        _save_blur_epoch(net, opt, meta_now, is_best, last_path, best_path)
        if progress is not None:
            progress(stats)
    return _blur_report(meta, state, val_mae, val_rho, epoch_seconds, int(n_params), last_path, best_path)
