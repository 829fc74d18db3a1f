"""The terrain segmenter: tiny seeded training, checkpoints and their metadata, loading errors, data layouts,
and the shipped default checkpoint on a sample frame."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from amco_cli.core.errors import DataError
from amco_cli.core.files import read_rgb, write_png
from amco_cli.core.terrain import LABEL_COLORS, RUGD_CLASSES
from amco_cli.perception.label_files import read_labels
from amco_cli.perception.segmentation import make_segmenter
from amco_cli.perception.segnet import (
    CLASS_NAMES,
    FORMAT,
    FORMAT_VERSION,
    SegmenterModel,
    SegMetrics,
    confusion,
    evaluate_segmenter,
    find_pairs,
    load_segmenter,
    split_pairs,
    train_segmenter,
)

from .conftest import ROOT, SAMPLE_SCENES

#: one pytest-xdist worker runs this module: its module fixtures are built once
pytestmark = pytest.mark.xdist_group("segnet")

torch.set_num_threads(1)
DEFAULT_SEG = ROOT / "models" / "seg" / "default.pt"
TINY_HW = (32, 48)


def synthetic_scene(k: int, h: int = 48, w: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """A picture of coloured rectangles (sky, two ground materials, an obstacle) and its label mask."""
    labels = np.full((h, w), 6, dtype=np.uint8)
    labels[h // 4 :, :] = 0
    labels[h // 2 :, (k * 7) % (w // 2) : (k * 7) % (w // 2) + w // 2] = 1
    labels[h // 5 : h // 2, w - 12 - k : w - 4 - k] = 4
    rgb = LABEL_COLORS[labels].copy()
    noise = np.random.default_rng(k).integers(-10, 11, size=rgb.shape)
    return np.clip(rgb.astype(int) + noise, 0, 255).astype(np.uint8), labels


def write_sim_layout(root: Path, n: int = 4) -> Path:
    """A simulator-layout folder (rgb/ + labels/ with AMCO ids) of ``n`` synthetic scenes."""
    for k in range(n):
        rgb, labels = synthetic_scene(k)
        write_png(root / "rgb" / f"{k:05d}.000.png", rgb)
        write_png(root / "labels" / f"{k:05d}.000.png", labels)
    return root


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory: pytest.TempPathFactory):
    """A tiny training run (4 images, 2 epochs of 2 steps) shared by the tests below."""
    root = tmp_path_factory.mktemp("seg")
    data = write_sim_layout(root / "walk")
    out = root / "model"
    report = train_segmenter([data], out, epochs=2, seed=3, input_hw=TINY_HW, batch_size=2, val_fraction=0.25)
    return data, out, report


def test_tiny_training_writes_last_and_best_with_metadata(tiny_run):
    data, out, report = tiny_run
    assert (out / "last.pt").is_file() and (out / "best.pt").is_file()
    assert not list(out.glob(".*.tmp*")), "no temporary files are left behind"
    assert report.train_files == 3 and report.val_files == 1 and report.epochs == 2
    assert 1 <= report.best_epoch <= 2 and 0.0 <= report.pixel_accuracy <= 1.0
    assert set(report.iou) == set(CLASS_NAMES) and len(report.history) == 2
    ckpt = torch.load(out / "last.pt", weights_only=True)
    assert ckpt["format"] == FORMAT and ckpt["version"] == FORMAT_VERSION
    assert ckpt["classes"] == list(CLASS_NAMES) and ckpt["input_hw"] == list(TINY_HW)
    assert ckpt["epoch"] == 2 and ckpt["arch"]["name"]
    assert set(ckpt["normalization"]) >= {"mean", "std", "scale"}
    assert set(ckpt["metrics"]) >= {"iou", "miou", "pixel_accuracy"}
    assert ckpt["train"]["seed"] == 3


def test_training_is_deterministic(tiny_run, tmp_path: Path):
    data, out, report = tiny_run
    again = train_segmenter([data], tmp_path, epochs=2, seed=3, input_hw=TINY_HW, batch_size=2, val_fraction=0.25)
    a = torch.load(out / "last.pt", weights_only=True)["state_dict"]
    b = torch.load(tmp_path / "last.pt", weights_only=True)["state_dict"]
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert again.history == report.history


def test_round_trip_predictions_are_identical_and_full_size(tiny_run):
    _, out, _ = tiny_run
    model = load_segmenter(out / "best.pt")
    again = make_segmenter(str(out / "best.pt"))
    assert isinstance(again, SegmenterModel)
    rgb = np.random.default_rng(0).integers(0, 256, size=(37, 53, 3), dtype=np.uint8)
    pred = model(rgb)
    assert pred.shape == (37, 53) and pred.dtype == np.uint8 and pred.max() < len(CLASS_NAMES)
    assert np.array_equal(pred, again(rgb)) and np.array_equal(pred, model(rgb))
    with pytest.raises(DataError):
        model(rgb[..., 0])


def test_load_errors_name_the_file(tiny_run, tmp_path: Path):
    _, out, _ = tiny_run
    missing = tmp_path / "nope.pt"
    with pytest.raises(DataError, match=r"nope.pt"):
        load_segmenter(missing)
    junk = tmp_path / "junk.pt"
    junk.write_text("not a checkpoint")
    with pytest.raises(DataError, match=r"junk.pt.*not a segmenter checkpoint"):
        load_segmenter(junk)
    other = tmp_path / "other.pt"
    torch.save({"weights": torch.zeros(3)}, other)
    with pytest.raises(DataError, match=r"other.pt.*not an AMCO segmenter"):
        load_segmenter(other)
    ckpt = torch.load(out / "best.pt", weights_only=True)
    wrong = tmp_path / "wrong_classes.pt"
    torch.save({**ckpt, "classes": [*CLASS_NAMES[:-1], "sky"]}, wrong)
    with pytest.raises(DataError, match=r"wrong_classes.pt.*classes"):
        load_segmenter(wrong)
    broken = tmp_path / "broken.pt"
    state = dict(ckpt["state_dict"])
    state.pop(next(iter(state)))
    torch.save({**ckpt, "state_dict": state}, broken)
    with pytest.raises(DataError, match=r"broken.pt.*do not match"):
        load_segmenter(broken)


def rugd_color_image(labels_rugd: np.ndarray) -> np.ndarray:
    """A RUGD colour-coded annotation of RUGD class indices."""
    colors = np.array([c[1] for c in RUGD_CLASSES], dtype=np.uint8)
    return colors[labels_rugd]


def test_rugd_colour_layouts_are_read(tmp_path: Path):
    idx = np.zeros((12, 16), dtype=np.uint8)
    idx[:4] = 7  # sky → background
    idx[4:8] = 3  # grass → high_resistance
    idx[8:, :8] = 10  # asphalt → stable
    idx[8:, 8:] = 14  # rock-bed → poor_foothold
    expected = np.select([idx == 7, idx == 3, idx == 10, idx == 14], [6, 3, 0, 2]).astype(np.uint8)
    rgb = np.full((12, 16, 3), 120, dtype=np.uint8)
    # images/ + annotations/
    write_png(tmp_path / "a" / "images" / "f1.png", rgb)
    write_png(tmp_path / "a" / "annotations" / "f1.png", rugd_color_image(idx))
    # the RUGD release: RUGD_frames-with-annotations/<seq>/ beside RUGD_annotations/<seq>/
    write_png(tmp_path / "rugd" / "RUGD_frames-with-annotations" / "creek" / "creek_1.png", rgb)
    write_png(tmp_path / "rugd" / "RUGD_annotations" / "creek" / "creek_1.png", rugd_color_image(idx))
    # an explicit IMAGES:LABELS pair
    write_png(tmp_path / "b" / "pics" / "g.png", rgb)
    write_png(tmp_path / "b" / "masks" / "g.png", rugd_color_image(idx))
    pairs = find_pairs([tmp_path / "a", tmp_path / "rugd", f"{tmp_path / 'b' / 'pics'}:{tmp_path / 'b' / 'masks'}"])
    assert [p.image.name for p in pairs] == ["f1.png", "creek_1.png", "g.png"]
    assert [p.label_format for p in pairs] == ["rugd-color", "rugd-color", "auto"]
    for p in pairs:
        assert np.array_equal(read_labels(p.labels, p.label_format), expected)


def test_split_is_by_file_seeded_and_disjoint(tmp_path: Path):
    pairs = find_pairs([write_sim_layout(tmp_path / "w", n=10)])
    train, val = split_pairs(pairs, 0.2, seed=1)
    assert len(train) == 8 and len(val) == 2 and not {p.image for p in train} & {p.image for p in val}
    assert split_pairs(pairs, 0.2, seed=1) == (train, val)


def test_metrics_of_a_confusion_matrix():
    truth = np.array([[0, 0, 1, 1]], dtype=np.uint8)
    pred = np.array([[0, 1, 1, 1]], dtype=np.uint8)
    m = SegMetrics.from_confusion(confusion(truth, pred))
    assert m.iou["stable"] == 0.5 and m.iou["granular"] == pytest.approx(2 / 3, abs=1e-4)
    assert m.iou["water"] is None and m.miou == pytest.approx((0.5 + 2 / 3) / 2, abs=1e-4)
    assert m.pixel_accuracy == 0.75


def test_shipped_default_segmenter_on_a_sample_frame():
    """The shipped default on the sample frame (scenario1, seed 0, t = 0).

    The training renders include scenario1 seed 0, so the same view with the same label mask is in the
    training set; its pixels differ (mean |ΔRGB| ≈ 23: the sample was rendered by an earlier texture version).
    The held-out numbers (other scenarios, seed 5) are in docs/segmenter.md.
    """
    assert DEFAULT_SEG.is_file() and DEFAULT_SEG.stat().st_size <= 5 * 1024 * 1024
    model = make_segmenter(str(DEFAULT_SEG))
    rgb = read_rgb(SAMPLE_SCENES / "rgb" / "00000.000.png")
    truth = read_labels(SAMPLE_SCENES / "labels" / "00000.000.png")
    pred = model(rgb)
    assert pred.shape == truth.shape and pred.dtype == np.uint8
    assert float((pred == truth).mean()) >= 0.8
    metrics = evaluate_segmenter(model, [SAMPLE_SCENES])
    assert metrics.pixel_accuracy >= 0.8
