"""The ``amco`` command line: thin wrappers over the library functions in ``amco_cli.app.jobs``.

Why one module of ~560 lines: one typer function per command (eleven, with their options and help
text), each a few lines over a library call; what they share lives in ``app/console.py``.
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import Progress
from rich.table import Table
from typer.core import TyperGroup

from amco_cli.app.console import install_exit_handlers, install_signal_handlers, names, progress_bar, shipped, tidy_help
from amco_cli.core.config import Config, check_seed, load_config
from amco_cli.core.datatypes import GAIT_NAMES
from amco_cli.core.errors import AmcoError, DataError, Terminated, UsageError, interrupt_exit_code
from amco_cli.core.plugins import plugin
from amco_cli.core.resources import shipped_input

app = typer.Typer(
    name="amco",
    help="AMCO: terrain-aware quadruped navigation coupling vision and proprioception.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
)
def _version(value: bool) -> None:
    if value:
        from amco_cli import __version__

        console.print(f"amco {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: Annotated[
        bool, typer.Option("--version", help="Print the version and exit.", callback=_version, is_eager=True)
    ] = False,
) -> None:
    """AMCO: terrain-aware quadruped navigation coupling vision and proprioception."""


eval_app = typer.Typer(help="Evaluations of the methods.", no_args_is_help=True)
app.add_typer(eval_app, name="eval")

console = Console(soft_wrap=True)  # a line into a file or pipe is one line, not wrapped at 80 columns
err_console = Console(stderr=True, soft_wrap=True)

ConfigOpt = Annotated[Path | None, typer.Option("--config", help="YAML file overriding configs/default.yaml.")]
SetOpt = Annotated[
    list[str] | None, typer.Option("--set", help="Override one key, e.g. --set perception.grid_n=20 (repeatable).")
]
SimBackendOpt = Annotated[str, typer.Option("--backend", help="A simulator backend.")]
FeaturesOnlyOpt = Annotated[
    bool, typer.Option("--features-only", help="Log only the configured feature signals (small files).")
]
ForceOpt = Annotated[bool, typer.Option("--force", help="Replace outputs that already exist (never done unasked).")]
PASS_THROUGH = {"allow_extra_args": True, "ignore_unknown_options": True}


SCENARIOS = shipped("scenarios")
METHODS = shipped("methods")


def _print_table(table: Table) -> None:
    """A table at its natural width: on a terminal within its columns, into a file or pipe never wrapped at 80."""
    if console.is_terminal:
        console.print(table)
        return
    from rich.measure import Measurement

    natural = Measurement.get(console, console.options.update_width(10_000), table).maximum
    width, console.width = console.width, max(console.width, natural)
    try:
        console.print(table)
    finally:
        console.width = width


def _progress() -> Progress:
    return progress_bar(err_console)


def _config(config: Path | None, overrides: list[str] | None) -> Config:
    return load_config(shipped_input(config) if config is not None else None, overrides or [])


@app.command("paths")
def paths_cmd() -> None:
    """Where AMCO's shipped configs, models and sample data are (relative paths under them resolve there)."""
    from amco_cli.core.resources import SHIPPED_DIRS, project_root, root_source

    root = project_root()
    console.print(f"resources: {root} ({root_source()})", highlight=False, soft_wrap=True)
    for name in SHIPPED_DIRS:
        console.print(f"{name + '/':10s} {root / name}", highlight=False, soft_wrap=True)


@app.command("backends")
def backends_cmd(config: ConfigOpt = None, set_: SetOpt = None) -> None:
    """List the installed backends (entry-point group amco.backends)."""
    from amco_cli.core.plugins import list_backends

    _config(config, set_)
    table = Table(title="AMCO backends")
    for col in ("name", "entry point", "description", "status"):
        table.add_column(col)
    for b in list_backends():  # escaped: a status such as "needs pip install 'amco[spot]'" is not markup
        table.add_row(*(escape(v) for v in (b.name, b.target, b.description, b.status)))
    _print_table(table)


@app.command("fit-ellipses")
def fit_ellipses_cmd(
    data: Annotated[list[Path], typer.Option("--data", help="Proprio log (CSV) or folder of logs; repeatable.")],
    out: Annotated[Path, typer.Option("--out", help="Ellipse model to write (YAML); a PNG is written beside it.")],
    force: ForceOpt = False,
    config: ConfigOpt = None,
    set_: SetOpt = None,
) -> None:
    """Fit gait–terrain ellipses (ProNav PCA) from labelled proprio logs."""
    from amco_cli.app.jobs import area_table, fit_ellipses, stability_path

    cfg = _config(config, set_)
    fit = fit_ellipses([shipped_input(d) for d in data], out, cfg, force=force)
    model = fit.model
    table = Table(title=f"Ellipse areas ({model.confidence:.0%} confidence; * = best gait)")
    table.add_column("terrain")
    for g in GAIT_NAMES:
        table.add_column(g, justify="right")
    for row in area_table(model):
        table.add_row(*row)
    _print_table(table)
    evr = model.explained_variance_ratio
    console.print(f"PCA explains {evr[0]:.1%} + {evr[1]:.1%} of the standardized variance")
    if isinstance(fit.stability, str):
        console.print(fit.stability)
        console.print(f"wrote {out} and {out.with_suffix('.png')}")
        return
    st = Table(title=f"Fit stability, leaving out each of {len(fit.stability.folds)} folds")
    for col in ("type", "g* (pool)", "g* of the folds", "area (pool) ± spread", "price ± spread", "g* stable"):
        st.add_column(col)
    for row in fit.stability.rows():
        st.add_row(*row)
    _print_table(st)
    console.print(fit.stability.verdict(), markup=False)
    console.print(f"wrote {out}, {out.with_suffix('.png')} and {stability_path(out)}")


@app.command("costmaps")
def costmaps_cmd(
    images: Annotated[Path, typer.Option("--images", help="Folder of RGB images.")],
    labels: Annotated[Path | None, typer.Option("--labels", help="Folder of label images (same stems).")] = None,
    segmenter: Annotated[
        str | None, typer.Option("--segmenter", help="Segmenter checkpoint instead of labels.")
    ] = None,
    ellipses: Annotated[Path | None, typer.Option("--ellipses", help="Ellipse model (default: config).")] = None,
    proprio: Annotated[Path | None, typer.Option("--proprio", help="Proprio log aligned by timestamps.")] = None,
    out: Annotated[Path | None, typer.Option("--out", help="Run directory (new or empty).")] = None,
    label_format: Annotated[str, typer.Option("--label-format", help="auto | amco | rugd-index | rugd-color")] = "auto",
    skip_bad: Annotated[bool, typer.Option("--skip-bad", help="Record bad frames in the summary and go on.")] = False,
    no_panels: Annotated[bool, typer.Option("--no-panels", help="Skip the PNG panels (faster).")] = False,
    config: ConfigOpt = None,
    set_: SetOpt = None,
) -> None:
    """Build the four AMCO cost maps, ξ and g* for every image of a folder."""
    from amco_cli.app.jobs import build_costmaps

    cfg = _config(config, set_)
    prog = _progress()
    task = prog.add_task("cost maps", total=None, item="")

    def report(done: int, total: int, item: str) -> None:
        prog.start()  # only once the inputs have been checked; idempotent
        prog.update(task, completed=done, total=total, item=item)

    try:
        run = build_costmaps(
            shipped_input(images), cfg, labels and shipped_input(labels), segmenter,
            ellipses and shipped_input(ellipses), proprio and shipped_input(proprio), out, label_format, skip_bad,
            not no_panels, report,
        )
    finally:
        prog.stop()
    msg = f"{run.frames} frames → {run.out}"
    if run.failed:
        msg += f" ({run.failed} failed, see summary.csv)"
    console.print(msg)
    for note in run.notes:
        console.print(f"note: {note}")


def _backend(name: str, cfg: Config):
    from amco_cli.core.plugins import load_backend

    cfg.backend.name = name
    return load_backend(name, cfg)


@app.command("collect")
def collect_cmd(
    terrain: Annotated[
        list[str], typer.Option("--terrain", help="Material of the terrain library; comma-separated or repeated.")
    ],
    gait: Annotated[list[str], typer.Option("--gait", help="trot | crawl | amble; comma-separated or repeated.")],
    seconds: Annotated[float, typer.Option("--seconds", help="Logged seconds per (terrain, gait).")] = 30.0,
    out: Annotated[Path, typer.Option("--out", help="Folder for the CSV logs.")] = Path("runs/collect"),
    backend: SimBackendOpt = "pybullet",
    seed: Annotated[list[int] | None, typer.Option("--seed", help="Seed(s); repeatable.")] = None,
    seeds_: Annotated[
        str | None, typer.Option("--seeds", help="Seeds as a range or list: 0-4, or 0,2,5 (with or instead of --seed).")
    ] = None,
    steer: Annotated[
        str, typer.Option("--steer", help="nav: the planner drives toward a goal ahead, as navigation walks; weave.")
    ] = "nav",
    speed: Annotated[float | None, typer.Option("--speed", help="Forward speed (default: gait's v_max).")] = None,
    features_only: FeaturesOnlyOpt = False,
    force: ForceOpt = False,
    config: ConfigOpt = None,
    set_: SetOpt = None,
) -> None:
    """Record labelled proprio logs (the format fit-ellipses reads) on single-terrain courses."""
    from amco_cli.app.collect import (
        WalkEnded,
        check_seconds,
        check_speed,
        check_steer,
        collect_proprio,
        nav_planner,
        proprio_log_path,
    )
    from amco_cli.core.datatypes import Gait
    from amco_cli.core.files import refuse_existing
    from amco_cli.planning.planner import navigation_speed

    check_seconds(seconds)  # before any walk: NaN would log nothing and still exit 0
    check_steer(steer)
    seeds = _seeds(seed, seeds_)
    cfg = _config(config, set_)
    check_speed(speed, cfg.planner.v_max)
    terrain = names(terrain)
    for option, given in (("--terrain", terrain), ("--gait", names(gait))):
        if not given:  # `--terrain ''` collected nothing and exited 0 (issue 45)
            raise UsageError(f"{option}: expected at least one name")
    try:
        gaits = [Gait.parse(g) for g in names(gait)]
    except ValueError as exc:
        raise UsageError(f"--gait: {exc}") from None
    seeds = seeds or [cfg.run.seed]
    if backend == "pybullet":
        cfg.backend.pybullet.camera_hz = 0.0  # proprio logs need no camera: render nothing, run faster
    jobs = [(t, g, s) for s in seeds for t in terrain for g in gaits]
    if not force:  # every log is checked before the first walk, so nothing fails after an hour of walking
        refuse_existing([proprio_log_path(out, t, g, s) for t, g, s in jobs], "--force replaces it")
    sim = _backend(backend, cfg)
    ended: list[str] = []
    try:
        with _progress() as prog:
            task = prog.add_task("collect", total=len(jobs) * seconds, item="")
            for k, (t, g, s) in enumerate(jobs):

                def report(done: float, total: float, k: int = k, t: str = t, g: Gait = g) -> None:
                    prog.update(task, completed=k * seconds + min(done, seconds), item=f"{t}/{g.value}")

                cols = cfg.perception.features.signals if features_only else None
                v = speed if speed is not None else navigation_speed(cfg.planner, g)
                try:
                    path = collect_proprio(sim, t, g, seconds, out, s, v, report, cols, force=force, steer=steer,
                                           planner=nav_planner(cfg.planner, g, v))
                except WalkEnded as exc:  # one walk's fall loses that log only; the others go on
                    ended.append(str(exc))
                    console.print(f"[yellow]no log:[/yellow] {exc}", markup=True)
                    continue
                console.print(f"wrote {path}")
    finally:
        sim.close()
    if ended:
        raise DataError(f"{len(ended)} of {len(jobs)} walks ended early and wrote no log: {'; '.join(ended[:3])}"
                        + (" …" if len(ended) > 3 else ""))


def _seeds(seed: list[int] | None, seeds: str | None) -> list[int]:
    """``--seed`` (repeatable) and ``--seeds`` (0-4, 0,2,7-9) together, each once and checked; [] if neither."""
    from amco_cli.app.console import seed_list

    for one in seed or []:
        check_seed(one)
    return list(dict.fromkeys([*(seed or []), *(seed_list(seeds, "--seeds") if seeds is not None else [])]))


@app.command("collect-images")
def collect_images_cmd(
    scenario: Annotated[
        list[str], typer.Option("--scenario", help="Scenario name or YAML; comma-separated or repeated.")
    ],
    seconds: Annotated[float, typer.Option("--seconds", help="Simulated seconds per scenario.")] = 30.0,
    out: Annotated[Path | None, typer.Option("--out", help="Run directory (new or empty).")] = None,
    backend: SimBackendOpt = "pybullet",
    seed: Annotated[
        int | None, typer.Option("--seed", help="Seed of the first scenario's walk (+1 for each next).")
    ] = None,
    every: Annotated[
        float, typer.Option("--every", help="Keep a frame at most every this many seconds (0: every frame).")
    ] = 0.0,
    features_only: FeaturesOnlyOpt = False,
    config: ConfigOpt = None,
    set_: SetOpt = None,
) -> None:
    """Write (RGB, label) pairs and the walk's proprio log from simulator walks."""
    from amco_cli.app.collect import check_every, check_seconds, collect_images
    from amco_cli.core.files import commit_stage, discard_stage, make_run_dir, new_stage, write_text
    from amco_cli.core.interrupts import held_stops

    check_seconds(seconds)  # before the run directory is made
    check_every(every)
    cfg = _config(config, set_)
    scenario = names(scenario)
    twice = sorted({n for n in scenario if scenario.count(n) > 1})
    if twice:  # each walk writes its own folder: a name given twice would collide after walking
        raise UsageError(f"--scenario {', '.join(twice)}: given more than once")
    s = cfg.run.seed if seed is None else seed
    check_seed(seed)
    check_seed(s + len(scenario) - 1, f"--seed + {len(scenario) - 1} (the last scenario's seed)")
    with held_stops():  # a signal now would leave a reserved run directory with only its lock in it
        run_dir = make_run_dir(cfg.run.root, "collect-images", cfg.run.name, out)
        stage = new_stage(run_dir)  # every scenario's folder and config.yaml, moved in together (issue 45)
    try:
        sim = _backend(backend, cfg)
        try:
            with _progress() as prog:
                task = prog.add_task("images", total=len(scenario) * seconds, item="")
                for k, name in enumerate(scenario):
                    sub = name.replace("/", "_").removesuffix(".yaml")

                    def report(done: float, total: float, k: int = k, name: str = name) -> None:
                        prog.update(task, completed=k * seconds + done, item=name)

                    cols = cfg.perception.features.signals if features_only else None
                    n = collect_images(sim, name, seconds, stage / sub, s + k, report, cols, every)
                    console.print(f"{name}: {n} frames → {run_dir / sub}")
        finally:
            sim.close()
        write_text(stage / "config.yaml", cfg.to_yaml())
        with held_stops():
            commit_stage(stage, run_dir)
    except BaseException:
        with held_stops():  # the clean-up is not cut short by a second signal
            discard_stage(stage, run_dir)
        raise


@app.command("train-seg")
def train_seg_cmd(
    data: Annotated[
        list[Path], typer.Option("--data", help="(RGB, label) folder: simulator or RUGD layout; repeatable.")
    ],
    out: Annotated[Path, typer.Option("--out", help="Folder for last.pt and best.pt.")],
    epochs: Annotated[int, typer.Option("--epochs", help="Passes over the training images.")] = 18,
    force: ForceOpt = False,
    seed: Annotated[
        int | None, typer.Option("--seed", help="Seed of the split, shuffling and init (default: run.seed).")
    ] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
) -> None:
    """Train the terrain segmenter (compact encoder–decoder CNN) on labelled image folders."""
    from amco_cli.perception.segnet import train_segmenter

    check_seed(seed)
    seen: dict[Path, Path] = {}
    for d in data:  # one folder given twice trained on its images twice, and split them across train and val
        key = Path(d).resolve()
        if key in seen:
            raise UsageError(f"--data {d}: given twice" + (f" (as {seen[key]})" if str(seen[key]) != str(d) else ""))
        seen[key] = Path(d)
    cfg = _config(config, set_)
    with _progress() as prog:
        task = prog.add_task("train-seg", total=None, item="")

        def report(done: float, total: float) -> None:
            prog.update(task, completed=done, total=total)

        rep = train_segmenter([shipped_input(d) for d in data], out, epochs, cfg.run.seed if seed is None else seed,
                              progress=report,
                              force=force)
    table = Table(title=f"Held-out IoU (mIoU {rep.miou:.3f}, pixel accuracy {rep.pixel_accuracy:.3f})")
    for name in rep.iou:
        table.add_column(name, justify="right")
    table.add_row(*["-" if v is None else f"{v:.3f}" for v in rep.iou.values()])
    _print_table(table)
    console.print(f"wrote {out / 'last.pt'} and {out / 'best.pt'}")


@app.command("train-blur")
def train_blur_cmd(
    images: Annotated[list[Path], typer.Option("--images", help="Image folder or file; repeatable.")],
    out: Annotated[Path, typer.Option("--out", help="Folder for last.pt and best.pt.")],
    arch: Annotated[str, typer.Option("--arch", help="resnet18 | resnet34 | resnet50 (the paper's).")] = "resnet50",
    epochs: Annotated[int, typer.Option("--epochs", help="Epochs of --samples-per-epoch corrupted crops.")] = 20,
    resume: Annotated[bool, typer.Option("--resume", help="Continue from OUT/last.pt.")] = False,
    force: ForceOpt = False,
    width: Annotated[float, typer.Option("--width", help="Channel width multiplier (0.25: CPU-sized).")] = 1.0,
    input_size: Annotated[int, typer.Option("--input-size", help="Network input (px, square).")] = 128,
    samples: Annotated[int, typer.Option("--samples-per-epoch", help="Corrupted crops per epoch.")] = 2048,
    seed: Annotated[
        int | None, typer.Option("--seed", help="Seed of the corruption and init (default: run.seed).")
    ] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
) -> None:
    """Train the motion-blur regressor: images corrupted by random linear motion blur, labelled in %."""
    from amco_cli.perception.blurnet import EpochStats, train_blur

    check_seed(seed)
    cfg = _config(config, set_)
    with _progress() as prog:
        task = prog.add_task("train-blur", total=epochs, item="")

        def report(st: EpochStats) -> None:
            prog.update(task, completed=st.epoch, item=f"val MAE {st.val_mae:.1f}, ρ {st.val_spearman:.3f}")

        rep = train_blur(
            [shipped_input(i) for i in images],
            out,
            arch,
            epochs,
            resume,
            cfg.run.seed if seed is None else seed,
            input_size,
            width,
            progress=report,
            samples_per_epoch=samples,
            force=force,
        )
    console.print(
        f"validation MAE {rep.val_mae:.2f} points, Spearman ρ {rep.val_spearman:.3f} "
        f"(best epoch {rep.best_epoch}: MAE {rep.best_val_mae:.2f}, ρ {rep.best_val_spearman:.3f})"
    )
    console.print(f"wrote {out / 'last.pt'} and {out / 'best.pt'}")


def _parse_goal(text: str) -> list[float]:
    import math

    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise UsageError(f"--goal {text!r}: expected X,Y in metres, e.g. --goal 10,0") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise UsageError(f"--goal {text!r}: expected finite X,Y in metres, e.g. --goal 10,0")
    return [x, y]


@app.command("navigate")
def navigate_cmd(
    backend: Annotated[str, typer.Option("--backend", help="pybullet | spot | replay (amco backends).")] = "pybullet",
    scenario: Annotated[
        str | None,
        typer.Option("--scenario", help=f"{SCENARIOS} or a YAML file (simulator: what is built; others: goal, map)."),
    ] = None,
    method: Annotated[str, typer.Option("--method", help=f"{METHODS} or a YAML file.")] = "amco",
    seed: Annotated[int | None, typer.Option("--seed", help="Episode seed (default: run.seed).")] = None,
    goal: Annotated[str | None, typer.Option("--goal", help="X,Y in metres, odometry frame.")] = None,
    out: Annotated[Path | None, typer.Option("--out", help="Run directory (new or empty).")] = None,
    frames: Annotated[bool, typer.Option("--frames", help="Also write the cost-map panels of every frame.")] = False,
    record: Annotated[Path | None, typer.Option("--record", help="Record the run as a ROS 2 bag (FILE.mcap).")] = None,
    rate: Annotated[float | None, typer.Option("--rate", help="Replay pace (1: real time; 0: fastest).")] = None,
    time_limit: Annotated[float | None, typer.Option("--time-limit", help="Seconds (default: the scenario's).")] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
) -> None:
    """Drive a robot toward a goal with one method (AMCO by default) on a backend; writes a run directory."""
    import math

    from rich.live import Live
    from rich.text import Text

    from amco_cli.app.navigate_command import navigate
    from amco_cli.core.config import method_config_path

    if time_limit is not None and not (math.isfinite(time_limit) and time_limit > 0):
        raise UsageError(f"--time-limit {time_limit}: expected seconds > 0")
    overrides = [f"backend.name={backend}", *(set_ or [])]  # validation checks limits against this backend
    if seed is not None:
        overrides.append(f"run.seed={seed}")
    if rate is not None:
        overrides.append(f"backend.replay.rate={rate}")
    if goal is not None:
        overrides.append(f"scenario.goal={_parse_goal(goal)}")
    cfg = load_config([method_config_path(method)] + ([config] if config else []), overrides)
    if scenario is None:  # the configured one, else the backend's own default (a plugin's: None, its own)
        scenario = cfg.scenario.name or plugin(backend).default_scenario
    live = Live(Text(""), console=err_console, transient=True, auto_refresh=False)
    status = _navigate_status(live, cfg.method.obstacles)
    with live:
        run = navigate(cfg, backend, scenario, out=out, frames=frames, record=record, on_step=status,
                       time_limit_s=time_limit)
    r = run.result
    code = _print_outcome(cfg.method.name, scenario or backend, run)
    if isinstance(r.exception, KeyboardInterrupt):  # typer would turn it into a bare "Aborted!"
        err_console.print("amco: interrupted: the robot was stopped and the outputs written")
        raise typer.Exit(interrupt_exit_code(r.exception))
    if r.exception is not None:  # outputs are written; now say what stopped the run (exit 3 for the robot)
        raise r.exception
    if code:
        raise typer.Exit(code)


def _print_outcome(method: str, where: str, run) -> int:
    """The episode's one-line outcome, where it was written, and a freeze's or time-out's explanation file; its exit
    code."""
    from amco_cli.runtime.result_record import outcome_of

    r, m = run.result, run.result.metrics
    words, code = outcome_of(r.success, r.failure, r.stopped)
    colour = "green" if r.success else "yellow" if code == 0 else "red"  # yellow: stopped as asked
    console.print(
        f"{method} on {where}: [{colour}]{words}[/{colour}] in {m['duration_s']:.1f} s "
        f"(path {m['path_length_m']:.2f} m, normalized {m['normalized_trajectory_length']:.2f}, "
        f"{m['final_distance_m']:.2f} m from the goal; wall {r.wall_s:.1f} s)"
    )
    console.print(f"wrote {run.run_dir}")
    if r.freeze is not None:
        console.print(_freeze_line(r.freeze, run.run_dir), highlight=False)
    if r.timeout_view is not None:
        console.print(_timeout_line(r.timeout_view, run.run_dir), highlight=False)
    return code


def _navigate_status(live, obstacles: str):
    """The per-step callback of `amco navigate`: one live line (time since the start, distance, gait, ξ, command)
    at most every 0.2 s, and once, at the start, the note of a backend that drives blind."""
    import math
    import time

    from rich.text import Text

    from amco_cli.app.navigate_command import blind_note

    last = [0.0]
    t0: list[float] = []

    def status(obs, decision) -> None:
        now = time.monotonic()
        if not t0:
            t0.append(obs.t)  # a robot's clock is the epoch: show time since the start
            if (note := blind_note(obs, obstacles)) is not None:
                err_console.print(note, highlight=False, soft_wrap=True)
        if now - last[0] < 0.2:
            return
        last[0] = now
        c = decision.command
        xi = "—" if math.isnan(decision.xi) else f"{decision.xi:.2f}"
        line = (f"t {obs.t - t0[0]:6.1f} s  to goal {decision.distance_to_goal:5.2f} m  gait {c.gait.value:5s}  "
                f"ξ {xi}  v {c.v:4.2f} m/s  ω {c.omega:+5.2f} rad/s")
        live.update(Text(line), refresh=True)

    return status


def _freeze_line(view: dict, run_dir: Path) -> str:
    """The one line `amco navigate` prints about a freeze: when, where, and the file with the planner's view."""
    from amco_cli.runtime.result_record import FREEZE_FILE

    x, y, _ = view["pose"]
    where = run_dir / FREEZE_FILE
    return f"the planner froze at t {view['t']:.1f} s at ({x:.2f}, {y:.2f}): its view then is in {where}"


def _timeout_line(view: dict, run_dir: Path) -> str:
    """The one line `amco navigate` prints about a time-out: where, the last seconds' gain, and the explanation file."""
    from amco_cli.runtime.result_record import TIMEOUT_FILE

    x, y, _ = view["pose"]
    p = view.get("progress") or {}
    gained = f", {p['gained_m']:.2f} m gained in its last {p['window_s']:.0f} s" if "gained_m" in p else ""
    return (f"the time ran out at t {view['t']:.1f} s at ({x:.2f}, {y:.2f}){gained}: the planner's view then is in "
            f"{run_dir / TIMEOUT_FILE}")


MethodsOpt = Annotated[
    list[str] | None, typer.Option("--methods", help=f"{METHODS}; comma-separated or repeated (default: all 7).")
]
TrialsOpt = Annotated[int | None, typer.Option("--trials", help="Trials per method and scenario; trial i: seed i.")]
WorkersOpt = Annotated[int | None, typer.Option("--workers", help="Parallel episodes (default: all cores).")]
ExecutorOpt = Annotated[str, typer.Option("--executor", help="process | ray (| inline, for debugging).")]
AddressOpt = Annotated[str | None, typer.Option("--address", help="Ray cluster address (with --executor ray).")]
EvalOutOpt = Annotated[Path | None, typer.Option("--out", help="Eval directory (new or empty).")]


def _check_eval_options(resume: Path | None, out: Path | None, workers: int | None, address: str | None,
                        executor: str, what: str = "an eval") -> None:
    """The options every eval command checks before anything else (one line each)."""
    if resume is not None and out is not None:
        raise UsageError(f"--resume DIR continues {what} in DIR; --out starts a new one: give one of them")
    if workers is not None and workers < 1:
        raise UsageError(f"--workers {workers}: expected at least 1")
    if address is not None and executor != "ray":
        raise UsageError("--address is the address of a Ray cluster: use it with --executor ray")


class EvalProgress:
    """What an eval shows while it runs: episodes done / total (those done before this run count as done, not as
    speed), the last episode's outcome, each running episode's simulated time (as ``amco navigate``'s live line
    shows it) and a line for each episode that raised. ``name``: a scenario as shown. ``report`` is run_eval's
    ``progress`` callback, ``running`` its ``running`` one."""

    def __init__(self, prog: Progress, total: int | None = None, name=str) -> None:
        self.prog, self.name = prog, name
        self.task = prog.add_task("episodes", total=total, item="")
        self.first = True
        self.last = ""
        self.now: dict[tuple, tuple[str, float]] = {}  # running episode → (its words, simulated seconds)
        prog.speed_estimate_period = 24 * 3600.0  # episodes take minutes: average over the whole run

    def _words(self, method: str, scenario: str, seed: int) -> str:
        return f"{method} · {self.name(scenario)} · seed {seed}"

    def item(self) -> str:
        """The line's text: the episodes running now with their simulated time, then the last one done."""
        run = ", ".join(f"{w} t {t:.0f} s" for w, t in self.now.values())
        parts = [f"running: {run}" if run else "", f"last: {self.last}" if self.last else ""]
        return "  ".join(p for p in parts if p)

    def running(self, spec, t: float) -> None:
        self.now[spec.key] = (self._words(spec.method, spec.scenario, spec.seed), t)
        self.prog.update(self.task, item=self.item())

    def report(self, done: int, total: int, rec: dict | None) -> None:
        prog = self.prog
        if self.first:  # episodes done before this run count as done, not as speed (the ETA)
            self.first = False
            prog.reset(self.task, total=total, completed=done)
            prog.start()
        if rec is None:
            return
        outcome = "goal" if rec.get("success") else (rec.get("failure") or "?")
        self.now.pop((rec["method"], rec["scenario"], rec["seed"]), None)
        if rec.get("error"):
            prog.console.print(f"[red]{rec['method']} / {self.name(rec['scenario'])} / seed {rec['seed']} raised:"
                               f"[/red] {str(rec['error']).splitlines()[0]}", highlight=False)
        self.last = f"{self._words(rec['method'], rec['scenario'], rec['seed'])}: {outcome}"
        prog.update(self.task, completed=done, total=total, item=self.item())


def _interrupted_eval(exc, command: str) -> typer.Exit:
    """An eval stopped by Ctrl-C or SIGTERM: say where its records are and how to go on; the exit to raise."""
    r = exc.run
    err_console.print(f"amco: interrupted: {r.ran} episodes recorded in {r.out / 'episodes.jsonl'}; "
                      f"continue with amco eval {command} --resume {r.out}", highlight=False, soft_wrap=True)
    return typer.Exit(interrupt_exit_code(exc.cause))


def _eval_summary(run, wrote: str) -> None:
    """The closing lines of an eval: episodes run, already recorded and raised; what it wrote."""
    msg = f"{run.ran} episodes in {run.wall_s:.0f} s"
    if run.skipped:
        msg += f" ({run.skipped} already recorded)"
    if run.errors:
        msg += f"; [red]{run.errors} raised[/red] (recorded in episodes.jsonl and report.md)"
    console.print(msg)
    console.print(f"wrote {run.out} ({wrote})")


def _scenario_tables(rows) -> None:
    """Table II per scenario, as eval scenarios prints it."""
    from amco_cli.evaluation.results_table import failures_text, fmt_stat, fmt_success, label

    for sc in dict.fromkeys(r.scenario for r in rows):
        shown = Path(sc).stem if sc.endswith((".yaml", ".yml")) else sc
        table = Table(title=f"{shown} (success over all trials; costs over successful trials, mean ± 95 % CI)")
        for col in ("method", "success", "norm. traj. length", "IMU energy density", "vibration cost", "failures"):
            table.add_column(col, justify="left" if col in ("method", "failures") else "right")
        for r in (r for r in rows if r.scenario == sc):
            table.add_row(label(r.method), fmt_success(r), fmt_stat(r.ntl), fmt_stat(r.imu), fmt_stat(r.vib),
                          failures_text(r) + (f"; {r.errors} raised" if r.errors else ""))
        _print_table(table)


@eval_app.command("scenarios")
def eval_scenarios_cmd(
    methods: MethodsOpt = None,
    scenarios: Annotated[
        list[str] | None,
        typer.Option("--scenarios", help=f"{SCENARIOS}; comma-separated or repeated (default: scenario1-4)."),
    ] = None,
    trials: TrialsOpt = None,
    quick: Annotated[
        bool, typer.Option("--quick", help="Smoke test: 1 trial of amco, ganav, inbuilt (eval.quick_*), full limits.")
    ] = False,
    workers: WorkersOpt = None,
    executor: ExecutorOpt = "process",
    address: AddressOpt = None,
    out: EvalOutOpt = None,
    resume: Annotated[
        Path | None, typer.Option("--resume", help="Continue the eval in DIR: skip episodes already recorded.")
    ] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
    random_n: Annotated[
        int | None, typer.Option("--random", help="Run on N generated courses (written to OUT/scenarios/); "
                                 "not with --scenarios.")
    ] = None,
    seed: Annotated[int | None, typer.Option("--seed", help="Seed of the --random courses (default 0).")] = None,
) -> None:
    """Compare the methods over scenarios × trials in simulation (paper Table II, Fig. 6)."""
    from amco_cli.evaluation.evaluate import EvalInterrupted, check_plan, make_plan, resume_plan, run_eval
    from amco_cli.evaluation.plan import random_spec

    _check_eval_options(resume, out, workers, address, executor)
    if seed is not None and random_n is None:
        raise UsageError(f"--seed {seed} is the seed of the generated courses: use it with --random N")
    drawn = random_spec(random_n, seed or 0) if random_n is not None else None
    if resume is not None:
        if set_ or config is not None or quick:
            raise UsageError("--resume: the configuration of an eval is fixed when it starts "
                             "(no --set, --config or --quick); start a new eval to change it")
        plan = resume_plan(resume, methods, scenarios, trials, random=drawn)
    else:
        plan = make_plan(methods, scenarios, trials, quick=quick, overrides=list(set_ or []),
                         config_files=[config] if config else [], random=drawn)
    check_plan(plan)
    prog = _progress()
    shown = EvalProgress(prog, len(plan.episodes()) or None,
                         name=lambda s: Path(s).stem if s.endswith((".yaml", ".yml")) else s)
    try:
        run = run_eval(plan, out=out, resume=resume, executor=executor, workers=workers, address=address,
                       progress=shown.report, running=shown.running)
    except EvalInterrupted as exc:
        prog.stop()
        raise _interrupted_eval(exc, "scenarios") from None
    finally:
        prog.stop()
    _scenario_tables(run.rows)
    _eval_summary(run, "report.md, results.csv, episodes.jsonl, figures/" + (", scenarios/" if run.plan.random else ""))


def _sweep_table(run) -> None:
    """The sweep's table: per value × method, success, IMU energy per metre, time to goal, failures."""
    from amco_cli.evaluation.results_table import failures_text, fmt_stat, fmt_success, label

    sweep = run.sweep
    table = Table(title=f"{', '.join(sweep.params)} on {sweep.stem} (success over all trials; costs over "
                        "successful trials, mean ± 95 % CI)")
    for col in ("value", "method", "success", "IMU energy per metre", "time to goal (s)", "failures"):
        table.add_column(col, justify="left" if col in ("value", "method", "failures") else "right")
    for x in run.rows:
        r = x.row
        table.add_row(escape(x.point.text), label(r.method), fmt_success(r), fmt_stat(r.stat("imu_energy_per_metre")),
                      fmt_stat(r.duration), failures_text(r) + (f"; {r.errors} raised" if r.errors else ""))
    _print_table(table)


@eval_app.command("sweep")
def eval_sweep_cmd(
    scenario: Annotated[
        str | None, typer.Option("--scenario", help=f"The base scenario: {SCENARIOS} or a YAML file.")
    ] = None,
    param: Annotated[
        list[str] | None,
        typer.Option("--param", metavar="DOTTED.PATH",
                     help="Path into the scenario's YAML, e.g. patches.deep-mud.physics.soil_depth or "
                          "lighting.profile.1.1; repeatable: every path is set to the same value."),
    ] = None,
    values: Annotated[
        list[str] | None,
        typer.Option("--values", metavar="V1,V2,…", help="The values, comma-separated or repeated (YAML scalars)."),
    ] = None,
    methods: MethodsOpt = None,
    trials: Annotated[
        int | None, typer.Option("--trials", help="Trials per value and method; trial i: seed i.")
    ] = None,
    workers: WorkersOpt = None,
    executor: ExecutorOpt = "process",
    address: AddressOpt = None,
    out: Annotated[Path | None, typer.Option("--out", help="Sweep directory (new or empty).")] = None,
    resume: Annotated[
        Path | None, typer.Option("--resume", help="Continue the sweep in DIR: skip episodes already recorded.")
    ] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
) -> None:
    """Sweep one scenario parameter over values: every method on every value, the same seeds (docs/eval.md)."""
    from amco_cli.evaluation.evaluate import EvalInterrupted
    from amco_cli.evaluation.sweep import run_sweep

    _check_eval_options(resume, out, workers, address, executor, "a sweep")
    if resume is not None and (set_ or config is not None):
        raise UsageError("--resume: the configuration of a sweep is fixed when it starts (no --set or --config); "
                         "start a new sweep to change it")
    prog = _progress()
    shown = EvalProgress(prog, name=lambda s: Path(s).stem)
    try:
        run = run_sweep(scenario, param, values, methods, trials, overrides=list(set_ or []),
                        config_files=[config] if config else [], out=out, resume=resume, executor=executor,
                        workers=workers, address=address, progress=shown.report, running=shown.running)
    except EvalInterrupted as exc:
        prog.stop()
        raise _interrupted_eval(exc, "sweep") from None
    finally:
        prog.stop()
    _sweep_table(run)
    _eval_summary(run.eval, "report.md, sweep.csv, results.csv, scenarios.md, episodes.jsonl, scenarios/, figures/")


def _plugin_commands() -> None:
    """Commands that installed backends bring (``amco spot-emulator``): the CLI never imports a backend."""
    from amco_cli.core.plugins import plugins

    for p in plugins().values():
        for name, fn in p.commands.items():
            app.command(name)(fn)


_plugin_commands()


def _interrupted_text(exc: KeyboardInterrupt) -> str:
    return "amco: interrupted" + (f" ({exc.args[0]})" if isinstance(exc, Terminated) else "")


def _keep_interrupts(command: TyperGroup) -> TyperGroup:
    """Every subcommand exits 128 + the signal on an interrupt that leaves it (130 Ctrl-C, 143 SIGTERM, 129 SIGHUP)
    and says so: typer turns any KeyboardInterrupt out of a command into a silent exit 130, which hid a SIGTERM
    that landed while a command was still loading (torch, the models) before its own handler was reached."""
    callback = command.callback
    if callback is not None:

        @functools.wraps(callback)
        def guarded(*args: object, **kwargs: object) -> object:
            try:
                return callback(*args, **kwargs)
            except KeyboardInterrupt as exc:
                err_console.print(_interrupted_text(exc), highlight=False)
                raise typer.Exit(interrupt_exit_code(exc)) from None

        command.callback = guarded
    for sub in getattr(command, "commands", {}).values():
        _keep_interrupts(sub)
    return command


def command() -> TyperGroup:
    """The command group behind ``amco``: what main() runs; tests call its ``main(args, standalone_mode=False)``."""
    return _keep_interrupts(tidy_help(typer.main.get_command(app)))


def main() -> None:
    """Console entry point: user errors print one line and exit 1 (data) or 2 (usage)."""
    install_signal_handlers()
    try:
        _main()
    finally:  # however it ends (sys.exit included), a signal at interpreter exit is one line and 128 + the signal
        install_exit_handlers()


def _main() -> None:
    try:
        command()(prog_name="amco")
    except AmcoError as exc:
        err_console.print(f"[red]amco: error:[/red] {escape(str(exc))}", highlight=False, soft_wrap=True)
        sys.exit(exc.exit_code)
    except OSError as exc:  # a full disk, a folder without write permission: one line naming the file
        where = f"{exc.filename}: " if exc.filename else ""
        err_console.print(f"[red]amco: error:[/red] {escape(where + (exc.strerror or str(exc)))}", highlight=False,
                          soft_wrap=True)
        sys.exit(1)
    except KeyboardInterrupt as exc:  # outside a subcommand (while the arguments are parsed)
        err_console.print(_interrupted_text(exc), highlight=False)
        sys.exit(interrupt_exit_code(exc))


if __name__ == "__main__":
    main()
