"""Every write of `amco navigate` survives a signal (issue 33): a SIGTERM or Ctrl-C while the run directory is
written or committed leaves the finished run, never a hidden partial beside a run directory holding only its
lock; a full disk names the file and leaves nothing half made."""

from __future__ import annotations

import errno
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from amco_cli.app import navigate_command as nc
from amco_cli.core import files

from .conftest import ROOT

OUTPUTS = ("metrics.json", "trajectory.csv", "perception.csv", "config.yaml", "trajectory.png")
QUICK = ["navigate", "--scenario", "flat", "--method", "inbuilt", "--time-limit", "1"]

#: The CLI in a subprocess, with navigate's writes patched to stop at one point of the write phase: it touches
#: MARKER there and waits for GO, so the test's signal lands exactly there (no test hook in the code itself).
DRIVER = r"""
import sys, time
from pathlib import Path
from amco_cli.app import navigate_command as nc
from amco_cli.app.cli import main

at, marker, go = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
real_write, real_commit = nc.write_text, nc.commit_stage

def pause():
    marker.touch()
    end = time.monotonic() + 60
    while not go.exists() and time.monotonic() < end:
        time.sleep(0.01)

def write_text(path, text):
    if at == "write" and Path(path).name == "perception.csv":
        pause()  # metrics.json and trajectory.csv are in the stage, the rest is not
    real_write(path, text)

def commit_stage(stage, target):
    if at == "commit":
        pause()  # every output is in the stage, the run directory is still the empty one reserved
    real_commit(stage, target)

nc.write_text, nc.commit_stage = write_text, commit_stage
sys.argv = ["amco", *sys.argv[4:]]
main()
"""


def _left_in(root: Path) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*"))


@pytest.mark.parametrize(("at", "sig"), [("write", signal.SIGTERM), ("commit", signal.SIGTERM),
                                         ("write", signal.SIGINT), ("commit", signal.SIGHUP)])
def test_a_signal_while_the_outputs_are_written_leaves_the_finished_run(tmp_path: Path, at: str,
                                                                        sig: signal.Signals):
    out, marker, go = tmp_path / "runs" / "run", tmp_path / "marker", tmp_path / "go"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen([sys.executable, "-c", DRIVER, at, str(marker), str(go), *QUICK, "--out", str(out)],
                            cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        end = time.monotonic() + 120
        while not marker.exists():
            assert proc.poll() is None and time.monotonic() < end, proc.communicate()[1]
            time.sleep(0.02)
        proc.send_signal(sig)
        time.sleep(0.3)  # the signal is the child's before it may go on
        go.touch()
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 128 + sig, stderr
    assert "Traceback" not in stderr
    assert stderr.strip().splitlines()[-1] == "amco: interrupted: the robot was stopped and the outputs written"
    assert f"wrote {out}" in stdout
    assert sorted(p.name for p in out.iterdir()) == sorted(OUTPUTS)  # whole, and its lock released
    assert _left_in(tmp_path / "runs") == ["run", *(f"run/{n}" for n in sorted(OUTPUTS))]  # no .run.*.partial


def test_a_signal_while_the_run_directory_is_reserved_leaves_nothing(tmp_path: Path, monkeypatch, capsys):
    from amco_cli.app.cli import command

    real = nc.new_stage

    def new_stage(target, *subdirs):
        os.kill(os.getpid(), signal.SIGINT)  # between the reservation and the stage: held, then delivered
        return real(target, *subdirs)

    monkeypatch.setattr(nc, "new_stage", new_stage)
    out = tmp_path / "runs" / "run"
    code = command().main([*QUICK, "--out", str(out)], prog_name="amco", standalone_mode=False)
    err = capsys.readouterr().err
    assert code == 130 and err.strip() == "amco: interrupted", err
    assert _left_in(tmp_path) == ["runs"] and out.resolve() not in files._LOCKS


def test_a_ctrl_c_in_the_write_phase_in_process(tmp_path: Path, monkeypatch, capsys):
    from amco_cli.app.cli import command

    real = nc.write_text

    def write_text(path, text):
        if Path(path).name == "config.yaml":
            os.kill(os.getpid(), signal.SIGINT)
        real(path, text)

    monkeypatch.setattr(nc, "write_text", write_text)
    out = tmp_path / "run"
    code = command().main([*QUICK, "--out", str(out)], prog_name="amco", standalone_mode=False)
    err = capsys.readouterr().err
    assert code == 130 and "outputs written" in err, err
    assert sorted(p.name for p in out.iterdir()) == sorted(OUTPUTS)
    assert not list(tmp_path.glob(".*partial")) and out.resolve() not in files._LOCKS
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # the gate put the handler back


@pytest.mark.parametrize("name", ["perception.csv", "trajectory.png"])
def test_a_full_disk_names_the_file_and_leaves_nothing_half_made(tmp_path: Path, monkeypatch, capsys, name: str):
    from amco_cli.app.cli import main

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")  # a failed write() names no file

    if name == "trajectory.png":
        from amco_cli.evaluation import figures

        monkeypatch.setattr(figures, "plot_trajectory", full)
    else:
        real = nc.write_text
        monkeypatch.setattr(nc, "write_text", lambda p, text: (full if Path(p).name == name else real)(p, text))
    out = tmp_path / "runs" / "run"
    monkeypatch.setattr(sys, "argv", ["amco", *QUICK, "--out", str(out)])
    with pytest.raises(SystemExit) as exit_:
        main()
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if line.strip()]
    assert exit_.value.code == 1 and len(lines) == 1, err
    assert lines[0] == f"amco: error: {out / name}: No space left on device"
    # no stage, no run directory holding only its lock
    assert _left_in(tmp_path) == ["runs"] and out.resolve() not in files._LOCKS


def test_the_gate_holds_a_signal_and_delivers_it_on_release():
    gate = nc._SignalGate()
    gate.hold()
    try:
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.05)  # nothing raised: noted
        assert gate.noted == [signal.SIGINT]
    finally:
        with pytest.raises(KeyboardInterrupt):
            gate.release()
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    ignored = signal.signal(signal.SIGHUP, signal.SIG_IGN)
    try:
        gate.hold()  # a signal the process ignores stays ignored; one left to the OS stays so
        assert signal.getsignal(signal.SIGHUP) is signal.SIG_IGN
        assert gate.restore() is None
    finally:
        signal.signal(signal.SIGHUP, ignored)
