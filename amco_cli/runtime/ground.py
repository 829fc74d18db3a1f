"""What the ground did to the robot, per patch of ground, from a simulator's ground truth (evaluation only).

The episode loop samples a :class:`~amco_cli.core.backend.GroundTruth` backend once per step and this log
sums it per region under the body (a scenario's named patch, e.g. ``wet-sand``, else the material): seconds
spent, the share of each gait walked there, the mean sinkage of the deepest foot and the mean slip of the
stance feet, and (given the episode's IMU samples and path) the IMU energy per metre walked there, the same
reading as the episode's metric. The report cites these numbers when it explains why a method's metrics differ from the
paper's (sinkage and slip are what the soil law makes of a gait; no method ever reads them).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from amco_cli.core.datatypes import GAITS
from amco_cli.runtime.metrics import imu_energy_samples, step_lengths


@dataclass
class _Region:
    steps: int = 0
    sinkage: float = 0.0  # Σ of the deepest foot's sinkage (m)
    slip: float = 0.0  # Σ of the mean stance-foot slip (m/s), over the steps with a stance foot slipping
    slip_steps: int = 0
    gaits: dict[str, int] = field(default_factory=dict)


class GroundLog:
    """Per-region sums of the simulator's truth, one sample per control step of ``period_s``."""

    def __init__(self, period_s: float) -> None:
        self.period_s = float(period_s)
        self._by: dict[str, _Region] = {}
        self._region: list[str] = []  # the region of each sample, in order

    def add(self, truth: Any, gait: str) -> None:
        """One sample: ``truth`` has ``region`` (the patch's name) or ``terrain`` (material name) and, where
        the simulator models soil, ``foot_sinkage`` and ``foot_slip`` (4 floats each)."""
        name = getattr(truth, "region", None) or getattr(truth, "terrain", None) or "unknown"
        m = self._by.setdefault(str(name), _Region())
        self._region.append(str(name))
        m.steps += 1
        m.gaits[gait] = m.gaits.get(gait, 0) + 1
        sink = getattr(truth, "foot_sinkage", None)
        if sink:
            m.sinkage += max(0.0, max(float(v) for v in sink))
        slip = [float(v) for v in getattr(truth, "foot_slip", ()) or () if v > 0.0]
        if slip:
            m.slip += sum(slip) / len(slip)
            m.slip_steps += 1

    def summary(self, accel: np.ndarray | None = None, xy: np.ndarray | None = None) -> dict[str, dict[str, Any]]:
        """``{region: {"s", "sinkage_m", "slip_mps", "gait_share": {gait: share}[, "m", "imu_energy_per_metre"]}}``,
        regions by time spent. With ``accel`` (N×3, one row per sample, as the episode's IMU energy uses it:
        the episode's mean removed) and ``xy`` (N×2) also the metres walked in each region (each sample's step
        from the previous one) and the IMU energy per metre there."""
        out: dict[str, dict[str, Any]] = {}
        n = len(self._region)
        per: dict[str, tuple[float, float]] = {}
        if accel is not None and xy is not None and len(accel) == n == len(xy) and n > 1:
            energy = imu_energy_samples(accel)
            step = np.r_[0.0, step_lengths(xy)]
            names = np.asarray(self._region)
            for name in self._by:
                sel = names == name
                per[name] = (float(step[sel].sum()), float(energy[sel].sum()))
        for name, m in sorted(self._by.items(), key=lambda kv: -kv[1].steps):
            out[name] = {
                "s": round(m.steps * self.period_s, 2),
                "sinkage_m": round(m.sinkage / m.steps, 4),
                "slip_mps": round(m.slip / m.slip_steps, 4) if m.slip_steps else 0.0,
                "gait_share": {g.value: round(m.gaits.get(g.value, 0) / m.steps, 3) for g in GAITS},
            }
            if name in per:
                metres, energy = per[name]
                out[name]["m"] = round(metres, 3)
                out[name]["imu_energy_per_metre"] = round(energy / metres, 3) if metres > 0 else None
        return out
