"""The cost maps (eq. 1, 3, 5, 6), gait selection (eq. 2) and the camera projection."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from amco_cli.core.datatypes import Gait
from amco_cli.core.terrain import NUM_LABELS, TERRAIN_TYPES, Label
from amco_cli.mapping.costmaps import CostMapper, CostScales, predominant_terrain
from amco_cli.mapping.equations import (
    TerrainHistory,
    cell_label_counts,
    couple,
    general_knowledge_map,
    history_map,
    normalized_distance,
    proprioception_map,
)
from amco_cli.perception.camera import PinholeCamera
from amco_cli.perception.proprio import EllipseModel

from .conftest import DEFAULT_ELLIPSES

AREAS = {0: 1.0, 1: 4.0, 2: 9.0, 3: 16.0, 4: 100.0, 5: 100.0, 6: 50.0}


def test_general_knowledge_map_by_hand():
    labels = np.array(
        [
            [0, 0, 1, 1],
            [0, 1, 1, 1],
            [2, 2, 3, 3],
            [2, 4, 3, 3],
        ]
    )
    c = general_knowledge_map(labels, AREAS, n=2, gamma=2.0)
    # γ/n² Σ: top-left 0,0,0,1 → 2/4·(1+1+1+4) = 3.5; top-right 1,1,1,1 → 2/4·16 = 8
    # bottom-left 2,2,2,4 → 2/4·(9·3 + 100) = 63.5; bottom-right 3·4 → 2/4·64 = 32
    assert c == pytest.approx(np.array([[3.5, 8.0], [63.5, 32.0]]))


def test_general_knowledge_map_crops_to_whole_cells_and_checks_labels():
    labels = np.zeros((5, 7), dtype=np.uint8)
    assert general_knowledge_map(labels, AREAS, n=2, gamma=1.0).shape == (2, 3)
    with pytest.raises(ValueError, match=r"unknown label ids \[9\]"):
        general_knowledge_map(np.full((4, 4), 9), AREAS, n=2, gamma=1.0)
    with pytest.raises(ValueError, match=r"no min-area value for label\(s\) \['obstacle'\]"):
        general_knowledge_map(np.full((4, 4), 4), {0: 1.0}, n=2, gamma=1.0)


def test_history_window_rate_and_sum_by_hand():
    h = TerrainHistory(alpha=4.5, window_s=2.0, rate_hz=2.0)  # capacity 4 samples
    assert h.add(0.0, 1, 30.0, 10.0)  # +20
    assert not h.add(0.2, 1, 99.0, 0.0)  # faster than 2 Hz: dropped
    assert h.add(0.5, 1, 5.0, 10.0)  # -5
    per = h.per_terrain(0.5)
    assert per[1] == pytest.approx(4.5 * (20 - 5) / 4)
    assert per[0] == per[2] == per[3] == 0.0  # never walked on
    for k, t in enumerate([1.0, 1.5, 2.0, 2.5]):
        h.add(t, 1, 10.0 + k, 10.0)  # +0, +1, +2, +3
    # window keeps t >= 0.5 and at most 4 samples: the last four
    assert h.per_terrain(2.5)[1] == pytest.approx(4.5 * (0 + 1 + 2 + 3) / 4)
    assert h.per_terrain(10.0)[1] == 0.0  # all older than the window
    assert h.walked() == set()


def test_history_map_spreads_by_pixel_share():
    labels = np.array([[1, 1, 0, 0], [1, 0, 0, 0]])
    counts = cell_label_counts(labels, 2)
    per = np.zeros(NUM_LABELS)
    per[1] = 40.0
    assert history_map(counts, per, 2) == pytest.approx(np.array([[30.0, 0.0]]))


def test_normalized_distance_is_ground_distance_through_the_camera_by_hand(cfg):
    """d of eq. 5: ground distance (from the body centre) of the point each cell centre sees, over range_m."""
    cam = PinholeCamera.from_config(cfg.perception.camera)
    d = normalized_distance(cam, 6, 8, 40, 4.0)
    # the bottom-centre-left cell's centre pixel (140, 220): the ray meets the ground by hand
    th = math.radians(cam.pitch_deg)
    xc, yc = (140 - cam.cx) / cam.fx, (220 - cam.cy) / cam.fy
    rx, ry, rz = -yc * math.sin(th) + math.cos(th), -xc, -yc * math.cos(th) - math.sin(th)
    lam = cam.mount_height / -rz
    gx, gy = cam.mount_forward + lam * rx, lam * ry
    assert d[5, 3] == pytest.approx(math.hypot(gx, gy) / 4.0)
    assert d[5, 3] == pytest.approx(d[5, 4])  # mirror cells at the same ground distance: no sideways gradient
    assert d[0].tolist() == [1.0] * 8  # the top row sees the sky (or beyond range_m)
    assert np.all(np.diff(d[:, 4]) <= 1e-12)  # nearer ground lower in the image


def test_proprioception_map_by_hand():
    d = np.array([[1.0, 0.5], [0.25, 0.0]])
    c = proprioception_map(d, s=3.0, U=127.0, delta=10.0, s_mod=1.0)
    assert c[1, 1] == pytest.approx(147.0)  # U + δ·(s − s_mod) at d = 0
    assert c == pytest.approx(np.array([[0.0, 73.5], [110.25, 147.0]]))
    assert proprioception_map(d, s=100.0, U=127.0, delta=10.0, s_mod=1.0)[1, 1] == 255.0
    assert proprioception_map(d, s=0.0, U=10.0, delta=100.0, s_mod=1.0)[1, 1] == 0.0
    assert not proprioception_map(d, s=None, U=127.0, delta=10.0, s_mod=1.0).any()


def test_proprioception_map_rises_when_the_robot_feels_worse():
    d = np.linspace(0.0, 1.0, 48).reshape(6, 8)
    lo = proprioception_map(d, 1.0, 127.0, 31.875, 2.0)
    hi = proprioception_map(d, 3.0, 127.0, 31.875, 2.0)
    assert np.all(hi >= lo) and hi.sum() > lo.sum()


def test_couple_by_hand():
    c_g = np.array([[100.0, 250.0]])
    c_h = np.array([[-150.0, 20.0]])
    c_p = np.array([[10.0, 5.0]])
    # vision part clipped to [0, 255]: [0, 255]; ξ = 0.5
    assert couple(c_g, c_h, c_p, 0.5) == pytest.approx(np.array([[10.0, 132.5]]))
    assert couple(c_g, np.zeros((1, 2)), c_p, 0.0) == pytest.approx(c_p)


label_images = st.integers(1, 6).flatmap(
    lambda n: st.tuples(
        st.just(n),
        arrays(
            np.uint8, st.tuples(st.integers(n, 5 * n), st.integers(n, 5 * n)), elements=st.integers(0, NUM_LABELS - 1)
        ),
    )
)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(label_images, st.floats(0, 1), st.floats(0, 1))
def test_maps_shapes_and_monotone_in_xi(data, xi_a, xi_b):
    n, labels = data
    shape = (labels.shape[0] // n, labels.shape[1] // n)
    counts = cell_label_counts(labels, n)
    assert counts.shape == (*shape, NUM_LABELS) and counts.sum() == shape[0] * shape[1] * n * n
    c_g = general_knowledge_map(labels, AREAS, n, 1.0)
    per = np.zeros(NUM_LABELS)
    per[1] = -30.0
    per[2] = 60.0
    c_h = history_map(counts, per, n)
    c_p = proprioception_map(np.full(shape, 0.5), 2.0, 127.0, 31.875, 1.0)
    assert c_g.shape == c_h.shape == c_p.shape == shape
    lo, hi = sorted((xi_a, xi_b))
    assert np.all(couple(c_g, c_h, c_p, lo) <= couple(c_g, c_h, c_p, hi) + 1e-9)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(label_images, st.sets(st.sampled_from([int(t) for t in TERRAIN_TYPES])))
def test_zero_history_for_terrains_never_walked_on(data, walked):
    n, labels = data
    h = TerrainHistory(4.5, 10.0, 100.0)
    for k, terrain in enumerate(sorted(walked)):
        h.add(0.01 * k, terrain, 200.0, 10.0)
    counts = cell_label_counts(labels, n)
    c_h = history_map(counts, h.per_terrain(0.1), n)
    only_unwalked = counts[..., sorted(walked)].sum(axis=-1) == 0 if walked else np.ones(c_h.shape, bool)
    assert np.all(c_h[only_unwalked] == 0.0)
    assert np.all(c_h >= 0.0)


def test_predominant_terrain_ignores_non_terrain():
    labels = np.array([[4, 4, 4], [1, 1, 2]])
    mask = np.ones_like(labels, dtype=bool)
    assert predominant_terrain(labels, mask) == Label.GRANULAR
    assert predominant_terrain(np.full((2, 2), 6), np.ones((2, 2), bool)) is None


def test_camera_projects_ground_points_by_hand():
    cam = PinholeCamera(320, 240, 200.0, 210.0, 160.0, 120.0, mount_height=0.5, mount_forward=0.3, pitch_deg=30.0)
    # the optical axis meets the ground h/tan θ ahead of the camera: the principal point
    ahead = 0.5 / math.tan(math.radians(30.0))
    u, v, front = cam.project_ground(np.array([0.3 + ahead]), np.array([0.0]))
    assert (u[0], v[0], front[0]) == pytest.approx((160.0, 120.0, True))
    # a point 1 m ahead of the camera and 0.2 m to the left
    th = math.radians(30.0)
    zc = 1.0 * math.cos(th) + 0.5 * math.sin(th)
    yc = -1.0 * math.sin(th) + 0.5 * math.cos(th)
    u, v, _ = cam.project_ground(np.array([1.3]), np.array([0.2]))
    assert u[0] == pytest.approx(160.0 - 200.0 * 0.2 / zc)
    assert v[0] == pytest.approx(120.0 + 210.0 * yc / zc)
    _, _, front = cam.project_ground(np.array([0.3 - 5.0]), np.array([0.0]))
    assert not front[0]  # behind the camera
    small = cam.resized(160, 120)
    assert (small.fx, small.cx, small.fy, small.cy) == (100.0, 80.0, 105.0, 60.0)


def test_gait_patch_mask_covers_the_projected_square(cfg):
    cam = PinholeCamera.from_config(cfg.perception.camera)
    mask = cam.ground_patch_mask(0.5, 1.0)
    assert mask.any()
    x0 = cam.mount_forward + 0.5
    u, v, _ = cam.project_ground(np.array([x0 + 0.5]), np.array([0.0]))  # the patch centre
    assert mask[int(v[0]), int(u[0])]
    u, v, _ = cam.project_ground(np.array([x0 + 3.0]), np.array([0.0]))  # beyond it
    assert not mask[int(v[0]), int(u[0])]


def test_cost_scales_are_derived_reproducibly(cfg):
    m = EllipseModel.load(DEFAULT_ELLIPSES)
    s = CostScales.derive(m, cfg.perception)
    areas = np.array([m.min_area(t) for t in TERRAIN_TYPES])
    typ = np.array([m.typical_feel(t) for t in TERRAIN_TYPES])  # issue 41 decision 3: weighted over gaits by 1/area
    assert s.gamma == pytest.approx(255.0 / areas.max())
    assert s.kappa == s.delta  # felt and typical cost in the cost units of eq. 5
    assert s.s_mod == pytest.approx((typ.min() + typ.max()) / 2)
    assert s.U + s.delta * (typ.max() - s.s_mod) == pytest.approx(255.0)
    cfg.perception.rescale_units = False
    paper = CostScales.derive(m, cfg.perception)
    assert (paper.gamma, paper.delta) == (1.0, 31.875)


def test_cost_mapper_layers_by_name(cfg):
    m = EllipseModel.load(DEFAULT_ELLIPSES)
    rgb = np.zeros((240, 320, 3), dtype=np.uint8)
    labels = np.full((240, 320), int(Label.GRANULAR), dtype=np.uint8)
    full = CostMapper(cfg.perception, m)
    assert list(full.layers) == ["general", "history", "proprio"]
    full.record_feel(0.0, Label.GRANULAR, 50.0, Gait.CRAWL)
    r = full(rgb, labels, 50.0, 0.0)
    assert r.xi == 0.0  # a black frame: no brightness, no edges
    assert r.c_c == pytest.approx(r.c_p)
    assert r.c_h.max() > 0 and r.c_p.max() > 0
    ablated = CostMapper(cfg.perception, m, maps=["general"], use_reliability=False)
    ablated.record_feel(0.0, Label.GRANULAR, 50.0, Gait.CRAWL)
    r2 = ablated(rgb, labels, 50.0, 0.0)
    assert r2.xi == 1.0 and not r2.c_h.any() and not r2.c_p.any()
    assert r2.c_c == pytest.approx(r2.c_g)
    no_history = CostMapper(cfg.perception, m, maps=["proprio", "general"])  # order does not matter
    assert list(no_history.layers) == ["general", "proprio"]
    with pytest.raises(ValueError, match="unknown map layer"):
        CostMapper(cfg.perception, m, maps=["general", "lidar"])


def test_method_maps_are_validated_with_a_one_line_error_naming_the_key():
    from amco_cli.core.config import load_config
    from amco_cli.core.errors import UsageError

    with pytest.raises(UsageError, match=r"config key 'method.maps\[1\]': expected a map layer: general, history"):
        load_config(overrides=["method.maps=[general, lidar]"])
    assert load_config(overrides=["method.maps=[]"]).method.maps == []


def test_history_is_zero_on_an_ordinary_day_and_moves_when_the_ground_feels_different(cfg):
    """Typical = κ·(mean s of the (terrain, gait) pair's own windows): feeling exactly that adds 0 (eq. 3)."""
    m = EllipseModel.load(DEFAULT_ELLIPSES)
    mapper = CostMapper(cfg.perception, m)
    g = Gait.TROT
    typ = m.typical_s(Label.GRANULAR, g)
    assert mapper.typical_cost(Label.GRANULAR, g) == pytest.approx(mapper.scales.kappa * typ)
    for k in range(20):
        mapper.record_feel(0.5 * k, Label.GRANULAR, typ, g)
    assert mapper.history.per_terrain(10.0)[Label.GRANULAR] == pytest.approx(0.0, abs=1e-9)
    for k in range(20, 40):  # wet sand: the same look, 1 unit of s worse
        mapper.record_feel(0.5 * k, Label.GRANULAR, typ + 1.0, g)
    h = mapper.history.per_terrain(20.0)[Label.GRANULAR]
    assert mapper.scales.alpha == 1.0  # rescaled units: the difference is a cost as it stands (docs/method.md)
    assert h == pytest.approx(mapper.scales.alpha * mapper.scales.kappa * 1.0)
