"""What a killed run leaves (SIGKILL: no handler runs) is removed by the next run beside it; a live run's is kept."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from amco_cli.core.files import LOCK_NAME, STALE_MIN_AGE_S, clean_stale, commit_stage, make_run_dir, new_stage

HOLD = """
import sys, time
from amco_cli.core.files import make_run_dir, new_stage
run = make_run_dir(sys.argv[1], "navigate", "x", None)
stage = new_stage(run)
(stage / "half.csv").write_text("t,x\\n0,")
print(run, stage, flush=True)
time.sleep(60)
"""


def _start(root: Path) -> tuple[subprocess.Popen, Path, Path]:
    proc = subprocess.Popen([sys.executable, "-c", HOLD, str(root)], stdout=subprocess.PIPE, text=True)
    run, stage = proc.stdout.readline().split()
    return proc, Path(run), Path(stage)


def test_a_killed_runs_stage_and_lock_only_dir_are_removed_by_the_next_run(tmp_path):
    proc, run, stage = _start(tmp_path)
    try:
        assert clean_stale(run.parent) == []  # alive: its stage and reserved dir are locked, kept
        assert stage.is_dir() and (run / LOCK_NAME).exists()
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    assert stage.is_dir() and [p.name for p in run.iterdir()] == [LOCK_NAME]  # what SIGKILL leaves
    assert clean_stale(run.parent) == []  # not yet: a fresh folder's lock may be free only because it is not held yet
    past = time.time() - 2 * STALE_MIN_AGE_S
    for p in (stage, run):
        os.utime(p, (past, past))
    nxt = make_run_dir(tmp_path, "navigate", "y", None)
    new = new_stage(nxt)  # the next run beside it cleans up
    assert not stage.exists() and not run.exists()
    (new / "metrics.json").write_text("{}")
    commit_stage(new, nxt)
    assert sorted(p.name for p in nxt.iterdir()) == ["metrics.json"]  # no lock file in a finished run
    assert [p.name for p in nxt.parent.iterdir()] == [nxt.name]


def test_an_unlocked_stage_is_kept_until_it_is_a_day_old(tmp_path):
    old = tmp_path / ".run.abcd.partial"
    old.mkdir()
    assert clean_stale(tmp_path) == [] and old.exists()
    hour = time.time() - 3600
    os.utime(old, (hour, hour))
    assert clean_stale(tmp_path) == [] and old.exists()  # an hour old, unlocked: kept (a day is the rule)
    past = time.time() - 25 * 3600
    os.utime(old, (past, past))
    assert clean_stale(tmp_path) == [old] and not old.exists()
    user = tmp_path / "notes"  # a user's own folder is never touched
    user.mkdir()
    (user / "a.txt").write_text("x")
    assert clean_stale(tmp_path) == [] and (user / "a.txt").exists()
