"""The DWA planner on hand-made cost fields and obstacles."""

from __future__ import annotations

import math

import numpy as np
import pytest

from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Gait
from amco_cli.mapping.ground_grid import GroundGrid
from amco_cli.perception.camera import PinholeCamera
from amco_cli.planning.planner import OBS_HORIZON, ROBOT_RADIUS, DwaPlanner, GroundView, obstacle_term, rollouts

CAM = PinholeCamera.from_config(load_config().perception.camera)


@pytest.fixture()
def planner():
    return DwaPlanner(load_config().planner)


def _grid_from_image(cost: np.ndarray, pose=(0.0, 0.0, 0.0)) -> GroundGrid:
    grid = GroundGrid(0.1, 12.0, 6.0)
    grid.update(pose, cost, (240, 320), CAM, 40)
    return grid


def test_rollouts_are_exact_arcs():
    x, y = rollouts(np.array([0.5, 0.5]), np.array([0.0, 0.2]), horizon=2.0, dt=0.5)
    assert x[0] == pytest.approx([0.25, 0.5, 0.75, 1.0]) and not y[0].any()
    r = 0.5 / 0.2  # turning radius
    assert x[1, -1] == pytest.approx(r * math.sin(0.4)) and y[1, -1] == pytest.approx(r * (1 - math.cos(0.4)))


def test_window_respects_limits(planner):
    c = planner.cfg
    V, W = planner.window(0.55, 0.15, Gait.TROT, period=0.1)
    assert V.min() >= 0.55 - c.accel_v * 0.1 - 1e-9 and V.max() <= c.v_max + 1e-9
    assert W.min() >= -c.omega_max - 1e-9 and W.max() <= c.omega_max + 1e-9
    V, _ = planner.window(0.55, 0.0, Gait.CRAWL, period=0.1)
    assert V.max() <= c.v_max_crawl + 1e-9 or V.max() <= 0.55 - c.accel_v * 0.1 + 1e-9
    V, _ = planner.window(0.0, 0.0, Gait.CRAWL, period=1.0)
    assert V.max() == pytest.approx(c.v_max_crawl)


def test_goes_straight_to_a_goal_ahead_and_turns_toward_one_on_the_left(planner):
    p = planner.plan((8.0, 0.0), 0.5, 0.0, Gait.TROT, 0.5, np.zeros((0, 2)))
    assert p.v == pytest.approx(planner.cfg.v_max) and p.omega == pytest.approx(0.0, abs=1e-9)
    p = planner.plan((2.0, 3.0), 0.3, 0.0, Gait.TROT, 0.5, np.zeros((0, 2)))
    assert p.omega > 0


def test_turns_toward_the_cheap_side(planner):
    cost = np.zeros((6, 8))
    cost[:, :5] = 255.0  # the left half and the centre column of cells are expensive
    straight = planner.plan((8.0, 0.0), 0.4, 0.0, Gait.TROT, 1.0, np.zeros((0, 2)))
    view = GroundView(_grid_from_image(cost), (0.0, 0.0, 0.0))
    p = planner.plan((8.0, 0.0), 0.4, 0.0, Gait.TROT, 1.0, np.zeros((0, 2)), view)
    assert straight.omega == pytest.approx(0.0, abs=1e-9) and p.omega < 0  # right = cheap
    view = GroundView(_grid_from_image(cost[:, ::-1].copy()), (0.0, 0.0, 0.0))
    p = planner.plan((8.0, 0.0), 0.4, 0.0, Gait.TROT, 1.0, np.zeros((0, 2)), view)
    assert p.omega > 0


def test_never_picks_a_colliding_rollout(planner):
    wall = np.stack([np.full(21, 1.2), np.linspace(-1.0, 1.0, 21)], axis=1)  # a wall 1.2 m ahead
    p = planner.plan((8.0, 0.0), 0.4, 0.0, Gait.TROT, 1.0, wall)
    x, y = rollouts(np.array([p.v]), np.array([p.omega]), planner.horizon(Gait.TROT), planner.step(Gait.TROT))
    d = np.hypot(x[..., None] - wall[:, 0], y[..., None] - wall[:, 1])
    assert d.min() >= ROBOT_RADIUS
    # the path obs is scored on holds the rollout: same arc, at least as long
    assert planner.path_length(Gait.TROT) >= p.v * planner.horizon(Gait.TROT) - 1e-9
    box = np.array([[0.3, 0.0], [0.0, 0.3], [0.0, -0.3], [-0.3, 0.0]])  # boxed in, inside the robot radius
    stop = planner.plan((8.0, 0.0), 0.0, 0.0, Gait.TROT, 0.1, box)
    assert (stop.v, stop.omega, stop.feasible) == (0.0, 0.0, 0)


def test_surface_cost_reads_the_ground_grid_and_adds_c_p_by_hand(planner):
    grid = GroundGrid(0.5, 10.0, 6.0)
    grid.fill_world(lambda wx, wy: np.where(wx >= 0.0, 10.0 * np.floor(wx / 0.5), np.nan))  # 10 per 0.5 m ahead
    x = np.array([[0.25, 1.25], [-1.0, -2.0], [0.75, -1.0]])
    y = np.zeros_like(x)
    pose = (0.0, 0.0, 0.0)
    sur = planner.surface_cost(x, y, GroundView(grid, pose))
    # row 0: cells 0 and 2 → (0 + 20)/2; row 1: nothing known → mean of every known point (0, 20, 10);
    # row 2: the unknown point takes the known one's value
    assert sur == pytest.approx([10.0, 10.0, 10.0])
    # C_p: near·(1 − min(ground distance / range, 1)) averaged over the points, added to the vision part
    view = GroundView(grid, pose, c_p_near=100.0, c_p_range_m=2.0)
    fade = 1.0 - np.minimum(np.abs(x) / 2.0, 1.0)
    assert planner.surface_cost(x, y, view) == pytest.approx(10.0 + 100.0 * fade.mean(axis=1))
    # the grid is read in the odometry frame: a robot at (1, 0) facing +x reads 0.5 m further on
    moved = planner.surface_cost(np.array([[0.25]]), np.array([[0.0]]), GroundView(grid, (1.0, 0.0, 0.0)))
    assert moved[0] == pytest.approx(20.0)


def test_horizon_reaches_the_same_ground_at_every_gait(planner):
    c = planner.cfg
    assert planner.horizon(Gait.TROT) == pytest.approx(max(c.horizon_s, c.horizon_m / c.v_max))
    assert planner.horizon(Gait.CRAWL) == pytest.approx(max(c.horizon_s, c.horizon_m / c.v_max_crawl))
    assert planner.horizon(Gait.CRAWL) * c.v_max_crawl >= c.horizon_m - 1e-9
    # the same points per metre at every gait's top speed
    assert planner.step(Gait.CRAWL) * c.v_max_crawl == pytest.approx(planner.step(Gait.TROT) * c.v_max)


def test_goal_term_scores_heading_by_hand(planner):
    x = np.array([[1.0], [1.0]])
    y = np.array([[0.0], [0.0]])
    W = np.array([0.0, 0.1])
    g = planner.goal_cost(x, y, W, 2.0, (3.0, 2.0))  # from (1, 0) the goal lies at 45°
    h = planner.cfg.heading_weight
    assert g[0] == pytest.approx(math.hypot(2, 2) + h * math.pi / 4)
    assert g[1] == pytest.approx(math.hypot(2, 2) + h * abs(math.pi / 4 - 0.2))


def test_slows_down_to_turn_onto_a_goal_beside_it(planner):
    """A goal 2 m to the side is inside the 3 m turning circle of v = 0.6 at ω_max = 0.2: the speed
    limit is ω_max·r with r = d²/(2|y|) (the arc tangent to the heading through the goal)."""
    assert planner.reachable_speed((10.0, 0.0)) == math.inf
    assert planner.reachable_speed((1.0, 2.0)) == pytest.approx(0.2 * 5.0 / 4.0)
    assert planner.reachable_speed((-1.0, 0.0)) == pytest.approx(0.1)
    v, w = 0.6, 0.2
    for _ in range(200):  # 4 s at 50 Hz from full speed: it slows toward the 0.25 m/s limit while turning left
        p = planner.plan((1.0, 2.0), v, w, Gait.TROT, 0.02, np.zeros((0, 2)))
        v, w = p.v, p.omega
    assert v <= 0.25 + 1e-9 and w > 0.15


# ---- closed loop on synthetic maps (issue 14): unicycle kinematics, no simulator ----------------------------------
def _render(pose, cost_at, cam=CAM, n=40):
    """The image-grid map a camera at ``pose`` would see of a world cost field (cell centres' ground points)."""
    from amco_cli.perception.camera import pixels_to_ground

    gh, gw = cam.height // n, cam.width // n
    v, u = np.mgrid[0:gh, 0:gw]
    gx, gy, hit = pixels_to_ground(cam, (u + 0.5) * n, (v + 0.5) * n)
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return np.where(hit, cost_at(x + c * gx - s * gy, y + s * gx + c * gy), 0.0)


def _drive(planner, goal, gait, cost_at, seconds, c_p_near=0.0, tol=None, period=0.1):
    """Plan at 1/period Hz, a frame mapped every step; returns the poses and the grid."""
    grid = GroundGrid(0.1, 12.0, 6.0)
    pose, v, w = (0.0, 0.0, 0.0), 0.0, 0.0
    poses = [pose]
    for _ in range(int(seconds / period)):
        grid.update(pose, _render(pose, cost_at), (240, 320), CAM, 40)
        x, y, yaw = pose
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = goal[0] - x, goal[1] - y
        p = planner.plan((c * dx + s * dy, -s * dx + c * dy), v, w, gait, period, np.zeros((0, 2)),
                         GroundView(grid, pose, c_p_near, 4.0))
        v, w = p.v, p.omega
        yaw2 = yaw + w * period
        if abs(w) > 1e-9:
            x, y = x + v / w * (math.sin(yaw2) - math.sin(yaw)), y - v / w * (math.cos(yaw2) - math.cos(yaw))
        else:
            x, y = x + v * period * c, y + v * period * s
        pose = (x, y, yaw2)
        poses.append(pose)
        if tol is not None and math.hypot(goal[0] - x, goal[1] - y) < tol:
            break
    return np.array(poses), grid


def test_at_crawl_speed_a_costly_blob_2_to_4_m_ahead_is_avoided(planner):
    def blob(wx, wy):
        return np.where(np.hypot(wx - 3.0, wy) < 1.0, 255.0, 20.0)

    crawl_s = 9.0 / planner.cfg.v_max_crawl  # the time the crawl's top speed needs for 9 m (45 s at 0.2 m/s)
    poses, _ = _drive(planner, (8.0, 0.0), Gait.CRAWL, blob, crawl_s)
    d = np.hypot(poses[:, 0] - 3.0, poses[:, 1])
    assert d.min() > 1.0 - 0.05, d.min()  # the body centre never enters it (to the grid's half cell)
    assert poses[-1, 0] > 5.0  # went past it toward the goal
    # without the cost field the same crawl drives straight through
    poses, _ = _drive(planner, (8.0, 0.0), Gait.CRAWL, lambda wx, wy: np.full_like(wx, 20.0), crawl_s / 1.8)
    assert np.abs(poses[:, 1]).max() < 1e-6


def test_a_uniform_cost_field_does_not_make_the_robot_turn(planner):
    poses, _ = _drive(planner, (12.0, 0.0), Gait.TROT, lambda wx, wy: np.full_like(wx, 150.0), 10.0, c_p_near=200.0)
    assert np.abs(poses[:, 1]).max() < 1e-6 and np.abs(poses[:, 2]).max() < 1e-6
    assert poses[-1, 0] > 4.0


def test_a_costly_region_just_walked_past_keeps_its_cost_in_the_ground_grid(planner):
    def patch(wx, wy):  # costly ground beside the path, 2–3 m ahead and 0.6–1.2 m to the left
        return np.where((wx > 2.0) & (wx < 3.0) & (wy > 0.6) & (wy < 1.2), 255.0, 0.0)

    grid = GroundGrid(0.1, 12.0, 6.0)
    for x in np.arange(0.0, 3.5, 0.1):  # walk straight along y = 0 past it, a frame every 0.1 m
        grid.update((x, 0.0, 0.0), _render((x, 0.0, 0.0), patch), (240, 320), CAM, 40)
    pose = (3.4, 0.0, 0.0)
    u, _, front = CAM.project_ground(np.array([2.5 - 3.4]), np.array([0.9]))
    assert not front[0]  # now behind the camera: out of view
    assert grid.at_world(2.5, 0.9) == 255.0 and grid.at_world(2.5, -0.9) == 0.0
    # and the planner still reads it: a rollout through it (turning back left) costs more than one away from it
    view = GroundView(grid, pose)
    xs, ys = np.array([[2.5 - 3.4]]), np.array([[0.9]])
    assert planner.surface_cost(xs, ys, view)[0] == 255.0


def test_a_goal_beside_the_robot_is_reached_without_orbiting(planner):
    goal = (0.0, 2.0)
    poses, _ = _drive(planner, goal, Gait.TROT, lambda wx, wy: np.full_like(wx, 50.0), 30.0, tol=0.5)
    assert math.hypot(goal[0] - poses[-1, 0], goal[1] - poses[-1, 1]) < 0.5
    steps = np.hypot(*np.diff(poses[:, :2], axis=0).T).sum()
    assert steps < 1.6 * 2.0  # a quarter circle of radius 1 m plus the approach, not loops
    assert np.abs(np.diff(poses[:, 2])).sum() < math.pi  # turned less than half a turn in all


def test_a_stopped_robot_facing_an_obstacle_off_its_line_to_the_goal_gets_going(planner):
    """Scored on the ΔT rollout, the intrusion into the 2 m obstacle horizon (β2 = 3.2 per m) grew faster than
    the goal term fell (β1 = 2.4 per m) for the few cm a stopped robot can roll out: it stayed stopped."""
    ang = np.linspace(0.3, 0.6, 6)
    bush = np.stack([2.0 * np.cos(ang), 2.0 * np.sin(ang)], axis=1)  # 2 m away, 17–34° to the left
    v, w, pose = 0.0, 0.0, np.zeros(3)
    for _ in range(150):  # 3 s at 50 Hz, the obstacle fixed in the world
        c, s = math.cos(pose[2]), math.sin(pose[2])
        rel = bush - pose[:2]
        obs = np.stack([c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]], axis=1)
        gx, gy = 6.0 - pose[0], 0.6 - pose[1]
        p = planner.plan((c * gx + s * gy, -s * gx + c * gy), v, w, Gait.TROT, 0.02, obs)
        v, w = p.v, p.omega
        pose = pose + 0.02 * np.array([v * c, v * s, w])
    assert v > 0.3 and pose[0] > 0.5


def test_the_grid_carries_pixel_labels_to_the_same_cells_and_rolls_them():
    """What the route layer re-prices (issue 28): each seen cell's own pixel lands on the cells the cost does."""
    def patch(wx, wy):
        return np.where((wx > 2.0) & (wx < 3.0), 200.0, 30.0)

    grid = GroundGrid(0.1, 12.0, 6.0)
    image = _render((0.0, 0.0, 0.0), patch)
    labels = np.repeat(np.repeat(image, 40, axis=0), 40, axis=1)  # every pixel of a cell holds the cell's value
    grid.update((0.0, 0.0, 0.0), image, (240, 320), CAM, 40, pixels={"label": labels})
    seen = np.isfinite(grid.values)
    assert seen.sum() > 100
    np.testing.assert_array_equal(np.isfinite(grid.pixels["label"]), seen)
    np.testing.assert_array_equal(grid.pixels["label"][seen], grid.values[seen])
    before = grid.pixels["label"].copy()
    grid.recentre(1.0, 0.5)  # 10 cells on in x, 5 in y: every layer rolls alike
    np.testing.assert_array_equal(grid.pixels["label"][:-10, :-5], before[10:, 5:])
    np.testing.assert_array_equal(np.isfinite(grid.pixels["label"]), np.isfinite(grid.values))


def test_a_turn_on_the_spot_slows_down_and_turns_at_the_limits():
    """DwaPlanner.rotate: v falls by accel_v·period to 0 at most, ω moves by accel_omega·period towards ±ω_max on the
    goal's side."""
    cfg = load_config().planner
    p = DwaPlanner(cfg)
    r = p.rotate((-1.0, -0.5), 0.3, 0.0, 0.1)
    assert r.v == pytest.approx(0.3 - cfg.accel_v * 0.1)
    assert r.omega == pytest.approx(-cfg.accel_omega * 0.1)
    r = p.rotate((-1.0, 0.5), 0.01, 0.19, 0.1)
    assert r.v == 0.0 and r.omega == pytest.approx(cfg.omega_max)  # capped at ω_max


def test_a_robot_standing_before_a_bush_on_its_line_gets_going_round_it(planner):
    """The freeze hunt's random-0-012 (issue 42; docs/method.md "Five planner fixes", 1 and 2): a bush 1.65 m ahead of
    a standing robot, the route's point 1.8 m off at 25° right. Every sample commits to a 1.5 m path, and the window
    of a standing robot holds only gentle curvatures, so every path ran into the bush: with collisions on the path,
    feasible 0 and (0, 0) — 60 s at the start for all three methods. Collisions are now on the ΔT rollout, and a
    path that hits scores less the later it hits."""
    ang = np.linspace(-1.2, 1.2, 13)
    bush = np.stack([1.65 - 0.3 * np.cos(ang), -0.13 + 0.3 * np.sin(ang)], axis=1)  # its near side, 0.3 m radius
    v, w, pose = 0.0, 0.0, np.zeros(3)
    first, closest = None, math.inf
    for _ in range(500):  # 10 s at 50 Hz, the bush fixed in the world
        c, s = math.cos(pose[2]), math.sin(pose[2])
        rel = bush - pose[:2]
        obs = np.stack([c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]], axis=1)
        gx, gy = 1.63 - pose[0], -0.76 - pose[1]
        p = planner.plan((c * gx + s * gy, -s * gx + c * gy), v, w, Gait.TROT, 0.02, obs)
        first = p if first is None else first
        v, w = p.v, p.omega
        pose = pose + 0.02 * np.array([v * c, v * s, w])
        closest = min(closest, float(np.hypot(*(bush - pose[:2]).T).min()))
    assert first.feasible > 0  # (on the path: 0 of 105)
    assert closest >= ROBOT_RADIUS
    # it gets going (it stood at the start); the DWA alone then turns away from the bush and stands 0.2 m on — the
    # navigator's route and rotate rule walk it round (test_navigator.py::test_a_robot_standing_before_a_bush_...)
    assert math.hypot(pose[0], pose[1]) > 0.15


def test_obstacle_term_by_hand():
    """obs: (2 m − clearance)⁺ for a path that keeps the robot radius; (2 − 0.35) + (L − s_hit) for one that comes
    within it at arc length s_hit (4 points on L = 2 m: s = 0.5, 1.0, 1.5, 2.0)."""
    clear = np.array([
        [3.0, 2.5, 2.2, 2.1],  # never within the horizon: 0
        [1.5, 1.2, 0.9, 1.1],  # clears: 2 − 0.9
        [1.0, 0.6, 0.3, 0.1],  # within the radius from s = 1.5: 1.65 + 0.5
        [0.2, 0.1, 0.1, 0.2],  # from s = 0.5: 1.65 + 1.5
    ])
    got = obstacle_term(clear, 2.0)
    np.testing.assert_allclose(got, [0.0, 1.1, OBS_HORIZON - ROBOT_RADIUS + 0.5, OBS_HORIZON - ROBOT_RADIUS + 1.5])
    graze = obstacle_term(np.array([[1.0, ROBOT_RADIUS + 1e-9], [1.0, ROBOT_RADIUS - 1e-9]]), 1.0)
    assert graze[0] == pytest.approx(graze[1])  # continuous where a path grazes at its end
    # two paths that touch an obstacle point (clearance 0: the old term was 2 m for both): the later hit scores less
    early, late = obstacle_term(np.array([[0.0, 0.0, 0.5, 0.5], [1.0, 0.8, 0.5, 0.0]]), 2.0)
    assert late == pytest.approx(OBS_HORIZON - ROBOT_RADIUS)
    assert early == pytest.approx(OBS_HORIZON - ROBOT_RADIUS + 1.5)
