"""What the figures show a reader (issue 30): legends list only what is drawn, axes in metres, C_c's real scale."""

from __future__ import annotations

from types import SimpleNamespace

import matplotlib.pyplot as plt
import numpy as np

from amco_cli.evaluation.figures import CostmapPanels, Track, _draw_ground, _gait_handles, plot_method_tracks


def _scenario() -> SimpleNamespace:
    patch = SimpleNamespace(rect=(2.0, 6.0, -1.0, 1.0), look=None, material="bush", physics={}, name="bushes")
    bush = SimpleNamespace(kind="bush", x=8.0, y=1.5, radius=0.4)
    return SimpleNamespace(bounds=(-1.0, 10.0, -3.0, 3.0), base="concrete", patches=[patch], obstacles=[bush],
                           start=(0.0, 0.0, 0.0), goal=(9.0, 0.0))


def _labels(handles: list) -> list[str]:
    return [h.get_label() for h in handles]


def test_gait_legend_lists_the_gaits_walked_and_failure_only_when_one_failed():
    crawl = Track(xy=np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]), gaits=["crawl", "crawl", "crawl"])
    assert _labels(_gait_handles([crawl])) == ["path: crawl"]
    failed = Track(xy=np.array([[0.0, 0.0], [1.0, 0.0]]), gaits=["trot", "crawl"], failed=True)
    assert _labels(_gait_handles([crawl, failed])) == ["path: trot", "path: crawl", "failed here"]


def test_a_stop_as_asked_is_drawn_as_a_stop_not_a_failure(tmp_path):
    """Issue 43: a track that ended as the user asked (--time-limit, the log's end) gets "stopped here", no ×."""
    stopped = Track(xy=np.array([[0.0, 0.0], [1.0, 0.0]]), gaits=["trot", "trot"], stopped=True)
    assert _labels(_gait_handles([stopped])) == ["path: trot", "stopped here (as asked)"]
    failed = Track(xy=np.array([[0.0, 0.0], [1.0, 0.0]]), gaits=["trot", "trot"], failed=True)
    assert _labels(_gait_handles([failed])) == ["path: trot", "failed here"]
    fig, ax = plt.subplots()
    try:
        from amco_cli.evaluation.figures import _draw_track

        _draw_track(ax, stopped)
        markers = [ln.get_marker() for ln in ax.get_lines()]
        colours = [ln.get_color() for ln in ax.get_lines()]
    finally:
        plt.close(fig)
    assert "x" not in markers and "|" in markers and "r" not in colours


def test_ground_legend_names_each_thing_once():
    fig, ax = plt.subplots()
    try:
        labels = _labels(_draw_ground(ax, _scenario()))
    finally:
        plt.close(fig)
    assert labels == ["concrete", "bush", "bush (obstacle)", "start", "goal"]
    assert "pole" not in labels and "tree" not in labels


def test_method_tracks_have_axes_in_metres(tmp_path, monkeypatch):
    seen: list[tuple[str, str]] = []
    real = plt.Figure.savefig

    def spy(fig, *args, **kwargs):
        seen.extend((ax.get_xlabel(), ax.get_ylabel()) for ax in fig.axes if ax.axison)
        return real(fig, *args, **kwargs)

    monkeypatch.setattr(plt.Figure, "savefig", spy)
    track = Track(xy=np.array([[0.0, 0.0], [4.0, 0.2], [9.0, 0.0]]), gaits=["trot"] * 3)
    plot_method_tracks(_scenario(), {"ganav": [track], "amco": [track]}, tmp_path / "f.png", "t")
    assert seen == [("x (m)", "y (m)")] * 2
    assert (tmp_path / "f.png").stat().st_size > 0


def test_the_coupled_panel_is_drawn_on_its_own_scale():
    # eq. 6: ξ·clip(C_g + C_h, 0, 255) + C_p reaches 510 (ξ = 1, both at 255); a 0–255 bar would saturate at 255
    titles = {title: (lo, hi) for title, _, lo, hi in CostmapPanels.MAPS}
    coupled = next(t for t in titles if t.startswith("C_c"))
    assert titles[coupled] == (0.0, 510.0) and "510" in coupled
    assert all(hi == 255.0 for t, (_, hi) in titles.items() if t != coupled)


# ---- panels one can read (issue 43, item 6) -------------------------------------------------------------------


def _result(gh: int = 6, gw: int = 8):
    from amco_cli.core.datatypes import Gait
    from amco_cli.mapping.costmaps import CostMapResult

    ramp = np.tile(np.linspace(0.0, 255.0, gh)[:, None], (1, gw))
    return CostMapResult(ramp, ramp - 128.0, ramp, 2 * ramp, 0.8, Gait.CRAWL, None, None, 0.5)  # type: ignore[arg-type]


def test_costmap_panels_have_no_cell_numbers_a_near_far_axis_and_little_white(tmp_path):
    from PIL import Image

    panels = CostmapPanels()
    rgb = np.full((240, 320, 3), 90, dtype=np.uint8)
    try:
        panels.render(rgb, rgb, _result(), tmp_path / "p.png", "frame")
        for ax in panels.map_axes:
            assert [t.get_text() for t in ax.get_yticklabels()] == ["far", "near"]
            assert ax.images[0].get_array().shape[:2] == (6, 8)  # one pixel per cell: no number written in it
            assert not ax.texts
    finally:
        panels.close()
    a = np.asarray(Image.open(tmp_path / "p.png").convert("RGB"))
    white_rows = (a == 255).all(-1).all(1).mean()
    assert white_rows < 0.15, f"{white_rows:.0%} of the panel's rows are white"


def test_ellipse_panels_have_their_own_scale_and_name_the_materials():
    from amco_cli.core.datatypes import Gait
    from amco_cli.core.resources import project_root
    from amco_cli.core.terrain import Label, class_name
    from amco_cli.evaluation.figures import ellipse_figure
    from amco_cli.perception.proprio import Ellipse, EllipseModel

    model = EllipseModel.load(project_root() / "models" / "ellipses" / "default.yaml")
    big = Ellipse(np.array([40.0, 30.0]), np.diag([25.0, 16.0]), 10, 1.0)
    model.ellipses[(Label.POOR_FOOTHOLD, Gait.AMBLE)] = big  # one terrain's ellipse far larger than the others'
    fig = ellipse_figure(model)
    try:
        axes = dict(zip([Label.STABLE, Label.GRANULAR, Label.POOR_FOOTHOLD, Label.HIGH_RESISTANCE], fig.axes[:4],
                        strict=True))
        stable_span = np.diff(axes[Label.STABLE].get_xlim())[0]
        poor_span = np.diff(axes[Label.POOR_FOOTHOLD].get_xlim())[0]
        assert poor_span > 40 and stable_span < 15  # the stable panel is not drawn on the large one's scale
        assert axes[Label.POOR_FOOTHOLD].get_title().startswith("poor foothold (rocks")
        assert "granular (sand" in axes[Label.GRANULAR].get_title()
    finally:
        plt.close(fig)
    assert class_name(Label.HIGH_RESISTANCE) == "high resistance (grass, bush, vegetation)"


def test_a_pole_legend_marker_is_the_size_of_the_drawn_pole():
    from amco_cli.evaluation.figures import marker_points

    sc = _scenario()
    sc.bounds = (-1.0, 30.0, -5.0, 5.0)
    sc.obstacles = [SimpleNamespace(kind="pole", x=8.0, y=1.5, radius=0.08),
                    SimpleNamespace(kind="tree", x=12.0, y=-2.0, radius=0.4)]
    fig, ax = plt.subplots(figsize=(11, 4.8))
    try:
        handles = {h.get_label(): h for h in _draw_ground(ax, sc)}
        ax.set_aspect("equal")
        drawn = marker_points(ax, 2 * 0.08)  # the drawn circle's diameter in points
        assert handles["pole"].get_markersize() < 3.5
        assert abs(handles["pole"].get_markersize() - drawn) < 0.3 * drawn + 0.5
        assert handles["tree"].get_markersize() > handles["pole"].get_markersize()
    finally:
        plt.close(fig)
