"""The PyBullet backend end to end: contract, walking, sensors, failures, determinism."""

from __future__ import annotations

import numpy as np
import pytest

from amco_cli import Command, Gait, load_backend
from amco_cli.core.config import load_config
from amco_cli.core.terrain import Label
from amco_cli.perception.camera import PinholeCamera


def scenario(patches=(), obstacles=(), lighting=None, goal=(10.0, 0.0)):
    data = {
        "name": "test",
        "bounds": [-3.0, 25.0, -5.0, 5.0],
        "base": "concrete",
        "start": [0.0, 0.0, 0.0],
        "goal": list(goal),
        "time_limit_s": 60,
        "stuck_s": 4,
        "patches": list(patches),
        "obstacles": list(obstacles),
    }
    if lighting is not None:
        data["lighting"] = lighting
    return data


@pytest.fixture(scope="module")
def sim():
    b = load_backend("pybullet", load_config())
    yield b
    b.close()


def walk(sim, seconds, v=0.4, omega=0.0, gait=Gait.TROT):
    obs = None
    for _ in range(int(round(seconds * 50))):
        obs = sim.step(Command(v, omega, gait))
    return obs


def test_observation_contract(sim):
    obs = sim.reset("flat", 0)
    for name in ("joint_position", "joint_velocity", "joint_torque"):
        arr = getattr(obs, name)
        assert arr.shape == (12,) and np.isfinite(arr).all()
    assert obs.foot_contact.shape == (4,) and obs.foot_contact.sum() >= 2  # on its feet
    assert obs.rgb.shape == (240, 320, 3) and obs.rgb.dtype == np.uint8
    assert obs.imu_accel.shape == (3,) and obs.imu_gyro.shape == (3,)
    # standing for 1 s: the specific force averages to gravity, pointing up in the body frame
    acc = np.mean([sim.step(Command.stop()).imu_accel for _ in range(50)], axis=0)
    assert acc[2] == pytest.approx(9.81, abs=0.5) and np.abs(acc[:2]).max() < 0.5
    assert 0 < obs.battery_current < 20 and 20 < obs.battery_voltage < 26
    assert obs.ranges.shape == obs.range_angles.shape
    truth = sim.truth()
    assert truth.terrain == "concrete" and truth.terrain_label == Label.STABLE and truth.failure is None
    # knee joints bent backwards in Spot's convention: kn < 0, as Spot reports it
    assert np.all(obs.joint_position[2::3] < 0)


def test_trot_tracks_speed_and_turns_follow_omega(sim):
    sim.reset("flat", 0)
    walk(sim, 1.0, 0.4)
    x0 = sim.truth().position[0]
    walk(sim, 4.0, 0.4)
    speed = (sim.truth().position[0] - x0) / 4.0
    assert 0.3 <= speed <= 0.5, speed
    obs = walk(sim, 1.0, 0.3, 0.2)
    yaw0 = obs.pose[2]
    obs = walk(sim, 3.0, 0.3, 0.2)
    rate = (obs.pose[2] - yaw0) / 3.0
    assert 0.13 <= rate <= 0.27, rate
    assert sim.truth().failure is None


def test_same_seed_same_trajectory(sim):
    poses = []
    for _ in range(2):
        sim.reset("scenario1", 3)
        obs = walk(sim, 2.0, 0.4, 0.1, Gait.AMBLE)
        poses.append((obs.pose, obs.joint_position.copy(), obs.rgb.copy()))
    assert poses[0][0] == poses[1][0]
    assert np.array_equal(poses[0][1], poses[1][1]) and np.array_equal(poses[0][2], poses[1][2])


def test_without_camera_the_physics_and_other_sensors_are_unchanged(sim):
    """reset(options={"camera": False}) skips rendering (methods without vision) and changes nothing else."""
    runs = []
    for camera in (True, False):
        sim.reset("terrain:sand", 2, {"camera": camera})
        obs = walk(sim, 1.5, 0.5, 0.15, Gait.CRAWL)
        runs.append(obs)
    on, off = runs
    assert on.rgb is not None and off.rgb is None and off.rgb_t is None
    assert on.pose == off.pose
    for name in ("joint_position", "joint_torque", "imu_accel", "imu_gyro", "ranges"):
        assert np.array_equal(getattr(on, name), getattr(off, name)), name
    assert on.battery_current == off.battery_current
    assert np.array_equal(on.extra["stereo_ranges"], off.extra["stereo_ranges"])
    sim.reset("flat", 0)  # the option lasts one episode
    assert sim.step(Command.stop()).rgb is not None


def test_patch_in_view_is_labelled_and_dark_lowers_brightness(sim):
    cfg = load_config()
    grass = {"material": "grass", "rect": [2.0, 4.0, -1.0, 1.0]}
    obs = sim.reset(scenario([grass]), 0)
    labels = sim.truth().labels
    cam = PinholeCamera.from_config(cfg.perception.camera)
    u, v, _ = cam.project_ground(np.array([3.0]), np.array([0.0]))
    assert labels[int(v[0]), int(u[0])] == Label.HIGH_RESISTANCE
    u, v, _ = cam.project_ground(np.array([1.2]), np.array([0.0]))
    assert labels[int(v[0]), int(u[0])] == Label.STABLE
    assert (labels[0] == Label.BACKGROUND).all()  # the sky at the top
    bright = obs.rgb.mean()
    # 1 lux: the exposure is at its cap and the gain at 16×, yet the image is far darker (ZED2I's model)
    dark = sim.reset(scenario([grass], lighting={"lux": 1.0}), 0).rgb.mean()
    assert dark < 0.3 * bright


def test_the_world_leaves_no_files_behind_and_still_renders_its_textures(sim):
    cam = PinholeCamera.from_config(load_config().perception.camera)
    obs = sim.reset(scenario([{"material": "grass", "rect": [2.0, 4.0, -1.0, 1.0]}]), 0)
    assert not sim.world.tmp.exists()  # removed once built: a worker killed by a signal leaves nothing in /tmp
    for _ in range(10):
        obs = sim.step(Command.stop())  # frames rendered after the files went
    u, v, _ = cam.project_ground(np.array([3.0, 1.2]), np.array([0.0, 0.0]))
    grass, concrete = (obs.rgb[int(b) - 6:int(b) + 6, int(a) - 6:int(a) + 6].reshape(-1, 3).astype(float)
                       for a, b in zip(u, v, strict=True))
    assert grass.std(axis=0).max() > 2.0  # textured, not a flat colour
    assert np.abs(grass.mean(axis=0) - concrete.mean(axis=0)).max() > 20.0


def test_pole_is_seen_by_lidar_and_walking_into_it_collides(sim):
    obs = sim.reset(scenario(obstacles=[{"kind": "pole", "at": [2.0, 0.0], "radius": 0.1}]), 0)
    ahead = int(np.argmin(np.abs(obs.range_angles)))
    assert obs.ranges[ahead] == pytest.approx(2.0 - 0.1, abs=0.1)
    assert obs.ranges[(ahead + len(obs.ranges) // 2) % len(obs.ranges)] == sim.lidar.max_range
    for _ in range(10 * 50):
        sim.step(Command(0.4, 0.0, Gait.TROT))
        if sim.truth().collided:
            break
    assert sim.truth().collided


def test_deep_mud_is_slow_but_has_a_bottom(sim):
    """Issue 13: deep mud (soft soil over a firm layer 9 cm down) slows a trot and sinks it to the layer, but
    is no trap: the feet stop at the layer and the robot keeps moving."""
    deep = {"material": "mud", "rect": [0.8, 20.0, -5.0, 5.0], "physics": {"soil_depth": 0.09, "drag": 150.0}}
    sim.reset(scenario([deep]), 0)
    sink = []
    for k in range(8 * 50):
        sim.step(Command(0.4, 0.0, Gait.TROT))
        if k >= 150:
            sink.append(sim.truth().foot_sinkage)
    truth = sim.truth()
    assert truth.failure is None
    assert 1.5 < truth.position[0] < 0.4 * 8.0 * 0.95  # moving, and slower than commanded
    assert 0.06 < float(np.max(sink)) < 0.09 + 0.01  # stopped at the firm layer


def test_firm_layer_ramps_up_to_the_ground_beside_it_by_hand():
    """firm_heights: a 9 cm layer beside rigid ground rises at the slope; beside a 6 cm layer it rises to 6 cm."""
    from amco_pybullet.world import firm_heights

    top = np.array([[0.0, *[-0.09] * 6, -0.06]]).T  # cells 0.05 m apart along x
    f = firm_heights(top, 0.05, slope=0.3)[:, 0]
    # from the rigid cell, 0.05…0.30 m: −0.015 … −0.09; from the −0.06 cell, 0.05 m: −0.075, 0.10 m: −0.09
    assert f == pytest.approx([0.0, -0.015, -0.03, -0.045, -0.06, -0.075, -0.075, -0.06])


def test_leaving_deep_mud_onto_concrete_is_no_trap(sim):
    """A trot out of 9 cm deep mud onto concrete (mech_dusk's ground) walks on: the firm layer's bank, not a
    wall, meets the concrete (every method fell at that edge before)."""
    deep = {"material": "mud", "rect": [0.8, 3.0, -5.0, 5.0], "physics": {"soil_depth": 0.09, "drag": 150.0}}
    for seed in (0, 1):
        sim.reset(scenario([deep]), seed)
        walk(sim, 12.0, 0.5)
        truth = sim.truth()
        assert truth.failure is None and truth.position[0] > 4.0, (seed, truth.position)


def test_unknown_scenario_and_terrain_are_clear_errors(sim):
    from amco_cli.core.errors import UsageError

    with pytest.raises(UsageError, match="unknown scenario 'nope'"):
        sim.reset("nope", 0)
    with pytest.raises(UsageError, match="unknown terrain 'lava'"):
        sim.reset("terrain:lava", 0)


def test_motion_blur_follows_body_rotation_and_exposure(sim):
    """Turning in place blurs the frame by f·ω·t: more in dusk light (exposure at its cap) than in daylight."""
    blur = {}
    for lux in (10_000.0, 20.0):
        sim.reset(scenario(lighting={"lux": lux}), 0)
        walk(sim, 1.0, v=0.0, omega=0.8)
        f = sim.frame
        blur[lux] = (f.blur_px, f.exposure_s)
    (day, t_day), (dusk, t_dusk) = blur[10_000.0], blur[20.0]
    assert t_dusk == pytest.approx(sim.cfg.backend.pybullet.max_exposure_s) and t_day < 0.005
    assert dusk > 3.0 and day < 0.5 and dusk / day == pytest.approx(t_dusk / t_day, rel=0.6)


def test_oracle_segmenter_reads_the_true_mask_and_says_so(sim):
    from amco_cli.core.errors import UsageError
    from amco_cli.perception.segmentation import make_segmenter

    obs = sim.reset("two_patch", 0)
    seg = make_segmenter("oracle", sim)
    assert seg.oracle is True
    assert np.array_equal(seg(obs.rgb), sim.truth().labels)
    with pytest.raises(UsageError, match="only with a simulator backend"):
        make_segmenter("oracle")


def test_stereo_sees_the_pole_in_daylight_and_loses_it_in_the_dark(sim):
    """The inbuilt method's stereo ranges (obs.extra) fail with the light; the lidar does not."""
    pole = [{"kind": "pole", "at": [2.0, 0.0], "radius": 0.1}]
    seen = {}
    for lux in (10_000.0, 0.2):
        obs = sim.reset(scenario(obstacles=pole, lighting={"lux": lux}), 0)
        ahead = int(np.argmin(np.abs(obs.range_angles)))
        hits = []
        for _ in range(10):  # ten stereo frames (10 Hz)
            obs = sim.step(Command.stop())
            for _ in range(4):
                sim.step(Command.stop())
            hits.append(obs.extra["stereo_ranges"][ahead] < obs.extra["stereo_range_max"])
            assert obs.ranges[ahead] == pytest.approx(1.9, abs=0.1)  # the lidar in any light
        seen[lux] = np.mean(hits)
    assert seen[10_000.0] == 1.0 and seen[0.2] <= 0.2


def test_ground_quads_are_tiled_with_world_uvs(tmp_path):
    """A 5 × 3 m ground rectangle renders as 3 × 2 tiles (≤ 2 m) whose UVs are world position / texture tile."""
    from amco_pybullet.world import _quad_obj

    path = tmp_path / "q.obj"
    _quad_obj(path, 5.0, 3.0, 10.0, -1.0, 0.5)
    lines = path.read_text().splitlines()
    verts = [tuple(map(float, ln.split()[1:3])) for ln in lines if ln.startswith("v ")]
    uvs = [tuple(map(float, ln.split()[1:3])) for ln in lines if ln.startswith("vt ")]
    assert len(verts) == 4 * 3 and sum(ln.startswith("f ") for ln in lines) == 3 * 2 * 2
    assert min(verts) == (-2.5, -1.5) and max(verts) == (2.5, 1.5)
    for (x, y), (u, v) in zip(verts, uvs, strict=True):
        assert u == pytest.approx((x + 10.0) / 0.5, abs=1e-4) and v == pytest.approx((y - 1.0) / 0.5, abs=1e-4)
