"""One episode, gymnasium-style: reset the backend, then observation → navigator → command → step
until the goal is reached, the time is up, the backend reports a failure, the planner freezes (runtime/freeze.py:
on a backend whose scenario names a stuck window), its data ends, or the user stops it. Whatever ends the episode,
the record is returned, so outputs are never lost; a freeze's record holds the planner's view at that moment
(``EpisodeResult.freeze``), a time-out's the same view with its last seconds' progress (``EpisodeResult.timeout_view``).

A watchdog guards real robots: when no new observation arrives (``obs.t`` does not advance) for
``episode.stale_observation_s`` of wall-clock time, the command becomes zero velocity.
"""

from __future__ import annotations

import bisect
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from amco_cli.core import interrupts
from amco_cli.core.backend import Backend, GroundTruth, Recorder, ScenarioInfo
from amco_cli.core.datatypes import FROZEN, GAITS, Command, Observation
from amco_cli.core.errors import EndOfLog, RobotError
from amco_cli.perception.features import observation_signals
from amco_cli.perception.proprio import EllipseModel
from amco_cli.planning.navigator import Decision, Navigator
from amco_cli.runtime.config import EpisodeConfig
from amco_cli.runtime.freeze import FreezeWatch
from amco_cli.runtime.ground import GroundLog
from amco_cli.runtime.metrics import Episode, episode_metrics

#: Default time limit where neither the config nor the scenario gives one.
DEFAULT_TIME_LIMIT_S = 120.0
#: The span a time-out's progress summary covers, back from its end (s).
PROGRESS_WINDOW_S = 10.0


@dataclass
class StepRecord:
    """One control step as trajectory.csv holds it."""

    t: float
    x: float
    y: float
    yaw: float
    v: float
    omega: float
    gait: str
    xi: float


@dataclass
class FrameRecord:
    """One camera frame the navigator mapped, as perception.csv holds it."""

    t: float
    frame_t: float
    xi: float
    gait: str
    s: float
    v: float
    omega: float
    terrain_ahead: str
    recorded_v: float
    recorded_omega: float


@dataclass
class EpisodeResult:
    """Everything an episode produced: the record, how it ended, and the metrics of §V-C."""

    goal: tuple[float, float]
    start: tuple[float, float]
    success: bool
    failure: str | None  # fallen, stuck, collided, sunk, frozen, timeout, robot_error, interrupted, error
    error: str | None  # the message of what raised, when something did
    steps: list[StepRecord]
    frames: list[FrameRecord]
    metrics: dict[str, object]
    wall_s: float
    stale_stops: int = 0
    ground: dict[str, dict[str, object]] | None = None  # per region, from a simulator's truth (runtime/ground.py)
    exception: BaseException | None = field(default=None, repr=False)
    #: CPU seconds of this process (all its threads) over the episode: beside wall_s it shows a shared or slow host
    cpu_s: float = math.nan
    #: a freeze's explanation: the planner's view when it was detected (Navigator.explain); None without a freeze
    freeze: dict[str, object] | None = None
    #: why the episode ended as asked, which is neither a success nor a failure (issue 43): ``time_limit`` (the
    #: caller's own limit, navigate's --time-limit) or ``log_end`` (a replayed log ran out); None otherwise
    stopped: str | None = None
    #: a time-out's explanation (failure ``timeout`` only, never the caller's ``time_limit``): the planner's view when
    #: the time ran out (Navigator.explain) with ``progress``, its last seconds (:func:`recent_progress`); else None
    timeout_view: dict[str, object] | None = None

    @property
    def outcome(self) -> str:
        """``reached`` (the goal), ``stopped`` (as asked: :attr:`stopped` says why) or ``failed`` (:attr:`failure`)."""
        return "reached" if self.success else "stopped" if self.stopped is not None else "failed"


def _nan(value: object) -> float:
    return math.nan if value is None else float(value)  # type: ignore[arg-type]


@dataclass
class _Loop:
    """The state of one episode's control loop, kept outside the loop so that whatever raises inside it, the
    record gathered so far, the last command and the last observation survive for the outputs."""

    obs: Observation
    t0: float
    start: tuple[float, float]
    hip_signals: list[str]
    ground: GroundLog | None
    command: Command = field(default_factory=Command.stop)
    first: bool = True
    last_t: float = 0.0
    last_new_wall: float = 0.0
    success: bool = False
    failure: str | None = None
    stopped: str | None = None  # the reason of an end the caller asked for (time_limit, log_end)
    stale_stops: int = 0
    watch: FreezeWatch | None = None  # the freeze rule, where the scenario names a stuck window
    freeze: dict[str, object] | None = None  # the planner's view when it froze
    timeout_view: dict[str, object] | None = None  # the planner's view, and its last seconds, when the time ran out
    ts: list[float] = field(default_factory=list)
    xy: list[tuple[float, float]] = field(default_factory=list)
    accel: list[np.ndarray] = field(default_factory=list)
    hips: list[np.ndarray] = field(default_factory=list)
    walked: list[str] = field(default_factory=list)  # the gait of the command the observation was walked with
    steps: list[StepRecord] = field(default_factory=list)
    frames: list[FrameRecord] = field(default_factory=list)


def _goal_and_limit(
    info: ScenarioInfo | None, goal: tuple[float, float] | None, time_limit_s: float | None
) -> tuple[tuple[float, float], float]:
    """The goal and the time limit of the episode: the caller's, else the backend's scenario's, else the default
    limit (RobotError when no goal is known, since the episode could never succeed)."""
    if goal is None:
        goal = info.goal if info is not None else None
        if goal is None:
            raise RobotError("no goal: the backend's scenario has none; pass --goal X,Y")
    goal = (float(goal[0]), float(goal[1]))
    limit = time_limit_s or (info.time_limit_s if info is not None else None) or DEFAULT_TIME_LIMIT_S
    return goal, limit


def _record_step(loop: _Loop, backend: Backend, decision: Decision, walking: Command) -> None:
    """Append one new observation and the navigator's decision on it to the record (trajectory, hips, IMU, the
    gait walked, the ground truth and the mapped frame), as the metrics and the output files read them."""
    obs, command, t0 = loop.obs, loop.command, loop.t0
    loop.ts.append(obs.t)
    loop.xy.append((obs.pose[0], obs.pose[1]))
    loop.hips.append(observation_signals(obs, loop.hip_signals))
    loop.walked.append((command if loop.first else walking).gait.value)
    if loop.ground is not None:
        loop.ground.add(backend.truth(), loop.walked[-1])  # type: ignore[attr-defined]
    if obs.imu_accel is not None:
        loop.accel.append(np.asarray(obs.imu_accel, dtype=float))
    loop.steps.append(StepRecord(obs.t - t0, *map(float, obs.pose), command.v, command.omega,
                                 command.gait.value, decision.xi))
    if decision.new_frame and decision.maps is not None:
        m = decision.maps
        loop.frames.append(FrameRecord(
            obs.t - t0, _nan(obs.rgb_t) - t0, decision.xi, command.gait.value, _nan(decision.s),
            command.v, command.omega, "" if m.terrain_ahead is None else m.terrain_ahead.name.lower(),
            _nan(obs.extra.get("recorded_v")), _nan(obs.extra.get("recorded_omega")),
        ))


def _drive(
    loop: _Loop,
    backend: Backend,
    navigator: Navigator,
    limits: EpisodeConfig,
    goal: tuple[float, float],
    limit: float,
    limit_asked: bool,
    on_step: Callable[[Observation, Decision], None] | None,
    recorder: Recorder | None,
) -> None:
    """Observe, decide and step until the goal is reached, the backend ends the episode or the time is up (the
    watchdog stopping the robot while observations stop arriving), leaving how it ended in ``loop``."""
    while True:
        if (stop := interrupts.pending()) is not None:  # a stop whose exception was swallowed on its way here
            raise stop
        now = time.monotonic()
        new = loop.first or loop.obs.t > loop.last_t
        frozen = False
        if new:
            loop.last_t, loop.last_new_wall = loop.obs.t, now
            walking = loop.command
            decision = navigator.act(loop.obs, goal)
            loop.command = decision.command
            _record_step(loop, backend, decision, walking)
            if on_step is not None:
                on_step(loop.obs, decision)
            if recorder is not None:
                recorder.write(loop.obs, loop.command)
            if decision.distance_to_goal < limits.goal_tolerance_m:
                loop.success = True
                break
            if loop.watch is not None:
                frozen = loop.watch.add(loop.obs.t, loop.command.v, decision.distance_to_goal,
                                        float(loop.obs.pose[2]), decision.feasible)
        elif now - loop.last_new_wall > limits.stale_observation_s:
            if loop.command.v != 0.0 or loop.command.omega != 0.0:
                loop.stale_stops += 1
            loop.command = Command.stop(loop.command.gait)
        loop.first = False
        if (why := backend.termination()) is not None:
            loop.failure = why
            break
        if frozen:
            loop.failure, loop.freeze = FROZEN, navigator.explain(loop.obs, goal, decision)
            loop.freeze["t"] = loop.obs.t - loop.t0  # the episode's time, as trajectory.csv counts it
            break
        if loop.obs.t - loop.t0 >= limit:
            if limit_asked:  # the caller's own limit: a stop as asked, not a failure of the robot
                loop.stopped = "time_limit"
            else:
                loop.failure = "timeout"
                loop.timeout_view = _timeout_view(loop, navigator, goal, decision)
            break
        loop.obs = backend.step(loop.command)  # type: ignore[attr-defined]


def recent_progress(steps: list[StepRecord], walked: list[str], goal: tuple[float, float],
                    window_s: float = PROGRESS_WINDOW_S) -> dict[str, object]:
    """The last ``window_s`` of the record in a few numbers (metres gained on the goal, path, net turn, mean commanded
    v and |ω|, each walked gait's share), so a reader of a time-out sees whether the robot crept, turned or stood."""
    if not steps:
        return {"window_s": 0.0}
    end = steps[-1].t
    i0 = max(bisect.bisect_right(steps, end - window_s, key=lambda s: s.t) - 1, 0)
    span = steps[i0:]
    xy = np.array([(s.x, s.y) for s in span], dtype=float)
    to_goal = np.hypot(goal[0] - xy[:, 0], goal[1] - xy[:, 1])
    turned = np.diff(np.array([s.yaw for s in span], dtype=float))
    turned = (turned + math.pi) % (2 * math.pi) - math.pi  # across ±π
    dt = np.diff(np.array([s.t for s in span], dtype=float))
    v = np.array([s.v for s in span], dtype=float)
    w = np.abs(np.array([s.omega for s in span], dtype=float))
    if dt.sum() > 0:  # each step's command holds until the next step
        v_mean, w_mean = float(v[:-1] @ dt / dt.sum()), float(w[:-1] @ dt / dt.sum())
    else:
        v_mean, w_mean = float(v[-1]), float(w[-1])
    # walked[k]: the gait step k's observation was walked with, i.e. over (t[k-1], t[k]]
    gaits = (walked[i0 + 1:] or walked[-1:]) if len(walked) == len(steps) else []
    return {
        "window_s": float(end - span[0].t), "from_t": float(span[0].t), "to_t": float(end),
        "gained_m": float(to_goal[0] - to_goal[-1]), "path_m": float(np.hypot(*np.diff(xy, axis=0).T).sum()),
        "net_turn_rad": float(turned.sum()), "v_mean": v_mean, "omega_abs_mean": w_mean,
        "gaits": {g: round(gaits.count(g) / len(gaits), 3) for g in dict.fromkeys(gaits)},
    }


def _timeout_view(loop: _Loop, navigator: Navigator, goal: tuple[float, float],
                  decision: Decision) -> dict[str, object]:
    """A time-out's explanation, built once when the time runs out: the planner's view (as a freeze's, at the
    episode's time) and the last :data:`PROGRESS_WINDOW_S` of progress, to tell why the goal was not reached."""
    view = navigator.explain(loop.obs, goal, decision)
    view["t"] = loop.obs.t - loop.t0
    view["progress"] = recent_progress(loop.steps, loop.walked, goal)
    return view


def _metrics(loop: _Loop, model: EllipseModel, goal: tuple[float, float]) -> tuple[Episode, dict[str, object]]:
    """The episode as the metrics of §V-C read it, and those metrics; an episode that observed nothing counts
    one sample of its start, so the record stays well-formed."""
    ts, xy, hips, walked = loop.ts, loop.xy, loop.hips, loop.walked
    if not ts:  # nothing observed: one sample of the start keeps the record well-formed
        ts, xy, hips, walked = [loop.t0], [loop.start], [observation_signals(loop.obs, loop.hip_signals)], []
    accel = loop.accel
    ep = Episode(
        t=np.asarray(ts),
        xy=np.asarray(xy, dtype=float),
        imu_accel=np.asarray(accel) if len(accel) == len(ts) and accel else None,
        hip=np.asarray(hips),
        start=loop.start,
        goal=goal,
        success=loop.success,
        failure=loop.failure,
        gait=np.asarray(walked) if len(walked) == len(ts) else None,
    )
    ref = model.hip_reference or {}
    ref_min = np.asarray(ref.get("min", [-np.inf] * len(loop.hip_signals)), dtype=float)
    ref_max = np.asarray(ref.get("max", [np.inf] * len(loop.hip_signals)), dtype=float)
    gait_ranges = {g.value: r for g in GAITS if (r := model.hip_range(g)) is not None}
    metrics = episode_metrics(ep, ref_min, ref_max, gait_ranges)
    metrics["final_distance_m"] = math.hypot(goal[0] - xy[-1][0], goal[1] - xy[-1][1])
    metrics["stale_stops"] = loop.stale_stops
    return ep, metrics


def run_episode(
    backend: Backend,
    navigator: Navigator,
    model: EllipseModel,
    limits: EpisodeConfig,
    *,
    scenario: object,
    seed: int,
    goal: tuple[float, float] | None = None,
    time_limit_s: float | None = None,
    on_step: Callable[[Observation, Decision], None] | None = None,
    recorder: Recorder | None = None,
    time_limit_asked: bool = False,
) -> EpisodeResult:
    """Run one episode. ``goal=None`` takes the goal of the backend's scenario (simulators).

    ``time_limit_asked``: ``time_limit_s`` is a stop the user asked for (navigate's --time-limit), so reaching it ends
    the episode ``stopped`` (reason ``time_limit``); otherwise (an eval's scenario limit) it is the failure
    ``timeout``. A replayed log's end is always a stop (reason ``log_end``)."""
    wall0, cpu0 = time.monotonic(), time.process_time()
    # a method without vision reads no images: the simulator need not render them (unless they are recorded)
    obs = backend.reset(scenario, seed, {"camera": bool(navigator.vision or recorder is not None)})
    info = backend.scenario_info()
    goal, limit = _goal_and_limit(info, goal, time_limit_s)
    hips_default = [f"joint_position.{leg}.hx" for leg in ("fl", "fr", "hl", "hr")]
    hip_signals = (model.hip_reference or {}).get("signals") or hips_default
    loop = _Loop(obs, obs.t, (float(obs.pose[0]), float(obs.pose[1])), hip_signals,
                 GroundLog(backend.period_s) if isinstance(backend, GroundTruth) else None)
    loop.last_t, loop.last_new_wall = obs.t, time.monotonic()
    if info is not None and info.stuck_s is not None:
        loop.watch = FreezeWatch(float(info.stuck_s))
    error, exc_out = None, None
    try:
        _drive(loop, backend, navigator, limits, goal, limit, time_limit_asked, on_step, recorder)
    except EndOfLog:
        loop.stopped = "log_end"
    except RobotError as exc:
        loop.failure, error, exc_out = "robot_error", str(exc), exc
    except KeyboardInterrupt as exc:
        interrupts.clear()
        loop.failure, error, exc_out = "interrupted", "interrupted by the user", exc
    except Exception as exc:  # recorded, then re-raised by the caller after the outputs are written
        loop.failure, error, exc_out = "error", f"{type(exc).__name__}: {exc}", exc
    if exc_out is not None and not isinstance(exc_out, RobotError):
        try:  # leave a simulator or robot standing still
            backend.step(Command.stop(loop.command.gait))  # type: ignore[attr-defined]
        except BaseException:  # the original error is what matters
            pass
    ep, metrics = _metrics(loop, model, goal)
    ground = loop.ground
    return EpisodeResult(goal, loop.start, loop.success, loop.failure, error, loop.steps, loop.frames, metrics,
                         time.monotonic() - wall0, loop.stale_stops,
                         ground.summary(ep.imu_accel, ep.xy) if ground else None, exc_out,
                         time.process_time() - cpu0, loop.freeze, loop.stopped, loop.timeout_view)
