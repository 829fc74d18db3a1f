"""The collection's heading hold: the instantaneous law on a low-passed pose (amco_cli.app.collect.HeadingHold)."""

import numpy as np
import pytest

from amco_cli.app.collect import HeadingHold, _heading_hold
from amco_cli.core.datatypes import Observation


def obs_at(y: float, yaw: float) -> Observation:
    return Observation(t=0.0, joint_position=np.zeros(12), joint_velocity=np.zeros(12), joint_torque=np.zeros(12),
                       foot_contact=np.ones(4, bool), battery_current=0.0, battery_voltage=0.0, pose=(0.0, y, yaw))


def test_the_first_pose_is_taken_as_it_is():
    hold = HeadingHold(0.02)
    assert hold(obs_at(0.1, 0.02)) == pytest.approx(_heading_hold(obs_at(0.1, 0.02)))  # -0.08 - 0.03


def test_a_step_in_the_pose_moves_the_filter_by_its_gain():
    hold = HeadingHold(0.02, tau_s=1.0)
    hold(obs_at(0.0, 0.0))
    a = 0.02 / 1.02  # the gain per step
    assert hold(obs_at(0.0, 0.1)) == pytest.approx(-1.5 * 0.1 * a)
    assert hold(obs_at(0.0, 0.1)) == pytest.approx(-1.5 * 0.1 * (a + a * (1 - a)))


def test_a_sway_at_the_crawl_frequency_is_damped_and_a_drift_is_not():
    hold = HeadingHold(0.02, tau_s=1.0)
    t = np.arange(0, 20, 0.02)
    sway = [hold(obs_at(0.0, 0.01 * np.sin(2 * np.pi * 1.0 * ti))) for ti in t]
    raw = [_heading_hold(obs_at(0.0, 0.01 * np.sin(2 * np.pi * 1.0 * ti))) for ti in t]
    # first order at 1 Hz, tau 1 s: |H| = 1 / sqrt(1 + (2π)²) = 0.157
    assert np.std(sway[500:]) / np.std(raw[500:]) == pytest.approx(0.157, abs=0.01)
    hold = HeadingHold(0.02, tau_s=1.0)
    drift = [hold(obs_at(0.0, 0.05)) for _ in range(500)]  # 10 s of a constant heading error
    assert drift[-1] == pytest.approx(-1.5 * 0.05, rel=1e-3)
