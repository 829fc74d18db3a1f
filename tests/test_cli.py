"""The real ``amco`` command in a subprocess: outputs, exit codes and one-line errors."""

from __future__ import annotations

import csv
import shutil

import cv2
import numpy as np
import pytest
import yaml

from amco_cli.core.config import load_config
from amco_cli.core.terrain import Label
from amco_cli.perception.proprio import EllipseModel

from .conftest import DEFAULT_ELLIPSES, SAMPLE_PROPRIO, SAMPLE_SCENES, run_amco, write_log

RGB = SAMPLE_SCENES / "rgb"
LABELS = SAMPLE_SCENES / "labels"
PROPRIO = SAMPLE_SCENES / "proprio.csv"
FRAMES = sorted(p.name for p in RGB.glob("*.png"))


def one_line_error(proc, code: int, *needles: str) -> None:
    assert proc.returncode == code, proc.stderr + proc.stdout
    err = proc.stderr.strip()
    assert "Traceback" not in err
    last = err.splitlines()[-1]
    assert last.startswith("amco: error:"), err
    for needle in needles:
        assert needle in err, err


def test_costmaps_on_the_sample_data_with_proprio(tmp_path):
    out = tmp_path / "run"
    proc = run_amco(
        "costmaps", "--images", str(RGB), "--labels", str(LABELS), "--proprio", str(PROPRIO), "--out", str(out)
    )
    assert proc.returncode == 0, proc.stderr
    frames = sorted(p.stem for p in RGB.glob("*.png"))
    for stem in frames:
        maps = np.load(out / "maps" / f"{stem}.npy")
        assert maps.shape == (4, 6, 8) and np.isfinite(maps).all()
        assert (out / "panels" / f"{stem}.png").stat().st_size > 1000
    rows = list(csv.DictReader((out / "summary.csv").open()))
    assert [r["image"] for r in rows] == [f"{s}.png" for s in frames]
    assert all(r["status"] == "ok" for r in rows)
    assert all(0.0 <= float(r["xi"]) <= 1.0 for r in rows)
    # the walk reaches sand (granular) and the gait follows the terrain ahead (eq. 2)
    assert rows[0]["terrain_ahead"] == "stable" and rows[-1]["terrain_ahead"] == "granular"
    model = EllipseModel.load(DEFAULT_ELLIPSES)
    assert {r["gait"] for r in rows} == {model.best_gait(Label.STABLE).value, model.best_gait(Label.GRANULAR).value}
    # the walk's feel on the sand differs from the typical (eq. 3): one class's history, so one sign, on the cells that
    # hold sand (each cell by its share of granular pixels). The trot's windows on this walk's dry and wet sand read
    # below the dry sand's typical since the torque is averaged (-10.5 at most; above it on the sampled torque,
    # docs/method.md "The crawl's steady states")
    last = np.load(out / "maps" / f"{frames[-1]}.npy")
    held = last[1][last[1] != 0]
    assert held.size >= last[1].size // 4 and (np.all(held < 0) or np.all(held > 0))
    assert load_config(out / "config.yaml") == load_config()
    meta = yaml.safe_load((out / "run.yaml").read_text())
    assert meta["notes"] == [] and meta["cost_scales"]["derived_from_ellipses"] is True
    assert not list(tmp_path.glob(".*partial*"))


def test_costmaps_without_proprio_says_what_history_and_proprio_are(tmp_path):
    out = tmp_path / "run"
    proc = run_amco(
        "costmaps",
        "--images",
        str(RGB),
        "--labels",
        str(LABELS),
        "--out",
        str(out),
        "--no-panels",
        "--set",
        "perception.grid_n=20",
    )
    assert proc.returncode == 0, proc.stderr
    maps = np.load(out / "maps" / FRAMES[0].replace(".png", ".npy"))
    assert maps.shape == (4, 12, 16)
    assert not maps[1].any() and not maps[2].any()
    assert "C_h ≡ 0" in yaml.safe_load((out / "run.yaml").read_text())["notes"][0]
    assert not (out / "panels").exists()


def test_run_directory_is_never_overwritten(tmp_path):
    out = tmp_path / "run"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    proc = run_amco("costmaps", "--images", str(RGB), "--labels", str(LABELS), "--out", str(out))
    one_line_error(proc, 2, "already exists and is not empty")
    assert (out / "keep.txt").read_text() == "mine"


def test_default_run_directory_layout(tmp_path):
    proc = run_amco(
        "costmaps",
        "--images",
        str(RGB),
        "--labels",
        str(LABELS),
        "--no-panels",
        "--set",
        f"run.root={tmp_path}",
        "--set",
        "run.name=demo",
    )
    assert proc.returncode == 0, proc.stderr
    (run,) = (tmp_path / "costmaps").iterdir()
    assert run.name.endswith("_demo") and (run / "summary.csv").is_file()


def _copy_scenes(tmp_path, n=3):
    rgb, lab = tmp_path / "rgb", tmp_path / "labels"
    rgb.mkdir()
    lab.mkdir()
    for p in sorted(RGB.glob("*.png"))[:n]:
        shutil.copy(p, rgb / p.name)
        shutil.copy(LABELS / p.name, lab / p.name)
    shutil.copy(RGB / "timestamps.csv", rgb / "timestamps.csv")
    return rgb, lab


def test_corrupt_image_fails_with_one_line_and_no_output(tmp_path):
    rgb, lab = _copy_scenes(tmp_path)
    data = (rgb / FRAMES[1]).read_bytes()
    (rgb / FRAMES[1]).write_bytes(data[: len(data) // 3])  # truncated
    out = tmp_path / "out"
    proc = run_amco("costmaps", "--images", str(rgb), "--labels", str(lab), "--out", str(out))
    one_line_error(proc, 1, FRAMES[1], "cannot decode image")
    assert not out.exists()
    assert not list(tmp_path.glob(".out*"))


def test_skip_bad_records_the_frame_and_goes_on(tmp_path):
    rgb, lab = _copy_scenes(tmp_path)
    (rgb / FRAMES[1]).write_bytes(b"not a png")
    out = tmp_path / "out"
    proc = run_amco("costmaps", "--images", str(rgb), "--labels", str(lab), "--out", str(out), "--skip-bad")
    assert proc.returncode == 0, proc.stderr
    rows = list(csv.DictReader((out / "summary.csv").open()))
    assert [r["status"][:5] for r in rows] == ["ok", "error", "ok"]
    stems = [f.removesuffix(".png") for f in FRAMES]
    assert (out / "maps" / f"{stems[2]}.npy").exists() and not (out / "maps" / f"{stems[1]}.npy").exists()


@pytest.mark.parametrize(
    "damage, needle",
    [
        (lambda lab: cv2.imwrite(str(lab / FRAMES[0]), np.zeros((100, 100), np.uint8)), "label image is 100×100"),
        (lambda lab: cv2.imwrite(str(lab / FRAMES[0]), np.full((240, 320), 42, np.uint8)), "unknown label ids [42]"),
        (lambda lab: (lab / FRAMES[0]).unlink(), f"no label image named {FRAMES[0][:-4]}"),
    ],
)
def test_bad_labels_fail_clearly(tmp_path, damage, needle):
    rgb, lab = _copy_scenes(tmp_path)
    damage(lab)
    proc = run_amco("costmaps", "--images", str(rgb), "--labels", str(lab), "--out", str(tmp_path / "o"))
    one_line_error(proc, 1, needle)
    assert not (tmp_path / "o").exists()


def test_rugd_colour_labels_are_mapped(tmp_path):
    from amco_cli.core.terrain import RUGD_CLASSES

    rgb, _ = _copy_scenes(tmp_path, n=1)
    lab = tmp_path / "rugd"
    lab.mkdir()
    img = np.zeros((240, 320, 3), np.uint8)
    colors = {name: c for name, c, _ in RUGD_CLASSES}
    img[:120] = colors["sky"]
    img[120:, :160] = colors["concrete"]
    img[120:, 160:] = colors["rock"]
    cv2.imwrite(str(lab / FRAMES[0]), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
    out = tmp_path / "o"
    proc = run_amco("costmaps", "--images", str(rgb), "--labels", str(lab), "--out", str(out), "--no-panels")
    assert proc.returncode == 0, proc.stderr
    c_g = np.load(out / "maps" / FRAMES[0].replace(".png", ".npy"))[0]
    assert c_g[-1, -1] > c_g[-1, 0]  # rocks cost more than concrete
    img[0, 0] = (1, 2, 3)
    cv2.imwrite(str(lab / FRAMES[0]), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
    proc = run_amco("costmaps", "--images", str(rgb), "--labels", str(lab), "--out", str(tmp_path / "o2"))
    one_line_error(proc, 1, "colours that are not RUGD classes")


def test_bad_ellipses_and_logs_fail_clearly(tmp_path):
    rgb, lab = _copy_scenes(tmp_path)
    data = yaml.safe_load(DEFAULT_ELLIPSES.read_text())
    data["ellipses"] = [e for e in data["ellipses"] if e["terrain"] != "granular"]
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(data))
    proc = run_amco("costmaps", "--images", str(rgb), "--labels", str(lab), "--ellipses", str(bad))
    one_line_error(proc, 1, "bad.yaml: no ellipse for terrain granular")
    log = tmp_path / "nan.csv"
    text = PROPRIO.read_text().splitlines()
    cols = text[3].split(",")
    cols[1] = "nan"  # joint_position.fl.hx, a signal the model uses
    text[3] = ",".join(cols)
    log.write_text("\n".join(text) + "\n")
    proc = run_amco(
        "costmaps", "--images", str(rgb), "--labels", str(lab), "--proprio", str(log), "--set", f"run.root={tmp_path}"
    )
    one_line_error(proc, 1, "nan.csv: row 4, column", "expected a finite number")


def test_usage_errors_exit_2(tmp_path):
    one_line_error(
        run_amco("costmaps", "--images", str(RGB), "--labels", str(LABELS), "--set", "perception.gama=1"),
        2,
        "unknown config key 'perception.gama'",
    )
    one_line_error(
        run_amco("costmaps", "--images", str(RGB), "--labels", str(LABELS), "--segmenter", "x.pt"), 2, "not both"
    )
    one_line_error(run_amco("costmaps", "--images", str(RGB), "--segmenter", "nope.pt"), 1, "nope.pt", "not found")
    one_line_error(run_amco("costmaps", "--images", str(tmp_path), "--labels", str(LABELS)), 2, "no images found")


def test_fit_ellipses_writes_model_figure_and_table(tmp_path):
    out = tmp_path / "e.yaml"
    proc = run_amco("fit-ellipses", "--data", str(SAMPLE_PROPRIO), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "Ellipse areas" in proc.stdout and "poor_foothold" in proc.stdout
    assert out.with_suffix(".png").stat().st_size > 5000
    from amco_cli.perception.proprio import EllipseModel

    fitted, shipped = EllipseModel.load(out), EllipseModel.load(DEFAULT_ELLIPSES)
    ref = fitted.hip_reference  # the hips' range trotting on concrete, for the vibration cost
    assert ref["signals"] == [f"joint_position.{leg}.hx" for leg in ("fl", "fr", "hl", "hr")]
    assert all(lo < hi for lo, hi in zip(ref["min"], ref["max"], strict=True))
    for key in shipped.ellipses:  # the shipped model is what this command makes of the sample logs
        assert fitted.area(*key) == pytest.approx(shipped.area(*key), rel=1e-6)


def test_fit_ellipses_bad_log(tmp_path):
    log = write_log(tmp_path / "x.csv", {"t": [0, 1, 2], "battery_current": [1, 2, 3]})
    proc = run_amco("fit-ellipses", "--data", str(log), "--out", str(tmp_path / "e.yaml"))
    one_line_error(proc, 1, "x.csv: missing column(s) joint_position.fl.hx")
    assert not (tmp_path / "e.yaml").exists()


def test_fit_ellipses_force_never_replaces_a_folder(tmp_path):
    """--out naming a folder: one line, and the folder and the figure beside it stay (issue 45: both were deleted)."""
    fe = tmp_path / "fe"
    (fe / "dir.yaml").mkdir(parents=True)
    (fe / "dir.png").write_bytes(b"the user's figure")
    proc = run_amco("fit-ellipses", "--data", str(SAMPLE_PROPRIO), "--out", str(fe / "dir.yaml"), "--force")
    one_line_error(proc, 2, "dir.yaml is a folder, not a file")
    assert (fe / "dir.yaml").is_dir() and (fe / "dir.png").read_bytes() == b"the user's figure"
    assert sorted(p.name for p in fe.iterdir()) == ["dir.png", "dir.yaml"]  # no stage left behind


def test_navigate_out_through_a_symlink_to_a_folder_writes_there(tmp_path):
    """--out a link to an empty folder: the run goes into that folder (issue 45: the whole episode ran, then "Not a
    directory" and the outputs were thrown away); a link loop is one line before any work."""
    (tmp_path / "real").mkdir()
    (tmp_path / "link").symlink_to(tmp_path / "real")
    proc = run_amco("navigate", "--scenario", "flat", "--time-limit", "1", "--out", str(tmp_path / "link"))
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "link").is_symlink() and (tmp_path / "real" / "metrics.json").is_file()
    (tmp_path / "a").symlink_to(tmp_path / "b")
    (tmp_path / "b").symlink_to(tmp_path / "a")
    one_line_error(run_amco("navigate", "--scenario", "flat", "--time-limit", "1", "--out", str(tmp_path / "a")),
                   2, "leads nowhere")


def test_backends_are_listed_and_loaded_through_entry_points():
    proc = run_amco("backends")
    assert proc.returncode == 0
    for name in ("pybullet", "spot", "replay"):
        assert name in proc.stdout
    assert "not implemented" not in proc.stdout
    from amco_cli import load_backend
    from amco_cli.core.errors import UsageError

    with pytest.raises(UsageError, match="unknown backend 'nope'"):
        load_backend("nope")
    for name in ("spot", "replay"):  # created without touching a robot or a file; both have a control period
        assert load_backend(name).period_s > 0


def test_train_blur_cli_tiny_run(tmp_path):
    out = tmp_path / "blur"
    proc = run_amco(
        "train-blur",
        "--images",
        str(RGB),
        "--out",
        str(out),
        "--arch",
        "resnet18",
        "--width",
        "0.25",
        "--epochs",
        "1",
        "--input-size",
        "32",
        "--samples-per-epoch",
        "64",
    )
    assert proc.returncode == 0, proc.stderr
    assert "Spearman" in proc.stdout and (out / "last.pt").is_file() and (out / "best.pt").is_file()
    proc = run_amco("train-blur", "--images", str(RGB), "--out", str(out), "--epochs", "1")
    assert proc.returncode == 2 and "Traceback" not in proc.stderr  # would overwrite last.pt without --resume
