"""The library functions behind the CLI commands, callable from a notebook as well."""

from __future__ import annotations

import csv
import functools
import io
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from amco_cli.core.config import Config
from amco_cli.core.datatypes import GAITS, LEGS, Gait
from amco_cli.core.errors import AmcoError, DataError, UsageError, short_repr
from amco_cli.core.files import (
    commit_files,
    commit_stage,
    discard_stage,
    list_images,
    make_run_dir,
    new_stage,
    read_rgb,
    refuse_existing,
    write_npy,
    write_text,
)
from amco_cli.core.resources import resource
from amco_cli.core.terrain import TERRAIN_TYPES, Label, colorize, parse_terrain
from amco_cli.evaluation.figures import CostmapPanels, plot_ellipses
from amco_cli.mapping.costmaps import CostMapResult, CostScales
from amco_cli.perception.features import Windows, check_header, read_csv_rows, read_log, window_at
from amco_cli.perception.fit_stability import Stability, fit_stability, write_stability
from amco_cli.perception.label_files import find_label_file, read_labels
from amco_cli.perception.proprio import EllipseModel, collect_windows, log_files
from amco_cli.perception.reliability import estimator_from_config
from amco_cli.perception.segmentation import make_segmenter
from amco_cli.planning.frame_pipeline import FramePipeline
from amco_cli.planning.gaits import GaitChooser, MapGait

#: a user's value for an error line, cut to 40 characters
_short = functools.partial(short_repr, limit=40)

Progress = Callable[[int, int, str], None]


# ---- fit-ellipses -------------------------------------------------------------------------------
def stability_path(out: Path) -> Path:
    """Where ``fit-ellipses`` writes the fit's stability table beside the model ``out``."""
    return out.with_name(out.stem + ".stability.md")


@dataclass
class FitResult:
    """A fitted model and its leave-one-log-out stability (or why there is none: a pair with one log)."""

    model: EllipseModel
    stability: Stability | str


def fit_ellipses(data: list[str | Path], out: str | Path, cfg: Config, force: bool = False) -> FitResult:
    """Fit the ellipse model on every labelled proprio log given, pooled; write it (YAML), its figure (PNG) and,
    with ≥ 2 logs of every (terrain, gait) pair, its leave-one-log-out stability table (``.stability.md``)."""
    out = Path(out)
    if out.suffix.lower() not in (".yaml", ".yml"):
        raise UsageError(f"--out {out}: expected a .yaml file (the model; its figure goes beside it as .png)")
    companions = (out, out.with_suffix(".png"), stability_path(out))
    for path in companions:  # --force replaces a file, never a folder or anything else
        if path.exists() and not path.is_file():
            raise UsageError(f"--out {out}: {path} is a {'folder' if path.is_dir() else 'special file'}, not a file "
                             "(--force replaces a file, never a folder)")
    if not force:
        refuse_existing(list(companions))
    f = cfg.perception.features
    paths = log_files(list(data))
    windows = collect_windows(paths, f.signals, f.stats, f.window_s, f.hop_s)
    ref = cfg.perception.reference
    try:
        reference = (parse_terrain(ref.terrain), Gait.parse(ref.gait))
    except ValueError as exc:
        raise UsageError(f"config key 'perception.reference': {exc}") from None

    def refit(w: Windows) -> tuple[EllipseModel, float, float]:
        m = EllipseModel.fit(
            w, f.signals, f.stats, f.window_s, f.hop_s, reference, cfg.perception.ellipse_confidence, cfg.run.seed
        )
        sc = CostScales.derive(m, cfg.perception)
        return m, sc.gamma, sc.delta

    model = refit(windows)[0]
    stability = fit_stability(windows, refit)
    model.source = ", ".join(str(p) for p in paths)
    model.hip_reference = hip_reference(paths, reference)
    p = model.project(windows.features)
    points = {}
    for terrain in TERRAIN_TYPES:
        for gait in GAITS:
            m = (windows.terrain == int(terrain)) & (windows.gait == gait.value)
            if m.any():
                points[(terrain, gait)] = p[m]
    _write_model_and_figure(model, out, points, stability if isinstance(stability, Stability) else None)
    return FitResult(model, stability)


def _write_model_and_figure(model: EllipseModel, out: Path, points: dict, stability: Stability | None = None) -> None:
    """Write the model, its figure and its stability table into a stage beside ``out``, then move them into place:
    a write that fails (a full disk) is a DataError naming the file and leaves none, so a rerun is not refused. A
    stability table of an earlier fit is removed when this fit has none (it would describe another pool)."""
    figure = out.with_suffix(".png")
    table = stability_path(out)
    try:
        stage = new_stage(out)
    except OSError as exc:
        raise DataError(f"{out}: cannot write beside it ({exc.strerror or exc})") from None
    try:
        _write_or_fail(out, lambda: model.save(stage / out.name))
        _write_or_fail(figure, lambda: plot_ellipses(model, stage / figure.name, points))
        if stability is not None:
            folders = sorted({str(Path(x.strip()).parent) for x in model.source.split(", ")})
            pool = f"{len(model.source.split(', '))} logs in {', '.join(folders)}"
            _write_or_fail(table, lambda: write_stability(stability, stage / table.name, pool))
        moves = [(figure.name, figure), *([(table.name, table)] if stability is not None else []), (out.name, out)]
        # all or none, under held signals (a model on disk always has its figure beside it); a stability table of
        # an earlier fit goes when this fit has none
        commit_files(stage, moves, remove=(table,) if stability is None and table.is_file() else ())
    finally:
        discard_stage(stage, stage)  # the stage alone: ``out`` is a file's path, and nothing at it is removed


def _write_or_fail(path: Path, write: Callable[[], object]) -> None:
    """Run ``write``; an OSError (a full disk, no permission) is a one-line DataError naming ``path``."""
    try:
        write()
    except OSError as exc:
        raise DataError(f"{path}: cannot write ({exc.strerror or exc})") from None


HIP_SIGNALS = [f"joint_position.{leg}.hx" for leg in LEGS]


def hip_reference(paths: list[Path], reference: tuple[Label, Gait]) -> dict | None:
    """[min, max] of each hip joint on the reference terrain: of the reference gait (signals, min, max)
    and of every gait walked there (per_gait), over the logs' samples (None if they lack hips)."""
    lo = {g: np.full(len(HIP_SIGNALS), np.inf) for g in GAITS}
    hi = {g: np.full(len(HIP_SIGNALS), -np.inf) for g in GAITS}
    for p in paths:
        try:
            log = read_log(p, HIP_SIGNALS, labelled=True)
        except DataError:
            return None
        for g in GAITS:
            sel = (log.terrain == int(reference[0])) & (log.gait == g.value)
            if sel.any():
                lo[g] = np.minimum(lo[g], log.values[sel].min(axis=0))
                hi[g] = np.maximum(hi[g], log.values[sel].max(axis=0))
    if not np.isfinite(lo[reference[1]]).all():
        return None
    per = {g.value: {"min": lo[g].tolist(), "max": hi[g].tolist()} for g in GAITS if np.isfinite(lo[g]).all()}
    return {"signals": HIP_SIGNALS, "min": lo[reference[1]].tolist(), "max": hi[reference[1]].tolist(),
            "per_gait": per}


def area_table(model: EllipseModel) -> list[list[str]]:
    """Rows terrain × gait of ellipse areas, with the best gait marked."""
    rows = []
    for terrain in TERRAIN_TYPES:
        best = model.best_gait(terrain)
        row = [terrain.name.lower()]
        for gait in GAITS:
            if (terrain, gait) in model.ellipses:
                a = f"{model.area(terrain, gait):.3f}"
                row.append(a + (" *" if gait == best else ""))
            else:
                row.append("-")
        rows.append(row)
    return rows


# ---- costmaps -----------------------------------------------------------------------------------
@dataclass
class CostmapRun:
    """What ``amco costmaps`` produced."""

    out: Path
    frames: int
    failed: int
    summary: Path
    notes: list[str]


SUMMARY_COLUMNS = [
    "image",
    "t",
    "status",
    "xi",
    "r_mean",
    "r_luma",
    "r_hwt",
    "o",
    "gait",
    "terrain_ahead",
    "terrain_underfoot",
    "s",
    "felt_cost",
    "cg_mean",
    "ch_mean",
    "cp_mean",
    "cc_mean",
]


def image_times(folder: Path, images: list[Path]) -> dict[str, float]:
    """Timestamps of images: ``timestamps.csv`` (columns image, t) or stems that are numbers."""
    table = folder / "timestamps.csv"
    if table.is_file():
        out: dict[str, float] = {}
        rows = read_csv_rows(table)
        header = [h.strip() for h in rows[0]] if rows else []
        if not {"image", "t"} <= set(header):
            raise DataError(f"{table}: expected columns image, t")
        check_header(table, header)
        ji, jt = header.index("image"), header.index("t")
        for i, row in enumerate(rows[1:]):
            if not row:
                continue
            if len(row) <= max(ji, jt):
                raise DataError(f"{table}: row {i + 2} has {len(row)} fields, expected {len(header)}")
            try:
                t = float(row[jt])
            except ValueError:
                raise DataError(f"{table}: row {i + 2}: t={_short(row[jt])} is not a number") from None
            if not math.isfinite(t):
                raise DataError(f"{table}: row {i + 2}: t={_short(row[jt])} (expected a finite number of seconds)")
            stem = Path(row[ji].strip()).stem
            if stem in out:
                raise DataError(f"{table}: row {i + 2}: image {_short(row[ji])} is listed twice")
            out[stem] = t
        missing = [p.name for p in images if p.stem not in out]
        if missing:
            raise DataError(
                f"{table}: no timestamp for {missing[0]}"
                + (f" and {len(missing) - 1} more" if len(missing) > 1 else "")
            )
        return out
    out = {}
    for p in images:
        try:
            out[p.stem] = float(p.stem)
        except ValueError:
            raise DataError(
                f"{p}: cannot tell when this image was taken (name it by its time in seconds, "
                f"or add {table.name} with columns image, t)"
            ) from None
        if not math.isfinite(out[p.stem]):  # nan.png, inf.png: float() reads them, and t = NaN matched no log row
            raise DataError(f"{p}: its name reads as t = {out[p.stem]} (expected a finite number of seconds; "
                            f"or add {table.name} with columns image, t)")
    return out


def same_stem(images: list[Path]) -> None:
    """Refuse two images of one stem (``x.png``, ``x.jpg``): maps, panels, label files and timestamps are keyed
    by the stem, so one would silently overwrite the other."""
    seen: dict[str, Path] = {}
    for image in images:
        other = seen.setdefault(image.stem, image)
        if other is not image:
            raise DataError(f"{image.parent}: {other.name} and {image.name} have the same name stem; their maps, "
                            "panels, labels and timestamps would collide (rename or move one)")


def _fmt(v: object) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


@dataclass(frozen=True)
class _FrameSource:
    """What every frame of one ``amco costmaps`` run is mapped with: where its labels come from, the proprio log
    and its gait column, the ellipse model and the navigator's per-frame pipeline."""

    labels_dir: Path | None
    label_format: str
    seg: object
    log: object
    gaits: np.ndarray | None
    model: EllipseModel
    pipe: FramePipeline


def _label_source(
    cfg: Config, labels_dir: str | Path | None, segmenter: str | None
) -> tuple[object, Path | None, str | None]:
    """(segmenter, label folder, segmenter spec): one of a folder of label images and a segmenter (the configured
    one when neither is given), checked before anything is written."""
    if labels_dir is not None and segmenter is not None:
        raise UsageError("give one of --labels DIR or --segmenter SPEC, not both")
    if labels_dir is None and segmenter is None:
        segmenter = cfg.perception.segmenter  # the configured segmenter (default: the shipped checkpoint)
    seg = None
    if segmenter is not None:
        seg = make_segmenter(str(resource(segmenter)) if segmenter.endswith(".pt") else segmenter)
    else:
        labels_dir = Path(labels_dir)  # type: ignore[arg-type]
        if not labels_dir.is_dir():
            raise UsageError(f"--labels {labels_dir}: not a directory")
    return seg, labels_dir, segmenter  # type: ignore[return-value]


def _proprio_inputs(
    proprio: str | Path | None, model: EllipseModel, images_dir: Path, images: list[Path]
) -> tuple[object, np.ndarray | None, dict[str, float]]:
    """(log, its gait column, each image's time) of the proprio log, or (None, None, {}) without one: the feel
    that C_h and C_p need, and when each image was taken along it."""
    log = None
    times: dict[str, float] = {}
    gaits: np.ndarray | None = None
    if proprio is not None:
        if not Path(proprio).is_file():  # a path that is not there is a usage error (exit 2), like --images
            raise UsageError(f"--proprio {proprio}: no such file")
        log = read_log(proprio, model.signals, labelled=False)
        gaits = log_gaits(proprio, len(log.t))
        times = image_times(images_dir, images)
    return log, gaits, times


def _map_frames(
    images: list[Path],
    src: _FrameSource,
    times: dict[str, float],
    stage: Path,
    panel_writer: CostmapPanels | None,
    skip_bad: bool,
    progress: Progress | None,
) -> tuple[list[dict[str, object]], int]:
    """The summary row of every image, in order, and how many failed: a bad frame stops the run, or with
    ``skip_bad`` is recorded as an error row so that the others still get their maps."""
    rows: list[dict[str, object]] = []
    failed = 0
    for k, image in enumerate(images):
        if progress:
            progress(k, len(images), image.name)
        t = times.get(image.stem, float(k))
        try:
            rows.append(_one_frame(image, src, t, stage, panel_writer))
        except DataError as exc:
            if not skip_bad:
                raise
            failed += 1
            rows.append({"image": image.name, "t": t, "status": f"error: {exc}"})
    if progress:
        progress(len(images), len(images), "")
    return rows, failed


def _write_summary(path: Path, rows: list[dict[str, object]]) -> None:
    """summary.csv: one row per image in SUMMARY_COLUMNS' order, numbers to 6 significant digits."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=SUMMARY_COLUMNS, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: _fmt(row.get(k)) for k in SUMMARY_COLUMNS})
    write_text(path, buf.getvalue())


def _costmap_meta(
    cfg: Config,
    images_dir: Path,
    src: _FrameSource,
    segmenter: str | None,
    model_path: Path,
    proprio: str | Path | None,
    frames: int,
    failed: int,
) -> dict:
    """run.yaml of a costmaps run: its inputs, the cost scales the maps are in, and what is missing from them."""
    s = src.pipe.mapper.scales
    return {
        "command": "costmaps",
        "images": str(images_dir),
        "labels": str(src.labels_dir) if src.seg is None else None,
        "segmenter": segmenter,
        "blur_net": cfg.perception.reliability.blur_net,
        "ellipses": str(model_path),
        "proprio": str(proprio) if proprio else None,
        "maps": "maps/<image>.npy: float array (4, H//n, W//n) = C_g, C_h, C_p, C_c in cost units",
        "cost_scales": {
            "gamma": s.gamma,
            "kappa": s.kappa,
            "delta": s.delta,
            "s_mod": s.s_mod,
            "U": s.U,
            "alpha": s.alpha,
            "derived_from_ellipses": s.derived,
        },
        "notes": []
        if src.log is not None
        else ["no proprio log: C_h ≡ 0 (no terrain has been felt) and C_p ≡ 0 (no present feel), so C_c = ξ·C_g"],
        "frames": frames,
        "failed": failed,
    }


def build_costmaps(
    images_dir: str | Path,
    cfg: Config,
    labels_dir: str | Path | None = None,
    segmenter: str | None = None,
    ellipses: str | Path | None = None,
    proprio: str | Path | None = None,
    out: str | Path | None = None,
    label_format: str = "auto",
    skip_bad: bool = False,
    panels: bool = True,
    progress: Progress | None = None,
) -> CostmapRun:
    """Per image: the four maps (.npy, stacked C_g, C_h, C_p, C_c), a panel PNG and a summary row.

    Outputs are staged and moved into the run directory only when the whole folder succeeded, so
    a bad input leaves nothing half written. With ``skip_bad`` a bad frame is recorded in the
    summary instead and the run goes on.
    """
    images_dir = Path(images_dir)
    images = list_images(images_dir)
    same_stem(images)
    seg, labels, segmenter = _label_source(cfg, labels_dir, segmenter)
    model_path = resource(ellipses or cfg.perception.ellipses)
    model = EllipseModel.load(model_path)
    log, gaits, times = _proprio_inputs(proprio, model, images_dir, images)
    m = cfg.method
    rel = estimator_from_config(cfg.perception.reliability)
    # the navigator's own per-frame pipeline; the gait column is eq. 2's g* whatever the method walks
    pipe = FramePipeline(cfg.perception, model, None, rel, maps=m.maps, use_reliability=m.use_reliability,
                         gaits=GaitChooser(MapGait(model)))
    src = _FrameSource(labels, label_format, seg, log, gaits, model, pipe)

    run_dir = make_run_dir(cfg.run.root, "costmaps", cfg.run.name, out)
    stage = new_stage(run_dir, "maps", *(["panels"] if panels else []))
    panel_writer = CostmapPanels() if panels else None  # one figure reused for every frame
    try:
        rows, failed = _map_frames(images, src, times, stage, panel_writer, skip_bad, progress)
        _write_summary(stage / "summary.csv", rows)
        write_text(stage / "config.yaml", cfg.to_yaml())
        meta = _costmap_meta(cfg, images_dir, src, segmenter, model_path, proprio, len(images), failed)
        write_text(stage / "run.yaml", yaml.safe_dump(meta, sort_keys=False, allow_unicode=True))
    except BaseException:
        discard_stage(stage, run_dir)
        raise
    finally:
        if panel_writer is not None:
            panel_writer.close()
    commit_stage(stage, run_dir)
    return CostmapRun(run_dir, len(images), failed, run_dir / "summary.csv", meta["notes"])


def _one_frame(
    image: Path, src: _FrameSource, t: float, stage: Path, panels: CostmapPanels | None
) -> dict[str, object]:
    """One image's maps (.npy), panel and summary row; a DataError for a frame that cannot be mapped."""
    labels_dir, label_format, seg, log, gaits, model, pipe = (
        src.labels_dir, src.label_format, src.seg, src.log, src.gaits, src.model, src.pipe,
    )
    rgb = read_rgb(image)
    if seg is not None:
        labels = seg(rgb)  # type: ignore[operator]
        label_path = image
    else:
        label_path = find_label_file(labels_dir, image)  # type: ignore[arg-type]
        labels = read_labels(label_path, label_format)
    if labels.shape != rgb.shape[:2]:
        raise DataError(
            f"{label_path}: label image is {labels.shape[1]}×{labels.shape[0]}, "
            f"but {image.name} is {rgb.shape[1]}×{rgb.shape[0]}"
        )
    mapper = pipe.mapper
    n = mapper.cfg.grid_n
    if labels.shape[0] < n or labels.shape[1] < n:
        raise DataError(f"{image}: {rgb.shape[1]}×{rgb.shape[0]} is smaller than one {n}×{n} cell")
    s = None
    walking = pipe.gaits.gait  # the gait walked: the log's gait column, else the gait the map chose
    if log is not None:
        if gaits is not None:
            k = int(np.searchsorted(log.t, t, side="right")) - 1  # type: ignore[attr-defined]
            walking = Gait(gaits[max(k, 0)])
        feats = window_at(log, t, model.window_s, model.stats)  # type: ignore[arg-type]
        s = None if feats is None else float(model.s(feats, walking))
    underfoot = pipe.feel(t, s, walking, None, labels)  # no odometry: the nearest ground in view
    try:
        result: CostMapResult
        result, _ = pipe.frame(rgb, t, s, labels=labels)
    except ValueError as exc:
        raise DataError(f"{image}: {exc}") from None
    write_npy(stage / "maps" / f"{image.stem}.npy", np.stack([result.c_g, result.c_h, result.c_p, result.c_c]))
    if panels is not None:
        panels.render(rgb, colorize(labels), result, stage / "panels" / f"{image.stem}.png", image.name)
    rel = result.reliability
    return {
        "image": image.name,
        "t": t,
        "status": "ok",
        "xi": result.xi,
        "r_mean": rel.r_mean,
        "r_luma": rel.r_luma,
        "r_hwt": rel.r_hwt,
        "o": rel.o,
        "gait": result.gait.value,
        "terrain_ahead": _name(result.terrain_ahead),
        "terrain_underfoot": _name(underfoot),
        "s": s,
        "felt_cost": None if s is None else mapper.felt_cost(s),
        "cg_mean": float(result.c_g.mean()),
        "ch_mean": float(result.c_h.mean()),
        "cp_mean": float(result.c_p.mean()),
        "cc_mean": float(result.c_c.mean()),
    }


def log_gaits(path: str | Path, rows: int) -> np.ndarray | None:
    """The gait column of a proprio log (the gait the robot was commanded, its own knowledge), or None
    when the log has none. The log's terrain column, if any, is never read here: that is ground truth."""
    path = Path(path)
    table = read_csv_rows(path)
    header = [h.strip() for h in table[0]] if table else []
    if "gait" not in header:
        return None
    check_header(path, header)
    j = header.index("gait")
    body = [r for r in table[1:] if r]
    gaits: list[str] = []
    for i, r in enumerate(body):
        try:
            gaits.append(Gait.parse(r[j]).value)
        except IndexError:
            raise DataError(f"{path}: row {i + 2} has {len(r)} fields, expected {len(header)}") from None
        except ValueError:
            raise DataError(f"{path}: row {i + 2}, column gait: unknown gait {_short(r[j])} "
                            f"(expected one of: {', '.join(g.value for g in GAITS)})") from None
    out = np.array(gaits, dtype=object)
    return out if len(out) == rows else None


def _name(label: Label | None) -> str:
    return "" if label is None else label.name.lower()


__all__ = ["AmcoError", "CostmapRun", "area_table", "build_costmaps", "fit_ellipses", "image_times"]
