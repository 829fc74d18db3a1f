"""One episode, gymnasium-style: reset the backend, then observation → navigator → command → step
until the goal is reached, the time is up, the backend reports a failure, its data ends, or the
user stops it. Whatever ends the episode, the record is returned, so outputs are never lost.

A watchdog guards real robots: when no new observation arrives (``obs.t`` does not advance) for
``episode.stale_observation_s`` of wall-clock time, the command becomes zero velocity.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from amco_cli.core.backend import Backend, GroundTruth, Recorder
from amco_cli.core.config import EpisodeConfig
from amco_cli.core.datatypes import GAITS, Command, Observation
from amco_cli.core.errors import EndOfLog, RobotError
from amco_cli.perception.features import observation_signals
from amco_cli.perception.proprio import EllipseModel
from amco_cli.planning.navigator import Decision, Navigator
from amco_cli.runtime.ground import GroundLog
from amco_cli.runtime.metrics import Episode, episode_metrics

#: Default time limit where neither the config nor the scenario gives one.
DEFAULT_TIME_LIMIT_S = 120.0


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
    failure: str | None  # fallen, stuck, collided, sunk, timeout, log_end, robot_error, interrupted, error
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


def _nan(value: object) -> float:
    return math.nan if value is None else float(value)  # type: ignore[arg-type]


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
) -> EpisodeResult:
    """Run one episode. ``goal=None`` takes the goal of the backend's scenario (simulators)."""
    wall0, cpu0 = time.monotonic(), time.process_time()
    # a method without vision reads no images: the simulator need not render them (unless they are recorded)
    obs = backend.reset(scenario, seed, {"camera": bool(navigator.vision or recorder is not None)})
    info = backend.scenario_info()
    if goal is None:
        goal = info.goal if info is not None else None
        if goal is None:
            raise RobotError("no goal: the backend's scenario has none; pass --goal X,Y")
    goal = (float(goal[0]), float(goal[1]))
    limit = time_limit_s or (info.time_limit_s if info is not None else None) or DEFAULT_TIME_LIMIT_S
    hips_default = [f"joint_position.{leg}.hx" for leg in ("fl", "fr", "hl", "hr")]
    hip_signals = (model.hip_reference or {}).get("signals") or hips_default
    t0 = obs.t
    start = (float(obs.pose[0]), float(obs.pose[1]))
    ts: list[float] = []
    xy: list[tuple[float, float]] = []
    accel: list[np.ndarray] = []
    hips: list[np.ndarray] = []
    walked: list[str] = []  # the gait of the command the observation was walked with
    steps: list[StepRecord] = []
    frames: list[FrameRecord] = []
    success, failure, error, exc_out = False, None, None, None
    stale_stops = 0
    last_t, last_new_wall = obs.t, time.monotonic()
    command = Command.stop()
    first = True
    ground = GroundLog(backend.period_s) if isinstance(backend, GroundTruth) else None
    try:
        while True:
            now = time.monotonic()
            new = first or obs.t > last_t
            if new:
                last_t, last_new_wall = obs.t, now
                walking = command
                decision = navigator.act(obs, goal)
                command = decision.command
                ts.append(obs.t)
                xy.append((obs.pose[0], obs.pose[1]))
                hips.append(observation_signals(obs, hip_signals))
                walked.append((command if first else walking).gait.value)
                if ground is not None:
                    ground.add(backend.truth(), walked[-1])  # type: ignore[attr-defined]
                if obs.imu_accel is not None:
                    accel.append(np.asarray(obs.imu_accel, dtype=float))
                steps.append(StepRecord(obs.t - t0, *map(float, obs.pose), command.v, command.omega,
                                        command.gait.value, decision.xi))
                if decision.new_frame and decision.maps is not None:
                    m = decision.maps
                    frames.append(FrameRecord(
                        obs.t - t0, _nan(obs.rgb_t) - t0, decision.xi, command.gait.value, _nan(decision.s),
                        command.v, command.omega, "" if m.terrain_ahead is None else m.terrain_ahead.name.lower(),
                        _nan(obs.extra.get("recorded_v")), _nan(obs.extra.get("recorded_omega")),
                    ))
                if on_step is not None:
                    on_step(obs, decision)
                if recorder is not None:
                    recorder.write(obs, command)
                if decision.distance_to_goal < limits.goal_tolerance_m:
                    success = True
                    break
            elif now - last_new_wall > limits.stale_observation_s:
                if command.v != 0.0 or command.omega != 0.0:
                    stale_stops += 1
                command = Command.stop(command.gait)
            first = False
            if (why := backend.termination()) is not None:
                failure = why
                break
            if obs.t - t0 >= limit:
                failure = "timeout"
                break
            obs = backend.step(command)  # type: ignore[attr-defined]
    except EndOfLog:
        failure = "log_end"
    except RobotError as exc:
        failure, error, exc_out = "robot_error", str(exc), exc
    except KeyboardInterrupt as exc:
        failure, error, exc_out = "interrupted", "interrupted by the user", exc
    except Exception as exc:  # recorded, then re-raised by the caller after the outputs are written
        failure, error, exc_out = "error", f"{type(exc).__name__}: {exc}", exc
    if exc_out is not None and not isinstance(exc_out, RobotError):
        try:  # leave a simulator or robot standing still
            backend.step(Command.stop(command.gait))  # type: ignore[attr-defined]
        except BaseException:  # the original error is what matters
            pass
    if not ts:  # nothing observed: one sample of the start keeps the record well-formed
        ts, xy, hips, walked = [t0], [start], [observation_signals(obs, hip_signals)], []
    ep = Episode(
        t=np.asarray(ts),
        xy=np.asarray(xy, dtype=float),
        imu_accel=np.asarray(accel) if len(accel) == len(ts) and accel else None,
        hip=np.asarray(hips),
        start=start,
        goal=goal,
        success=success,
        failure=failure,
        gait=np.asarray(walked) if len(walked) == len(ts) else None,
    )
    ref = model.hip_reference or {}
    ref_min = np.asarray(ref.get("min", [-np.inf] * len(hip_signals)), dtype=float)
    ref_max = np.asarray(ref.get("max", [np.inf] * len(hip_signals)), dtype=float)
    gait_ranges = {g.value: r for g in GAITS if (r := model.hip_range(g)) is not None}
    metrics = episode_metrics(ep, ref_min, ref_max, gait_ranges)
    metrics["final_distance_m"] = math.hypot(goal[0] - xy[-1][0], goal[1] - xy[-1][1])
    metrics["stale_stops"] = stale_stops
    return EpisodeResult(goal, start, success, failure, error, steps, frames, metrics,
                         time.monotonic() - wall0, stale_stops,
                         ground.summary(ep.imu_accel, ep.xy) if ground else None, exc_out,
                         time.process_time() - cpu0)
