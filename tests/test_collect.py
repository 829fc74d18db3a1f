"""Data collection in the simulator: labelled logs that fit-ellipses reads, windows that separate
terrains and gaits on a seed not seen in training, and (RGB, label) pairs for costmaps."""

from __future__ import annotations

import csv

import pytest

from amco_cli import Gait, load_backend
from amco_cli.app.collect import collect_proprio
from amco_cli.core.config import load_config
from amco_cli.perception.features import read_log
from amco_cli.perception.separation import separation

from .conftest import run_amco

#: one pytest-xdist worker runs this module: its module fixtures are built once
pytestmark = pytest.mark.xdist_group("collect")

MATERIALS = ["concrete", "sand", "rocks", "grass"]


@pytest.fixture(scope="module")
def logs(tmp_path_factory):
    root = tmp_path_factory.mktemp("logs")
    cfg = load_config(overrides=["backend.pybullet.camera_hz=0"])
    sim = load_backend("pybullet", cfg)
    try:
        for seed in (0, 1):
            for m in MATERIALS:
                for g in (Gait.TROT, Gait.CRAWL, Gait.AMBLE):
                    collect_proprio(sim, m, g, 8.0, root / f"seed{seed}", seed, columns=cfg.perception.features.signals)
    finally:
        sim.close()
    return root, cfg


def test_logs_are_labelled_and_readable(logs):
    root, cfg = logs
    log = read_log(root / "seed0" / "sand_crawl_s0.csv", cfg.perception.features.signals, labelled=True)
    assert 395 <= len(log.t) <= 405  # 8 s at 50 Hz
    assert set(log.gait) == {"crawl"} and set(log.terrain) == {1}


def test_windows_separate_terrains_and_gaits_on_another_seed(logs):
    root, cfg = logs
    f = cfg.perception.features
    res = separation([root / "seed0"], [root / "seed1"], f.signals, f.stats, f.window_s, f.hop_s)
    assert res.terrain_accuracy > 0.6, res  # chance: 0.25
    assert res.gait_accuracy > 0.8, res  # chance: 0.33


def test_fit_ellipses_on_simulator_logs(logs, tmp_path):
    root, _ = logs
    out = tmp_path / "e.yaml"
    proc = run_amco("fit-ellipses", "--data", str(root / "seed0"), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert out.is_file() and out.with_suffix(".png").is_file()


def test_collect_cli_errors_are_one_line(tmp_path):
    proc = run_amco("collect", "--terrain", "lava", "--gait", "trot", "--seconds", "1", "--out", str(tmp_path))
    assert proc.returncode == 2 and "unknown terrain 'lava'" in proc.stderr and "Traceback" not in proc.stderr
    proc = run_amco("collect", "--terrain", "sand", "--gait", "gallop", "--seconds", "1", "--out", str(tmp_path))
    assert proc.returncode == 2 and "unknown gait 'gallop'" in proc.stderr


def test_collect_images_then_costmaps(tmp_path):
    out = tmp_path / "imgs"
    proc = run_amco("collect-images", "--scenario", "two_patch", "--seconds", "2", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    walk = out / "two_patch"
    rgb = sorted((walk / "rgb").glob("*.png"))
    assert len(rgb) == len(list((walk / "labels").glob("*.png"))) >= 19  # 10 Hz
    rows = list(csv.DictReader((walk / "proprio.csv").open()))
    assert rows and {"t", "terrain", "gait", "battery_current"} <= set(rows[0])
    proc = run_amco(
        "costmaps",
        "--images",
        str(walk / "rgb"),
        "--labels",
        str(walk / "labels"),
        "--proprio",
        str(walk / "proprio.csv"),
        "--out",
        str(tmp_path / "cm"),
        "--no-panels",
    )
    assert proc.returncode == 0, proc.stderr
    assert (out / "config.yaml").is_file()
