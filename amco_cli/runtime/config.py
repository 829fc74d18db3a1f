"""The runtime layer's config section: when an episode ends, and the watchdog (``episode``).

The loader (``amco_cli.core.config``) builds them into the ``Config`` tree that ``core/config_schema.py`` assembles
(and re-exports them from); this module imports nothing of AMCO but the field helpers (``core/config_fields.py``), so
the core assembles the tree without importing this layer's code.
"""

from __future__ import annotations

from dataclasses import dataclass

from amco_cli.core.config_fields import positive


@dataclass
class EpisodeConfig:
    """When an episode ends, and the watchdog."""

    goal_tolerance_m: float = positive("m", 100.0)
    time_limit_s: float | None = positive("s", 86_400.0)
    stale_observation_s: float = positive("s", 3600.0)
