"""The trunk meets the soil (issue 29): Bekker's plate law and Janosi-Hanamoto shear on the trunk's bottom face,
the failure rules that read it (sunk: high-centred; fallen: measured above the rigid ground), and a trot walking
into mud whose firm layer is deeper than its legs clear.

Hand values: sandy loam 32 % (Wong 2008: k_c 0.77 kN/m^(n+1), k_phi 51.91 kN/m^(n+2), n 0.5, c 5.17 kPa,
φ 11°, K 0.02 m); the A1's trunk box 0.267 × 0.194 m, 12 points of 0.0043165 m² each.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from amco_pybullet.backend import PybulletBackend
from amco_pybullet.soil import (
    KEQ,
    N_COLS,
    SLIN,
    SOFT,
    TANPHI,
    TRUNK_BOX,
    TRUNK_COM,
    C,
    K,
    N,
    TrunkSoil,
    s_lin,
    trunk_points,
)

from amco_cli import Command, Gait
from amco_cli.core.config import load_config

KEQ_TRUNK = 0.77e3 / 0.194 + 51.91e3  # k_c/b + k_phi at b = the trunk's width: 55,879.07 N/m^2.5
A_POINT = 0.267 * 0.194 / 12  # 0.00431650 m²


def mud_row() -> list[float]:
    row = [0.0] * N_COLS
    row[SOFT], row[KEQ], row[N] = 1.0, KEQ_TRUNK, 0.5
    row[C], row[TANPHI], row[K] = 5.17e3, math.tan(math.radians(11.0)), 0.02
    row[SLIN] = s_lin(KEQ_TRUNK, 0.5, A_POINT)
    return row


def test_plate_points_share_the_trunk_bottom():
    pts = np.array(trunk_points())
    assert pts.shape == (12, 3)
    assert TrunkSoil().point_area == pytest.approx(A_POINT, rel=1e-12)
    # the grid is centred on the box (the link frame), which sits TRUNK_COM from the base (inertial) frame
    assert pts[:, :2].mean(axis=0) == pytest.approx(-TRUNK_COM[:2], abs=1e-12)
    assert pts[:, 2] == pytest.approx(-TRUNK_BOX[2] / 2 - TRUNK_COM[2], abs=1e-12)
    assert pts[:, 0].max() - pts[:, 0].min() == pytest.approx(0.267 * 3 / 4)


def test_a_plate_point_pressed_in_carries_bekkers_load():
    """Pressed 1 cm into sandy loam 32 %: F = (k_c/b + k_phi)·A·√s = 55,879.07 × 0.0043165 × 0.1 = 24.12 N."""
    law = TrunkSoil()
    row = [mud_row()] * 12
    for k in range(1, 21):  # slowly down to 1 cm (every point level, no velocity: no damping)
        z = -0.0005 * k
        pts = [(x, y, z) for x, y, _ in law.points]
        forces = law.step(pts, [(0.0, 0.0, 0.0)] * 12, row)
    assert forces[0][2] == pytest.approx(24.12, abs=0.01)
    assert law.load == pytest.approx(12 * 24.12, abs=0.2)
    assert law.engaged


def test_a_loaded_plate_sliding_is_held_by_the_shear_law():
    """Sliding 0.2 m (10 K) at 1 cm sinkage: τ_max·A = c·A + F·tanφ = 22.32 + 24.12 × 0.1944 = 27.01 N a point."""
    law = TrunkSoil()
    row = [mud_row()] * 12
    for k in range(1, 21):
        law.step([(x, y, -0.0005 * k) for x, y, _ in law.points], [(0.0, 0.0, 0.0)] * 12, row)
    for k in range(1, 401):  # 0.5 mm a step along x
        dx = 0.0005 * k
        forces = law.step([(x + dx, y, -0.01) for x, y, _ in law.points], [(0.0, 0.0, 0.0)] * 12, row)
    fx, fy, fz = forces[0]
    assert fz == pytest.approx(24.12, abs=0.01)
    assert -fx == pytest.approx(27.01 * (1 - math.exp(-10)), rel=0.02)
    assert fy == pytest.approx(0.0, abs=1e-9)


def test_the_plate_is_clear_of_rigid_ground():
    law = TrunkSoil()
    rigid = [0.0] * N_COLS
    rigid[K], rigid[SLIN] = 0.02, 1e-6
    forces = law.step([(x, y, -0.01) for x, y, _ in law.points], [(0.0, 0.0, 0.0)] * 12, [rigid] * 12)
    assert all(f == (0.0, 0.0, 0.0) for f in forces) and law.load == 0.0


def test_world_points_rotate_and_move_with_the_base():
    law = TrunkSoil()
    yaw = math.pi / 2  # base turned 90° left, spinning at 1 rad/s about z
    rot = [[math.cos(yaw), -math.sin(yaw), 0.0], [math.sin(yaw), math.cos(yaw), 0.0], [0.0, 0.0, 1.0]]
    pts, vels = law.world_points([1.0, 2.0, 0.3], rot, [0.5, 0.0, 0.0], [0.0, 0.0, 1.0])
    bx, by, bz = law.points[0]
    assert pts[0] == pytest.approx((1.0 - by, 2.0 + bx, 0.3 + bz))
    assert vels[0] == pytest.approx((0.5 - bx, -by, 0.0))  # v + ω × r, r = (−by, bx, bz)


MUD = {"name": "deep", "bounds": [-3, 14, -3, 3], "base": "concrete", "start": [0, 0, 0], "goal": [12, 0],
       "time_limit_s": 60, "stuck_s": 10, "obstacles": [],
       "patches": [{"material": "mud", "rect": [1, 11, -2, 2], "name": "deep-mud",
                    "physics": {"soil_depth": 0.35, "drag": 150.0, "friction": 0.35}}]}


@pytest.fixture(scope="module")
def sim():
    s = PybulletBackend(load_config(overrides=["backend.pybullet.camera_hz=0"]))
    yield s
    s.close()


def test_world_gives_the_trunk_its_own_bekker_rows(sim):
    sim.reset(MUD, 0)
    row = sim.world.trunk_rows([(5.0, 0.0, 0.0)])[0]
    foot = sim.world.soil_rows([(5.0, 0.0, 0.0)])[0]
    scale = foot[KEQ] / (0.77e3 / 0.02 + 51.91e3)  # the patch's soil_scale (its seeded jitter), the same for both
    assert 0.8 < scale < 1.2
    assert row[SOFT] == 1.0 and row[KEQ] == pytest.approx(KEQ_TRUNK * scale, rel=1e-9)
    assert row[C] == pytest.approx(foot[C]) and row[7] == 0.0 and foot[7] > 100.0  # drag on the legs only


def test_a_low_trunk_is_a_fall_only_above_rigid_ground(sim):
    """Base 0.10 m up: 0.45 m above the firm layer of 35 cm of mud (not a fall), on concrete a fall."""
    for x, fallen in ((5.0, False), (-1.0, True)):
        sim.reset(MUD, 0)
        st = sim._state
        low = dataclasses.replace(st, base_pos=np.array([x, 0.0, 0.10]))
        sim._check_failures(low)
        assert sim.termination() == ("fallen" if fallen else None)


def test_sunk_is_the_soil_carrying_the_trunk_for_a_second(sim):
    sim.reset(MUD, 0)
    weight = sim.robot.MASS * 9.81
    st = dataclasses.replace(sim._state, base_pos=np.array([5.0, 0.0, 0.06]))
    sim.trunk_soil.law._normal = [0.6 * weight / 12] * 12  # 60 % of the weight on the plate
    sim._check_failures(st)
    sim.t += 0.98
    sim._check_failures(st)
    assert sim.termination() is None
    sim.t += 0.02
    sim._check_failures(st)
    assert sim.termination() == "sunk"
    sim.reset(MUD, 0)
    sim.trunk_soil.law._normal = [0.4 * weight / 12] * 12  # 40 %: the legs still carry most of it
    for _ in range(3):
        sim._check_failures(st)
        sim.t += 1.0
    assert sim.termination() is None


def test_a_trot_into_mud_deeper_than_its_legs_clear_fails_and_the_trunk_meets_it(sim):
    """35 cm of sandy loam 32 % over the firm layer: two stance toes at ~61 N each sink (61 / 0.001257 / 90,410)²
    = 0.29 m on Bekker's curve; the trot sinks that deep and the trunk reaches the soil."""
    sim.reset(MUD, 0)
    load, sink = 0.0, 0.0
    for _ in range(20 * 50):
        sim.step(Command(0.4, 0.0, Gait.TROT))
        load, sink = max(load, sim.trunk_soil.load), max(sink, float(sim.soil.sinkage.max()))
        if sim.termination():
            break
    assert sim.termination() in ("fallen", "sunk", "stuck")
    assert sink > 0.2 and load > 0.0
    assert sim._state.base_pos[0] < 4.0  # it did not get across


@pytest.mark.parametrize("depth, reached", [(0.05, True), (0.35, False)])
def test_inbuilt_in_mech_dusk_reaches_the_goal_over_5_cm_and_not_over_35(depth, reached):
    """Issue 29's check, seed 0: the deep mud's firm layer 5 cm down is crossed, 35 cm down is a failure."""
    from amco_cli.core.config import method_config_path
    from amco_cli.core.files import read_yaml
    from amco_cli.core.resources import resource
    from amco_cli.planning.navigator import Navigator
    from amco_cli.runtime.episode import run_episode

    sc = read_yaml(resource("configs/scenarios/mech_dusk.yaml"))
    (patch,) = [q for q in sc["patches"] if q["name"] == "deep-mud"]
    patch["physics"]["soil_depth"] = depth
    cfg = load_config([method_config_path("inbuilt")], ["backend.pybullet.camera_hz=0"])
    nav = Navigator.from_config(cfg, 0.02)
    sim = PybulletBackend(cfg)
    try:
        r = run_episode(sim, nav, nav.model, cfg.episode, scenario=sc, seed=0)
    finally:
        sim.close()
    assert r.success is reached, r.failure
    if not reached:
        assert r.failure in ("fallen", "sunk", "stuck")
