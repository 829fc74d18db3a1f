"""The navigation loop in the simulator: AMCO reaches the goals of easy scenarios, and every method
of §V-B drives scenario 1 for 10 s through the same loop."""

from __future__ import annotations

import math

import numpy as np
import pytest

from amco_cli import load_backend
from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Gait, Observation
from amco_cli.mapping.ground_grid import GroundGrid
from amco_cli.planning.navigator import Navigator, RotateRule
from amco_cli.planning.planner import ROBOT_RADIUS, DwaPlanner, GroundView
from amco_cli.runtime.episode import run_episode

from .conftest import ROOT

METHODS = ["amco", "amco-no-reliability", "amco-no-history", "ganav", "pronav", "rfc", "inbuilt"]


def _episode(method: str, scenario: str, time_limit: float | None = None):
    cfg = load_config([ROOT / "configs" / "methods" / f"{method}.yaml"])
    sim = load_backend("pybullet", cfg)
    try:
        nav = Navigator.from_config(cfg, sim.period_s, sim)
        return run_episode(sim, nav, nav.model, cfg.episode, scenario=scenario, seed=0, time_limit_s=time_limit)
    finally:
        sim.close()


#: the easy scenarios, their goals brought to 4.5 m: the shipped model crawls on concrete, and the crawl is a static
#: walk at 0.09 m/s (issue 40), which covers flat's 10 m in 60 s no longer
EASY = {
    "flat": {"name": "flat-short", "bounds": [-3, 30, -5, 5], "base": "concrete", "start": [0, 0, 0],
             "goal": [4.5, 0], "time_limit_s": 70, "stuck_s": 10},
    "two_patch": {"name": "two_patch-short", "bounds": [-3, 16, -5, 5], "base": "concrete", "start": [0, 0, 0],
                  "goal": [4.5, 0], "time_limit_s": 70, "stuck_s": 10,
                  "patches": [{"material": "grass", "rect": [2.5, 16, -5, 5], "name": "grass"}]},
}


@pytest.mark.parametrize("scenario", ["flat", "two_patch"])
def test_amco_reaches_the_goal(scenario):
    r = _episode("amco", EASY[scenario])  # the model may crawl on concrete
    assert r.success and r.failure is None, (r.failure, r.metrics)
    assert r.metrics["final_distance_m"] < 0.5
    assert all(0.0 <= f.xi <= 1.0 for f in r.frames) and len(r.frames) > 50
    # straight to the goal: a crawl's body sways side to side and fore and aft at every step (the static walk's
    # shift into each support triangle, ±6 cm), which the pose track (and so the path length) holds, hence the
    # looser bound on the normalized length (1.35 on the clock crawl's ±2 cm sway over 10 m; 1.47–1.56 here)
    assert max(abs(st.y) for st in r.steps) < 0.3
    assert r.metrics["normalized_trajectory_length"] < 1.7


@pytest.mark.parametrize("method", METHODS)
def test_every_method_drives_scenario1_for_10_s(method):
    r = _episode(method, "scenario1", 10.0)
    assert r.error is None, r.error
    assert r.failure in (None, "timeout")
    assert r.steps[-1].t == pytest.approx(10.0, abs=0.05)
    assert r.metrics["path_length_m"] > 1.0  # it moved toward the goal at (16, 0)
    looks = method not in ("pronav", "rfc", "inbuilt")
    assert bool(r.frames) == looks  # only the methods that look map camera frames
    xi = [f.xi for f in r.frames]
    if method in ("amco-no-reliability", "ganav"):
        assert xi and all(v == 1.0 for v in xi)
    elif looks:
        assert all(0.0 <= v <= 1.0 for v in xi) and min(xi) < 1.0
    gaits = {s.gait for s in r.steps}
    if method in ("ganav", "inbuilt"):
        assert gaits == {"trot"}
    for key in ("imu_energy_density", "vibration_cost", "normalized_trajectory_length"):
        assert math.isfinite(r.metrics[key])


def test_no_fresh_image_gives_xi_zero_and_the_proprio_map(cfg):
    """A frame older than perception.image_timeout_s is no image: ξ = 0, C_c = C_p (issue 8's gap rule)."""
    nav = Navigator.from_config(cfg, 0.02)
    z = np.zeros(12)
    rgb = np.full((240, 320, 3), 128, dtype=np.uint8)
    obs = Observation(1.0, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (0.0, 0.0, 0.0), rgb=rgb, rgb_t=0.2)
    d = nav.act(obs, (5.0, 0.0))
    assert not d.new_frame and d.xi == 0.0
    assert d.maps is not None and np.array_equal(d.maps.c_c, d.maps.c_p) and not d.maps.c_g.any()
    fresh = Observation(1.02, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (0.0, 0.0, 0.0), rgb=rgb, rgb_t=1.0)
    d2 = nav.act(fresh, (5.0, 0.0))
    assert d2.new_frame and d2.labels is not None and d2.labels.shape == (240, 320)
    assert d2.command.gait in tuple(Gait)


@pytest.mark.parametrize(("method", "source"), [("inbuilt", "stereo"), ("amco", "lidar")])
def test_method_preset_chooses_its_obstacle_ranges(method, source):
    """inbuilt avoids what Spot's stereo cameras return (obs.extra), the others what the lidar returns."""
    cfg = load_config([ROOT / "configs" / "methods" / f"{method}.yaml"])
    assert cfg.method.obstacles == source
    nav = Navigator.from_config(cfg, 0.02)
    seen = []
    plan = nav.planner.plan
    nav.planner.plan = lambda *a: seen.append(a[5]) or plan(*a)  # the obstacle points it was given
    z = np.zeros(12)
    angles = np.linspace(-math.pi, math.pi, 72, endpoint=False)
    lidar = np.where(np.abs(angles) < 0.05, 1.0, 6.0)  # a pole 1 m ahead for the lidar only
    extra = {"range_max": 6.0, "stereo_ranges": np.full(72, 6.0), "stereo_range_max": 6.0}
    obs = Observation(1.0, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (0.0, 0.0, 0.0),
                      ranges=lidar, range_angles=angles, extra=extra)
    nav.act(obs, (5.0, 0.0))
    assert len(seen[0]) == (0 if source == "stereo" else 1)


def test_mapped_frames_feed_the_ground_grid_and_a_blind_step_keeps_it(cfg):
    """The image's share of eq. 6, ξ·clip(C_g + C_h), lands on the planner's ground grid at the pose; a frame
    that is too old writes nothing (the memory stands)."""
    from amco_cli.core.resources import resource
    from amco_cli.core.terrain import Label
    from amco_cli.perception.proprio import EllipseModel

    model = EllipseModel.load(resource(cfg.perception.ellipses))
    labels = np.full((240, 320), int(Label.GRANULAR), dtype=np.uint8)
    nav = Navigator(cfg, model, lambda rgb: labels, None, 0.02)
    z = np.zeros(12)
    rgb = np.full((240, 320, 3), 128, dtype=np.uint8)
    obs = Observation(1.0, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (2.0, 1.0, 0.0), rgb=rgb, rgb_t=1.0)
    d = nav.act(obs, (10.0, 1.0))
    assert d.new_frame and d.maps is not None
    vision = d.maps.c_c - d.maps.c_p
    assert np.allclose(vision, vision[0, 0])  # one terrain everywhere: a uniform vision part
    ahead = nav.ground.at_world(2.0 + 2.0, 1.0)  # 2 m ahead of the robot, in view
    assert ahead == pytest.approx(vision[0, 0])
    assert math.isnan(nav.ground.at_world(2.0 - 1.0, 1.0))  # behind the camera: never seen
    old = Observation(2.0, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (2.5, 1.0, 0.0), rgb=rgb, rgb_t=1.0)
    d2 = nav.act(old, (10.0, 1.0))
    assert not d2.new_frame and d2.xi == 0.0
    assert nav.ground.at_world(4.0, 1.0) == pytest.approx(ahead)


@pytest.mark.parametrize("route", ["grid", "none"])
def test_the_dwa_aims_at_the_routes_look_ahead_point(route):
    """planner.route: grid aims the DWA at the route's look-ahead point, round a costly patch on the straight line;
    none aims it at the goal itself (the DWA alone, as before issue 28)."""
    cfg = load_config([ROOT / "configs" / "methods" / "inbuilt.yaml"], [f"planner.route={route}"])
    nav = Navigator.from_config(cfg, 0.02)
    # what a looking method's maps would have written: concrete at 29.7, a 3 × 2 m patch at 97.5 on the line
    nav.ground.fill_world(lambda x, y: np.where((x >= 1.5) & (x < 4.5) & (np.abs(y) < 1.0), 97.5, 29.7))
    z = np.zeros(12)
    obs = Observation(1.0, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (0.0, 0.0, 0.0))
    d = nav.act(obs, (5.8, 0.0))
    if route == "none":
        assert d.route is None and d.target == (5.8, 0.0)
        return
    assert d.route is not None and d.route.reaches_goal
    assert np.abs(d.route.xy[:, 1]).max() > 1.0  # round the patch
    tx, ty = d.target
    assert math.hypot(tx, ty) == pytest.approx(cfg.planner.route_lookahead_m, abs=0.15) and abs(ty) > 0.3
    assert d.distance_to_goal == pytest.approx(5.8)  # the episode's own distance, not the look-ahead's


def test_the_route_prices_every_seen_cell_at_the_present_history_and_xi(monkeypatch):
    """Each ground cell is priced from its own pixel's label by eq. 1 + eq. 3: γ·A_min(τ) as seen, H_τ and ξ of now
    (cells seen at different times alike; a far image cell's mix of terrains does not spread over the ground)."""
    from amco_cli.core.terrain import NUM_LABELS, Label

    cfg = load_config([ROOT / "configs" / "methods" / "amco.yaml"], ["planner.route=grid"])
    nav = Navigator(cfg, Navigator.from_config(load_config([ROOT / "configs" / "methods" / "inbuilt.yaml"]),
                                               0.02).model, lambda rgb: None, None, 0.02)
    g = nav.ground
    n = g.n
    label = np.full((n, n), float(Label.STABLE))
    label[: n // 2] = np.nan  # never seen
    label[n // 2, :5] = float(Label.GRANULAR)  # one row's first cells: another terrain, priced as that terrain
    g.pixels["label"] = label
    h = np.zeros(NUM_LABELS)
    h[int(Label.STABLE)] = 40.0
    monkeypatch.setattr(nav.mapper.history, "per_terrain", lambda t: h)
    nav.maps = type("M", (), {"xi": 0.5})()
    got = nav._route_costs(10.0)
    c_stable = nav.mapper.scales.gamma * nav.mapper.areas[int(Label.STABLE)]
    c_granular = nav.mapper.scales.gamma * nav.mapper.areas[int(Label.GRANULAR)]
    assert c_granular != c_stable and min(c_granular, c_stable) > 0  # two prices (their order is the model's)
    assert np.isnan(got[: n // 2]).all()
    np.testing.assert_allclose(got[n // 2 + 1:], 0.5 * (c_stable + 40.0))  # ξ·clip(C_g + C_h): one price a terrain
    np.testing.assert_allclose(got[n // 2, :5], 0.5 * c_granular)
    h[int(Label.STABLE)] = 300.0  # clipped at 255 before ξ, as eq. 6
    np.testing.assert_allclose(nav._route_costs(11.0)[n // 2 + 1:], 0.5 * 255.0)


@pytest.mark.parametrize("route", ["grid", "none"])
def test_a_route_point_behind_the_robot_turns_it_on_the_spot(route):
    """planner.route: grid with the look-ahead point more than route_rotate_deg (45°) off the heading: the speed comes
    down and the yaw rate goes towards the point's side, each at its acceleration limit (the DWA had stood still
    there, scoring a rotation on the arc ahead); none: the DWA decides as before."""
    cfg = load_config([ROOT / "configs" / "methods" / "inbuilt.yaml"], [f"planner.route={route}"])
    nav = Navigator.from_config(cfg, 0.02)
    pl = cfg.planner
    z = np.zeros(12)
    # facing 2 rad to the left of the goal: the goal (and the route's point) lies 115° to the right
    obs = Observation(1.0, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (0.0, 0.0, 2.0))
    d = nav.act(obs, (5.8, 0.0))
    if route == "none":
        assert d.route is None
        return
    assert d.command.v == 0.0
    assert d.command.omega == pytest.approx(-pl.accel_omega * 0.02)  # towards the right, at the limit
    for k in range(200):
        d = nav.act(Observation(1.02 + 0.02 * k, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (0.0, 0.0, 2.0)),
                    (5.8, 0.0))
    assert d.command.omega == pytest.approx(-pl.omega_max) and d.command.v == 0.0
    # the point ahead again (facing the goal): the DWA decides, and drives forward
    d = nav.act(Observation(6.0, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (0.0, 0.0, 0.0)), (5.8, 0.0))
    assert d.command.v > 0.0


def test_forward_gain_bearing_by_hand():
    from amco_cli.planning.planner import forward_gain_bearing

    # tan b = r / heading_weight: 2 m at 0.5 m/rad → atan(4) = 75.96°; far points → 90°; on the point → 0
    assert math.degrees(forward_gain_bearing(2.0, 0.5)) == pytest.approx(75.963756, abs=1e-6)
    assert math.degrees(forward_gain_bearing(1e6, 0.5)) == pytest.approx(90.0, abs=1e-4)
    assert forward_gain_bearing(0.0, 0.5) == 0.0


def test_a_route_point_abeam_where_going_forward_gains_nothing_turns_it_on_the_spot():
    """The freeze of issue 42's hunt (random-0-008 / random-0-005, seed 0): the route's look-ahead point 1.9 m away
    at 81° (under route_rotate_deg, then 90°), the DWA's best sample from rest was v = 0 with |ω| < 0.003 and the robot
    stood for stuck_s. Going forward there raises the goal term (tan 81° > 1.9 / 0.5), so the rule turns it on the
    spot; the DWA alone (the rule's old threshold) stands still."""
    cfg = load_config([ROOT / "configs" / "methods" / "inbuilt.yaml"], ["planner.route=grid"])
    z = np.zeros(12)
    yaw = -math.radians(81.0)  # the goal 5 m along +x, the route's look-ahead point 2 m: 81° left of the heading
    obs = Observation(1.0, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (0.0, 0.0, yaw))
    planner = Navigator.from_config(cfg, 0.02).planner
    c, s_ = math.cos(yaw), math.sin(yaw)
    goal_r = (c * 1.9, -s_ * 1.9)  # a point 1.9 m away at 81°, in the robot's frame
    alone = planner.plan(goal_r, 0.0, 0.0, Gait.TROT, 0.02, np.zeros((0, 2)), None)
    assert alone.v == 0.0  # the DWA's own optimum: stand (the freeze)
    nav = Navigator.from_config(cfg, 0.02)
    d = nav.act(obs, (5.0, 0.0))
    st = nav.rotate_state
    assert st.active and st.bearing_deg == pytest.approx(81.0, abs=1.0), st
    assert st.threshold_deg == pytest.approx(cfg.planner.route_rotate_deg), st  # 45° (fix 6), inside 76° here
    near = Navigator.from_config(cfg, 0.02).planner.rotate_threshold(0.3)  # a point 0.3 m away: forward gains to 31°
    assert math.degrees(near) == pytest.approx(math.degrees(math.atan2(0.3, 0.5)))
    assert d.command.v == 0.0 and d.command.omega == pytest.approx(cfg.planner.accel_omega * 0.02)  # left, at the limit


def _band_walk(rotate_deg: float, seconds: float = 20.0) -> np.ndarray:
    """A crawl from rest at (1.81, 0.53), facing 73.7° left of +x, 0.19 m before a band of cost 200 (x ≥ 2 m) that
    spans the way, the ground behind at 2; the route runs straight across it along y = 0.55, its point 2 m on. The DWA
    and the rotate rule drive a unicycle; returns the final pose."""
    cfg = load_config([ROOT / "configs" / "methods" / "amco.yaml"], [f"planner.route_rotate_deg={rotate_deg}"])
    planner = DwaPlanner(cfg.planner)
    rule = RotateRule(planner)
    pose = np.array([1.81, 0.53, math.radians(73.7)])
    grid = GroundGrid(0.1, 12.0, 6.0)
    grid.recentre(pose[0], pose[1])
    grid.fill_world(lambda wx, wy: np.where(wx >= 2.0, 200.0, 2.0))
    v = w = 0.0
    for _ in range(int(seconds / 0.02)):
        c, s = math.cos(pose[2]), math.sin(pose[2])
        dx, dy = 2.0, 0.55 - pose[1]  # the route's point, 2 m along it
        goal_r = (c * dx + s * dy, -s * dx + c * dy)
        if rule.check(goal_r).active:
            plan = planner.rotate(goal_r, v, w, 0.02, rule.side)
        else:
            plan = planner.plan(goal_r, v, w, Gait.CRAWL, 0.02, np.zeros((0, 2)),
                                GroundView(grid, tuple(pose), 100.0, 4.0))
        v, w = plan.v, plan.omega
        pose = pose + 0.02 * np.array([v * math.cos(pose[2]), v * math.sin(pose[2]), w])
    return pose


def test_a_robot_at_the_edge_of_a_band_it_must_cross_turns_to_it_and_crosses():
    """Fix 6 (docs/method.md "Routes"; the freeze hunt's pass 6, AMCO on random-0-072): sur pulls the turn away from a
    route point across a costly band, and the DWA turns away until the point lies at the forward-gain bearing (76° at
    2 m), where going forward gains nothing, and stands there. With the rule at 90° the crawl never leaves the band's
    edge; at Nav2's 45° it turns to the point and crosses."""
    old = _band_walk(90.0)
    assert old[0] < 1.85 and math.degrees(old[2]) == pytest.approx(76.0, abs=1.5)  # stood at the threshold
    new = _band_walk(45.0)
    assert new[0] > 3.0 and abs(new[1] - 0.55) < 0.6  # across 1 m of the band, near the route


def test_a_turn_on_the_spot_keeps_its_side_while_the_point_wobbles_about_180_degrees():
    """docs/method.md "Five planner fixes", 5 (the freeze hunt's GA-Nav on random-0-070 and -085): the rotate rule
    picked its side from the sign of the point's lateral offset every step; a point near 180° changed sides as the
    robot turned and the route was replanned, and ω went +0.2 ↔ −0.2 until `frozen`. A turn begun keeps its side
    until the rule lets go."""
    cfg = load_config([ROOT / "configs" / "methods" / "inbuilt.yaml"], ["planner.route=grid"])
    nav = Navigator.from_config(cfg, 0.02)
    z = np.zeros(12)

    def act(t, yaw):
        return nav.act(Observation(t, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (0.0, 0.0, yaw)), (5.8, 0.0))

    d = act(1.0, 3.10)  # the goal 178° to the right
    assert d.command.omega < 0.0
    for k in range(20):  # it wobbles to 178° on the left and back, and on to 150° on the left: still to the right
        d = act(1.02 + 0.02 * k, -3.10 if k % 2 == 0 else (3.12 if k < 10 else -math.radians(150.0)))
        assert d.command.omega < 0.0, k
    assert nav.rotate_state.active
    before = act(2.0, 0.0).command.omega  # facing the point: the rule lets go
    assert not nav.rotate_state.active
    d = act(2.02, -math.radians(150.0))  # a new turn: its side from the point's, to the left (at accel_omega)
    assert d.command.omega == pytest.approx(before + cfg.planner.accel_omega * 0.02)


def _scan(pose, centre, radius, beams=72, range_max=6.0):
    """A 360° lidar scan of one round obstacle from ``pose`` (ranges, angles in the robot frame)."""
    ang = np.linspace(-math.pi, math.pi, beams, endpoint=False)
    x, y, yaw = pose
    dx, dy = math.cos(yaw) * np.cos(ang) - math.sin(yaw) * np.sin(ang), math.sin(yaw) * np.cos(ang) + math.cos(
        yaw) * np.sin(ang)
    ox, oy = centre[0] - x, centre[1] - y
    b = dx * ox + dy * oy
    disc = b * b - (ox * ox + oy * oy - radius * radius)
    hit = (disc >= 0) & (b > 0)
    r = np.where(hit, b - np.sqrt(np.maximum(disc, 0.0)), range_max)
    return np.minimum(r, range_max), ang


def test_a_robot_standing_before_a_bush_on_its_line_walks_round_it():
    """The freeze hunt's random-0-012 (issue 42; docs/method.md "Five planner fixes"): a bush (radius 0.5 m) 1.65 m
    ahead of the start, the goal 11.4 m on. Every DWA sample committed to a 1.5 m path that ran into the bush (the
    turns in place too), so every method stood at the start for the whole 60 s (feasible 0). The navigator (route,
    look-ahead in line of sight, DWA with collisions on the rollout) walks round it, never within the radius."""
    cfg = load_config([ROOT / "configs" / "methods" / "inbuilt.yaml"], ["planner.route=grid"])
    nav = Navigator.from_config(cfg, 0.02)
    z = np.zeros(12)
    centre, radius, goal = (1.65, -0.13), 0.5, (11.4, -0.9)
    pose = np.zeros(3)
    closest = math.inf
    for k in range(1500):  # 30 s at 50 Hz, a unicycle that does what it is told
        ranges, ang = _scan(tuple(pose), centre, radius)
        obs = Observation(0.02 * k, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, tuple(pose), ranges=ranges,
                          range_angles=ang, extra={"range_max": 6.0})
        d = nav.act(obs, goal)
        v, w = d.command.v, d.command.omega
        pose = pose + 0.02 * np.array([v * math.cos(pose[2]), v * math.sin(pose[2]), w])
        closest = min(closest, math.hypot(pose[0] - centre[0], pose[1] - centre[1]) - radius)
    print(pose, closest)
    assert closest >= ROBOT_RADIUS - 0.02
    assert pose[0] > 4.0  # past the bush and on towards the goal
