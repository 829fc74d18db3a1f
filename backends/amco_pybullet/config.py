"""The ``backend.pybullet`` config section (defaults: defaults.yaml beside this file)."""

from __future__ import annotations

from dataclasses import dataclass, field

from amco_cli.core.config import positive, ranged


@dataclass
class PybulletConfig:
    """The PyBullet simulator backend (each number's range is checked when the configuration loads)."""

    gui: bool
    physics_hz: float = ranged(10.0, 10_000.0, "Hz")
    step_hz: float = ranged(1.0, 1000.0, "Hz")
    camera_hz: float = ranged(0.0, 100.0, "Hz")  # 0: no camera
    max_exposure_s: float = positive("s", 1.0)
    lidar_beams: int = ranged(1, 4096)
    lidar_hz: float = ranged(0.1, 1000.0, "Hz")  # a scan every 1/lidar_hz s; the observation carries the latest
    lidar_range_m: float = positive("m", 200.0)
    sunk_load_share: float = positive("", 1.0)  # share of the weight
    terrains: str = field()
