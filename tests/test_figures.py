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
