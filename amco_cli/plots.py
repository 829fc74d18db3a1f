"""Figures: the gait–terrain ellipses (paper Fig. 3) and the cost-map panel (paper Fig. 4)."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Ellipse as EllipsePatch

from .costmaps import COST_MAX, CostMapResult
from .io import atomic_path
from .proprio import EllipseModel
from .terrain import TERRAIN_TYPES
from .types import GAITS, Gait

#: Line style of each gait, as in the paper's Fig. 3.
GAIT_STYLES = {Gait.TROT: "-", Gait.AMBLE: "--", Gait.CRAWL: "-."}
GAIT_COLORS = {Gait.TROT: "tab:blue", Gait.CRAWL: "tab:red", Gait.AMBLE: "tab:green"}


def _save(fig: plt.Figure, path: str | Path, dpi: int) -> None:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png", bbox_inches="tight")
    plt.close(fig)


def plot_ellipses(model: EllipseModel, path: str | Path, points: dict | None = None) -> None:
    """One panel per terrain, one ellipse per gait (line style per gait), optional window points."""
    fig, axes = plt.subplots(1, len(TERRAIN_TYPES), figsize=(4.5 * len(TERRAIN_TYPES), 4.5), squeeze=False)
    k = math.sqrt(model.k2)
    lo, hi = np.zeros(2), np.zeros(2)  # the reference (origin) is always in view
    for ax, terrain in zip(axes[0], TERRAIN_TYPES, strict=True):
        for gait in GAITS:
            e = model.ellipses.get((terrain, gait))
            if e is None:
                continue
            vals, vecs = np.linalg.eigh(e.cov)
            vals = np.maximum(vals, 0.0)
            angle = math.degrees(math.atan2(vecs[1, 1], vecs[0, 1]))
            width, height = 2 * k * math.sqrt(vals[1]), 2 * k * math.sqrt(vals[0])
            ax.add_patch(
                EllipsePatch(
                    tuple(e.mean),
                    width,
                    height,
                    angle=angle,
                    fill=False,
                    linestyle=GAIT_STYLES[gait],
                    color=GAIT_COLORS[gait],
                    linewidth=2,
                    label=f"{gait.value}: area {e.area(model.k2):.2f}",
                )
            )
            if points and (terrain, gait) in points:
                pts = points[(terrain, gait)]
                ax.scatter(pts[:, 0], pts[:, 1], s=3, color=GAIT_COLORS[gait], alpha=0.25)
            half = k * np.sqrt(np.diag(e.cov))  # the ellipse's bounding box
            lo, hi = np.minimum(lo, e.mean - half), np.maximum(hi, e.mean + half)
        ax.set_title(f"{terrain.name.lower().replace('_', ' ')} (best: {model.best_gait(terrain).value})")
        ax.set_xlabel("PC 1")
        ax.set_ylabel("PC 2")
        ax.legend(loc="upper right", fontsize=8)
        ax.grid(alpha=0.3)
    pad = 0.08 * float((hi - lo).max()) + 1e-9
    for ax in axes[0]:
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
    fig.suptitle(f"Gait–terrain ellipses ({model.confidence:.0%} confidence)")
    _save(fig, path, dpi=90)


def _grid(ax: plt.Axes, data: np.ndarray, title: str, cmap: str, vmin: float, vmax: float) -> None:
    ax.imshow(data, cmap=cmap, vmin=vmin, vmax=vmax, interpolation="nearest")
    if data.size <= 400:
        for (i, j), v in np.ndenumerate(data):
            ax.text(j, i, f"{v:.0f}", ha="center", va="center", fontsize=6, color="white")
    ax.set_title(title, fontsize=9)
    ax.set_xticks([])
    ax.set_yticks([])


def plot_costmap_panel(
    rgb: np.ndarray | None, seg_rgb: np.ndarray, result: CostMapResult, path: str | Path, title: str
) -> None:
    """RGB, segmentation, C_g, C_h, C_p and C_c side by side, with ξ and g* in the title."""
    fig, axes = plt.subplots(1, 6, figsize=(18, 3.2))
    axes[0].imshow(rgb if rgb is not None else np.zeros_like(seg_rgb))
    axes[0].set_title("RGB" if rgb is not None else "RGB (missing)", fontsize=9)
    axes[1].imshow(seg_rgb)
    axes[1].set_title("segmentation", fontsize=9)
    for ax in axes[:2]:
        ax.set_xticks([])
        ax.set_yticks([])
    _grid(axes[2], result.c_g, "C_g general knowledge", "jet", 0, COST_MAX)
    lim = max(1.0, float(np.abs(result.c_h).max()))
    _grid(axes[3], result.c_h, "C_h history", "RdBu_r", -lim, lim)
    _grid(axes[4], result.c_p, "C_p proprioception", "jet", 0, COST_MAX)
    _grid(axes[5], result.c_c, "C_c coupled", "jet", 0, max(COST_MAX, float(result.c_c.max())))
    ahead = result.terrain_ahead.name.lower() if result.terrain_ahead is not None else "none"
    fig.suptitle(f"{title}    ξ = {result.xi:.2f}    g* = {result.gait.value}    terrain ahead: {ahead}", fontsize=11)
    _save(fig, path, dpi=80)
