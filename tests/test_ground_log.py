"""GroundLog: per-region time, gait shares, sinkage and slip, against sums done by hand."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from amco_cli.runtime.ground import GroundLog


def truth(region, sink, slip):
    return SimpleNamespace(region=region, terrain="sand", foot_sinkage=sink, foot_slip=slip)


def test_sums_per_region_by_hand():
    log = GroundLog(0.02)
    log.add(truth("wet-sand", (0.02, 0.05, 0.01, 0.0), (0.1, 0.3, 0.0, 0.0)), "trot")  # deepest 0.05, slip 0.2
    log.add(truth("wet-sand", (0.03, 0.01, 0.07, 0.02), (0.0, 0.0, 0.0, 0.0)), "crawl")  # deepest 0.07, no slip
    log.add(truth("concrete", (0.0, 0.0, 0.0, 0.0), (0.05, 0.05, 0.05, 0.05)), "trot")
    s = log.summary()
    assert list(s) == ["wet-sand", "concrete"]  # most time first
    w = s["wet-sand"]
    assert w["s"] == pytest.approx(0.04)
    assert w["sinkage_m"] == pytest.approx(0.06)
    assert w["slip_mps"] == pytest.approx(0.2)  # the mean over the one step with a slipping stance foot
    assert w["gait_share"] == {"trot": 0.5, "crawl": 0.5, "amble": 0.0}
    assert s["concrete"]["sinkage_m"] == 0.0 and s["concrete"]["slip_mps"] == pytest.approx(0.05)


def test_a_truth_without_soil_fields_counts_time_only():
    log = GroundLog(0.1)
    log.add(SimpleNamespace(terrain="grass"), "amble")
    assert log.summary() == {"grass": {"s": 0.1, "sinkage_m": 0.0, "slip_mps": 0.0,
                                       "gait_share": {"trot": 0.0, "crawl": 0.0, "amble": 1.0}}}


def test_imu_energy_per_metre_per_region_by_hand():
    import numpy as np

    log = GroundLog(0.02)
    for region in ("a", "a", "b", "b"):
        log.add(truth(region, (0.0,) * 4, (0.0,) * 4), "trot")
    accel = np.array([[1.0, 0, 0], [3.0, 0, 0], [1.0, 0, 0], [3.0, 0, 0]])  # mean 2: energy 1 per sample
    xy = np.array([[0.0, 0.0], [1.0, 0.0], [1.5, 0.0], [3.5, 0.0]])  # steps 0, 1 (in a), 0.5, 2 (in b)
    s = log.summary(accel, xy)
    assert s["a"]["m"] == 1.0 and s["a"]["imu_energy_per_metre"] == 2.0
    assert s["b"]["m"] == 2.5 and s["b"]["imu_energy_per_metre"] == 0.8
