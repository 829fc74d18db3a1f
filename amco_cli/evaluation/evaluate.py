"""`amco eval scenarios` as a library: the paper's comparison (Table II, Fig. 6) in simulation, at scale.

An eval is a plan of episodes — methods × scenarios × trials, trial i on seed i for every method —
run by an executor and appended, one JSON line per finished episode, to ``episodes.jsonl``:

- ``process`` (default): N worker processes (spawned, so each imports torch fresh with one thread),
  each holding one simulator backend that it resets for every episode. A worker that dies takes
  only its own episode with it: that episode is recorded with the error, a new worker replaces it.
- ``ray``: the same runner inside Ray actors (one CPU each) on a local Ray instance or a cluster
  (``address``); every node needs AMCO installed.
- ``inline``: in this process, one episode after the other (debugging and tests).

Nothing finished is ever lost: every record is flushed and fsynced as it arrives, ``resume`` skips
the (method, scenario, seed) triples already recorded without an error (and refuses to go on when the
configuration, a method's preset or a scenario resolves differently from when the eval started), and ``results.csv``,
``report.md`` and ``figures/`` are regenerated from ``episodes.jsonl`` at the end (amco_cli.evaluation.report).

A plan of generated courses (``plan.random``, ``--random N --seed S``) has its courses drawn and checked before
anything is created, then written into the new directory's ``scenarios/`` before ``eval.yaml``
(amco_cli.evaluation.random_eval); a resume reads them back and draws nothing.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

from amco_cli.core.config import Config, load_config
from amco_cli.core.errors import UsageError
from amco_cli.core.files import _slug, lock_run_dir, make_run_dir, unlock_run_dir, write_text
from amco_cli.evaluation.episode_log import (
    EPISODES,
    EpisodeLog,
    done_keys,
    latest_records,
    read_episodes,
    record_key,
    software,
)
from amco_cli.evaluation.executors import Tick, _run_inline, _run_process, _run_ray, check_executor
from amco_cli.evaluation.plan import (
    EVAL_BACKEND,
    PLAN,
    SWEEP,
    EpisodeSpec,
    EvalPlan,
    _read_plan,
    _write_plan,
    check_plan,
    check_resume,
    make_plan,
    plan_inputs,
    random_resumed,
    resume_plan,
)
from amco_cli.evaluation.random_eval import draw_courses, write_courses
from amco_cli.runtime.result_record import FREEZE_KEY, TIMEOUT_KEY, dumps, take_freeze

#: The folder of an eval directory that holds each freeze's explanation (the planner's view when it froze), one JSON
#: file per episode, named by its method, scenario and seed; the episode's record names its file ("explanation").
FREEZES = "freezes"
#: The folder that holds each time-out's explanation (the planner's view when the time ran out, and its last
#: seconds' progress) in the same way, named under "explanation" of its record too.
TIMEOUTS = "timeouts"

__all__ = [
    "EPISODES",
    "EVAL_BACKEND",
    "PLAN",
    "EpisodeSpec",
    "EvalInterrupted",
    "EvalPlan",
    "EvalRun",
    "check_plan",
    "latest_records",
    "make_plan",
    "read_episodes",
    "record_key",
    "resume_plan",
    "run_eval",
    "run_eval_in",
    "start_eval_dir",
]


#: What a progress callback receives: episodes done (this run and earlier), the total, the last record.
Progress = Callable[[int, int, "dict[str, Any] | None"], None]


@dataclass
class EvalRun:
    """Where an eval went and what this call did."""

    out: Path
    plan: EvalPlan
    ran: int  # episodes run by this call
    skipped: int  # already in episodes.jsonl
    errors: int  # of the episodes run by this call
    wall_s: float
    interrupted: bool = False
    rows: list[Any] = field(default_factory=list)  # report.Row per scenario × method, of the whole eval


#: What writes an eval's outputs from its episodes.jsonl at the end of a run: (out, plan, runs, figures) → rows.
Reports = Callable[[Path, EvalPlan, list[dict[str, Any]], bool], list[Any]]


def _open_resumed(plan: EvalPlan, out_dir: Path, held: list[Path]) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """Lock an eval directory to resume it and check its inputs: (inputs to store, its earlier runs)."""
    _, stored = _read_plan(out_dir)
    if (out_dir / SWEEP).is_file():  # its outputs are a sweep's: `amco eval sweep --resume` regenerates them
        raise UsageError(f"--resume {out_dir}: a sweep directory ({SWEEP}); continue it with amco eval sweep --resume")
    lock_run_dir(out_dir)  # two resumes of one eval would run the same seeds
    held.append(out_dir)
    inputs = check_resume(out_dir, plan, stored)  # the config, presets and scenarios it started with, or none
    return inputs, list(stored.get("runs") or [])


def start_eval_dir(plan: EvalPlan, out_dir: Path, base: Config) -> dict[str, Any]:
    """Write config.yaml into a new eval directory; returns the inputs a resume must find unchanged."""
    inputs = plan_inputs(plan, base)
    write_text(out_dir / "config.yaml", base.to_yaml())
    return inputs


def _run_eval(
    plan: EvalPlan,
    *,
    out: str | Path | None = None,
    resume: str | Path | None = None,
    held: list[Path],
    **options: Any,
) -> EvalRun:
    """Run the plan's episodes not yet recorded, then (re)write results.csv, report.md and figures/."""
    check_executor(options.get("executor", "process"))  # before anything is created: a failed start leaves no dir
    if resume is not None:
        out_dir = Path(resume)
        if plan.random is not None and not plan.scenarios:  # a plan of make_plan(random=...): the eval's own courses
            plan.scenarios = random_resumed(out_dir, _read_plan(out_dir)[0], plan.random)
        inputs, runs = _open_resumed(plan, out_dir, held)
    else:
        base = load_config(plan.config_files, plan.overrides)
        docs = draw_courses(plan.random) if plan.random is not None else None  # checked before anything is created
        if docs is None:
            inputs = plan_inputs(plan, base)  # what a resume must find unchanged (before anything is created)
        name = base.run.name or (f"random-{plan.random['seed']}" if plan.random is not None else "scenarios")
        out_dir = make_run_dir(base.run.root, "eval", name, out)  # locked for this run
        held.append(out_dir)
        if plan.random is not None and docs is not None:  # written before eval.yaml: a resume finds them all
            plan.scenarios = write_courses(out_dir, plan.random, docs)
            inputs = plan_inputs(plan, base)
        write_text(out_dir / "config.yaml", base.to_yaml())
        runs = []
    return run_eval_in(plan, out_dir, inputs, runs, **options)


class _Sink:
    """Where the executor's records go: episodes.jsonl (flushed as each arrives), the counts and the progress."""

    def __init__(self, log: EpisodeLog, progress: Progress | None, skipped: int, total: int) -> None:
        self.log, self.progress, self.skipped, self.total = log, progress, skipped, total
        self.ran = 0

    def __call__(self, rec: dict[str, Any]) -> None:
        if rec.get("failure") == "interrupted":  # a stopped episode is not a result; resume runs it again
            return
        stem = f"{_slug(rec['method'])}__{_slug(Path(str(rec['scenario'])).stem)}__seed{rec['seed']}.json"
        for folder, key in ((FREEZES, FREEZE_KEY), (TIMEOUTS, TIMEOUT_KEY)):
            view = take_freeze(rec, f"{folder}/{stem}", key)
            if view is not None:  # the planner's view when it froze or timed out, beside the records (written first)
                write_text(self.log.path.parent / folder / stem, dumps(view) + "\n")
        self.log.append(rec)
        self.ran += 1
        if self.progress is not None:
            self.progress(self.skipped + self.ran, self.total, rec)


def _run_info(executor: str, workers: int | None, address: str | None, to_run: int, skipped: int) -> dict[str, Any]:
    """eval.yaml's entry of this run, before it runs (the rest is added when it ends)."""
    n_workers = workers if workers is not None else (os.cpu_count() or 1)
    return {
        "started": datetime.now().isoformat(timespec="seconds"), "executor": executor,
        "workers": 1 if executor == "inline" else ((workers or "all CPUs") if executor == "ray" else n_workers),
        "address": address, "to_run": to_run, "skipped": skipped, "software": software(),
    }


def _dispatch(plan: EvalPlan, todo: list[EpisodeSpec], sink: _Sink, executor: str, workers: int | None,
              address: str | None, start_method: str, running: Tick | None = None) -> int:
    """Run the episodes on the executor; returns how many workers it ran at once. ``running`` hears each running
    episode's simulated time (inline and process executors; Ray's actors report only their records)."""
    if executor == "inline":
        return _run_inline(plan, todo, sink, running)
    if executor == "process":
        n_workers = workers if workers is not None else (os.cpu_count() or 1)
        return _run_process(plan, todo, n_workers, sink, start_method, tick=running)
    return _run_ray(plan, todo, workers, sink, address)


def run_eval_in(
    plan: EvalPlan,
    out_dir: Path,
    inputs: dict[str, Any] | None,
    runs: list[dict[str, Any]],
    *,
    executor: str = "process",
    workers: int | None = None,
    address: str | None = None,
    progress: Progress | None = None,
    figures: bool = True,
    start_method: str = "spawn",
    reports: Reports | None = None,
    running: Tick | None = None,
) -> EvalRun:
    """Run the plan's episodes not yet recorded in ``out_dir`` (already made, or checked for a resume, and locked by
    the caller), then write the outputs from episodes.jsonl (``reports``, by default results.csv, report.md and
    figures/). ``inputs``: what eval.yaml records for a resume to check; ``runs``: its earlier runs; ``running``: told
    each running episode's simulated seconds about once a second (a live line, as ``amco navigate`` shows)."""
    from amco_cli.evaluation import report

    check_executor(executor)
    if plan.random is not None and not plan.scenarios:
        raise UsageError(f"{out_dir}: an eval of generated courses whose courses are not written (run_eval does)")
    records = read_episodes(out_dir / EPISODES)
    done = done_keys(records)
    todo = [s for s in plan.episodes() if s.key not in done]
    total = len(plan.episodes())
    skipped = total - len(todo)
    run_info = _run_info(executor, workers, address, len(todo), skipped)
    _write_plan(out_dir, plan, [*runs, run_info], inputs)
    sink = _Sink(EpisodeLog(out_dir / EPISODES), progress, skipped, total)
    if progress is not None:
        progress(skipped, total, None)
    t0 = time.monotonic()
    interrupted, cause = False, None
    try:
        if todo:
            run_info["workers"] = _dispatch(plan, todo, sink, executor, workers, address, start_method, running)
    except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM/SIGHUP (core.errors.Terminated): workers are ended
        interrupted, cause = True, exc
    finally:
        sink.log.close()
        wall = time.monotonic() - t0
        new = read_episodes(out_dir / EPISODES)[len(records):]  # what landed, even if Ctrl-C hit the sink
        counts = {"ran": len(new), "errors": sum(r.get("error") is not None for r in new)}
        run_info.update(finished=datetime.now().isoformat(timespec="seconds"), wall_s=round(wall, 2),
                        ran=counts["ran"], errors=counts["errors"], interrupted=interrupted)
        _write_plan(out_dir, plan, [*runs, run_info], inputs)
    rows = (reports or report.write_all)(out_dir, plan, [*runs, run_info], figures)
    run = EvalRun(out_dir, plan, counts["ran"], skipped, counts["errors"], wall, interrupted, rows)
    if interrupted:
        raise EvalInterrupted(run, cause)
    return run


def run_eval(plan: EvalPlan, **options: Any) -> EvalRun:
    """Run the plan's episodes not yet recorded, then (re)write results.csv, report.md and figures/.

    Options: ``out`` or ``resume`` (the directory), ``executor`` (process | ray | inline), ``workers``,
    ``address`` (Ray), ``progress`` (a callback), ``running`` (told each running episode's simulated time),
    ``figures``, ``start_method``. The directory is locked
    while the eval writes it, so two evals (or two resumes) never interleave.
    """
    held: list[Path] = []
    try:
        return _run_eval(plan, held=held, **options)
    finally:
        for d in held:
            unlock_run_dir(d)


class EvalInterrupted(KeyboardInterrupt):
    """Ctrl-C during an eval: what finished is in episodes.jsonl and the report; ``run`` says where."""

    def __init__(self, run: EvalRun, cause: BaseException | None = None) -> None:
        super().__init__("interrupted")
        self.run = run
        self.cause = cause  # the KeyboardInterrupt or Terminated that stopped it (the exit code follows it)

