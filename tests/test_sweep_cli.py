"""`amco eval sweep` as a user runs it: one-line errors that leave nothing behind, and one real sweep (two values of
a tiny course, one camera-less method, one trial each: a few simulated seconds) with its resume."""

from __future__ import annotations

import csv
import json
import sys

import pytest
import yaml

from amco_cli.app.cli import main

from .conftest import run_amco
from .test_cli import one_line_error

#: a 1.2–1.5 m walk on concrete that Inbuilt finishes in ~3 simulated seconds
TINY = {"name": "tiny", "description": "a short course", "bounds": [-2, 6, -2, 2], "base": "concrete",
        "start": [0, 0, 0], "goal": [1.5, 0], "time_limit_s": 5, "stuck_s": 10,
        "patches": [{"material": "grass", "rect": [3, 6, -2, 2], "name": "grass"}]}


def _run_main(monkeypatch, capsys, *args: str) -> tuple[int, str]:
    monkeypatch.setattr(sys, "argv", ["amco", *args])
    with pytest.raises(SystemExit) as exit_:
        main()
    return int(exit_.value.code or 0), capsys.readouterr().err


@pytest.mark.parametrize(("args", "needle"), [
    (["--scenario", "scenario4", "--param", "patches.deep-mu.physics.soil_depth", "--values", "0.1"],
     "--param patches.deep-mu.physics.soil_depth: no 'deep-mu' in patches (names: mud, grass, deep-mud, puddle; "
     "or an index 0–3)"),
    (["--scenario", "scenario4", "--param", "patches.deep-mud.physics.soil_depth", "--values", "0.2,-0.1"],
     "--values -0.1: patches[2].physics.soil_depth: expected a number > 0 m, got -0.1"),
    (["--scenario", "scenario4", "--param", "time_limit_s", "--values", "60,fast"],
     "--values fast: time_limit_s expects a number, 120 in the base scenario; got the string 'fast'"),
    (["--scenario", "scenario4", "--param", "time_limit_s", "--values", "60,60.0"], "--values: 60.0 is given twice"),
    (["--scenario", "scenario9", "--param", "time_limit_s", "--values", "60"], "unknown scenario 'scenario9'"),
    (["--scenario", "scenario4", "--values", "60"], "--scenario, --param and --values say what to sweep"),
    (["--scenario", "scenario4", "--param", "time_limit_s", "--values", "60", "--methods", "nope"],
     "unknown method 'nope'"),
    (["--scenario", "scenario4", "--param", "time_limit_s", "--values", "60", "--resume", "somewhere"],
     "give one of them"),
])
def test_errors_are_one_line_and_leave_nothing(tmp_path, monkeypatch, capsys, args, needle):
    code, err = _run_main(monkeypatch, capsys, "eval", "sweep", *args, "--out", str(tmp_path / "s"))
    assert code == 2 and "Traceback" not in err and err.count("\n") == 1, err
    assert err.startswith("amco: error:") and needle in err, err
    assert not (tmp_path / "s").exists()


def test_a_real_sweep_then_resume(tmp_path):
    base = tmp_path / "tiny.yaml"
    base.write_text(yaml.safe_dump(TINY, sort_keys=False))
    out = tmp_path / "s"
    args = ["eval", "sweep", "--scenario", str(base), "--param", "goal.0", "--values", "1.2,1.5", "--methods",
            "inbuilt", "--trials", "1", "--executor", "inline"]
    proc = run_amco(*args, "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "2 episodes in" in proc.stdout and "Inbuilt" in proc.stdout
    rows = list(csv.DictReader((out / "sweep.csv").open()))
    assert [(r["param"], r["value"], r["scenario"], r["method"], r["n"], r["errors"]) for r in rows] == [
        ("goal.0", "1.2", "tiny@1.2", "inbuilt", "1", "0"), ("goal.0", "1.5", "tiny@1.5", "inbuilt", "1", "0")]
    recs = {json.loads(line)["scenario"]: json.loads(line) for line in (out / "episodes.jsonl").read_text().split()}
    for r, v in zip(rows, ("1.2", "1.5"), strict=True):
        rec = recs[str((out / "scenarios" / f"tiny@{v}.yaml").resolve())]
        assert rec["seed"] == 0 and rec["error"] is None
        assert r["successes"] == str(int(rec["success"])) and r["failures_timeout"] == str(
            int(rec["failure"] == "timeout"))
        if rec["success"]:
            assert float(r["imu_energy_per_metre_mean"]) == pytest.approx(rec["imu_energy_per_metre"], rel=1e-5)
    assert yaml.safe_load((out / "scenarios" / "tiny@1.2.yaml").read_text())["goal"] == [1.2, 0]
    assert (out / "figures" / "sweep.png").stat().st_size > 10_000
    assert "| 1.5 | Inbuilt |" in (out / "report.md").read_text()
    again = run_amco("eval", "sweep", "--resume", str(out), "--executor", "inline")
    assert again.returncode == 0, again.stderr
    assert "0 episodes in" in again.stdout and "2 already recorded" in again.stdout
    assert len((out / "episodes.jsonl").read_text().splitlines()) == 2
    one_line_error(run_amco("eval", "sweep", "--resume", str(out), "--values", "1.2,2.0"), 2,
                   f"--resume {out}: --values 1.2, 2.0 are not the sweep's (1.2, 1.5)")
    assert len((out / "episodes.jsonl").read_text().splitlines()) == 2
