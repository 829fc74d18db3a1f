"""Shared fixtures: the default config, the shipped sample data and small synthetic logs."""

from __future__ import annotations

import csv
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from amco_cli.core.config import load_config

ROOT = Path(__file__).resolve().parent.parent
SAMPLE_SCENES = ROOT / "datasets" / "sample_scenes"
SAMPLE_PROPRIO = ROOT / "datasets" / "sim_proprio"
DEFAULT_ELLIPSES = ROOT / "models" / "ellipses" / "default.yaml"


@pytest.fixture(scope="session", autouse=True)
def _sigint_raises():
    """Ctrl-C raises KeyboardInterrupt here and in the CLIs the tests start, as in a terminal: a suite started
    in the background (`pytest &`, nohup) inherits SIGINT ignored, and so would every child it starts, which
    made the interrupt tests fail for the way they were launched (a child keeps a handler's disposition only
    as SIG_DFL across exec, so Python installs its own)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


@pytest.fixture()
def cfg():
    return load_config()


def run_amco(*args: str, cwd: Path | None = None, timeout: float = 120) -> subprocess.CompletedProcess:
    """Run the real CLI in a subprocess, as a user would."""
    return subprocess.run(
        [sys.executable, "-c", "from amco_cli.app.cli import main; main()", *args],
        capture_output=True,
        text=True,
        cwd=cwd or ROOT,
        timeout=timeout,
    )


def write_log(path: Path, columns: dict[str, np.ndarray | list]) -> Path:
    """A CSV proprio log from columns."""
    names = list(columns)
    n = len(columns[names[0]])
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(names)
        for i in range(n):
            w.writerow([columns[c][i] for c in names])
    return path
