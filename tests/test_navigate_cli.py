"""`amco navigate` as a user runs it: the run directory, Ctrl-C, and one-line errors."""

from __future__ import annotations

import csv
import json
import signal
import subprocess
import sys
import time

import pytest

from .conftest import ROOT, run_amco
from .test_cli import one_line_error


def test_navigate_writes_the_run_directory(tmp_path):
    out = tmp_path / "run"
    proc = run_amco("navigate", "--scenario", "two_patch", "--method", "amco", "--time-limit", "2", "--frames",
                    "--seed", "3", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    m = json.loads((out / "metrics.json").read_text())
    for key in ("success", "failure", "normalized_trajectory_length", "imu_energy_density", "vibration_cost",
                "duration_s"):
        assert key in m
    # --time-limit is a stop the user asked for: no failure of the robot (issue 43)
    assert m["outcome"] == "stopped" and m["stop_reason"] == "time_limit" and m["failure"] is None
    assert m["success"] is False and m["seed"] == 3 and m["method"] == "amco"
    assert "stopped: the time limit asked for (--time-limit) reached" in proc.stdout and "failed" not in proc.stdout
    assert m["oracle_segmenter"] is False
    rows = list(csv.DictReader((out / "trajectory.csv").open()))
    assert list(rows[0]) == ["t", "x", "y", "yaw", "v", "omega", "gait", "xi"]
    assert len(rows) == 101  # 2 s at 50 Hz, both ends
    assert float(rows[-1]["x"]) > float(rows[0]["x"])
    frames = list(csv.DictReader((out / "perception.csv").open()))
    assert 19 <= len(frames) <= 21 and all(0 <= float(f["xi"]) <= 1 for f in frames)
    assert len(list((out / "frames").glob("*.png"))) == len(frames)
    assert (out / "trajectory.png").stat().st_size > 10_000
    assert (out / "config.yaml").is_file()
    assert not list(tmp_path.glob(".*partial"))


def test_ctrl_c_stops_cleanly_and_still_writes_the_outputs(tmp_path):
    out = tmp_path / "run"
    proc = subprocess.Popen(
        [sys.executable, "-c", "from amco_cli.app.cli import main; main()", "navigate", "--scenario", "flat",
         "--method", "ganav", "--goal", "25,0", "--frames", "--out", str(out)],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    deadline = time.monotonic() + 180  # walking once the first cost-map panel is in the run's stage
    while time.monotonic() < deadline and not any(tmp_path.glob(".run.*.partial/frames/frame_*.png")):
        time.sleep(0.2)
    time.sleep(1.0)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr and "interrupted" in stderr
    m = json.loads((out / "metrics.json").read_text())
    assert m["failure"] == "interrupted" and m["duration_s"] > 0
    assert (out / "trajectory.png").is_file()


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--goal", "ten,0"], "--goal 'ten,0': expected X,Y"),
        (["--method", "nope"], "unknown method 'nope'"),
        (["--record", "x.bag"], "no recorder for '.bag' files (known: .mcap)"),
        (["--set", "episode.goal_tolerance_m=0"], "episode.goal_tolerance_m"),
        (["--backend", "robotx"], "unknown backend 'robotx'"),
    ],
)
def test_navigate_usage_errors(tmp_path, args, needle):
    one_line_error(run_amco("navigate", "--scenario", "flat", "--out", str(tmp_path / "r"), *args), 2, needle)
    assert not (tmp_path / "r").exists()
