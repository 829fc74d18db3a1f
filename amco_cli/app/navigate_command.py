"""`amco navigate` as a library call: one episode on any backend, and its run directory
(metrics.json, trajectory.csv, perception.csv, trajectory.png, config.yaml, optional frames/; freeze.json where the
planner froze: its view at that moment).

A signal at any moment leaves the finished run directory or nothing: the episode itself may be interrupted
(run_episode stops the robot and returns), but while the run directory is reserved, written, committed or
removed, Ctrl-C, SIGTERM and SIGHUP wait (see :class:`_SignalGate`) and take effect once it is whole or gone.
"""

from __future__ import annotations

import contextlib
import csv
import io
import math
import signal
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np

from amco_cli.core.backend import ScenarioInfo
from amco_cli.core.config import Config
from amco_cli.core.datatypes import Observation
from amco_cli.core.errors import UsageError
from amco_cli.core.files import commit_stage, discard_stage, make_run_dir, new_stage, unlock_run_dir, write_text
from amco_cli.core.interrupts import SignalGate
from amco_cli.core.plugins import (
    check_requirements,
    load_backend,
    make_recorder,
    plugin,
    recorder_factory,
    scenario_info,
)
from amco_cli.core.terrain import colorize
from amco_cli.planning.navigator import Decision, Navigator
from amco_cli.runtime.episode import EpisodeResult, FrameRecord, Recorder, StepRecord, run_episode
from amco_cli.runtime.result_record import (
    FREEZE_FILE,
    FREEZE_KEY,
    TIMEOUT_FILE,
    TIMEOUT_KEY,
    dumps,
    outcome_of,
    result_record,
    take_freeze,
)


@dataclass
class NavigateRun:
    """Where the outputs went and how the episode ended."""

    run_dir: Path
    result: EpisodeResult


def resolve_goal(cfg: Config, backend_name: str, scenario: str | None) -> tuple[float, float] | None:
    """--goal / scenario.goal, else the scenario file's goal; None lets a simulator use its own. A goal given on the
    command line must lie inside the scenario's bounds and outside its obstacles (issue 45: ``--goal 500,0`` on flat
    was accepted, and the robot walked toward it until the time limit)."""
    info = scenario_info(backend_name, scenario)
    if cfg.scenario.goal is not None:
        goal = (float(cfg.scenario.goal[0]), float(cfg.scenario.goal[1]))
        layout = info.layout if info is not None else None
        if layout is not None:
            check_point(goal, layout, f"--goal (scenario.goal) {goal[0]:g},{goal[1]:g}", f"scenario {info.name}")
        return goal
    if info is not None and info.goal is not None:
        return (float(info.goal[0]), float(info.goal[1]))
    if plugin(backend_name).scenario is not None:
        return None  # a backend that knows scenarios takes the goal of the one it is reset to
    raise UsageError(f"no goal for backend {backend_name!r}: pass --goal X,Y (metres, odometry frame)")


def check_point(xy: tuple[float, float], layout: object, what: str, where: str) -> None:
    """UsageError naming ``what`` when (x, y) is outside the layout's bounds or inside one of its obstacles."""
    x, y = xy
    x0, x1, y0, y1 = layout.bounds  # type: ignore[attr-defined]
    if not (x0 < x < x1 and y0 < y < y1):
        raise UsageError(f"{what}: outside the bounds of {where} [{x0:g}, {x1:g}, {y0:g}, {y1:g}]")
    for o in getattr(layout, "obstacles", ()) or ():
        if math.hypot(x - o.x, y - o.y) <= o.radius:
            raise UsageError(f"{what}: inside an obstacle of {where} (the {o.kind} at {o.x:g},{o.y:g}, radius "
                             f"{o.radius:g} m)")


def blind_note(obs: Observation, obstacles: str) -> str | None:
    """One line when the first reading carries no obstacle ranges the method reads (``obs.ranges``, and with
    ``method.obstacles: stereo`` also ``extra["stereo_ranges"]``): the planner then avoids nothing; else None."""
    stereo = obs.extra.get("stereo_ranges") if obstacles == "stereo" else None
    if obs.ranges is not None or stereo is not None:
        return None
    return ("amco: warning: the backend reports no obstacle ranges (Observation.ranges and extra['stereo_ranges'] "
            "are None): the planner drives blind to obstacles")


def _csv(rows: list, cls: type) -> str:
    buf = io.StringIO()
    names = [f.name for f in fields(cls)]
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(names)
    for r in rows:
        w.writerow(["" if isinstance(v, float) and math.isnan(v) else (f"{v:.6g}" if isinstance(v, float) else v)
                    for v in asdict(r).values()])
    return buf.getvalue()


def _named(exc: OSError, path: Path) -> OSError:
    """The same OSError (errno, reason) naming ``path``: a failed write() (a full disk) names no file."""
    return OSError(exc.errno, exc.strerror or str(exc), str(path))


def write_outputs(stage: Path, cfg: Config, result: EpisodeResult, meta: dict, info: ScenarioInfo | None,
                  shown: Path | None = None) -> None:
    """metrics.json, trajectory.csv, perception.csv, trajectory.png and config.yaml into ``stage`` (and freeze.json,
    the planner's view, where it froze; timeout.json, that view and its last seconds, where the time ran out).

    An OSError (a full disk, a quota) names the file it was writing, as ``shown / NAME`` when ``shown`` (the
    run directory the stage becomes) is given: the stage is hidden and removed on failure.
    """
    from amco_cli.evaluation.figures import Track, plot_trajectory, scenario_title

    where = shown if shown is not None else stage

    def put(name: str, text: str) -> None:
        try:
            write_text(stage / name, text)
        except OSError as exc:
            raise _named(exc, where / name) from None

    rec = {**meta, **result_record(result)}
    for name, key in ((FREEZE_FILE, FREEZE_KEY), (TIMEOUT_FILE, TIMEOUT_KEY)):
        view = take_freeze(rec, name, key)
        if view is not None:
            put(name, dumps(view) + "\n")
    put("metrics.json", dumps(rec, indent=2) + "\n")
    put("trajectory.csv", _csv(result.steps, StepRecord))
    put("perception.csv", _csv(result.frames, FrameRecord))
    put("config.yaml", cfg.to_yaml())
    xy = [(s.x, s.y) for s in result.steps] or [result.start]
    gaits = [s.gait for s in result.steps] or ["trot"]
    outcome, _ = outcome_of(result.success, result.failure, result.stopped)
    title_where = scenario_title(meta["scenario"]) or meta["backend"]
    title = f"{meta['method']} on {title_where} (seed {meta['seed']}): {outcome}"
    try:
        plot_trajectory(info.layout if info else None,
                        Track(xy=np.asarray(xy), gaits=gaits, failed=result.outcome == "failed",
                              stopped=result.stopped is not None),
                        stage / "trajectory.png", title, dict(info.colors) if info else None)
    except OSError as exc:
        raise _named(exc, where / "trajectory.png") from None


#: The signals that stop a run: Ctrl-C, and SIGTERM/SIGHUP, which the CLI takes the Ctrl-C way.
#: the gate that holds the stop signals while the run directory is reserved, written or removed
_SignalGate = SignalGate


def _abandon(stage: Path | None, run_dir: Path) -> None:
    """A run that did not finish: its stage, its lock and its reserved (empty) run directory are removed."""
    if stage is not None:
        discard_stage(stage, run_dir)
        return
    unlock_run_dir(run_dir)
    with contextlib.suppress(OSError):
        if run_dir.is_dir() and not any(run_dir.iterdir()):
            run_dir.rmdir()


def navigate(
    cfg: Config,
    backend_name: str,
    scenario: str | None,
    *,
    out: str | Path | None = None,
    frames: bool = False,
    record: str | Path | None = None,
    on_step: Callable[[Observation, Decision], None] | None = None,
    time_limit_s: float | None = None,
) -> NavigateRun:
    """Run one episode of ``cfg.method`` on ``backend_name`` and write its run directory."""
    check_requirements(plugin(backend_name))  # what the run needs is checked before anything is created
    if record is not None:
        recorder_factory(Path(record))
    goal = resolve_goal(cfg, backend_name, scenario)
    cfg.backend.name = backend_name
    name = cfg.run.name or f"{cfg.method.name}_{scenario or backend_name}"
    gate = _SignalGate()
    try:
        gate.hold()  # a signal now would leave a reserved run directory with only its lock in it
        run_dir = make_run_dir(cfg.run.root, "navigate", name, out)
        stage: Path | None = None
        try:
            stage = new_stage(run_dir)
            gate.release()  # the episode may be interrupted: run_episode stops the robot and returns
            result, info = _run(cfg, backend_name, scenario, stage, goal, frames, record, on_step, time_limit_s)
            gate.hold()  # from here the run directory is written whole, then a signal noted meanwhile counts
            meta = {
                "method": cfg.method.name,
                "backend": backend_name,
                "scenario": scenario,
                "seed": cfg.run.seed,
                "segmenter": cfg.perception.segmenter,
                # the oracle reads the simulator's label mask: a debugging aid, never a method's result
                "oracle_segmenter": cfg.perception.segmenter == "oracle",
                "time_limit_asked": time_limit_s is not None,
            }
            write_outputs(stage, cfg, result, meta, info, shown=run_dir)
            commit_stage(stage, run_dir)
        except BaseException:
            gate.hold()  # the clean-up is not cut short by a second Ctrl-C
            _abandon(stage, run_dir)
            raise
    finally:
        noted = gate.restore()
    if noted is not None:  # it came while the outputs were written: they are whole; now it stops the command
        try:
            signal.raise_signal(noted)
        except KeyboardInterrupt as exc:  # the CLI says "interrupted" and exits 128 + the signal
            if result.exception is None:
                result.exception = exc
    return NavigateRun(run_dir, result)


def _run(
    cfg: Config,
    backend_name: str,
    scenario: str | None,
    stage: Path,
    goal: tuple[float, float] | None,
    frames: bool,
    record: str | Path | None,
    on_step: Callable[[Observation, Decision], None] | None,
    time_limit_s: float | None,
) -> tuple[EpisodeResult, ScenarioInfo | None]:
    """Load the backend and the method, run the episode, close what was opened; what the scenario looked like."""
    backend = None
    recorder: Recorder | None = None
    try:
        backend = load_backend(backend_name, cfg)
        navigator = Navigator.from_config(cfg, float(backend.period_s), backend)
        model = navigator.model
        if record is not None:
            recorder = make_recorder(Path(record), cfg)
        frame_cb = on_step
        if frames:
            frame_cb = _frames_writer(stage / "frames", on_step)
        result = run_episode(
            backend, navigator, model, cfg.episode, scenario=scenario, seed=cfg.run.seed, goal=goal,
            time_limit_s=time_limit_s or cfg.episode.time_limit_s, on_step=frame_cb, recorder=recorder,
            time_limit_asked=time_limit_s is not None,
        )
    except BaseException:
        if recorder is not None:
            recorder.abort()
        if backend is not None:
            backend.close()
        raise
    try:
        if recorder is not None:
            recorder.close()
    finally:
        backend.close()
    return result, backend.scenario_info() or scenario_info(backend_name, scenario)


def _frames_writer(folder: Path, inner: Callable[[Observation, Decision], None] | None):
    """An on_step hook that also writes the cost-map panel of every mapped frame."""
    from amco_cli.evaluation.figures import CostmapPanels

    panels = CostmapPanels()  # one figure reused for every frame (closed with the process)

    folder.mkdir(parents=True, exist_ok=True)

    def hook(obs: Observation, decision: Decision) -> None:
        if decision.new_frame and decision.maps is not None and decision.labels is not None:
            name = f"frame_{obs.t:08.3f}.png"
            panels.render(obs.rgb, colorize(decision.labels), decision.maps, folder / name, f"t = {obs.t:.2f} s")
        if inner is not None:
            inner(obs, decision)

    return hook

