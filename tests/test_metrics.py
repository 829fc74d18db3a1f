"""The §V-C metrics against values computed by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from amco_cli.runtime.metrics import (
    Episode,
    episode_metrics,
    imu_energy_density,
    normalized_trajectory_length,
    vibration_cost,
)


def test_normalized_trajectory_length_by_hand():
    xy = np.array([[0.0, 0.0], [3.0, 4.0], [6.0, 0.0]])  # two 5 m legs to a goal 6 m away
    ep = Episode(np.arange(3.0), xy, None, np.zeros((3, 4)), (0.0, 0.0), (6.0, 0.0), True)
    assert normalized_trajectory_length(ep) == pytest.approx(10.0 / 6.0)


def test_imu_energy_density_removes_gravity_then_sums_squares():
    a = np.array([[1.0, 0.0, 9.81], [-1.0, 0.0, 9.81], [0.0, 2.0, 11.81], [0.0, -2.0, 7.81]])
    # minus the per-axis mean (0, 0, 9.81): x² 1 + 1, y² 4 + 4, z² 4 + 4
    assert imu_energy_density(a) == pytest.approx(18.0)
    assert math.isnan(imu_energy_density(None))


def test_vibration_cost_counts_only_excursions_outside_the_reference_range():
    hip = np.array([[0.0, 0.1, -0.3, 0.2], [0.5, 0.0, 0.0, 0.0]])
    lo, hi = np.full(4, -0.1), np.full(4, 0.1)
    # row 1: 0 + 0 + 0.2 + 0.1; row 2: 0.4 + 0 + 0 + 0
    assert vibration_cost(hip, lo, hi) == pytest.approx(0.7)


def test_episode_metrics_has_the_fields_of_metrics_json():
    ep = Episode(
        np.array([0.0, 1.0]),
        np.array([[0.0, 0.0], [1.0, 0.0]]),
        np.zeros((2, 3)),
        np.zeros((2, 4)),
        (0.0, 0.0),
        (2.0, 0.0),
        False,
        "stuck",
    )
    m = episode_metrics(ep, np.full(4, -1.0), np.full(4, 1.0))
    assert m == {
        "success": False,
        "failure": "stuck",
        "normalized_trajectory_length": 0.5,
        "normalized_trajectory_length_cycle": 0.5,
        "imu_energy_density": 0.0,
        "imu_energy_per_metre": 0.0,
        "vibration_cost": 0.0,
        "vibration_cost_trot_reference": 0.0,
        "duration_s": 1.0,
        "path_length_m": 1.0,
        "path_length_cycle_m": 1.0,
    }


def test_the_cycle_averaged_path_drops_the_sway_by_hand():
    from amco_cli.runtime.metrics import cycle_averaged, normalized_trajectory_length_cycle

    # 10 m at 0.2 m/s, 50 Hz, swaying ±3 cm sideways at the crawl's 1 Hz: the raw track is longer than 10 m
    t = np.arange(0.0, 50.0 + 1e-9, 0.02)
    xy = np.stack([0.2 * t, 0.03 * np.sin(2 * np.pi * t)], axis=1)
    ep = Episode(t, xy, None, np.zeros((len(t), 4)), (0.0, 0.0), (10.0, 0.0), True)
    assert normalized_trajectory_length(ep) > 1.05  # the sway counted as path (0.12 m sideways a cycle)
    assert normalized_trajectory_length_cycle(ep) == pytest.approx(1.0, abs=0.003)
    smooth = cycle_averaged(t, xy)
    np.testing.assert_allclose([smooth[0], smooth[-1]], [xy[0], xy[-1]], atol=1e-12)  # the ends stay
    # by hand, 5 samples at 1 s apart with a 2 s window: the middle averages 3, its neighbours 3, the ends 1
    t5 = np.arange(5.0)
    xy5 = np.array([[0.0, 0.0], [1.0, 3.0], [2.0, 0.0], [3.0, 3.0], [4.0, 0.0]])
    np.testing.assert_allclose(cycle_averaged(t5, xy5), [[0, 0], [1, 1], [2, 2], [3, 1], [4, 0]])


def test_imu_energy_per_metre_and_vibration_against_the_walked_gaits_own_range_by_hand():
    t = np.arange(4.0)
    xy = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [4.0, 0.0]])  # 4 m
    a = np.array([[1.0, 0.0, 9.81], [-1.0, 0.0, 9.81], [0.0, 2.0, 11.81], [0.0, -2.0, 7.81]])  # E = 18
    hip = np.array([[0.3, 0.0, 0.0, 0.0], [0.3, 0.0, 0.0, 0.0], [0.3, 0.0, 0.0, 0.0], [0.3, 0.0, 0.0, 0.0]])
    gait = np.array(["trot", "crawl", "crawl", "amble"])
    ep = Episode(t, xy, a, hip, (0.0, 0.0), (4.0, 0.0), True, gait=gait)
    trot = (np.full(4, -0.1), np.full(4, 0.1))
    ranges = {"trot": trot, "crawl": (np.full(4, -0.5), np.full(4, 0.5))}  # amble: no range of its own
    m = episode_metrics(ep, *trot, ranges)
    assert m["imu_energy_density"] == pytest.approx(18.0)
    assert m["imu_energy_per_metre"] == pytest.approx(18.0 / 4.0)
    # against trot's range every sample leaves it by 0.2; crawl's range holds 0.3; amble falls back to trot's
    assert m["vibration_cost_trot_reference"] == pytest.approx(0.8)
    assert m["vibration_cost"] == pytest.approx(0.2 + 0.0 + 0.0 + 0.2)
