"""`amco navigate --record` on the simulator, then `amco navigate --backend replay` on the recording: the same
perception (ξ), gait and planned velocities frame by frame, and what the robot did beside them."""

from __future__ import annotations

import csv
import json

import pytest

from .conftest import run_amco

pytest.importorskip("rosbags")


def rows(path):
    with path.open() as fh:
        return list(csv.DictReader(fh))


def test_navigate_record_then_replay_gives_the_same_perception(tmp_path):
    bag, d1, d2 = tmp_path / "flat.mcap", tmp_path / "D1", tmp_path / "D2"
    proc = run_amco("navigate", "--backend", "pybullet", "--scenario", "flat", "--record", str(bag),
                    "--time-limit", "4", "--out", str(d1))
    assert proc.returncode == 0, proc.stderr
    assert bag.is_file() and not list(tmp_path.glob(".*partial*"))
    proc = run_amco("navigate", "--backend", "replay", "--set", f"backend.replay.path={bag}", "--goal", "10,0",
                    "--out", str(d2))
    assert proc.returncode == 0, proc.stderr
    # both ends are stops as asked, not failures (issue 43): --time-limit, then the log's end
    for d, reason in ((d1, "time_limit"), (d2, "log_end")):
        m = json.loads((d / "metrics.json").read_text())
        assert (m["outcome"], m["stop_reason"], m["failure"]) == ("stopped", reason, None)
    sim, rep = rows(d1 / "perception.csv"), rows(d2 / "perception.csv")
    assert len(sim) >= 35 and len(rep) == len(sim)  # 10 Hz camera over 4 s
    for a, b in zip(sim, rep, strict=True):
        assert (b["t"], b["frame_t"], b["xi"]) == (a["t"], a["frame_t"], a["xi"])
        assert b["gait"] == a["gait"]
        # the same plan; the pose read back from the bag's quaternion may differ in the last bit (ω 6e-17 vs 0)
        assert float(b["v"]) == pytest.approx(float(a["v"]), abs=1e-9)
        assert float(b["omega"]) == pytest.approx(float(a["omega"]), abs=1e-9)
        # what the robot did (the recorded cmd_vel) is what the simulated run planned
        assert float(b["recorded_v"]) == pytest.approx(float(a["v"]), abs=1e-5)
        assert float(b["recorded_omega"]) == pytest.approx(float(a["omega"]), abs=1e-5)
    assert {r["xi"] for r in sim} != {""}


def test_replay_of_a_bad_bag_is_one_line_and_leaves_no_run_directory(tmp_path):
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(b"\x89MCAP0\r\n" + b"\0" * 100)
    out = tmp_path / "D"
    proc = run_amco("navigate", "--backend", "replay", "--set", f"backend.replay.path={bad}", "--goal", "1,0",
                    "--out", str(out))
    assert proc.returncode == 1, proc.stderr
    err = proc.stderr.strip()
    assert "Traceback" not in err and str(bad) in err.splitlines()[-1]
    assert not out.exists() or not any(out.iterdir())
