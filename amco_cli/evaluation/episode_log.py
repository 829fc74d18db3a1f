"""episodes.jsonl: one JSON record per finished episode, written as it arrives and read back torn-line tolerant.

The same record (``episode_record``) is what ``amco navigate`` writes into metrics.json, so one serializer
serves both.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import platform
import socket
import subprocess
from datetime import datetime
from importlib import metadata
from pathlib import Path
from typing import Any

from amco_cli.core.errors import DataError
from amco_cli.core.files import write_text
from amco_cli.evaluation.plan import EpisodeSpec
from amco_cli.runtime.result_record import clean_json, result_record

EPISODES = "episodes.jsonl"

def record_key(record: dict[str, Any]) -> tuple[str, str, int]:
    """(method, scenario, seed) of an episodes.jsonl record."""
    return (str(record["method"]), str(record["scenario"]), int(record["seed"]))



def check_regular(path: Path) -> None:
    """An episodes.jsonl that is there must be a regular file: a FIFO blocks the eval for good when it is opened
    and /dev/zero takes each record and keeps none (issue 45); refused, naming it, before anything is opened."""
    if (path.exists() or path.is_symlink()) and not path.is_file():
        raise DataError(f"{path}: not a regular file, expected the eval's episode records (JSON lines)")


class EpisodeLog:
    """Append-only episodes.jsonl: one JSON object a line, flushed and fsynced as each arrives."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        check_regular(self.path)
        self._repair()
        self.fh = self.path.open("a", encoding="utf-8")

    def _repair(self) -> None:
        """A torn last line (a crash in the middle of a write) is dropped before appending after it."""
        if not self.path.is_file() or self.path.stat().st_size == 0:
            return
        data = self.path.read_bytes()
        if data.endswith(b"\n"):
            return
        keep = data[: data.rfind(b"\n") + 1]
        write_text(self.path, keep.decode("utf-8", errors="replace"))

    def append(self, record: dict[str, Any]) -> None:
        self.fh.write(json.dumps(clean_json(record), separators=(",", ":"), allow_nan=False) + "\n")
        self.fh.flush()
        os.fsync(self.fh.fileno())

    def close(self) -> None:
        """Close the log; every record is already flushed, so a failing close (a full disk) hides no data and
        must not hide the error that is already on its way (the first one is what the user needs to see)."""
        with contextlib.suppress(OSError):
            self.fh.close()


#: Fields of a record that are numbers (or null) wherever they appear.
NUMERIC_FIELDS = ("normalized_trajectory_length", "normalized_trajectory_length_cycle", "imu_energy_density",
                  "imu_energy_per_metre", "vibration_cost", "vibration_cost_trot_reference", "duration_s",
                  "path_length_m", "path_length_cycle_m", "final_distance_m", "wall_s", "cpu_s", "xi_mean")


def check_record(rec: dict[str, Any], where: str) -> None:
    """A record counts only if it says how the episode went: DataError naming the line and the field."""
    if not isinstance(rec.get("method"), str) or not isinstance(rec.get("scenario"), str) \
            or type(rec.get("seed")) is not int:
        raise DataError(f"{where}: method and scenario must be names and seed an integer")
    if not isinstance(rec.get("success"), bool):
        raise DataError(f"{where}: 'success' must be true or false, got {str(rec.get('success'))[:40]!r}")
    if rec.get("failure") is not None and not isinstance(rec["failure"], str):
        raise DataError(f"{where}: 'failure' must be a name or null")
    for key in NUMERIC_FIELDS:
        v = rec.get(key)
        if v is not None and (isinstance(v, bool) or not isinstance(v, int | float)):
            raise DataError(f"{where}: '{key}' must be a number or null, got {str(v)[:40]!r}")


def read_episodes(path: str | Path) -> list[dict[str, Any]]:
    """Every complete record of an episodes.jsonl (a torn last line is skipped; a bad line elsewhere is an error)."""
    path = Path(path)
    check_regular(path)
    if not path.is_file():
        return []
    try:
        lines = path.read_text(encoding="utf-8", errors="replace").split("\n")
    except OSError as exc:
        raise DataError(f"{path}: cannot read ({exc.strerror or exc})") from None
    out = []
    for i, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
            record_key(rec)
        except (ValueError, KeyError, TypeError):
            if i == len(lines):  # the last line, not ended by a newline: a write cut short
                break
            raise DataError(f"{path}:{i}: not an episode record (JSON with method, scenario, seed)") from None
        check_record(rec, f"{path}:{i}")
        out.append(rec)
    return out


def latest_records(records: list[dict[str, Any]]) -> dict[tuple[str, str, int], dict[str, Any]]:
    """The last record of each (method, scenario, seed): a resumed episode replaces its errored try."""
    out: dict[tuple[str, str, int], dict[str, Any]] = {}
    for r in records:
        out[record_key(r)] = r
    return out


def done_keys(records: list[dict[str, Any]]) -> set[tuple[str, str, int]]:
    """Episodes that need not run again: recorded without an error (an errored one is retried on resume)."""
    return {k for k, r in latest_records(records).items() if r.get("error") is None}


def _worker_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def _base_record(spec: EpisodeSpec) -> dict[str, Any]:
    return {"method": spec.method, "scenario": spec.scenario, "seed": spec.seed}


def error_record(spec: EpisodeSpec, error: str, wall_s: float = math.nan, tb: str | None = None,
                 worker: str | None = None) -> dict[str, Any]:
    """The record of an episode that raised, or whose worker died."""
    return {
        **_base_record(spec),
        "success": False,
        "failure": "error",
        "error": error,
        "traceback": tb,
        "wall_s": wall_s,
        "worker": worker,
        "finished": datetime.now().isoformat(timespec="seconds"),
    }


def episode_record(spec: EpisodeSpec, result: Any, track_every: int, time_limit_s: float | None) -> dict[str, Any]:
    """The record of a finished episode (runtime.result_record.result_record) with who ran it, and when."""
    return {
        **_base_record(spec),
        **result_record(result, track_every=track_every, time_limit_s=time_limit_s),
        "worker": _worker_name(),
        "hash_seed": os.environ.get("PYTHONHASHSEED"),  # "0" in workers: the episode is reproducible
        "finished": datetime.now().isoformat(timespec="seconds"),
    }


# the packages whose numerics an episode goes through (physics, arrays, the random forest, the networks, images)
SOFTWARE_PACKAGES = ("amco", "numpy", "pybullet", "scikit-learn", "torch", "opencv-python-headless")


def _git(*args: str) -> str:
    """stdout of a git command in this package's checkout ('' where it fails)."""
    out = subprocess.run(["git", *args], cwd=Path(__file__).resolve().parent, capture_output=True, text=True,
                         timeout=5, check=False)
    return out.stdout


def software() -> dict[str, Any]:
    """The commit and package versions an eval ran on: the same seed can walk differently on another build (RFC's
    random forest did between two machines), so a result names what produced it."""
    try:
        commit = _git("rev-parse", "--short=12", "HEAD").strip() or None
        dirty = _git("status", "--porcelain", "--untracked-files=no").splitlines()
    except (OSError, subprocess.SubprocessError):  # no git, or not a checkout (an installed wheel)
        commit, dirty = None, []
    versions: dict[str, Any] = {"python": platform.python_version()}
    for name in SOFTWARE_PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    # the tracked files that differ from the commit (docs edited during a run are not a code change)
    modified = sorted(line[3:] for line in dirty if len(line) > 3)
    return {"commit": commit, "modified": modified, **versions, "machine": platform.machine()}
