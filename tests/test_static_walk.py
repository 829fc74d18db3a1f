"""The crawl as a static walk (backends/amco_pybullet/static_walk.py): its geometry and force law against values
computed by hand, then the walk itself in the simulator: the body over three loaded feet before a leg lifts, one
leg at a time, and a swing that clears the soil a foot sank into (issue 40's method-free check, small)."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from amco_pybullet.legs import HIP_LIST as _HIP_LIST
from amco_pybullet.legs import leg_fk
from amco_pybullet.locomotion import GaitController
from amco_pybullet.static_walk import min_jerk_step, stance_forces, support_target, triangle_margin

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))

TRI = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]


def test_triangle_margin_is_the_distance_to_the_nearest_edge():
    assert triangle_margin(0.25, 0.25, TRI) == pytest.approx(0.25)
    assert triangle_margin(0.25, 0.25, list(reversed(TRI))) == pytest.approx(0.25)  # either orientation
    assert triangle_margin(0.45, 0.3, TRI) == pytest.approx((1.0 - 0.75) / math.sqrt(2.0))
    assert triangle_margin(-0.1, 0.5, TRI) == pytest.approx(-0.1)  # outside: negative
    # a drift of 0.2 along x carries (0.25, 0.25) to (0.45, 0.25): 0.3 / √2 from the hypotenuse
    assert triangle_margin(0.25, 0.25, TRI, (0.2, 0.0)) == pytest.approx(0.3 / math.sqrt(2.0))


def test_support_target_is_the_nearest_point_with_the_margin():
    assert support_target(0.2, 0.3, TRI, 0.1, (0.0, 0.0)) == pytest.approx((0.2, 0.3))  # already inside
    assert support_target(-1.0, 0.3, TRI, 0.1, (0.0, 0.0)) == pytest.approx((0.1, 0.3))
    # x + y ≤ 1 − 0.1·√2 on the hypotenuse: (1, 1) projects onto its middle
    half = (1.0 - 0.1 * math.sqrt(2.0)) / 2.0
    assert support_target(1.0, 1.0, TRI, 0.1, (0.0, 0.0)) == pytest.approx((half, half))
    # every foot ≥ 30 % by statics: x ≥ 0.3, y ≥ 0.3, x + y ≤ 0.7; (0.3, 0.3) has barycentric (0.4, 0.3, 0.3)
    assert support_target(-1.0, 0.3, TRI, 0.05, (0.0, 0.0), share=0.3) == pytest.approx((0.3, 0.3))
    # a drift of 0.1 along +x: the hypotenuse moves in by 0.1/√2, so x + y ≤ 0.9 − 0.1·√2 ... for the drifted point
    x, y = support_target(1.0, 0.0, TRI, 0.05, (0.1, 0.0))
    assert triangle_margin(x + 0.1, y, TRI) == pytest.approx(0.05)
    # no room left: the incentre
    inc = support_target(5.0, 5.0, TRI, 0.4, (0.0, 0.0))
    r = (2.0 - math.sqrt(2.0)) / 2.0
    assert inc == pytest.approx((r, r))


def test_min_jerk_step_from_rest():
    p, v, a = min_jerk_step(0.0, 0.0, 0.0, 1.0, 1.0, 0.5)
    assert (p, v, a) == pytest.approx((0.5, 1.875, 0.0), abs=1e-12)  # 10u³ − 15u⁴ + 6u⁵ and its rates at u = ½
    p, v, a = min_jerk_step(0.0, 0.0, 0.0, 1.0, 1.0, 1.0)
    assert (p, v, a) == pytest.approx((1.0, 0.0, 0.0), abs=1e-12)


def test_leg_fk_inverts_the_controllers_ik_and_its_jacobian_is_the_derivative():
    c = GaitController()
    sv = c._sv
    sv.targets = [(0.2, 0.14, 0.0, 1.0), (0.15, -0.12, 0.01, 1.0), (-0.2, 0.10, -0.02, 1.0), (-0.17, -0.15, 0.0, 1.0)]
    sv.z0, sv.c_roll, sv.c_pitch = -0.27, 0.0, 0.0
    c._leg_ik()
    for i in range(4):
        q = np.array(sv.q_des[3 * i:3 * i + 3])
        p, jac = leg_fk(*q, _HIP_LIST[i][3])
        assert p == pytest.approx(sv.legs[i][:3], abs=1e-9)
        for k in range(3):
            dq = np.zeros(3)
            dq[k] = 1e-6
            p2, _ = leg_fk(*(q + dq), _HIP_LIST[i][3])
            assert (np.array(p2) - np.array(p)) / 1e-6 == pytest.approx(jac[k], abs=1e-5)


def test_stance_forces_carry_the_weight_with_support_first():
    feet = [(0, 1.0, 0.1, 0.0), (2, 1.0, -0.1, 0.1), (3, 1.0, -0.1, -0.1)]  # fl, hl, hr around the COM
    assert stance_forces(feet, 100.0, 0.0, 0.0) == pytest.approx([50.0, 0.0, 25.0, 25.0], abs=0.05)
    # a roll moment of 10 N·m asks hl − hr = 100 N: hr would go to −25; support first keeps it at 10 N (α = 0.3)
    assert stance_forces(feet, 100.0, 10.0, 0.0, f_min=10.0) == pytest.approx([50.0, 0.0, 40.0, 10.0], abs=0.05)


def test_stance_forces_on_four_feet_raise_the_lightest_foot_along_the_twist():
    """Four feet at (±0.2, ±0.1) m, the COM at the centroid of fl, fr, hl — where the walk holds it for hr's swing,
    and where hr has just landed. The least-norm share f = 25 + b·X + c·Y (Σf·x = Σf·y = 0 about the COM at
    (0.2/3, 0.1/3): b = 100·cx/0.16, c = 100·cy/0.04) gives 41.67 / 25 / 25 / 8.33 N; with f_min = 15 the twist
    (+1, −1, −1, +1: no change of total or moment) raises hr by 6.67 N and fl with it."""
    cx, cy = 0.2 / 3.0, 0.1 / 3.0
    feet = [(0, 1.0, 0.2 - cx, 0.1 - cy), (1, 1.0, 0.2 - cx, -0.1 - cy), (2, 1.0, -0.2 - cx, 0.1 - cy),
            (3, 1.0, -0.2 - cx, -0.1 - cy)]
    assert stance_forces(feet, 100.0, 0.0, 0.0) == pytest.approx([125 / 3, 25.0, 25.0, 25 / 3], abs=0.01)
    f = stance_forces(feet, 100.0, 0.0, 0.0, f_min=15.0)
    assert f == pytest.approx([145 / 3, 55 / 3, 55 / 3, 15.0], abs=0.01)
    assert sum(fi * x for fi, (_, _, x, _) in zip(f, feet, strict=True)) == pytest.approx(0.0, abs=1e-3)
    assert sum(fi * y for fi, (_, _, _, y) in zip(f, feet, strict=True)) == pytest.approx(0.0, abs=1e-3)
    # every foot already over f_min: nothing moves
    centred = [(i, 1.0, x + cx, y + cy) for i, _, x, y in feet]
    assert stance_forces(centred, 100.0, 0.0, 0.0, f_min=15.0) == pytest.approx([25.0] * 4, abs=0.01)
    # a foot whose share ramps (weight < 1) is bound at 0 only: hr ramping in gets no f_min
    ramp = [*feet[:3], (3, 0.5, -0.2 - cx, -0.1 - cy)]
    f = stance_forces(ramp, 100.0, 0.0, 0.0, f_min=15.0)
    assert f[3] < 15.0 and f == pytest.approx(stance_forces(ramp, 100.0, 0.0, 0.0), abs=1e-9)


def _crawl_log(scenario: dict, seconds: float, seed: int = 0):
    """The crawl at its navigation speed along y = 0, logged every physics step (tools/probe_crawl.StepLog)."""
    import probe_crawl as pc
    from amco_pybullet.backend import PybulletBackend

    from amco_cli.app.collect import _heading_hold
    from amco_cli.core.config import load_config
    from amco_cli.core.datatypes import Command, Gait
    from amco_cli.planning.planner import navigation_speed

    cfg = load_config(overrides=["backend.pybullet.camera_hz=0"])
    b = PybulletBackend(cfg)
    try:
        o = b.reset(scenario, seed)
        log = pc.StepLog(b)
        v = navigation_speed(cfg.planner, "crawl")
        while o.t < seconds:
            o = b.step(Command(v, _heading_hold(o), Gait.CRAWL))
            assert b.truth().failure is None, (o.t, o.pose)
        return log.rows, b.robot.MASS * 9.81, float(o.pose[0])
    finally:
        b.close()


def test_the_crawl_lifts_a_leg_only_over_three_loaded_feet():
    """On flat concrete every swing is one leg's, with the whole robot's COM ≥ 2 cm inside the other three feet's
    triangle throughout, and at every lift-off those three carry ≥ 15 % of the weight each. The clock crawl this
    replaced kept the COM 0.7 cm inside at the median, −0.3 cm at worst (docs/scenarios.md)."""
    import probe_crawl as pc

    rows, weight, x = _crawl_log(pc.flat_course("concrete"), 10.0)
    swings = pc.swings(rows, weight, 2.0)
    assert len(swings) >= 8 and x > 0.5, (len(swings), x)
    assert all(sum(sw) <= 1 for *_, sw in rows[1000:])  # one foot at a time
    assert min(s["margin"] for s in swings) >= 0.02, [round(s["margin"], 3) for s in swings]
    lifts = [k for k in range(1001, len(rows)) if sum(rows[k][4]) == 1 and sum(rows[k - 1][4]) == 0]
    assert lifts
    for k in lifts:
        leg = rows[k][4].index(True)
        load = rows[k - 1][1]
        assert all(load[i] >= 0.15 * weight for i in range(4) if i != leg), (rows[k][0], load.round(1))


@pytest.mark.parametrize("material", ["concrete", "sand"])
def test_every_crawl_swing_keeps_three_feet_loaded(material):
    """Issue 40's load check, small: through every swing of a 12 s crawl the three other feet each carry ≥ 15 % of the
    weight for ≥ 95 % of the swing's time. The static walk before the force tracking, the centroid and the twist met
    it on 33 % of concrete swings and 4 % of sand's (docs/scenarios.md "The load check met")."""
    import probe_crawl as pc

    rows, weight, x = _crawl_log(pc.flat_course(material), 12.0)
    swings = pc.swings(rows, weight, 2.0)
    assert len(swings) >= 10 and x > 0.6, (len(swings), x)
    shares = [s["loaded"] / s["n"] for s in swings]
    assert min(shares) >= 0.95, [round(v, 2) for v in shares]


def test_a_sunk_foot_clears_the_bog_it_swings_out_of():
    """In a bog of wet sandy loam whose firm layer lies 6 cm down every toe's swing apex is ≥ 3 cm above the soil's
    surface (the clock crawl's hind toes never left it: −0.7 … −2.7 cm)."""
    import probe_crawl as pc

    scenario = pc.bank_course(0.06)
    scenario["start"] = [1.2, 0.0, 0.0]  # the bog from 1.5 m: in it within a few steps
    rows, weight, x = _crawl_log(scenario, 16.0)
    bog = [s for s in pc.swings(rows, weight, 2.0) if pc.BOG[0] + 0.1 < s["x"] < pc.BOG[1] - 0.1]
    assert len(bog) >= 4, (len(bog), x)
    assert min(s["apex"] for s in bog) >= 0.03, [round(s["apex"], 3) for s in bog]


def _walk_then_turn(terrain: str, seed: int, until: float, read) -> tuple[float, float, list, str | None]:
    """Crawl at 0.09 m/s for 6 s, then turn in place (v = 0, ω = 0.2 rad/s) until ``until`` or a failure; returns the
    yaw at the turn's start and at its end, ``read(walk)`` at every turning step, and the failure."""
    from amco_cli.core.config import load_config
    from amco_cli.core.datatypes import Command, Gait
    from amco_cli.core.plugins import load_backend

    sim = load_backend("pybullet", load_config(overrides=["backend.pybullet.camera_hz=0"]))
    inner = getattr(sim, "_inner", sim)
    try:
        obs = sim.reset(f"terrain:{terrain}", seed)
        while obs.t < 6.0:
            obs = sim.step(Command(0.09, 0.0, Gait.CRAWL))
        yaw0, seen = obs.pose[2], []
        while obs.t < until and sim.truth().failure is None:
            obs = sim.step(Command(0.0, 0.2, Gait.CRAWL))
            seen.append(read(inner.controller.walk))
        return yaw0, obs.pose[2], seen, sim.truth().failure
    finally:
        sim.close()


def test_a_crawl_told_to_turn_in_place_on_mud_never_steps_back_and_stands():
    """A walk at 0.09 m/s, then v = 0, ω = 0.2 rad/s (what the DWA commands before a puddle): the speed correction
    planned a 4.4 cm backward step there and the crawl fell on mud within 2 s on 6 of 6 seeds (RFC's fall in scenario4
    seed 3); the steps' progress now stays ≥ 0 under a command ≥ 0 and the robot turns in place."""
    yaw0, yaw1, progress, failure = _walk_then_turn("mud", 3, 10.0, lambda w: w.progress)
    assert failure is None and min(progress) >= 0.0
    # it turns: 0.23 rad in these 4 s before the load check's changes, 0.17 since (a turn at most YAW_RATE_MAX over a
    # shift, the unload held T_CARRY: longer steps; docs/scenarios.md "The load check met")
    assert yaw1 - yaw0 > 0.1


def test_a_crawl_turning_in_place_on_rocks_stands_its_turn_bounded():
    """A walk, then a turn in place at ω = 0.2 rad/s on rocks (seed 0): 0.13 rad a step fell at 9.5 s; the step's turn
    is bounded by YAW_STEP_MAX and the robot turns, slower, and stands."""
    from amco_pybullet.static_walk import StaticWalk

    yaw0, yaw1, turns, failure = _walk_then_turn("rocks", 0, 12.0, lambda w: abs(w.yaw_step))
    assert failure is None
    assert max(turns) <= StaticWalk.YAW_STEP_MAX
    assert math.remainder(yaw1 - yaw0, 2 * math.pi) > 0.2  # it turns
