"""The A1 robot wrapper and the gait controller on flat ground (PyBullet DIRECT, a few seconds simulated each)."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pybullet_data
import pytest
from amco_pybullet.locomotion import NOMINAL_FEET, GaitController
from amco_pybullet.robot import (
    SPOT_ORDER,
    STAND_Q,
    TIME_STEP,
    TORQUE_LIMIT,
    A1Robot,
    configure_physics,
)

COMMANDS = {"trot": 0.5, "amble": 0.4, "crawl": 0.09}  # the crawl: a static walk, 0.09 m/s at most


@pytest.fixture()
def world():
    c = p.connect(p.DIRECT)
    configure_physics(c)
    p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=c)
    plane = p.loadURDF("plane.urdf", physicsClientId=c)
    p.changeDynamics(plane, -1, lateralFriction=0.8, physicsClientId=c)
    yield c
    p.disconnect(c)


def walk(c: int, seconds: float, v, omega: float, gait, start_yaw: float = 0.0) -> np.ndarray:
    """Walk and log (vx heading frame, yaw rate, roll, pitch, z, x, y) per step; ``v`` and ``gait`` may be
    functions of t."""
    robot = A1Robot(c, start_yaw=start_yaw)
    ctrl = GaitController(TIME_STEP)
    n = round(seconds / TIME_STEP)
    log = np.zeros((n, 7))
    for k in range(n):
        t = k * TIME_STEP
        s = robot.read_state()
        g = gait(t) if callable(gait) else gait
        robot.apply_torques(ctrl.torques(t, s, v(t) if callable(v) else v, omega, g))
        p.stepSimulation(physicsClientId=c)
        roll, pitch, yaw = p.getEulerFromQuaternion(s.base_quat)
        vx = math.cos(yaw) * s.base_lin_vel[0] + math.sin(yaw) * s.base_lin_vel[1]
        log[k] = (vx, s.base_ang_vel[2], roll, pitch, s.base_pos[2], s.base_pos[0], s.base_pos[1])
    p.removeBody(robot.body_id, physicsClientId=c)
    return log


def assert_upright(log: np.ndarray) -> None:
    assert log[:, 4].min() > 0.2
    assert np.abs(log[:, 2:4]).max() < math.radians(25)


def test_spot_order_names_and_links(world):
    robot = A1Robot(world)
    assert len(SPOT_ORDER) == 12 and SPOT_ORDER[:3] == ("fl.hx", "fl.hy", "fl.kn") and SPOT_ORDER[-1] == "hr.kn"
    a1 = {"fl": "FL", "fr": "FR", "hl": "RL", "hr": "RR"}
    part = {"hx": "hip", "hy": "upper", "kn": "lower"}
    for name, j in zip(SPOT_ORDER, robot.joint_ids, strict=True):
        leg, joint = name.split(".")
        assert p.getJointInfo(robot.body_id, j, physicsClientId=world)[1].decode() == f"{a1[leg]}_{part[joint]}_joint"
    for leg, toe, calf in zip(("fl", "fr", "hl", "hr"), robot.foot_links, robot.lower_leg_links, strict=True):
        assert p.getJointInfo(robot.body_id, toe, physicsClientId=world)[12].decode() == f"{a1[leg]}_toe"
        assert p.getJointInfo(robot.body_id, calf, physicsClientId=world)[12].decode() == f"{a1[leg]}_lower"
    assert 12.0 < robot.MASS < 13.0


def test_moving_one_joint_moves_the_expected_foot(world):
    robot = A1Robot(world, start_pos=(0.0, 0.0, 1.0))

    def feet(q):
        for j, qq in zip(robot.joint_ids, q, strict=True):
            p.resetJointState(robot.body_id, j, float(qq), physicsClientId=world)
        ls = p.getLinkStates(robot.body_id, robot.foot_links, computeForwardKinematics=1, physicsClientId=world)
        return np.array([s[4] for s in ls])

    base = feet(STAND_Q)
    assert (base[[0, 1], 0] > 0).all() and (base[[2, 3], 0] < 0).all()  # fl, fr in front
    assert (base[[0, 2], 1] > 0).all() and (base[[1, 3], 1] < 0).all()  # fl, hl on the left
    for i, name in enumerate(SPOT_ORDER):
        q = STAND_Q.copy()
        q[i] += 0.3
        moved = np.linalg.norm(feet(q) - base, axis=1) > 1e-3
        assert moved.tolist() == [k == i // 3 for k in range(4)], name
    # signs: +hx moves the foot to +y on both sides, +hy swings the foot backwards
    q = STAND_Q.copy()
    q[SPOT_ORDER.index("fr.hx")] += 0.2
    q[SPOT_ORDER.index("hl.hy")] += 0.2
    d = feet(q) - base
    assert d[1, 1] > 0.02 and d[2, 0] < -0.02


def test_read_state_and_torque_clip(world):
    robot = A1Robot(world)
    for _ in range(300):
        s = robot.read_state()
        robot.apply_torques(200.0 * (STAND_Q - s.q) - 3.0 * s.dq)
        p.stepSimulation(physicsClientId=world)
    s = robot.read_state()
    assert s.q.shape == s.dq.shape == s.tau.shape == (12,)
    assert s.foot_pos.shape == (4, 3) and s.foot_contact.dtype == bool
    assert s.foot_contact.all()
    assert 0.25 < s.base_pos[2] < 0.33
    tau = robot.apply_torques(np.full(12, 100.0))
    assert np.allclose(tau, TORQUE_LIMIT)
    assert np.allclose(robot.read_state().tau, TORQUE_LIMIT)


@pytest.mark.parametrize("gait", ["trot", "amble", "crawl"])
def test_gait_tracks_speed_on_flat(world, gait):
    v = COMMANDS[gait]
    log = walk(world, 6.0, v, 0.0, gait)
    assert_upright(log)
    mean_v = log[round(1.0 / TIME_STEP) :, 0].mean()
    assert abs(mean_v - v) < 0.25 * v, mean_v


@pytest.mark.parametrize("omega", [0.3, -0.3])
def test_turn_rate(world, omega):
    log = walk(world, 5.0, 0.3, omega, "trot", start_yaw=0.5)
    assert_upright(log)
    w = log[round(1.5 / TIME_STEP) :, 1].mean()
    assert np.sign(w) == np.sign(omega) and abs(w - omega) < 0.35 * abs(omega), w


def test_gait_switches_while_walking(world):
    def gait(t):
        return "trot" if t < 2.0 else "amble" if t < 4.0 else "crawl" if t < 6.0 else "trot"

    log = walk(world, 8.0, 0.2, 0.0, gait)
    assert_upright(log)
    assert abs(log[-round(1.0 / TIME_STEP) :, 0].mean() - 0.2) < 0.05


def test_crawl_to_trot_switch_while_turning_and_speeding_up(world):
    """A crawl -> trot switch at the start of the crawl clock's cycle (t = 3 s), turning at 0.2 rad/s, the speed
    stepping 0.2 -> 0.6 -> 0.3 m/s as the planner does: it fell at t ≈ 3.8 s while the crawl sway, phased on the
    trot's offsets, still swayed the trunk (tools/probe_switches.py)."""
    log = walk(world, 5.0, lambda t: 0.2 if t < 3.0 else 0.6 if t < 3.5 else 0.3, 0.2,
               lambda t: "crawl" if t < 3.0 else "trot")
    assert_upright(log)


def test_deterministic(world):
    a = walk(world, 1.5, 0.4, 0.1, "amble")
    b = walk(world, 1.5, 0.4, 0.1, "amble")
    assert np.array_equal(a, b)


def test_unknown_gait_rejected(world):
    robot = A1Robot(world)
    with pytest.raises(ValueError):
        GaitController().torques(0.0, robot.read_state(), 0.1, 0.0, "gallop")


def test_crawl_crosses_concrete_to_mud_boundary():
    """The crawl used to tip over where rigid ground meets soft mud (seed 0, x ≈ 2.35 m, t ≈ 12 s)."""
    from amco_pybullet.backend import PybulletBackend

    from amco_cli.app.collect import _heading_hold
    from amco_cli.core.config import load_config
    from amco_cli.core.datatypes import Command, Gait

    scenario = {
        "name": "boundary",
        "bounds": [-3, 20, -5, 5],
        "base": "concrete",
        "start": [0, 0, 0],
        "goal": [10, 0],
        "stuck_s": 8,
        "patches": [{"material": "mud", "rect": [2, 20, -5, 5], "physics": {"drag": 0.0}}],
    }
    b = PybulletBackend(load_config(overrides=["backend.pybullet.camera_hz=0"]))
    try:
        o = b.reset(scenario, 0)
        while o.t < 40.0:  # (the static walk crawls at ~0.08 m/s)
            o = b.step(Command(0.1, _heading_hold(o), Gait.CRAWL))
            assert b.truth().failure is None, (o.t, o.pose)
        assert o.pose[0] > 2.6
    finally:
        b.close()


def test_stance_forces_balance_the_weight_about_the_com():
    """Three feet down: the feed-forward forces carry the weight with no moment about the whole robot's COM (the
    static share of a three-legged stance); four feet down, a foot at the end of its load ramp carries ~nothing."""
    c = GaitController()
    c.shift = [0.03, 0.03]  # the trunk swayed towards the front-left triangle
    cx, cy = 0.03 + c.COM_OFFSET[0], 0.03 + c.COM_OFFSET[1]
    targets = [(x, y, 0.0, 1.0) for x, y in NOMINAL_FEET.tolist()]
    f = c._stance_forces(targets, [1.0, 1.0, 1.0, 0.0], 100.0, 0.0, 0.0)  # hr in the air
    assert f[3] == 0.0 and min(f[:3]) > 0.0
    assert sum(f) == pytest.approx(100.0)
    assert sum(fi * (t[0] - cx) for fi, t in zip(f, targets, strict=True)) == pytest.approx(0.0, abs=0.05)
    assert sum(fi * (t[1] - cy) for fi, t in zip(f, targets, strict=True)) == pytest.approx(0.0, abs=0.05)
    f4 = c._stance_forces(targets, [1.0, 1.0, 1.0, c.LOAD_FLOOR], 100.0, 0.0, 0.0)  # hr about to lift
    assert f4[3] < 5.0 and sum(f4) == pytest.approx(100.0)


def test_switch_into_the_crawl_in_water_keeps_the_stride_in_reach():
    """Amble at 0.2, then 0.55 m/s through water (drag 160), then the crawl at 0.2 m/s, as the planner switches: the
    speed integral that the amble built against the drag made the crawl's 2.5× longer stride (duty / freq) reach
    0.3 m past a foot's nominal point, and the robot pitched over 1 s later (tools/probe_switches.py, water, seed 1).
    With the stride bounded by the leg's reach it stays upright and every stance foot stays in reach."""
    from amco_pybullet.backend import PybulletBackend

    from amco_cli.core.config import load_config
    from amco_cli.core.datatypes import Command, Gait

    scenario = {
        "name": "water", "bounds": [-12, 32, -12, 12], "base": "water", "start": [0, 0, 0], "goal": None,
        "time_limit_s": 1e9, "stuck_s": 4, "patches": [{"material": "water", "rect": [-12, 32, -12, 12]}],
        "obstacles": [],
    }
    b = PybulletBackend(load_config(overrides=["backend.pybullet.camera_hz=0"]))
    try:
        o = b.reset(scenario, 1)
        c = b.controller
        reach = 0.0
        switched, last = None, 0.0
        while o.t < 6.0:
            now = (c.clock - 1.0 / 3.0) % 1.0
            if switched is None and o.t >= 3.0 and now < last:
                switched = o.t
            last = now
            crawl = switched is not None
            o = b.step(Command(0.2 if crawl or o.t < 2.5 else 0.55, 0.0, Gait.CRAWL if crawl else Gait.AMBLE))
            assert b.truth().failure is None, o.t
            if crawl:
                reach = max(reach, *(abs(f[0] - n[0]) for f, n, s in zip(c.feet, NOMINAL_FEET, c.swing,
                                                                          strict=True) if not s))
        assert switched is not None and reach <= c.STRIDE_REACH + 0.03, reach
    finally:
        b.close()


def test_a_switch_into_the_crawl_hands_the_legs_to_the_static_walk(world):
    """Trot at 0.6 m/s for 2 s, then the crawl: the swings under way land, no other leg lifts, and the static walk
    takes the legs once every foot stands and the stance has settled; from then on one leg swings at a time. (The clock
    crawl re-sequenced the legs on the clock instead, and RFC fell in scenario4's deep mud about 1 s after its
    trot → crawl switch while a diagonal pair still swung together; docs/scenarios.md.)"""
    robot = A1Robot(world)
    ctrl = GaitController(TIME_STEP)
    taken, most = None, 0
    for k in range(round(5.0 / TIME_STEP)):
        t = k * TIME_STEP
        crawl = t >= 2.0
        s = robot.read_state()
        robot.apply_torques(ctrl.torques(t, s, 0.1 if crawl else 0.6, 0.0, "crawl" if crawl else "trot"))
        p.stepSimulation(physicsClientId=world)
        if crawl and taken is None and ctrl.walk.active:
            taken = t
        if taken is not None:
            most = max(most, sum(ctrl.swing))
    assert taken is not None and taken - 2.0 < ctrl.SETTLE_MAX_S, taken  # (0.58 s here: the trot stops and settles)
    assert most == 1
    s = robot.read_state()
    assert abs(p.getEulerFromQuaternion(s.base_quat)[0]) < 0.2 and s.base_pos[2] > 0.2


def test_rfc_switches_into_the_crawl_in_deep_mud_and_reaches_the_goal():
    """The eval's own episode that first showed the defect (RFC, scenario4, seed 3: it fell in the deep mud 1 s after
    its trot → crawl switch); the static walk takes the legs only once every foot stands, and it crawls on without a
    fall (at its 0.09 m/s it may not reach the goal in the scenario's 120 s)."""
    from amco_cli.evaluation.executors import EpisodeRunner
    from amco_cli.evaluation.plan import EpisodeSpec, EvalPlan

    runner = EpisodeRunner(EvalPlan(methods=["rfc"], scenarios=["scenario4"], seeds=[3]))
    try:
        rec = runner.run(EpisodeSpec("rfc", "scenario4", 3))
    finally:
        runner.close()
    assert rec["error"] is None and rec["failure"] in (None, "timeout"), rec["failure"]  # no fall (the static walk
    assert rec["ground"]["deep-mud"]["gait_share"]["crawl"] > 0.2  # crawls at 0.09 m/s: the goal may be out of time)


def _crawl_across_sand_into_grass(seconds: float) -> tuple[float, float, str | None]:
    """Crawl at 0.1 m/s from dry sand onto grass (the edge at x = 1 m, the grass's stems off, so only the ground
    differs); returns (x reached, the largest |roll| in degrees, the failure)."""
    from amco_pybullet.backend import PybulletBackend

    from amco_cli.app.collect import _heading_hold
    from amco_cli.core.config import load_config
    from amco_cli.core.datatypes import Command, Gait

    scenario = {
        "name": "sand-grass", "bounds": [-3, 12, -4, 4], "base": "sand", "start": [0, 0, 0], "goal": None,
        "time_limit_s": 1e9, "stuck_s": 100, "obstacles": [],
        "patches": [{"material": "sand", "rect": [-3, 1.0, -4, 4]},
                    {"material": "grass", "rect": [1.0, 12, -4, 4], "physics": {"drag": 0.0, "snag": 0.0}}],
    }
    b = PybulletBackend(load_config(overrides=["backend.pybullet.camera_hz=0"]))
    try:
        o = b.reset(scenario, 1)
        roll_max, failure = 0.0, None
        while o.t < seconds and failure is None:
            o = b.step(Command(0.1, _heading_hold(o), Gait.CRAWL))
            roll = p.getEulerFromQuaternion(b.robot.read_state().base_quat)[0]
            roll_max = max(roll_max, abs(math.degrees(roll)))
            failure = b.truth().failure
        return float(o.pose[0]), roll_max, failure
    finally:
        b.close()


def test_crawl_crosses_from_sand_onto_grass():
    """Hind feet sunk 4–5 cm in sand while the fore feet stand on the grass's firm soil tilt the plane of the stance
    feet; with every foot target in the trunk frame a landing fore foot is left above the grass, the next leg lifts
    onto a diagonal, and the crawl rolls over (ProNav and RFC, mech_gait seed 1, x ≈ 13.7 m; here seed 1 of a short
    course, which fell at 8.1 s, before the crawl's proportional attitude term, K_ATT_P_STATIC)."""
    x, roll_max, failure = _crawl_across_sand_into_grass(28.0)  # (the static walk crawls at ~0.08 m/s)
    assert failure is None and x > 1.6, (failure, x)  # the hind feet are on the grass too
    assert roll_max < 12.0, roll_max  # the static walk: 11.2° (the clock crawl's attitude term held 7.9°)
