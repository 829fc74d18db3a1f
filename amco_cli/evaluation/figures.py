"""Figures: the gait–terrain ellipses (paper Fig. 3), the cost-map panel (paper Fig. 4), the methods' paths (Fig. 6)
and a sweep's success and IMU energy per metre against the swept value."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib import patheffects
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Rectangle
from matplotlib.patches import Ellipse as EllipsePatch

from amco_cli.core.datatypes import GAITS, Gait
from amco_cli.core.files import atomic_path
from amco_cli.core.terrain import TERRAIN_TYPES
from amco_cli.mapping.costmaps import COST_MAX, CostMapResult
from amco_cli.perception.proprio import EllipseModel

#: Line style of each gait, as in the paper's Fig. 3.
GAIT_STYLES = {Gait.TROT: "-", Gait.AMBLE: "--", Gait.CRAWL: "-."}
#: Gait colours chosen to stand out on every terrain colour (none is green or brown), drawn with a white edge.
GAIT_COLORS = {Gait.TROT: "#1f4fd1", Gait.CRAWL: "#e8175d", Gait.AMBLE: "#8e2bd9"}


def _save(fig: plt.Figure, path: str | Path, dpi: int) -> None:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png", bbox_inches="tight")
    plt.close(fig)


def ellipse_figure(model: EllipseModel, points: dict | None = None) -> plt.Figure:
    """One panel per terrain, one ellipse per gait (line style per gait), optional window points. Each panel has
    its own axes, fitted to its own ellipses and the reference (the origin), so a terrain's small ellipses are not
    drawn as dots beside another's large ones; its title names the materials behind the class."""
    from amco_cli.core.terrain import class_name

    fig, axes = plt.subplots(1, len(TERRAIN_TYPES), figsize=(4.5 * len(TERRAIN_TYPES), 4.8), squeeze=False)
    k = math.sqrt(model.k2)
    for ax, terrain in zip(axes[0], TERRAIN_TYPES, strict=True):
        lo, hi = np.zeros(2), np.zeros(2)  # the reference (origin) is always in view
        for gait in GAITS:
            e = model.ellipses.get((terrain, gait))
            if e is None:
                continue
            vals, vecs = np.linalg.eigh(e.cov)
            vals = np.maximum(vals, 0.0)
            angle = math.degrees(math.atan2(vecs[1, 1], vecs[0, 1]))
            width, height = 2 * k * math.sqrt(vals[1]), 2 * k * math.sqrt(vals[0])
            ax.add_patch(EllipsePatch(tuple(e.mean), width, height, angle=angle, fill=False,
                                      linestyle=GAIT_STYLES[gait], color=GAIT_COLORS[gait], linewidth=2,
                                      label=f"{gait.value}: area {e.area(model.k2):.2f}"))
            if points and (terrain, gait) in points:
                pts = points[(terrain, gait)]
                ax.scatter(pts[:, 0], pts[:, 1], s=3, color=GAIT_COLORS[gait], alpha=0.25)
            half = k * np.sqrt(np.diag(e.cov))  # the ellipse's bounding box
            lo, hi = np.minimum(lo, e.mean - half), np.maximum(hi, e.mean + half)
        pad = 0.08 * float((hi - lo).max()) + 1e-9
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
        best = model.best_gait(terrain).value if any((terrain, g) in model.ellipses for g in GAITS) else "—"
        ax.set_title(f"{class_name(terrain)}\n(best: {best})", fontsize=10)
        ax.set_xlabel("PC 1")
        ax.set_ylabel("PC 2")
        ax.legend(loc="upper right", fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle(f"Gait–terrain ellipses ({model.confidence:.0%} confidence; each panel on its own scale)", y=1.04)
    return fig


def plot_ellipses(model: EllipseModel, path: str | Path, points: dict | None = None) -> None:
    """The ellipse figure (:func:`ellipse_figure`) as a PNG."""
    _save(ellipse_figure(model, points), path, dpi=90)


class CostmapPanels:
    """The cost-map panel of the paper's Fig. 4 (RGB, segmentation, C_g, C_h, C_p, C_c, ξ and g*), one per frame.

    One figure is built once and reused: each frame only swaps the images and the title, which is several times
    faster than a new figure per frame (``amco costmaps`` on hundreds of frames, ``amco navigate --frames``). Colour
    bars are fixed: C_g and C_p 0–255, C_h ±255, and C_c 0–510, since eq. 6 (ξ·(C_g + C_h) + C_p, with C_g + C_h
    clipped to 0–255) is not clipped itself. The maps are the image's cells (``perception.grid_n`` pixels each),
    so they keep the image's shape: the top row is the farthest ground (or sky), the bottom row the nearest; the
    colour bar carries the values (a number per cell cannot be read at the panel's size, issue 43).
    """

    #: (title, colour map, lowest, highest value of the colour bar) of each map.
    MAPS = (("C_g general knowledge (0–255)", "jet", 0.0, COST_MAX),
            ("C_h history (±255)", "RdBu_r", -COST_MAX, COST_MAX),
            ("C_p proprioception (0–255)", "jet", 0.0, COST_MAX),
            ("C_c coupled (0–510, eq. 6 unclipped)", "jet", 0.0, 2 * COST_MAX))
    #: figure size (in) and resolution: six image-shaped panels side by side, with room for titles and the legend
    SIZE, DPI = (20.0, 2.8), 80

    def __init__(self) -> None:
        self.fig: plt.Figure | None = None
        self.shape: tuple[int, ...] | None = None

    def _build(self, rgb_shape: tuple[int, ...], grid_shape: tuple[int, ...]) -> None:
        from amco_cli.core.terrain import LABEL_COLORS, Label

        if self.fig is not None:
            plt.close(self.fig)
        fig, axes = plt.subplots(1, 6, figsize=self.SIZE)
        fig.subplots_adjust(left=0.02, right=0.975, bottom=0.11, top=0.86, wspace=0.3)
        blank = np.zeros(rgb_shape, dtype=np.uint8)
        self.rgb_im = axes[0].imshow(blank)
        self.seg_im = axes[1].imshow(blank)
        axes[1].set_title("segmentation", fontsize=9)
        legend = [Rectangle((0, 0), 1, 1, fc=LABEL_COLORS[int(lab)] / 255, label=lab.name.lower().replace("_", " "))
                  for lab in Label]
        axes[1].legend(handles=legend, loc="upper center", bbox_to_anchor=(0.5, -0.01), ncol=4, fontsize=6,
                       frameon=False, handlelength=1.0, columnspacing=0.8, borderaxespad=0.0)
        self.map_ims, self.mappables = [], []
        gh, gw = grid_shape[:2]
        for ax, (title, cmap, vmin, vmax) in zip(axes[2:], self.MAPS, strict=True):
            mappable = plt.cm.ScalarMappable(matplotlib.colors.Normalize(vmin, vmax), plt.get_cmap(cmap))
            bar = fig.colorbar(mappable, ax=ax, fraction=0.046, pad=0.02)
            bar.ax.tick_params(labelsize=6)
            ax.set_title(title, fontsize=9)
            # one image pixel per cell, stretched to the image's shape (cells are square in the image)
            self.map_ims.append(ax.imshow(np.zeros((gh, gw, 3), dtype=np.uint8), interpolation="nearest",
                                          aspect=(rgb_shape[0] / gh) / (rgb_shape[1] / gw)))
            self.mappables.append(mappable)
        for ax in axes:
            ax.set_xticks([])
            ax.set_yticks([])
        for ax in axes[2:]:
            ax.set_yticks([0, gh - 1], ["far", "near"], fontsize=7, rotation=90, va="center")
            ax.tick_params(axis="y", length=0, pad=2)
        self.rgb_ax, self.map_axes = axes[0], list(axes[2:])
        self.title = fig.suptitle("", fontsize=11, y=0.99)
        self.fig, self.shape = fig, (rgb_shape, grid_shape)

    def render(self, rgb: np.ndarray | None, seg_rgb: np.ndarray, result: CostMapResult, path: str | Path,
               title: str) -> None:
        """Write the panel of one frame to ``path`` (PNG, atomically)."""
        maps = (result.c_g, result.c_h, result.c_p, result.c_c)
        if self.fig is None or self.shape != (seg_rgb.shape, maps[0].shape):
            self._build(seg_rgb.shape, maps[0].shape)
        self.rgb_im.set_data(rgb if rgb is not None else np.zeros_like(seg_rgb))
        self.rgb_ax.set_title("RGB" if rgb is not None else "RGB (missing)", fontsize=9)
        self.seg_im.set_data(seg_rgb)
        for im, mappable, data in zip(self.map_ims, self.mappables, maps, strict=True):
            im.set_data(self._cells(data, mappable))
        ahead = result.terrain_ahead.name.lower() if result.terrain_ahead is not None else "none"
        self.title.set_text(f"{title}    ξ = {result.xi:.2f}    g* = {result.gait.value}    terrain ahead: {ahead}")
        with atomic_path(path) as tmp:
            self.fig.savefig(tmp, dpi=self.DPI, format="png")

    @staticmethod
    def _cells(data: np.ndarray, mappable: plt.cm.ScalarMappable) -> np.ndarray:
        """The map in its colour map's colours, one pixel per cell."""
        return np.ascontiguousarray(mappable.to_rgba(np.nan_to_num(data), bytes=True)[..., :3]).astype(np.uint8)

    def close(self) -> None:
        if self.fig is not None:
            plt.close(self.fig)
            self.fig = None


def plot_costmap_panel(
    rgb: np.ndarray | None, seg_rgb: np.ndarray, result: CostMapResult, path: str | Path, title: str
) -> None:
    """One frame's cost-map panel (a one-off :class:`CostmapPanels`)."""
    panels = CostmapPanels()
    try:
        panels.render(rgb, seg_rgb, result, path, title)
    finally:
        panels.close()


@dataclass
class Track:
    """One path to draw: positions, the gait walked at each, and a legend label."""

    xy: np.ndarray  # (N, 2)
    gaits: list[str]
    label: str = ""
    failed: bool = False  # a red × "failed here" at its end
    stopped: bool = False  # ended as the user asked (--time-limit, the log's end): a black bar "stopped here"


#: Obstacles drawn by kind: face colour and the legend's name.
OBSTACLE_STYLE = {"tree": ("#5b3a1e", "tree"), "pole": ("#404040", "pole"), "bush": ("#2f6b2f", "bush"),
                  "rock": ("#7a7a7a", "rock"), "building": ("#8a5a44", "building")}


def _material_color(material: str, colors: dict[str, tuple[int, int, int]] | None) -> tuple[float, float, float]:
    """The colour a material looks like (its texture's base colour), else its label's colour."""
    from amco_cli.core.terrain import LABEL_COLORS, MATERIALS

    if colors and material in colors:
        rgb = colors[material]
    else:
        label = MATERIALS.get(material)
        rgb = LABEL_COLORS[int(label)] if label is not None else (200, 200, 200)
    return tuple(float(c) / 255 for c in rgb)  # type: ignore[return-value]


def marker_points(ax: plt.Axes, diameter_m: float, lo: float = 2.0, hi: float = 12.0) -> float:
    """The size in points (a marker's ``ms``) of ``diameter_m`` metres drawn on ``ax`` at its present limits and
    size (an equal-aspect axes: the tighter of its two scales), kept within [lo, hi] so a marker stays visible."""
    bbox = ax.get_window_extent()
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    per_m = min(bbox.width / abs(x1 - x0), bbox.height / abs(y1 - y0)) * 72.0 / ax.figure.dpi
    return float(min(hi, max(lo, diameter_m * per_m)))


def _draw_ground(ax: plt.Axes, scenario: object, colors: dict | None = None, labels: bool = True) -> list:
    """Terrain patches coloured like their look, obstacles by kind, start and goal, top-down.

    Returns the legend handles of what was drawn (materials, hidden physics, obstacles, start, goal)."""
    x0, x1, y0, y1 = scenario.bounds  # type: ignore[attr-defined]
    base = scenario.base  # type: ignore[attr-defined]
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, color=_material_color(base, colors), alpha=0.55, lw=0))
    looks = {base: _material_color(base, colors)}
    hidden_any = False
    for p in scenario.patches:  # type: ignore[attr-defined]
        px0, px1, py0, py1 = p.rect
        look = p.look or p.material
        hidden = bool(p.physics) or (p.look is not None and p.look != p.material)
        hidden_any |= hidden
        looks[look] = _material_color(look, colors)
        ax.add_patch(Rectangle((px0, py0), px1 - px0, py1 - py0, facecolor=looks[look], alpha=0.8, lw=0.6,
                               edgecolor="0.25", hatch="//" if hidden else None))
        if labels and (px1 - px0) >= 2.0 and (py1 - py0) >= 1.0:  # names only where they fit
            ax.text(px0 + 0.15, py1 - 0.15, p.name or p.material, ha="left", va="top", fontsize=7,
                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.7})
    kinds: dict[str, str] = {}
    radii: dict[str, list[float]] = {}
    for o in scenario.obstacles:  # type: ignore[attr-defined]
        face, name = OBSTACLE_STYLE.get(o.kind, ("#303030", o.kind))
        kinds[o.kind] = face
        radii.setdefault(o.kind, []).append(float(o.radius))
        ax.add_patch(Circle((o.x, o.y), o.radius, facecolor=face, edgecolor="black", lw=0.5, alpha=0.95))
    sx, sy, _ = scenario.start  # type: ignore[attr-defined]
    ax.plot([sx], [sy], "o", color="white", mec="black", ms=7, zorder=5)
    goal = scenario.goal  # type: ignore[attr-defined]
    if goal is not None:
        ax.plot([goal[0]], [goal[1]], "*", color="gold", mec="black", ms=15, zorder=5)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    handles: list = [Rectangle((0, 0), 1, 1, fc=c, ec="0.25", lw=0.6, label=m) for m, c in looks.items()]
    if hidden_any:
        handles.append(Rectangle((0, 0), 1, 1, fc="white", ec="0.25", hatch="//", label="behaves unlike its look"))
    for k, c in kinds.items():  # "bush" the obstacle beside "bush" the ground: one legend name each
        name = OBSTACLE_STYLE.get(k, ("", k))[1]
        name = f"{name} (obstacle)" if name in looks else name
        size = marker_points(ax, 2 * float(np.mean(radii[k])))  # the legend's marker as large as the drawn one
        handles.append(Line2D([], [], marker="o", ls="", mfc=c, mec="black", ms=size, mew=0.5, label=name))
    handles.append(Line2D([], [], marker="o", ls="", mfc="white", mec="black", ms=7, label="start"))
    if goal is not None:
        handles.append(Line2D([], [], marker="*", ls="", mfc="gold", mec="black", ms=12, label="goal"))
    return handles


def _draw_track(ax: plt.Axes, track: Track, linewidth: float = 2.0, style: str = "-") -> None:
    xy = np.asarray(track.xy, dtype=float)
    if len(xy) < 2:
        return
    gaits = list(track.gaits)
    start = 0
    for i in range(1, len(xy) + 1):  # one polyline per run of the same gait (a few per episode)
        if i == len(xy) or gaits[i] != gaits[start]:
            seg = xy[start : min(i + 1, len(xy))]
            g = Gait.parse(gaits[start]) if gaits[start] else Gait.TROT
            ax.plot(seg[:, 0], seg[:, 1], style, color=GAIT_COLORS[g], lw=linewidth, solid_capstyle="round",
                    path_effects=[patheffects.Stroke(linewidth=linewidth + 1.6, foreground="white"),
                                  patheffects.Normal()])
            start = i
    if track.failed:
        ax.plot([xy[-1, 0]], [xy[-1, 1]], "rx", ms=9, mew=2)
    elif track.stopped:
        ax.plot([xy[-1, 0]], [xy[-1, 1]], "|", color="black", ms=11, mew=2.5)


def _gait_handles(tracks: list[Track]) -> list:
    """Legend entries for the gaits the tracks walk, "failed here" only when one of them failed and "stopped here"
    only when one ended as the user asked."""
    walked = {Gait.parse(g) if g else Gait.TROT for t in tracks if len(t.xy) >= 2 for g in t.gaits}
    handles = [Line2D([], [], color=GAIT_COLORS[g], lw=2.5, label=f"path: {g.value}") for g in GAITS if g in walked]
    if any(t.failed for t in tracks):
        handles.append(Line2D([], [], color="r", marker="x", ls="", mew=2, label="failed here"))
    if any(t.stopped and not t.failed for t in tracks):
        handles.append(Line2D([], [], color="black", marker="|", ls="", ms=10, mew=2.5,
                              label="stopped here (as asked)"))
    return handles


def scenario_title(name: str | None) -> str:
    """A scenario's name for a title: ``scenario1``, not ``/abs/path/configs/scenarios/scenario1.yaml``."""
    if not name:
        return ""
    return Path(name).stem if str(name).endswith((".yaml", ".yml")) else str(name)


def plot_trajectory(scenario: object | None, track: Track, path: str | Path, title: str,
                    colors: dict | None = None) -> None:
    """Top-down terrain patches and obstacles with the path coloured by gait (like the paper's Fig. 1)."""
    fig, ax = plt.subplots(figsize=(11, 4.8))
    handles = _draw_ground(ax, scenario, colors) if scenario is not None else []
    _draw_track(ax, track)
    if scenario is None:
        ax.autoscale()
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=10)
    ax.legend(handles=handles + _gait_handles([track]), loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8,
              frameon=False)
    _save(fig, path, dpi=100)


def plot_method_tracks(scenario: object | None, tracks: dict[str, list[Track]], path: str | Path, title: str,
                       colors: dict | None = None) -> None:
    """One panel per method, every trial's path over the same ground (like the paper's Fig. 6).

    Panels are sized to the scenario's aspect, two columns from five methods on, with one gait
    legend for the figure.
    """
    names = list(tracks)
    if scenario is not None:
        x0, x1, y0, y1 = scenario.bounds  # type: ignore[attr-defined]
        aspect = (y1 - y0) / max(x1 - x0, 1e-9)
    else:
        aspect = 0.45
    cols = 2 if len(names) >= 5 else 1
    rows = max(1, math.ceil(len(names) / cols))
    width = 6.5 if cols == 2 else 9.0
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols, rows * (width * aspect + 0.7) + 0.9),
                             squeeze=False, layout="constrained")
    ground: list = []
    for k, ax in enumerate(axes.flat):
        if k >= len(names):
            ax.axis("off")
            continue
        name = names[k]
        if scenario is not None:
            ground = _draw_ground(ax, scenario, colors, labels=k == 0)
        for tr in tracks[name]:
            _draw_track(ax, tr, linewidth=1.2)
        if scenario is None:
            ax.autoscale()
        ax.set_aspect("equal")
        ax.tick_params(labelsize=7)
        ax.set_xlabel("x (m)", fontsize=7)
        ax.set_ylabel("y (m)", fontsize=7)
        ok = sum(not t.failed for t in tracks[name])
        ax.set_title(f"{name}: {ok}/{len(tracks[name])} reached the goal", fontsize=9)
    handles = ground + _gait_handles([t for ts in tracks.values() for t in ts])
    fig.legend(handles=handles, loc="outside lower center", ncol=min(len(handles), 6), fontsize=8, frameon=False)
    fig.suptitle(title, fontsize=11)
    _save(fig, path, dpi=80)


@dataclass
class SweepLine:
    """One method's points of a sweep: x (the value, or its position when the values are not numbers), the success
    rate and the IMU energy per metre with their (lower, upper) error bar lengths (0 where there is none)."""

    label: str
    x: list[float]
    rate: list[float]
    rate_err: tuple[list[float], list[float]]
    epm: list[float]
    epm_err: tuple[list[float], list[float]]
    dashed: bool = False  # an earlier run's line, drawn beside the new one (tools/sweep_compare.py)
    color: str | None = None  # the same method's colour in both runs (None: matplotlib's cycle)


def plot_sweep(lines: list[SweepLine], path: str | Path, xlabel: str, title: str,
               ticks: list[tuple[float, str]] | None = None, confidence: str = "95 %") -> None:
    """Two panels against the swept value, one line per method: the success rate with its Wilson interval and the
    IMU energy per metre (successful trials) with its Student-t interval. ``ticks``: (position, text) of
    values that are not numbers."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2), layout="constrained")
    xs = [x for ln in lines for x in ln.x]
    # values over two decades or more (a light from 1,000 to 1 lux) are drawn on a log axis
    log_x = not ticks and bool(xs) and min(xs) > 0 and max(xs) / min(xs) >= 100
    span = (max(xs) - min(xs)) if xs else 0.0
    span = span if span > 0 else 1.0
    for j, ln in enumerate(lines):  # a small sideways shift per method, so the error bars do not hide each other
        shift = (j - (len(lines) - 1) / 2) * 0.012
        x = np.asarray(ln.x, dtype=float)
        x = x * 10 ** (shift * np.log10(max(xs) / min(xs))) if log_x else x + shift * span
        style: dict = {"linestyle": "--", "marker": "s", "mfc": "none", "alpha": 0.7} if ln.dashed else {"marker": "o"}
        if ln.color:
            style["color"] = ln.color
        left.errorbar(x, ln.rate, yerr=np.asarray(ln.rate_err, dtype=float), capsize=3, label=ln.label, **style)
        right.errorbar(x, ln.epm, yerr=np.asarray(ln.epm_err, dtype=float), capsize=3, label=ln.label, **style)
    left.set_ylim(-0.05, 1.05)
    left.set_ylabel(f"success rate (Wilson {confidence} interval)", fontsize=9)
    right.set_ylabel(f"IMU energy per metre (successful trials, ± {confidence} CI)", fontsize=9)
    for ax in (left, right):
        if log_x:
            ax.set_xscale("log")
        ax.set_xlabel(xlabel + (" (log scale)" if log_x else ""), fontsize=9)
        ax.tick_params(labelsize=8)
        ax.grid(alpha=0.3)
        if ticks:
            ax.set_xticks([t for t, _ in ticks], [s for _, s in ticks])
    left.legend(fontsize=8, frameon=False)
    fig.suptitle(title, fontsize=11)
    _save(fig, path, dpi=100)
