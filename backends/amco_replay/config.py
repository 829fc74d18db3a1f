"""The ``backend.replay`` config section (defaults: defaults.yaml beside this file; docs/replay.md)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from amco_cli.core.config_fields import positive, ranged

#: The latest log time a start or end may name, s after the first message (~31 years; the bag's clock is int64 ns:
#: issue 45, start_s = 1e300 was an OverflowError).
MAX_LOG_S = 1e9
#: The slowest pace other than 0 (as fast as possible): 100× slower than real time, so one step waits at most
#: 100 s of wall clock at step_hz ≥ 1 (issue 45: a pace of 1e-9 slept for ever, 1e-300 was an OverflowError).
MIN_RATE = 0.01


@dataclass
class ReplayTopicsConfig:
    """Topic names the replay backend reads (and ``--record`` writes); null: the bag has no such stream."""

    image: str | None
    joint_states: str
    battery: str | None
    odometry: str
    feet: str | None
    imu: str | None
    cmd_vel: str | None


@dataclass
class ReplayConfig:
    """The ROS-bag replay backend (each number's range is checked when the configuration loads)."""

    path: str | None
    rate: float = ranged(0.0, None)  # 0, or at least MIN_RATE (checked by the backend)
    step_hz: float = ranged(1.0, 10_000.0, "Hz")
    tolerance_s: float = positive("s", 86_400.0)
    image_tolerance_s: float | None = positive("s", 86_400.0)
    stamps: Literal["header", "log"] = field()
    start_s: float = ranged(0.0, MAX_LOG_S, "s")
    end_s: float | None = ranged(0.0, MAX_LOG_S, "s", open_lo=True)
    battery_current_scale: float = ranged(-1000.0, 1000.0)
    topics: ReplayTopicsConfig = field()
