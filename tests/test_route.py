"""The route layer on the planner alone (issue 28): minimum-cost routes over the ground grid, priced in the DWA's
exchange rate (1 + (β3/β1)·cost metres per metre), with hysteresis. No simulator."""

from __future__ import annotations

import itertools
import math
import time

import numpy as np
import pytest

from amco_cli.mapping.ground_grid import GroundGrid
from amco_cli.planning.route import RoutePlanner

PER_COST = 0.05 / 2.4  # β3 / β1, the paper's weights


def field(patch_cost: float, base: float = 29.7, rect=(1.5, 4.5, -1.0, 1.0), unseen=None) -> GroundGrid:
    """A 12 m grid around the origin: ``base`` everywhere, ``patch_cost`` in ``rect``; ``unseen(x, y)`` → NaN."""
    g = GroundGrid(0.1, 12.0, 6.0)
    x0, x1, y0, y1 = rect

    def value(x, y):
        v = np.where((x >= x0) & (x < x1) & (y >= y0) & (y < y1), patch_cost, base)
        return np.where(unseen(x, y), np.nan, v) if unseen is not None else v

    g.fill_world(value)
    return g


def inside(route, rect=(1.5, 4.5, -1.0, 1.0)) -> float:
    """Metres of the route inside ``rect`` (sampled every 1 cm)."""
    pts = route.xy
    seg = np.hypot(np.diff(pts[:, 0]), np.diff(pts[:, 1]))
    total = 0.0
    for a, b, ln in zip(pts[:-1], pts[1:], seg, strict=True):
        n = max(1, int(ln / 0.01))
        f = (np.arange(n) + 0.5) / n
        x, y = a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])
        total += ln * float(((x >= rect[0]) & (x < rect[1]) & (y >= rect[2]) & (y < rect[3])).mean())
    return total


def test_a_costly_patch_on_the_straight_line_is_walked_around():
    # crossing 3 m at 97.5 instead of 29.7 adds 3·67.8·β3/β1 = 4.24 m; the bypass (≈ 1.1 m longer at 29.7, ×1.62)
    # adds ≈ 1.8 m: walk around
    r = RoutePlanner(0.2, PER_COST).plan(field(97.5), (0.0, 0.0, 0.0), (5.8, 0.0))
    assert r.reaches_goal and inside(r) < 0.1, inside(r)  # (the taut line may clip a corner cell of the patch)
    assert np.abs(r.xy[:, 1]).max() > 1.0  # it left the straight line, to one side of the patch
    assert r.xy[-1].tolist() == [5.8, 0.0]


def test_a_patch_not_worth_the_detour_is_crossed():
    # at 40 the crossing adds 3·10.3·β3/β1 = 0.64 m, less than the bypass's ≈ 1.8 m
    r = RoutePlanner(0.2, PER_COST).plan(field(40.0), (0.0, 0.0, 0.0), (5.8, 0.0))
    assert inside(r) > 2.9 and np.abs(r.xy[:, 1]).max() < 0.2


def test_a_uniform_field_gives_the_straight_line():
    r = RoutePlanner(0.2, PER_COST).plan(field(29.7), (0.0, 0.0, 0.0), (5.8, 0.0))
    assert np.abs(r.xy[:, 1]).max() < 0.11  # within the route cells' half width
    length = float(np.hypot(np.diff(r.xy[:, 0]), np.diff(r.xy[:, 1])).sum())
    assert length == pytest.approx(5.8, rel=0.02)  # (route cells' centres are 0.1 m off the line)
    assert r.cost == pytest.approx(5.8 * (1 + PER_COST * 29.7), rel=0.02)  # metre-equivalents


def test_a_goal_beyond_the_grid_is_reached_through_its_edge():
    planner = RoutePlanner(0.2, PER_COST)
    r = planner.plan(field(29.7), (0.0, 0.0, 0.0), (30.0, 2.0))
    assert not r.reaches_goal
    end = r.xy[-1]
    assert end[0] > 5.5 and abs(end[1] - 6.0 * 2.0 / 30.0) < 0.4  # leaves the grid towards the goal
    assert r.lookahead(0.0, 0.0, 1.5)[0] == pytest.approx(1.5, abs=0.1)
    # a 2 m thick band of costly ground across the way out (crossing it adds 2·225·β3/β1 = 9.4 m): the route
    # leaves the grid round its end, not through it
    wall = field(255.0, rect=(3.0, 5.0, -6.0, 4.0))
    r = RoutePlanner(0.2, PER_COST).plan(wall, (0.0, 0.0, 0.0), (30.0, 0.0))
    assert inside(r, (3.0, 5.0, -6.0, 4.0)) < 0.05 and r.xy[:, 1].max() > 4.0


def test_two_equal_bypasses_do_not_flip_flop():
    rng = np.random.default_rng(0)

    def sides(memory: bool) -> list[int]:
        planner = RoutePlanner(0.2, PER_COST, hysteresis=0.05)
        out = []
        for _ in range(30):  # a patch symmetric about the robot's line (y = 0.1, a route cell's centre), replanned
            g = field(97.5, rect=(1.5, 4.5, -0.9, 1.1))  # with a little noise on every cell
            g.values = g.values + rng.normal(0.0, 1.0, g.values.shape)
            if not memory:
                planner.route = None  # every replan from scratch
            r = planner.plan(g, (0.0, 0.0, 0.0), (5.9, 0.1))  # (the robot's route cell is centred at y = 0.1)
            out.append(int(np.sign(r.xy[np.argmax(np.abs(r.xy[:, 1] - 0.1)), 1] - 0.1)))
        return out

    held = sides(memory=True)
    assert len(set(held)) == 1, held
    assert len(set(sides(memory=False))) == 2  # without it the noise alone flips the bypass


def test_a_route_through_unseen_ground_prices_it_at_the_cheapest_seen():
    # only the patch and a strip behind the robot are seen: unseen ground costs the 10th percentile of the seen
    # route cells (the strip's 29.7, the freespace assumption), not their mean (≈ 63, raised by the patch)
    g = field(97.5, unseen=lambda x, y: ~((x < 0.0) | ((x >= 1.5) & (x < 4.5) & (np.abs(y) < 1.0))))
    planner = RoutePlanner(0.2, PER_COST)
    per_m, prior_m, *_ = planner.costs(g)
    assert prior_m == pytest.approx(1 + PER_COST * 29.7)
    r = planner.plan(g, (0.0, 0.0, 0.0), (5.8, 0.0))
    assert inside(r) < 0.1 and r.reaches_goal
    # the patch seen, its flanks never: at the mean (63) the bypass through them would cost more than it saves
    flanks = field(97.5, unseen=lambda x, y: (x >= 1.0) & (x < 5.0) & (np.abs(y) >= 1.0))
    r = RoutePlanner(0.2, PER_COST).plan(flanks, (0.0, 0.0, 0.0), (5.8, 0.0))
    assert inside(r) < 0.1 and r.reaches_goal
    # nothing seen at all: every cell alike, the straight line
    blank = GroundGrid(0.1, 12.0, 6.0)
    r = RoutePlanner(0.2, PER_COST).plan(blank, (0.0, 0.0, 0.0), (5.8, 0.0))
    assert np.abs(r.xy[:, 1]).max() < 0.11


def test_a_uniform_corridor_with_noise_gives_a_taut_straight_route():
    # every 8-connected cell path of one length ties in a uniform corridor; the route pulled taut is the straight
    # line (without it, the search's order picked a side: AMCO drifted 0.6 m on `flat`)
    rng = np.random.default_rng(1)
    g = field(43.0, base=43.0)  # uniform
    g.values = g.values + rng.uniform(-0.5, 0.5, g.values.shape)
    planner = RoutePlanner(0.2, PER_COST)
    for goal in ((5.8, 0.0), (30.0, 0.0), (5.0, 1.3)):
        r = planner.plan(g, (0.05, 0.03, 0.0), goal)
        if r.reaches_goal:
            assert len(r.xy) <= 3, r.xy  # robot → (at most one bend) → goal
        gx, gy = goal
        d = np.abs((r.xy[:, 0] - 0.05) * gy - (r.xy[:, 1] - 0.03) * gx) / math.hypot(gx, gy)  # off the line
        assert d.max() < 0.15, (goal, r.xy)


def test_obstacles_block_their_cells_and_the_route_keeps_the_radius():
    obstacles = np.array([[2.5, y] for y in np.arange(-0.6, 0.61, 0.1)])  # a lidar-seen wall across the line
    r = RoutePlanner(0.2, PER_COST, robot_radius=0.35).plan(field(29.7), (0.0, 0.0, 0.0), (5.8, 0.0), obstacles)
    d = np.hypot(r.xy[:, None, 0] - obstacles[None, :, 0], r.xy[:, None, 1] - obstacles[None, :, 1]).min()
    assert d > 0.35 and r.reaches_goal


def test_a_replan_on_the_12_m_grid_is_fast():
    planner, g = RoutePlanner(0.2, PER_COST), field(97.5)
    planner.plan(g, (0.0, 0.0, 0.0), (30.0, 0.0))
    t0 = time.perf_counter()
    for _ in range(5):
        planner.plan(g, (0.0, 0.0, 0.0), (30.0, 0.0))
    assert (time.perf_counter() - t0) / 5 < 0.05  # a loose bound against a pathology; benchmarks/ has the figure
    assert math.isfinite(planner.route.cost)


def test_the_ground_grid_keeps_each_cells_own_pixel_not_its_image_cells_mix():
    """A far image cell (n = 40 px, row 1 sees 3.1 to 35 m of ground) holds one value for metres of ground; the
    route's labels are sampled per ground cell at the pixel its centre projects to."""
    from amco_cli.core.config import load_config
    from amco_cli.perception.camera import PinholeCamera, pixels_to_ground

    cfg = load_config()
    cam = PinholeCamera.from_config(cfg.perception.camera)
    h, w, n = cam.height, cam.width, 40
    # ground nearer than 4 m labelled 0, farther 1 (in pixels: rows below / above the 4 m row)
    v = np.arange(h, dtype=float)
    x, _, hit = pixels_to_ground(cam, np.full(h, cam.cx), v)
    far_row = hit & (x > 4.0)
    labels = np.where(far_row[:, None], 1, 0) * np.ones((h, w), dtype=np.int64)
    image_map = np.full((h // n, w // n), 7.0)
    g = GroundGrid(0.1, 12.0, 6.0)
    g.update((0.0, 0.0, 0.0), image_map, (h, w), cam, n, pixels={"label": labels})
    lab = g.pixels["label"]
    wx, wy = g.centres()
    seen = np.isfinite(lab)
    assert seen.sum() > 100 and np.isfinite(g.values[seen]).all()
    near, far = seen & (np.abs(wy) < 0.5) & (wx < 3.8), seen & (np.abs(wy) < 0.5) & (wx > 4.2)
    assert near.any() and far.any()
    assert (lab[near] == 0).all() and (lab[far] == 1).all()  # the boundary at 4 m, not at an image cell's edge
    g.recentre(1.0, 0.0)  # rolls with the grid, like its values
    assert np.isfinite(g.pixels["label"]).sum() <= seen.sum()


def test_a_route_past_an_obstacle_keeps_a_finite_cost():
    """A diagonal move past a blocked cell's corner is priced as the search priced it (its two end cells), not as
    blocked because a quarter-cell sample touched the corner: an infinite cost made the navigator drop the route."""
    rng = np.random.default_rng(0)
    ang = np.linspace(-math.pi, math.pi, 72, endpoint=False)
    r = 1.2 + 3.0 * rng.random(72)  # every beam hits: a cluttered lidar scan
    obstacles = np.stack([r * np.cos(ang), r * np.sin(ang)], axis=1)
    planner = RoutePlanner(0.2, PER_COST)
    for goal in ((5.8, 0.0), (30.0, 3.0), (-4.0, 2.0)):
        route = planner.plan(field(29.7), (0.0, 0.0, 0.0), goal, obstacles)
        assert math.isfinite(route.cost) and len(route.xy) >= 2, (goal, route.cost)


def test_the_route_keeps_off_a_bush_where_there_is_room():
    """docs/method.md "Five planner fixes", 3 (the freeze hunt's random-0-012): a bush (0.5 m) on the line. Blocked only
    within the robot radius and half a cell, the route passed 0.45 m from its surface, where every DWA path scores
    obs; inflated as Nav2 inflates (252·exp(−10·(d − 0.45)) cost units out to 1.0 m) it keeps farther off (a
    little: 56 cost units at 0.6 m, against 29.7 of ground)."""
    ang = np.linspace(-math.pi, math.pi, 60, endpoint=False)
    bush = np.stack([2.5 + 0.5 * np.cos(ang), 0.05 + 0.5 * np.sin(ang)], axis=1)
    plain = RoutePlanner(0.2, PER_COST).plan(field(29.7), (0.0, 0.0, 0.0), (5.8, 0.0), bush)
    inflated = RoutePlanner(0.2, PER_COST, inflation_m=1.0).plan(field(29.7), (0.0, 0.0, 0.0), (5.8, 0.0), bush)

    def gap(route):  # the route's least distance to the bush's surface points, sampled every 1 cm
        pts = route.xy
        f = np.linspace(0.0, 1.0, 101)[:, None]
        samples = np.concatenate([a + f * (b - a) for a, b in itertools.pairwise(pts)])
        return float(np.hypot(samples[:, None, 0] - bush[None, :, 0], samples[:, None, 1] - bush[None, :, 1]).min())

    assert 0.45 < gap(plain) < 0.55  # (measured 0.52)
    assert gap(inflated) > gap(plain) + 0.05 and inflated.reaches_goal  # (measured 0.60)


def test_inflated_cell_costs_by_hand():
    """One obstacle point: a route cell at distance d costs max(ground, 1 + β3/β1·252·exp(−10·(d − 0.45))) per metre
    for 0.45 < d ≤ 1.0, inf within 0.45, the ground's beyond."""
    planner = RoutePlanner(0.2, PER_COST, inflation_m=1.0)
    g = field(29.7)
    per_m, _, m, size, corner = planner.costs(g, np.array([[0.1, 0.1]]))
    cx = corner[0] + (np.arange(m) + 0.5) * size
    cy = corner[1] + (np.arange(m) + 0.5) * size
    d = np.hypot(*np.meshgrid(cx - 0.1, cy - 0.1, indexing="ij"))
    ground = 1.0 + PER_COST * 29.7
    ring = (d > 0.45) & (d <= 1.0)
    expect = np.maximum(ground, 1.0 + PER_COST * 252.0 * np.exp(-10.0 * (d - 0.45)))
    far = d > 1.0 + 0.45 + 0.2  # beyond the inflation and the footprint's reach of it
    assert np.isinf(per_m[d <= 0.45]).all()
    np.testing.assert_allclose(per_m[far], ground)
    # inside the ring a cell is at least its own inflation (the footprint filter may price it by a nearer cell)
    assert (per_m[ring] >= expect[ring] - 1e-9).all() and ring.sum() > 10


def test_the_look_ahead_point_is_in_line_of_sight():
    """docs/method.md "Five planner fixes", 4: 2 m along a route that bends round an obstacle, the straight line to the
    point cuts the corner (here 0.35 m from the obstacle); the point in line of sight is the farthest whose line and
    route keep the route's reach (0.45 m)."""
    from amco_cli.planning.route import Route

    r = Route(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]]), 1.0, True)
    post = np.array([[0.5, 0.5]])
    assert r.lookahead(0.0, 0.0, 2.0) == pytest.approx((1.0, 1.0))  # its line passes the post at 0.0 m
    x, y = r.visible_lookahead(0.0, 0.0, 2.0, post, 0.45)
    # along the leg (1, 0) → (1, 2): the line from the origin to (1, t) passes the post at |0.5·t − 0.5| / √(1 + t²)
    # ≥ 0.45 for t ≤ 0.097; the candidates lie every 5 cm along the route: t = 0.05 (0.10 passes it at 0.448)
    assert (x, y) == pytest.approx((1.0, 0.05))
    assert r.visible_lookahead(0.0, 0.0, 2.0, None, 0.45) == pytest.approx((1.0, 1.0))
    assert r.visible_lookahead(0.0, 0.0, 2.0, np.array([[5.0, 5.0]]), 0.45) == pytest.approx((1.0, 1.0))
