"""The perception layer's config sections (keys under ``perception``): the camera, the proprioceptive
windows and their reference, and the reliability ξ (eq. 4).

The loader (``amco_cli.core.config``) builds them into the ``Config`` tree that ``core/config_schema.py`` assembles
(and re-exports them from); this module imports nothing of AMCO but the field helpers (``core/config_fields.py``), so
the core assembles the tree without importing this layer's code.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from amco_cli.core.config_fields import positive, ranged


@dataclass
class CameraConfig:
    """Pinhole camera on the robot: image size, intrinsics (px) and mounting (m, degrees)."""

    # ranges the simulator can render (issue 45: 4096×4096 was a 448 MiB allocation traceback; fx = fy = 1e300, a
    # motion blur of 1e300 px, was cv2's "Can't parse ksize"): 2048² frames and a focal length of at most 20,000 px
    width: int = ranged(8, 2048, "px")
    height: int = ranged(8, 2048, "px")
    fx: float = positive("px", 20000.0)
    fy: float = positive("px", 20000.0)
    cx: float = ranged(0.0, 2048.0, "px")
    cy: float = ranged(0.0, 2048.0, "px")
    mount_height: float = positive("m", 10.0)
    mount_forward: float = ranged(-5.0, 5.0, "m")
    pitch_deg: float = ranged(-89.0, 89.0, "°", open_lo=True, open_hi=True)


@dataclass
class FeatureConfig:
    """Which raw signals make a proprioceptive window, and how a window becomes a vector."""

    signals: list[str]
    stats: list[Literal["mean", "std", "min", "max", "ptp"]]
    window_s: float = positive("s", 60.0)
    hop_s: float = positive("s", 60.0)


@dataclass
class ReferenceConfig:
    """The stable reference that features are standardized against (ProNav)."""

    terrain: str
    gait: str


@dataclass
class ReliabilityConfig:
    """Eq. 4: ξ = λ1·r_mean + λ2·r_luma + λ3·r_hwt + λ4·O."""

    rho: list[float] = ranged(0.0, 1.0)
    lambdas: list[float] = ranged(0.0, 1.0)
    haar_threshold: float = positive(hi=255.0)
    haar_min_zero: float = ranged(0.0, 1.0)
    blur_net: str | None
