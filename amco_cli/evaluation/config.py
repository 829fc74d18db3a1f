"""The evaluation layer's config section: what ``amco eval scenarios`` runs (``eval``).

The loader (``amco_cli.core.config``) builds them into the ``Config`` tree that ``core/config_schema.py`` assembles
(and re-exports them from); this module imports nothing of AMCO but the field helpers (``core/config_fields.py``), so
the core assembles the tree without importing this layer's code.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from amco_cli.core.config_fields import ranged


@dataclass
class EvalConfig:
    """`amco eval scenarios`: what runs by default, --quick, and what each episode's record keeps."""

    methods: list[str]
    scenarios: list[str]
    trials: int = ranged(1, 100_000)
    quick_trials: int = ranged(1, 100_000)
    quick_methods: list[str] = field()
    quick_scenarios: list[str] = field()
    track_every: int = ranged(1, 100_000)
    confidence: float = ranged(0.0, 1.0, open_lo=True, open_hi=True)
