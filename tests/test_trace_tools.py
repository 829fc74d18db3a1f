"""The episode tracer runs the eval's own episode and prints the controller's state (tools/trace_episode.py): it
wraps the simulator behind the motion gate; wrapping the gate itself recursed (issue 32 to 2026-12-25)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

TOOLS = Path(__file__).resolve().parents[1] / "tools"


def test_trace_episode_prints_the_controller_and_reaches_the_goal_on_flat() -> None:
    out = subprocess.run(
        [sys.executable, str(TOOLS / "trace_episode.py"), "--method", "inbuilt", "--scenario", "flat", "--seed", "0",
         "--from", "17.0"],
        capture_output=True, text=True, timeout=120, check=True,
    ).stdout
    rows = [line for line in out.splitlines() if "| trot" in line]
    assert rows, out[-500:]
    assert all(float(r.split()[0]) >= 17.0 for r in rows)
    assert "roll" in rows[0] and "sink" in rows[0]
    assert out.strip().endswith("s") and "goal after" in out
