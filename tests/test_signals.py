"""SIGTERM and SIGHUP stop a run the way Ctrl-C does: robot stopped, outputs written, exit 128 + signal (issue 16)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from amco_cli.core.errors import Terminated, interrupt_exit_code

from .conftest import ROOT


def _amco(*args: str) -> subprocess.Popen:
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    return subprocess.Popen([sys.executable, "-m", "amco_cli.app.cli", *args], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _wait_for(predicate, timeout: float) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return
        time.sleep(0.1)
    raise AssertionError("timed out waiting")


def _children(pid: int) -> list[int]:
    out = subprocess.run(["ps", "-o", "pid=", "--ppid", str(pid)], capture_output=True, text=True).stdout
    return [int(p) for p in out.split()]


def test_exit_codes():
    assert interrupt_exit_code(KeyboardInterrupt()) == 130
    assert interrupt_exit_code(Terminated(signal.SIGTERM)) == 143
    assert interrupt_exit_code(Terminated(signal.SIGHUP)) == 129


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGHUP])
def test_navigate_stops_and_writes_its_outputs(tmp_path: Path, sig: signal.Signals):
    out = tmp_path / "run"
    # 25 m at 0.6 m/s: ≥ 40 s of simulated walking, so the signal lands mid-episode, not in the interpreter's
    # shutdown after an early goal (there Python has restored the default handler); a method that looks, since
    # a camera-less one (no frames rendered) walks those 40 s in a few seconds of wall time
    proc = _amco("navigate", "--scenario", "flat", "--method", "ganav", "--goal", "25,0", "--time-limit", "120",
                 "--frames", "--out", str(out))
    # the episode is stepping once its first cost-map panel is in the stage (a fixed wait was not enough on a
    # loaded machine: the signal landed while torch was still loading; test_a_signal_while_loading covers that)
    _wait_for(lambda: any(tmp_path.glob(".run.*.partial/frames/frame_*.png")), 180)
    time.sleep(1)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + sig, err
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["failure"] == "interrupted" and metrics["steps"] > 0
    assert "the robot was stopped and the outputs written" in err
    assert not list(tmp_path.glob(".run.*.partial"))


def test_a_signal_while_loading_exits_128_plus_it_and_leaves_nothing(tmp_path: Path, monkeypatch, capsys):
    # typer turns a KeyboardInterrupt out of a command into a silent exit 130, whatever the signal
    from amco_cli.app.cli import command
    from amco_cli.planning.navigator import Navigator

    def loading(*args, **kwargs):
        raise Terminated(signal.SIGTERM)  # what the handler raises while torch and the models load

    monkeypatch.setattr(Navigator, "from_config", staticmethod(loading))
    out = tmp_path / "run"
    code = command().main(["navigate", "--scenario", "flat", "--method", "ganav", "--out", str(out)], prog_name="amco",
                          standalone_mode=False)
    err = capsys.readouterr().err
    assert code == 143 and "amco: interrupted (SIGTERM)" in err, err
    assert not list(tmp_path.glob(".run.*.partial")) and not (out / "metrics.json").exists()


def test_eval_ends_its_workers_and_keeps_what_finished(tmp_path: Path):
    out = tmp_path / "e"
    proc = _amco("eval", "scenarios", "--methods", "ganav", "--scenarios", "flat", "--trials", "4", "--workers", "1",
                 "--out", str(out), "--set", "episode.time_limit_s=6")
    _wait_for(lambda: (out / "episodes.jsonl").is_file() and (out / "episodes.jsonl").read_text().count("\n") >= 1,
              180)
    workers = _children(proc.pid)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143, err
    assert "--resume" in err and (out / "report.md").is_file()
    time.sleep(0.5)
    alive = [p for p in workers if Path(f"/proc/{p}").exists() and "Z" not in Path(f"/proc/{p}/stat").read_text()]
    assert alive == [], f"workers left running: {alive}"
