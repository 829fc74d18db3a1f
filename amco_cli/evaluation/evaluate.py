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
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

from amco_cli.core.config import load_config
from amco_cli.core.files import lock_run_dir, make_run_dir, unlock_run_dir, write_text
from amco_cli.evaluation.executors import _run_inline, _run_process, _run_ray, check_executor
from amco_cli.evaluation.plan import (
    EVAL_BACKEND,
    PLAN,
    EpisodeSpec,
    EvalPlan,
    _read_plan,
    _write_plan,
    check_plan,
    check_resume,
    make_plan,
    plan_inputs,
    resume_plan,
)
from amco_cli.evaluation.records import (
    EPISODES,
    EpisodeLog,
    done_keys,
    latest_records,
    read_episodes,
    record_key,
    software,
)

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


def _run_eval(
    plan: EvalPlan,
    *,
    out: str | Path | None = None,
    resume: str | Path | None = None,
    executor: str = "process",
    workers: int | None = None,
    address: str | None = None,
    progress: Progress | None = None,
    figures: bool = True,
    start_method: str = "spawn",
    held: list[Path],
) -> EvalRun:
    """Run the plan's episodes not yet recorded, then (re)write results.csv, report.md and figures/."""
    from amco_cli.evaluation import report

    check_executor(executor)  # before anything is created: a failed start leaves no directory behind
    if resume is not None:
        out_dir = Path(resume)
        _, stored = _read_plan(out_dir)
        lock_run_dir(out_dir)  # two resumes of one eval would run the same seeds
        held.append(out_dir)
        inputs = check_resume(out_dir, plan, stored)  # the config, presets and scenarios it started with, or none
        runs = list(stored.get("runs") or [])
    else:
        base = load_config(plan.config_files, plan.overrides)
        inputs = plan_inputs(plan, base)  # what a resume must find unchanged (before anything is created)
        out_dir = make_run_dir(base.run.root, "eval", base.run.name or "scenarios", out)  # locked for this run
        held.append(out_dir)
        write_text(out_dir / "config.yaml", base.to_yaml())
        runs = []
    records = read_episodes(out_dir / EPISODES)
    done = done_keys(records)
    todo = [s for s in plan.episodes() if s.key not in done]
    total = len(plan.episodes())
    skipped = total - len(todo)
    n_workers = workers if workers is not None else (os.cpu_count() or 1)
    run_info: dict[str, Any] = {
        "started": datetime.now().isoformat(timespec="seconds"), "executor": executor,
        "workers": 1 if executor == "inline" else ((workers or "all CPUs") if executor == "ray" else n_workers),
        "address": address, "to_run": len(todo), "skipped": skipped, "software": software(),
    }
    _write_plan(out_dir, plan, [*runs, run_info], inputs)
    counts = {"ran": 0, "errors": 0}

    log = EpisodeLog(out_dir / EPISODES)

    def sink(rec: dict[str, Any]) -> None:
        if rec.get("failure") == "interrupted":  # a stopped episode is not a result; resume runs it again
            return
        log.append(rec)
        counts["ran"] += 1
        counts["errors"] += rec.get("error") is not None
        if progress is not None:
            progress(skipped + counts["ran"], total, rec)

    if progress is not None:
        progress(skipped, total, None)
    t0 = time.monotonic()
    interrupted, cause = False, None
    try:
        if todo:
            if executor == "inline":
                used = _run_inline(plan, todo, sink)
            elif executor == "process":
                used = _run_process(plan, todo, n_workers, sink, start_method)
            else:
                used = _run_ray(plan, todo, workers, sink, address)
            run_info["workers"] = used
    except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM/SIGHUP (core.errors.Terminated): workers are ended
        interrupted, cause = True, exc
    finally:
        log.close()
        wall = time.monotonic() - t0
        new = read_episodes(out_dir / EPISODES)[len(records):]  # what landed, even if Ctrl-C hit the sink
        counts = {"ran": len(new), "errors": sum(r.get("error") is not None for r in new)}
        run_info.update(finished=datetime.now().isoformat(timespec="seconds"), wall_s=round(wall, 2),
                        ran=counts["ran"], errors=counts["errors"], interrupted=interrupted)
        _write_plan(out_dir, plan, [*runs, run_info], inputs)
    rows = report.write_all(out_dir, plan, [*runs, run_info], figures=figures)
    run = EvalRun(out_dir, plan, counts["ran"], skipped, counts["errors"], wall, interrupted, rows)
    if interrupted:
        raise EvalInterrupted(run, cause)
    return run


def run_eval(plan: EvalPlan, **options: Any) -> EvalRun:
    """Run the plan's episodes not yet recorded, then (re)write results.csv, report.md and figures/.

    Options: ``out`` or ``resume`` (the directory), ``executor`` (process | ray | inline), ``workers``,
    ``address`` (Ray), ``progress`` (a callback), ``figures``, ``start_method``. The directory is locked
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

