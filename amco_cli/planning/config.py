"""The planning layer's config sections: the gait patch (``perception.gait_patch``, eq. 2), the planner
(``planner``, eq. 7–9) and the method (``method``, §V-B).

The loader (``amco_cli.core.config``) builds them into the ``Config`` tree that ``core/config_schema.py`` assembles
(and re-exports them from); this module imports nothing of AMCO but the field helpers (``core/config_fields.py``), so
the core assembles the tree without importing this layer's code.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from amco_cli.core.config_fields import positive, ranged


@dataclass
class GaitPatchConfig:
    """Eq. 2: the ground patch ahead of the robot whose predominant terrain picks the gait."""

    ahead_m: float = ranged(0.0, 20.0, "m")
    size_m: float = positive("m", 20.0)


@dataclass
class PlannerConfig:
    """Eq. 7–9: DWA-style sampling and the objective's weights."""

    v_max: float = positive("m/s", 10.0)
    v_max_crawl: float = positive("m/s", 10.0)
    v_max_amble: float = positive("m/s", 10.0)
    omega_max: float = positive("rad/s", 10.0)
    beta_goal: float = ranged(0.0, 1e3)
    beta_obs: float = ranged(0.0, 1e3)
    beta_sur: float = ranged(0.0, 1e3)
    horizon_s: float = positive("s", 60.0)
    horizon_m: float = ranged(0.0, 50.0, "m")
    heading_weight: float = ranged(0.0, 100.0, "m/rad")
    dt: float = ranged(0.01, 10.0, "s")  # rollout steps: horizon / dt of them, times every sample
    v_samples: int = ranged(2, 64)
    omega_samples: int = ranged(2, 128)
    accel_v: float = positive("m/s²", 100.0)
    accel_omega: float = positive("rad/s²", 100.0)
    grid_cell_m: float = ranged(0.02, 5.0, "m")
    grid_size_m: float = positive("m", 100.0)  # with grid_cell_m: at most 1000 × 1000 cells (_check)
    view_range_m: float = positive("m", 100.0)
    route: str = "grid"
    route_cell_m: float = ranged(0.02, 5.0, "m", default=0.2)
    route_lookahead_m: float = positive("m", 50.0, default=2.0)
    route_hysteresis: float = ranged(0.0, 1.0, open_hi=True, default=0.05)
    route_hz: float = positive("Hz", 100.0, default=10.0)
    route_rotate_deg: float = ranged(0.0, 180.0, "deg", open_lo=True, default=45.0)
    route_inflation_m: float = ranged(0.0, 10.0, "m", default=1.0)
    route_inflation_scaling: float = positive("1/m", 100.0, default=10.0)


@dataclass
class MethodConfig:
    """Which method drives, and which AMCO terms it uses (paper §V-B)."""

    name: str
    use_reliability: bool
    maps: list[str]
    surface: bool
    gait: str
    rfc_data: list[str]
    rfc_trees: int = ranged(1, 10_000)
    obstacles: Literal["lidar", "stereo"] = field()
