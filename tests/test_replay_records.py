"""Speed-ups that claim to be pure change no digit (issue 31): one short episode per kind of method, replayed and
compared with the record stored before the change.

Each case runs a few simulated seconds of ``tests/data/replay_course.yaml`` (dry sand, wet sand over a firm
layer, grass, concrete, a pole) and keeps (1) a SHA-256 over every observation and decision of the episode
(joints, IMU, battery, pose, lidar, stereo, every image's bytes, the command and ξ) and (2) the episode record
(metrics.json less its wall time). A change that alters a single bit anywhere fails here. When a change is
meant to alter the simulation, regenerate the records with ``AMCO_WRITE_RECORDS=1 pytest
tests/test_replay_records.py`` and say so in the commit.
"""

from __future__ import annotations

import hashlib
import json
import os

import numpy as np
import pytest

from amco_cli.core.config import load_config, method_config_path
from amco_cli.core.plugins import load_backend
from amco_cli.planning.navigator import Navigator
from amco_cli.runtime.episode import run_episode
from amco_cli.runtime.result_record import TIMEOUT_KEY, clean_json, result_record

from .conftest import ROOT

COURSE = ROOT / "tests" / "data" / "replay_course.yaml"
STORED = ROOT / "tests" / "data" / "replay_records.json"
#: case: (method, simulated seconds, overrides). Camera-less (inbuilt), proprioception only (pronav), vision + both
#: networks (amco), each with the DWA alone (planner.route: none, the planner before issue 28 and of the runs
#: published before 2026-12-23: these records were stored before the speed-ups of issue 31); and AMCO on the route
#: layer (planner.route: grid, the default since then; its record regenerated with issue 28's readings 1-5).
CASES = {
    "inbuilt": ("inbuilt", 4.0, ["planner.route=none"]),
    "pronav": ("pronav", 4.0, ["planner.route=none"]),
    "amco": ("amco", 3.0, ["planner.route=none"]),
    "amco-route": ("amco", 3.0, ["planner.route=grid"]),
}
#: what depends on the machine's speed, not on the simulation
WALL_KEYS = ("wall_s", "cpu_s")
#: what the stored records predate and metrics.json does not hold: a time-out's explanation (its own file, read off
#: the last decision the digest already covers)
NEWER_KEYS = (TIMEOUT_KEY,)


def replay(method: str, seconds: float, overrides: list[str]) -> dict:
    cfg = load_config([method_config_path(method)], ["run.seed=3", "run.threads=1", *overrides])
    backend = load_backend("pybullet", cfg)
    digest = hashlib.sha256()

    def feed(obs, decision) -> None:
        for name in ("joint_position", "joint_velocity", "joint_torque", "foot_contact", "imu_accel", "imu_gyro",
                     "ranges"):
            value = getattr(obs, name)
            digest.update(b"-" if value is None else np.ascontiguousarray(value).tobytes())
        digest.update(np.array([obs.t, obs.battery_current, obs.battery_voltage, *obs.pose]).tobytes())
        digest.update(np.ascontiguousarray(obs.extra["stereo_ranges"]).tobytes())
        if obs.rgb is not None:
            digest.update(np.ascontiguousarray(obs.rgb).tobytes())
        c = decision.command
        digest.update(np.array([c.v, c.omega, decision.xi if decision.xi is not None else np.nan]).tobytes())
        digest.update(c.gait.value.encode())

    try:
        nav = Navigator.from_config(cfg, float(backend.period_s), backend)
        result = run_episode(backend, nav, nav.model, cfg.episode, scenario=str(COURSE), seed=3,
                             time_limit_s=seconds, on_step=feed)
    finally:
        backend.close()
    rec = {k: v for k, v in clean_json(result_record(result, track_every=10)).items()
           if k not in WALL_KEYS + NEWER_KEYS}
    return {"digest": digest.hexdigest(), "record": rec}


@pytest.mark.parametrize("case", list(CASES))
def test_the_replayed_episode_is_the_stored_one(case: str) -> None:
    got = replay(*CASES[case])
    if os.environ.get("AMCO_WRITE_RECORDS"):
        stored = json.loads(STORED.read_text()) if STORED.is_file() else {}
        stored[case] = got
        STORED.write_text(json.dumps(stored, indent=1, sort_keys=True) + "\n")
        pytest.skip(f"wrote the record of {case} to {STORED.name}")
    want = json.loads(STORED.read_text())[case]
    assert got["record"]["steps"] > 100 and got["record"]["error"] is None
    assert got["record"] == want["record"]  # the readable part first: which metric moved
    assert got["digest"] == want["digest"], "a bit of some observation or decision changed"
