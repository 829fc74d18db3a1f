"""The mapping layer's config sections (keys under ``perception``): the non-terrain costs, the felt history (eq. 3)
and the proprioceptive map (eq. 5).

The loader (``amco_cli.core.config``) builds them into the ``Config`` tree that ``core/config_schema.py`` assembles
(and re-exports them from); this module imports nothing of AMCO but the field helpers (``core/config_fields.py``), so
the core assembles the tree without importing this layer's code.
"""

from __future__ import annotations

from dataclasses import dataclass

from amco_cli.core.config_fields import positive, ranged


@dataclass
class CostConfig:
    """Costs (0–255) of labels that are not terrain."""

    obstacle: float = ranged(0.0, 255.0)
    water: float = ranged(0.0, 255.0)
    unknown: float = ranged(0.0, 255.0)


@dataclass
class HistoryConfig:
    """Eq. 3: α and the bounded window of felt costs per terrain."""

    alpha: float = ranged(0.0, 1000.0)
    window_s: float = positive("s", 3600.0)
    rate_hz: float = positive("Hz", 100.0)


@dataclass
class ProprioMapConfig:
    """Eq. 5: U (a moderate terrain's cost), δ (cost per unit of s) and the ground range over which it fades."""

    U: float = ranged(0.0, 255.0)
    delta: float = ranged(0.0, 1e4)
    range_m: float = positive("m", 100.0)
