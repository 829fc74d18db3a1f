"""`amco eval sweep` as a library: one scenario with one parameter (or several paths set together) swept over a
list of values, every method on every value with the same seeds (trial i on seed i), run as an eval.

The derived scenarios (amco_cli.evaluation.sweep_spec) are checked by the simulator's own parser before anything
is created; then the sweep's directory is made and locked, the scenarios are written into ``scenarios/`` with
sweep.yaml (the base scenario and a digest of it, the paths, the values and their scenario files), and the eval
runs them (evaluate.run_eval_in): episodes.jsonl appended as they finish, failures recorded and the sweep going
on, Ctrl-C / SIGTERM keeping what finished. ``resume`` refuses a sweep whose base scenario, paths, values, methods
or configuration changed since it started (one line naming what), then runs what is not yet recorded. The outputs
are regenerated from episodes.jsonl at the end (amco_cli.evaluation.sweep_report).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from amco_cli.core.config import load_config
from amco_cli.core.errors import UsageError
from amco_cli.core.files import (
    commit_stage,
    discard_stage,
    lock_run_dir,
    make_run_dir,
    new_stage,
    read_yaml,
    unlock_run_dir,
)
from amco_cli.evaluation.evaluate import EvalRun, Progress, run_eval_in, start_eval_dir
from amco_cli.evaluation.executors import Tick, check_executor
from amco_cli.evaluation.plan import (
    EvalPlan,
    _read_plan,
    _split,
    _write_plan,
    check_plan,
    check_resume,
    make_plan,
    resume_plan,
)
from amco_cli.evaluation.sweep_report import SweepRow, sweep_rows, write_sweep_outputs
from amco_cli.evaluation.sweep_spec import (
    Sweep,
    content_digest,
    make_sweep,
    parse_values,
    read_sweep,
    same_value,
    scenario_file,
    validate,
    value_text,
    write_scenarios,
)

__all__ = ["Sweep", "SweepRow", "SweepRun", "run_sweep"]


@dataclass
class SweepRun:
    """Where a sweep went, what this call did (``eval``), and its rows per value × method."""

    eval: EvalRun
    sweep: Sweep
    rows: list[SweepRow]

    @property
    def out(self) -> Path:
        return self.eval.out


# ---- what a resume refuses ----------------------------------------------------------------------------------


def _check_unchanged(out: Path, sweep: Sweep, scenario: str | None, params: list[str] | None,
                     values: str | list[str] | None, methods: str | list[str] | None, stored: list[str]) -> None:
    """Refuse (one line naming what changed) to resume a sweep whose base scenario changed since it started, or with
    a scenario, paths, values or methods other than its own."""
    fix = "resume without it or start a new sweep"
    if scenario is not None and scenario_file(scenario) != sweep.file:
        raise UsageError(f"--resume {out}: --scenario {scenario} is not the sweep's ({sweep.scenario}); {fix}")
    given = _split(params)
    if given and list(dict.fromkeys(given)) != sweep.params:
        raise UsageError(f"--resume {out}: --param {', '.join(given)} is not the sweep's "
                         f"({', '.join(sweep.params)}); {fix}")
    if _split(values):
        now = parse_values(values)
        if len(now) != len(sweep.values) or not all(
                same_value(a, b) for a, b in zip(now, sweep.values, strict=True)):
            raise UsageError(f"--resume {out}: --values {', '.join(map(value_text, now))} are not the sweep's "
                             f"({', '.join(p.text for p in sweep.points)}); {fix}")
    if _split(methods) and _split(methods) != stored:
        raise UsageError(f"--resume {out}: --methods {', '.join(_split(methods) or [])} are not the sweep's "
                         f"({', '.join(stored)}); {fix}")
    if not sweep.file.is_file():
        raise UsageError(f"--resume {out}: the base scenario {sweep.file} is gone; restore it or start a new sweep")
    if content_digest(read_yaml(sweep.file)) != sweep.digest:
        raise UsageError(f"--resume {out}: the base scenario {sweep.file} changed since the sweep started; "
                         "restore it or start a new sweep")


def _resumed_plan(out: Path, sweep: Sweep, methods: str | list[str] | None, trials: int | None,
                  scenario: str | None, params: list[str] | None, values: str | list[str] | None) -> EvalPlan:
    """The sweep's stored plan (``trials`` may extend it), once nothing it depends on has changed."""
    plan = resume_plan(out, trials=trials)
    _check_unchanged(out, sweep, scenario, params, values, methods, plan.methods)
    here = [str((out / p.file).resolve()) for p in sweep.points]
    if plan.scenarios != here:
        raise UsageError(f"--resume {out}: the sweep was started in {Path(plan.scenarios[0]).parent.parent} (its "
                         "records name its scenario files by path); resume it there or start a new sweep")
    for p in sweep.points:
        if not (out / p.file).is_file():
            raise UsageError(f"--resume {out}: {p.file} is missing; restore it or start a new sweep")
    return plan


def _start(scenario: str, params: list[str], values: str | list[str], methods: str | list[str] | None,
           trials: int | None, overrides: list[str], config_files: list[str | Path], out: str | Path | None,
           held: list[Path]) -> tuple[EvalPlan, Path, dict[str, Any], Sweep]:
    """A new sweep: everything checked first (paths, values, methods, configuration, each derived scenario by the
    simulator's parser), then its directory made, locked and filled with the scenarios, sweep.yaml and config.yaml."""
    sweep, docs = make_sweep(scenario, params, values)
    plan = make_plan(methods, [str(sweep.file)], trials, overrides=overrides, config_files=config_files)
    check_plan(plan)  # the methods, the configuration and the base scenario as the simulator reads it
    validate(sweep, docs)
    base = load_config(plan.config_files, plan.overrides)
    out_dir = make_run_dir(base.run.root, "eval", base.run.name or f"sweep-{sweep.stem}", out)  # locked
    held.append(out_dir)
    # The set-up (a thousand scenario files, sweep.yaml, config.yaml, eval.yaml) is staged beside the directory and
    # committed as one: a SIGTERM part-way leaves no directory that --resume cannot read (issue 45: 565 scenario
    # files and no sweep.yaml), and the lock is held from the reservation to the end.
    stage = new_stage(out_dir)
    try:
        plan.scenarios = write_scenarios(stage, sweep, docs)  # digested where they are written …
        inputs = start_eval_dir(plan, stage, base)
        final = [str((out_dir / p.file).resolve()) for p in sweep.points]  # … recorded where they will be
        inputs["scenarios"] = dict(zip(final, inputs["scenarios"].values(), strict=True))
        plan.scenarios = final
        _write_plan(stage, plan, [], inputs)
        commit_stage(stage, out_dir, keep_lock=True)
    except BaseException:
        discard_stage(stage, out_dir)
        raise
    return plan, out_dir, inputs, sweep


def _resume(out_dir: Path, scenario: str | None, params: list[str] | None, values: str | list[str] | None,
            methods: str | list[str] | None, trials: int | None,
            held: list[Path]) -> tuple[EvalPlan, dict[str, Any], list[dict[str, Any]], Sweep]:
    """A sweep to go on with: refused (one line) when anything it was started with changed; then locked."""
    sweep = read_sweep(out_dir)
    plan = _resumed_plan(out_dir, sweep, methods, trials, scenario, params, values)
    check_plan(plan)
    _, stored = _read_plan(out_dir)
    lock_run_dir(out_dir)  # two resumes of one sweep would run the same seeds
    held.append(out_dir)
    inputs = check_resume(out_dir, plan, stored)  # the configuration, presets and derived scenarios it started with
    return plan, inputs, list(stored.get("runs") or []), sweep


def run_sweep(
    scenario: str | None = None,
    params: list[str] | None = None,
    values: str | list[str] | None = None,
    methods: str | list[str] | None = None,
    trials: int | None = None,
    *,
    overrides: list[str] | None = None,
    config_files: list[str | Path] | None = None,
    out: str | Path | None = None,
    resume: str | Path | None = None,
    executor: str = "process",
    workers: int | None = None,
    address: str | None = None,
    progress: Progress | None = None,
    figures: bool = True,
    start_method: str = "spawn",
    running: Tick | None = None,
) -> SweepRun:
    """Sweep ``params`` (dotted paths into the scenario's YAML, each set to the same value) of ``scenario`` (a name
    of configs/scenarios/ or a YAML path) over ``values`` (``"a,b,c"`` or a list, YAML scalars) for every method ×
    trial, in a new directory (``out``, default runs/eval/<timestamp>_sweep-<stem>) or continuing ``resume``
    (where ``trials`` may extend it, and ``scenario``, ``params``, ``values`` and ``methods``, if given, must be the
    sweep's own). Raises UsageError / DataError (one line) before anything is created, EvalInterrupted on Ctrl-C or
    SIGTERM once what finished is written. Options as evaluate.run_eval.
    """
    check_executor(executor)
    if resume is not None and out is not None:
        raise UsageError("--resume DIR continues a sweep in DIR; --out starts a new one: give one of them")
    held: list[Path] = []
    try:
        if resume is None:
            if scenario is None or not _split(params) or not _split(values):
                raise UsageError("--scenario, --param and --values say what to sweep (or --resume DIR continues one)")
            plan, out_dir, inputs, sweep = _start(scenario, list(params or []), values or [], methods, trials,
                                                  list(overrides or []), list(config_files or []), out, held)
            runs: list[dict[str, Any]] = []
        else:
            if overrides or config_files:
                raise UsageError("--resume: the configuration of a sweep is fixed when it starts (no --set or "
                                 "--config); start a new sweep to change it")
            out_dir = Path(resume)
            plan, inputs, runs, sweep = _resume(out_dir, scenario, params, values, methods, trials, held)

        def reports(out: Path, plan: EvalPlan, runs: list[dict[str, Any]], figures: bool) -> list[Any]:
            return write_sweep_outputs(out, plan, runs, figures, sweep=sweep)

        run = run_eval_in(plan, out_dir, inputs, runs, executor=executor, workers=workers, address=address,
                          progress=progress, figures=figures, start_method=start_method, reports=reports,
                          running=running)
        return SweepRun(run, sweep, sweep_rows(run.rows, plan, sweep))
    finally:
        for d in held:
            unlock_run_dir(d)
