"""Who runs an eval's episodes: ``inline`` (this process), ``process`` (a pool of spawned workers) or ``ray``.

A worker holds one simulator backend, resets it for every episode and dies alone: an episode whose worker
dies is recorded with the error and a fresh worker takes the next one.
"""

from __future__ import annotations

import contextlib
import os
import signal
import time
import traceback
from collections import deque
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

from amco_cli.core.config import load_config, method_config_path
from amco_cli.core.errors import UsageError
from amco_cli.core.plugins import import_problem, load_backend
from amco_cli.evaluation.episode_log import _worker_name, episode_record, error_record
from amco_cli.evaluation.plan import EVAL_BACKEND, EpisodeSpec, EvalPlan

#: Environment of every worker: one thread per math library, so N workers share N cores fairly, and a
#: fixed string-hash seed, so that nothing keyed on Python's per-process string hash can make the same
#: seed give two different episodes (the simulator seeds its textures with a stable CRC since).
WORKER_ENV = {"OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "PYTHONHASHSEED": "0"}


THREAD_ENV = {k: v for k, v in WORKER_ENV.items() if k != "PYTHONHASHSEED"}


EXECUTORS = ("process", "ray", "inline")

#: What a running episode reports while it runs: its spec and the simulated seconds since its start.
Tick = Callable[[EpisodeSpec, float], None]
#: How often (wall seconds) a running episode reports its simulated time.
TICK_S = 1.0


def _ticker(spec: EpisodeSpec, tick: Tick | None) -> Callable[[Any, Any], None] | None:
    """An episode's on_step that reports its simulated time to ``tick`` at most every TICK_S of wall time."""
    if tick is None:
        return None
    t0: list[float] = []
    last = [time.monotonic()]

    def on_step(obs: Any, decision: Any) -> None:
        if not t0:
            t0.append(float(obs.t))
        now = time.monotonic()
        if now - last[0] >= TICK_S:
            last[0] = now
            tick(spec, float(obs.t) - t0[0])

    return on_step


def check_executor(executor: str) -> None:
    """UsageError before anything is created when an executor is unknown or its package is missing."""
    if executor not in EXECUTORS:
        raise UsageError(f"--executor {executor!r}: expected one of {', '.join(EXECUTORS)}")
    if executor == "ray" and (why := import_problem("ray")) is not None:
        raise UsageError(f"--executor ray needs Ray ({why}): pip install 'amco[ray]'")


def limit_threads() -> None:
    """One thread for torch and the BLAS libraries in this process (a worker among N)."""
    os.environ.update(THREAD_ENV)
    import torch

    torch.set_num_threads(1)
    with contextlib.suppress(RuntimeError):  # only settable before the first parallel op
        torch.set_num_interop_threads(1)


class EpisodeRunner:
    """Runs episodes of one plan in this process, on one simulator backend reused (reset) for each."""

    def __init__(self, plan: EvalPlan) -> None:
        self.plan = plan
        self.backend: Any = None

    def _sim(self) -> Any:
        if self.backend is None:
            cfg = load_config(self.plan.config_files, self.plan.overrides)
            cfg.backend.name = EVAL_BACKEND
            self.backend = load_backend(EVAL_BACKEND, cfg)
        return self.backend

    def drop_backend(self) -> None:
        """After an error the simulator may be in any state: the next episode gets a fresh one."""
        if self.backend is not None:
            with contextlib.suppress(Exception):
                self.backend.close()
        self.backend = None

    def run(self, spec: EpisodeSpec, tick: Tick | None = None) -> dict[str, Any]:
        """One episode → its record; an exception becomes an error record (KeyboardInterrupt propagates).
        ``tick``: told the episode's simulated time while it runs (about once a second)."""
        from amco_cli.planning.navigator import Navigator
        from amco_cli.runtime.episode import run_episode

        t0 = time.monotonic()
        try:
            cfg = load_config([method_config_path(spec.method), *self.plan.config_files],
                              [*self.plan.overrides, f"run.seed={spec.seed}"])
            sim = self._sim()
            nav = Navigator.from_config(cfg, float(sim.period_s), sim)
            result = run_episode(sim, nav, nav.model, cfg.episode, scenario=spec.scenario, seed=spec.seed,
                                 time_limit_s=cfg.episode.time_limit_s, on_step=_ticker(spec, tick))
        except Exception as exc:
            self.drop_backend()
            tb = "".join(traceback.format_exception(exc))[-4000:]
            return error_record(spec, f"{type(exc).__name__}: {exc}", time.monotonic() - t0, tb, _worker_name())
        if result.failure == "interrupted":
            raise KeyboardInterrupt
        if result.exception is not None:
            self.drop_backend()
        return episode_record(spec, result, self.plan.track_every, cfg.episode.time_limit_s)

    def close(self) -> None:
        self.drop_backend()


Sink = Callable[[dict[str, Any]], None]


def _guarded(runner: EpisodeRunner, spec: EpisodeSpec, tick: Tick | None = None) -> dict[str, Any]:
    """runner.run, and whatever escapes it still becomes the episode's error record."""
    t0 = time.monotonic()
    try:
        return runner.run(spec, tick) if tick is not None else runner.run(spec)
    except Exception as exc:
        runner.drop_backend()
        tb = "".join(traceback.format_exception(exc))[-4000:]
        return error_record(spec, f"{type(exc).__name__}: {exc}", time.monotonic() - t0, tb, _worker_name())


def _run_inline(plan: EvalPlan, specs: list[EpisodeSpec], sink: Sink, tick: Tick | None = None) -> int:
    runner = EpisodeRunner(plan)
    try:
        for spec in specs:
            sink(_guarded(runner, spec, tick))
    finally:
        runner.close()
    return 1


def _process_worker(conn: Any, plan_data: dict[str, Any], ticks: bool = False) -> None:
    """A worker process: episodes in, records out, until told to stop (None) or the pipe closes. With ``ticks``
    it also sends ``("tick", simulated seconds)`` about once a second while an episode runs."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle; it ends the workers
    limit_threads()
    runner = EpisodeRunner(EvalPlan.from_dict(plan_data))
    try:
        while True:
            try:
                msg = conn.recv()
            except (EOFError, OSError):
                break
            if msg is None:
                break
            spec = EpisodeSpec(*msg)
            try:
                rec = _guarded(runner, spec, (lambda _s, t: conn.send(("tick", t))) if ticks else None)
            except KeyboardInterrupt:
                break
            conn.send(rec)
    finally:
        runner.close()
        conn.close()


@contextlib.contextmanager
def _environ(values: dict[str, str]) -> Iterator[None]:
    """Set environment variables for the processes started inside the block (restored after)."""
    saved = {k: os.environ.get(k) for k in values}
    os.environ.update(values)
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _exit_reason(code: int | None) -> str:
    if code is not None and code < 0:
        try:
            return f"killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exit code {code}"


@dataclass
class _Worker:
    proc: Any
    conn: Any
    spec: EpisodeSpec | None = None


class _ProcessPool:
    """Worker processes fed one episode at a time, so the parent always knows who runs what; a worker that dies
    costs its own episode (recorded with the error) and a fresh one takes its place, up to ``limit`` times."""

    def __init__(self, plan: EvalPlan, specs: list[EpisodeSpec], sink: Sink, start_method: str,
                 max_respawns: int | None, tick: Tick | None = None) -> None:
        import multiprocessing as mp

        self.ctx = mp.get_context(start_method)
        self.queue = deque(specs)
        self.pool: list[_Worker] = []
        self.sink = sink
        self.tick = tick
        self.respawns = 0
        self.limit = max_respawns if max_respawns is not None else max(10, 2 * len(specs))
        self.plan_data = plan.to_dict()

    def spawn(self) -> None:
        """Start a worker, add it to the pool and give it the next episode."""
        parent, child = self.ctx.Pipe()
        with _environ(WORKER_ENV):
            proc = self.ctx.Process(target=_process_worker, args=(child, self.plan_data, self.tick is not None),
                                    daemon=True, name="amco-eval-worker")
            proc.start()
        child.close()
        w = _Worker(proc, parent)
        self.pool.append(w)
        self.feed(w)

    def feed(self, w: _Worker) -> None:
        """The next episode to a worker, or None (stop) when there is none."""
        w.spec = self.queue.popleft() if self.queue else None
        try:
            w.conn.send(None if w.spec is None else (w.spec.method, w.spec.scenario, w.spec.seed))
        except (BrokenPipeError, OSError):
            pass  # it died idle; its sentinel says so on the next wait

    def died(self, w: _Worker) -> None:
        """A worker's process ended: its episode is recorded with the reason and a fresh worker goes on."""
        w.proc.join(timeout=5)
        spec, w.spec = w.spec, None
        self.pool.remove(w)
        w.conn.close()
        if spec is not None:
            self.sink(error_record(spec, f"worker died ({_exit_reason(w.proc.exitcode)}) during this episode"))
        if self.queue and self.respawns < self.limit:
            self.respawns += 1
            self.spawn()
        elif self.queue and not any(x.spec is not None for x in self.pool):
            while self.queue:  # workers keep dying: record what is left rather than loop forever
                self.sink(error_record(self.queue.popleft(), "not run: the worker processes kept dying"))

    def step(self) -> bool:
        """Wait for any busy worker to answer or die and handle it; False once no worker is busy."""
        from multiprocessing.connection import wait

        busy = [w for w in self.pool if w.spec is not None]
        if not busy:
            return False
        ready = set(wait([w.conn for w in busy] + [w.proc.sentinel for w in busy]))
        for w in busy:
            if w.conn not in ready and w.proc.sentinel not in ready:
                continue
            rec = None
            try:
                if w.conn.poll():
                    rec = w.conn.recv()
            except (EOFError, OSError):
                rec = None
            if isinstance(rec, tuple) and rec and rec[0] == "tick":  # the running episode's simulated time
                if self.tick is not None and w.spec is not None:
                    self.tick(w.spec, float(rec[1]))
            elif rec is not None:
                self.sink(rec)
                self.feed(w)
            elif not w.proc.is_alive():
                self.died(w)
        return True

    def close(self) -> None:
        """Tell every worker to stop, give them 10 s in all, then kill what is left."""
        for w in self.pool:
            with contextlib.suppress(Exception):
                w.conn.send(None)
        deadline = time.monotonic() + 10
        for w in self.pool:
            w.proc.join(timeout=max(0.1, deadline - time.monotonic()))
            if w.proc.is_alive():
                w.proc.kill()
                w.proc.join(timeout=5)
            with contextlib.suppress(Exception):
                w.conn.close()

    def run(self, workers: int) -> int:
        """Every episode of the queue; returns the number of workers run at once."""
        n = min(max(1, workers), len(self.queue))
        try:
            for _ in range(n):
                self.spawn()
            while self.step():
                pass
        except BaseException:  # Ctrl-C or a failure here: the episodes in flight are abandoned, not waited for
            for w in self.pool:
                w.proc.terminate()
            raise
        finally:
            self.close()
        return n


def _run_process(plan: EvalPlan, specs: list[EpisodeSpec], workers: int, sink: Sink, start_method: str = "spawn",
                 max_respawns: int | None = None, tick: Tick | None = None) -> int:
    """A pool of worker processes fed one episode at a time, so the parent always knows who runs what; ``tick``
    hears each running episode's simulated time.

    Returns the number of workers it ran at once.
    """
    return _ProcessPool(plan, specs, sink, start_method, max_respawns, tick).run(workers)


class _RayEpisodeActor:
    """A Ray actor holding one EpisodeRunner (and so one simulator backend) for its whole life."""

    def __init__(self, plan_data: dict[str, Any]) -> None:
        limit_threads()
        self.runner = EpisodeRunner(EvalPlan.from_dict(plan_data))

    def run(self, method: str, scenario: str, seed: int) -> dict[str, Any]:
        return _guarded(self.runner, EpisodeSpec(method, scenario, seed))

    def close(self) -> None:
        self.runner.close()


#: ray.init arguments of a local instance (no dashboard, a small object store: records are small).
RAY_LOCAL = {"include_dashboard": False, "object_store_memory": 80 * 1024 * 1024, "log_to_driver": False}


def _run_ray(plan: EvalPlan, specs: list[EpisodeSpec], workers: int | None, sink: Sink,
             address: str | None = None) -> int:
    """Episodes on Ray actors (one CPU each), each reusing its backend; local Ray or a cluster by address.

    Returns the number of actors (by default one per CPU of the cluster).
    """
    check_executor("ray")
    import ray
    from ray.exceptions import RayActorError, RayError

    started = False
    if not ray.is_initialized():
        env = {"env_vars": dict(WORKER_ENV)}
        if address:
            ray.init(address=address, log_to_driver=False, runtime_env=env)
        else:
            ray.init(num_cpus=max(1, workers or os.cpu_count() or 1), runtime_env=env, **RAY_LOCAL)
        started = True
    actor_cls = ray.remote(num_cpus=1, max_restarts=0)(_RayEpisodeActor)
    cpus = int(ray.cluster_resources().get("CPU", 1))
    n = min(max(1, workers or cpus), len(specs))
    plan_data = plan.to_dict()
    queue = deque(specs)
    actors: list[Any] = []
    pending: dict[Any, tuple[Any, EpisodeSpec]] = {}
    respawns, limit = 0, max(10, 2 * len(specs))

    def submit(actor: Any) -> None:
        if queue:
            spec = queue.popleft()
            pending[actor.run.remote(spec.method, spec.scenario, spec.seed)] = (actor, spec)

    try:
        for _ in range(n):
            a = actor_cls.remote(plan_data)
            actors.append(a)
            submit(a)
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                actor, spec = pending.pop(ref)
                try:
                    rec = ray.get(ref)
                except RayActorError as exc:  # the actor's process died: this episode goes, a new actor comes
                    sink(error_record(spec, f"worker died (Ray actor: {type(exc).__name__}) during this episode"))
                    actors.remove(actor)
                    with contextlib.suppress(Exception):
                        ray.kill(actor)
                    if respawns >= limit:
                        continue
                    respawns += 1
                    actor = actor_cls.remote(plan_data)
                    actors.append(actor)
                except RayError as exc:  # raised inside run(): recorded, the actor goes on
                    sink(error_record(spec, f"{type(exc).__name__}: {str(exc).splitlines()[0]}"))
                else:
                    sink(rec)
                submit(actor)
        while queue:
            sink(error_record(queue.popleft(), "not run: the Ray actors kept dying"))
        with contextlib.suppress(Exception):  # all idle now: let them close their simulators
            ray.get([a.close.remote() for a in actors], timeout=10)
    finally:  # on Ctrl-C too: the episodes in flight are abandoned, not waited for
        for a in actors:
            with contextlib.suppress(Exception):
                ray.kill(a)
        if started:
            ray.shutdown()
    return n

