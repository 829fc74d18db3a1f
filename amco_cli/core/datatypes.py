"""The data that flows between a backend, perception and the planner (docs/architecture.md)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np

#: Joint order of every proprioceptive vector: Spot's legs fl, fr, hl, hr × hx, hy, kn.
LEGS: tuple[str, ...] = ("fl", "fr", "hl", "hr")
JOINT_AXES: tuple[str, ...] = ("hx", "hy", "kn")
JOINT_NAMES: tuple[str, ...] = tuple(f"{leg}.{axis}" for leg in LEGS for axis in JOINT_AXES)


class Gait(StrEnum):
    """The three gaits of the paper (§III-A)."""

    TROT = "trot"
    CRAWL = "crawl"
    AMBLE = "amble"

    @classmethod
    def parse(cls, value: str | Gait) -> Gait:
        """Gait from its name, with a clear error for anything else."""
        if isinstance(value, Gait):
            return value
        try:
            return cls(str(value).strip().lower())
        except ValueError:
            names = ", ".join(g.value for g in cls)
            raise ValueError(f"unknown gait {value!r} (expected one of: {names})") from None


GAITS: tuple[Gait, ...] = (Gait.TROT, Gait.CRAWL, Gait.AMBLE)
#: The gaits' names in that order ("trot", "crawl", "amble"): CSV columns, tables, the config's fixed gaits.
GAIT_NAMES: tuple[str, ...] = tuple(g.value for g in GAITS)

#: The physical failures a simulator's ``termination()`` reports, in the order a step checks them (the first that
#: happened is the episode's failure); the eval report counts them, then ``timeout``, in this order.
FAILURES: tuple[str, ...] = ("fallen", "collided", "sunk", "stuck")
#: The planner's failure the episode loop names (runtime/freeze.py): commanded to stand, neither moving nor turning
#: toward the goal, for the stuck window, while some arc the planner sampled is free of obstacles.
FROZEN = "frozen"


@dataclass(frozen=True)
class Command:
    """A velocity command: forward speed v (m/s), yaw rate omega (rad/s) and the gait to use."""

    v: float
    omega: float
    gait: Gait = Gait.TROT

    def __post_init__(self) -> None:
        if not (math.isfinite(self.v) and math.isfinite(self.omega)):
            raise ValueError(f"command velocities must be finite, got v={self.v}, omega={self.omega}")
        object.__setattr__(self, "gait", Gait.parse(self.gait))

    @classmethod
    def stop(cls, gait: Gait = Gait.TROT) -> Command:
        """The zero-velocity command a watchdog sends."""
        return cls(0.0, 0.0, gait)


@dataclass
class Observation:
    """One reading of the robot: image, proprioception, optional IMU, pose and obstacle ranges."""

    t: float
    joint_position: np.ndarray  # (12,) rad, order JOINT_NAMES
    joint_velocity: np.ndarray  # (12,) rad/s
    joint_torque: np.ndarray  # (12,) N·m (Spot: joint load)
    foot_contact: np.ndarray  # (4,) bool, order LEGS
    battery_current: float  # A
    battery_voltage: float  # V
    pose: tuple[float, float, float]  # x, y, yaw in the odometry frame
    rgb: np.ndarray | None = None  # (H, W, 3) uint8, the latest camera frame
    rgb_t: float | None = None  # when that frame was taken (frames come slower than observations)
    imu_accel: np.ndarray | None = None  # (3,) m/s²
    imu_gyro: np.ndarray | None = None  # (3,) rad/s
    ranges: np.ndarray | None = None  # obstacle ranges (m), one per beam
    range_angles: np.ndarray | None = None  # beam angles (rad, robot frame)
    extra: dict[str, object] = field(default_factory=dict)
    #: the body's roll and pitch (rad; pitch > 0 nose down), as an IMU or the odometry gives them; None where the
    #: backend does not know them (the camera is then taken at its nominal mount)
    attitude: tuple[float, float] | None = None


_JOINT_KINDS = ("joint_position", "joint_velocity", "joint_torque")
_SCALARS = ("battery_current", "battery_voltage")


def parse_signal(name: str) -> tuple[str, int | None]:
    """``joint_position.fl.hx`` → ("joint_position", 0); ``battery_current`` → (…, None).

    Signal names are also the column names of a proprio log.
    """
    parts = name.split(".")
    kind = parts[0]
    if kind in _SCALARS and len(parts) == 1:
        return kind, None
    if kind in _JOINT_KINDS and len(parts) == 3 and parts[1] in LEGS and parts[2] in JOINT_AXES:
        return kind, LEGS.index(parts[1]) * 3 + JOINT_AXES.index(parts[2])
    if kind == "foot_contact" and len(parts) == 2 and parts[1] in LEGS:
        return kind, LEGS.index(parts[1])
    raise ValueError(
        f"unknown signal {name!r} (expected joint_position|joint_velocity|joint_torque.<leg>.<axis>, "
        "foot_contact.<leg>, battery_current or battery_voltage; legs fl fr hl hr, axes hx hy kn)"
    )
