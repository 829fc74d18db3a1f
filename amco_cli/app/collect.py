"""Data collection on a backend: labelled proprio logs (for fit-ellipses) and (RGB, label) pairs
(for segmenter training). Ground truth is used here only to label data, as a training set is."""

from __future__ import annotations

import csv
import dataclasses
import io
import math
from collections.abc import Callable
from pathlib import Path

import numpy as np

from amco_cli.core.backend import GroundTruth
from amco_cli.core.config_schema import PlannerConfig
from amco_cli.core.datatypes import JOINT_NAMES, LEGS, Command, Gait, Observation
from amco_cli.core.errors import DataError, UsageError
from amco_cli.core.files import commit_stage, discard_stage, new_stage, refuse_existing, write_png, write_text
from amco_cli.perception.features import observation_signals
from amco_cli.planning.planner import DwaPlanner, obstacle_points

#: Forward speed of each gait while collecting: its navigation speed (the planner's v_max of the gait,
#: configs/default.yaml ``planner``), the same on every terrain, so that what the logs learn is the
#: terrain and the gait at the speed navigation walks it (s and the hip ranges shift with speed).
#: ``amco collect`` passes the configured speeds; these are the defaults.
COLLECT_SPEED = {Gait.TROT: 0.6, Gait.AMBLE: 0.55, Gait.CRAWL: 0.09}
WARMUP_S = 6.0  # s walked before logging: the gait walking, not starting (docs/method.md "The reference's recipe", 5)

LOG_COLUMNS = (
    ["t"]
    + [f"joint_position.{j}" for j in JOINT_NAMES]
    + [f"joint_velocity.{j}" for j in JOINT_NAMES]
    + [f"joint_torque.{j}" for j in JOINT_NAMES]
    + [f"foot_contact.{leg}" for leg in LEGS]
    + ["battery_current", "battery_voltage"]
)

Progress = Callable[[float, float], None]


def observation_row(obs: Observation, columns: list[str] | None = None) -> list[str]:
    """One log row (without labels) from an observation: every column, or only ``columns``."""
    if columns is not None:
        return [f"{obs.t:.4f}", *(f"{v:.5g}" for v in observation_signals(obs, columns))]
    vals = [f"{obs.t:.4f}"]
    for arr in (obs.joint_position, obs.joint_velocity, obs.joint_torque):
        vals += [f"{v:.5g}" for v in arr]
    vals += [str(int(c)) for c in obs.foot_contact]
    vals += [f"{obs.battery_current:.5g}", f"{obs.battery_voltage:.5g}"]
    return vals


def _heading_hold(obs: Observation, y_ref: float = 0.0, omega_max: float = 0.2) -> float:
    """Yaw rate that keeps the robot on the line y = y_ref, heading +x (odometry pose)."""
    x, y, yaw = obs.pose
    return float(np.clip(-0.8 * (y - y_ref) - 1.5 * yaw, -omega_max, omega_max))


#: How ``collect`` steers: ``nav`` (the default, issue 41 decision 1) drives the walk with the project's own DWA
#: toward a goal straight ahead, the way navigation walks; ``weave`` is the earlier recipe (a gentle weave at 80–100 %
#: of the speed), kept as an option.
STEERS = ("nav", "weave")
#: nav: the goal's distance ahead of the start (m); far beyond any 30 s walk, so the DWA never slows for it
NAV_GOAL_AHEAD_M = 50.0


class NavSteer:
    """Steers a collection walk as navigation does: the planner's DWA (eq. 7–9, ``planner`` config) toward a goal
    straight ahead, the gait fixed, no cost map (sur off) and the lidar's obstacles as navigation reads them, the
    dynamic window spanning the real time since the last reading (``Navigator.act``'s rule)."""

    def __init__(self, planner: DwaPlanner, period: float, goal: tuple[float, float]) -> None:
        self.planner = planner
        self.period = period
        self.goal = goal
        self.command = Command.stop()
        self._last_t: float | None = None

    def __call__(self, obs: Observation, gait: Gait) -> Command:
        """The command for this observation."""
        period = self.period
        if self._last_t is not None and obs.t > self._last_t:
            period = min(max(obs.t - self._last_t, self.period), 5 * self.period)
        self._last_t = obs.t
        x, y, yaw = obs.pose
        dx, dy = self.goal[0] - x, self.goal[1] - y
        c, sn = math.cos(yaw), math.sin(yaw)
        goal_r = (c * dx + sn * dy, -sn * dx + c * dy)
        range_max = float(obs.extra.get("range_max", math.inf))  # type: ignore[arg-type]
        obstacles = obstacle_points(obs.ranges, obs.range_angles, range_max)
        plan = self.planner.plan(goal_r, self.command.v, self.command.omega, gait, period, obstacles, None)
        self.command = Command(plan.v, plan.omega, gait)
        return self.command


class WalkEnded(DataError):
    """A collection walk that ended before its time (the robot fell or stuck): no log is written for it."""


def nav_planner(cfg: PlannerConfig, gait: Gait, speed: float) -> DwaPlanner:
    """The DWA that drives a ``nav`` collection walk: ``cfg`` with ``gait``'s speed cap set to ``speed`` (its
    navigation speed, or ``--speed`` in its place)."""
    key = {Gait.CRAWL: "v_max_crawl", Gait.AMBLE: "v_max_amble"}.get(gait, "v_max")
    return DwaPlanner(dataclasses.replace(cfg, **{key: speed}))


def check_steer(steer: str) -> None:
    """``--steer``: one of :data:`STEERS`."""
    if steer not in STEERS:
        raise UsageError(f"--steer {steer!r}: expected one of {', '.join(STEERS)}")


def collect_proprio(
    backend: object,
    terrain: str,
    gait: Gait,
    seconds: float,
    out_dir: str | Path,
    seed: int = 0,
    speed: float | None = None,
    progress: Progress | None = None,
    columns: list[str] | None = None,
    force: bool = False,
    steer: str = "nav",
    planner: DwaPlanner | None = None,
) -> Path:
    """Walk one terrain with one gait and write a labelled proprio log (CSV), never over an existing one.

    ``columns``: only these signals (e.g. the feature signals), for small logs; default every one.
    ``steer``: ``nav`` (``planner`` drives toward a goal straight ahead, as navigation walks; the default
    planner is the default config's with this gait's speed cap set to ``speed``) or ``weave`` (the heading hold on a
    gentle weave at 80–100 % of ``speed``, the recipe before issue 41).
    """
    check_seconds(seconds)
    check_speed(speed)
    check_steer(steer)
    if not isinstance(backend, GroundTruth):
        raise UsageError("data collection needs a simulator backend (one with truth())")
    path = proprio_log_path(out_dir, terrain, gait, seed)
    if not force:
        refuse_existing([path])
    v = COLLECT_SPEED[gait] if speed is None else speed
    if steer == "nav" and planner is None:
        from amco_cli.core.config import load_config  # the default config's planner, the gait capped at v

        planner = nav_planner(load_config().planner, gait, v)
    obs = backend.reset(f"terrain:{terrain}", seed)  # type: ignore[attr-defined]
    t0 = obs.t
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([*(LOG_COLUMNS if columns is None else ["t", *columns]), "terrain", "gait"])
    rows = 0
    nav = None
    if steer == "nav":
        x0, y0, yaw0 = obs.pose
        goal = (x0 + NAV_GOAL_AHEAD_M * math.cos(yaw0), y0 + NAV_GOAL_AHEAD_M * math.sin(yaw0))
        nav = NavSteer(planner, float(backend.period_s), goal)  # type: ignore[arg-type, attr-defined]
    while obs.t - t0 < WARMUP_S + seconds:
        if nav is not None:
            command = nav(obs, gait)
        else:
            # Weave gently (±0.8 m over 6 m) and vary the speed between 80 % and 100 % of v, the same on
            # every terrain (the recipe of the fits before issue 41).
            y_ref = 0.8 * math.sin(2 * math.pi * obs.pose[0] / 6.0)
            v_now = v * (0.9 + 0.1 * math.sin(2 * math.pi * (obs.t - t0) / 7.0))
            command = Command(v_now, _heading_hold(obs, y_ref), gait)
        obs = backend.step(command)  # type: ignore[attr-defined]
        truth = backend.truth()  # type: ignore[attr-defined]
        if truth.failure:
            raise WalkEnded(
                f"collection on {terrain} with {gait.value} (seed {seed}) ended: the robot {truth.failure} at "
                f"t={obs.t:.1f} s"
            )
        if obs.t - t0 >= WARMUP_S:
            w.writerow([*observation_row(obs, columns), terrain, gait.value])
            rows += 1
        if progress:
            progress(min(obs.t - t0, WARMUP_S + seconds), WARMUP_S + seconds)
    write_text(path, buf.getvalue())
    return path


def check_seconds(seconds: float) -> None:
    """``--seconds``: a finite number of seconds > 0 (NaN would log nothing and still exit 0)."""
    if not (math.isfinite(seconds) and seconds > 0):
        raise UsageError(f"--seconds {seconds}: expected a finite number of seconds > 0")


def check_speed(speed: float | None, v_limit: float | None = None) -> None:
    """``--speed``: None (each gait's navigation speed) or a finite speed > 0, at most the robot's hard limit."""
    if speed is None:
        return
    if not (math.isfinite(speed) and speed > 0):
        raise UsageError(f"--speed {speed}: expected a finite speed > 0 m/s (or leave it out: the gait's v_max)")
    if v_limit is not None and speed > v_limit:
        raise UsageError(f"--speed {speed:g}: exceeds the robot's hard limit {v_limit:g} m/s")


def check_every(every_s: float) -> None:
    """``--every``: 0 (the default) keeps every camera frame; a positive finite number thins them out."""
    if not (math.isfinite(every_s) and every_s >= 0):
        raise UsageError(f"--every {every_s}: expected seconds >= 0 (0: keep every frame)")


def proprio_log_path(out_dir: str | Path, terrain: str, gait: Gait, seed: int) -> Path:
    """Where ``collect`` writes the log of one (terrain, gait, seed)."""
    return Path(out_dir) / f"{terrain}_{gait.value}_s{seed}.csv"


def collect_images(
    backend: object,
    scenario: str,
    seconds: float,
    out_dir: str | Path,
    seed: int = 0,
    progress: Progress | None = None,
    columns: list[str] | None = None,
    every_s: float = 0.0,
) -> int:
    """Walk a scenario along a weaving path and write every camera frame with its true label mask.

    Layout: ``rgb/<t>.png``, ``labels/<t>.png`` (AMCO ids), ``rgb/timestamps.csv``, and
    ``proprio.csv``: the walk's proprio log at the step rate, with the true terrain and the gait.
    """
    check_seconds(seconds)
    check_every(every_s)
    if not isinstance(backend, GroundTruth):
        raise UsageError("collect-images needs a simulator backend (one with truth())")
    out = Path(out_dir)
    stage = new_stage(out, "rgb", "labels")
    rng = np.random.default_rng(seed)
    obs = backend.reset(scenario, seed)  # type: ignore[attr-defined]
    t0 = obs.t
    last_t = None
    stamps = ["image,t"]
    log = io.StringIO()
    log_w = csv.writer(log, lineterminator="\n")
    log_w.writerow([*(LOG_COLUMNS if columns is None else ["t", *columns]), "terrain", "gait"])
    phase = rng.uniform(0, 2 * math.pi)
    gait = Gait.TROT
    try:
        while obs.t - t0 < seconds:
            x, y, yaw = obs.pose
            y_ref = 2.0 * math.sin(0.25 * x + phase)
            if rng.random() < 0.01:
                gait = [Gait.TROT, Gait.AMBLE, Gait.CRAWL][int(rng.integers(3))]
            v = min(COLLECT_SPEED[gait], 0.35)
            obs = backend.step(Command(v, _heading_hold(obs, y_ref), gait))  # type: ignore[attr-defined]
            truth = backend.truth()  # type: ignore[attr-defined]
            log_w.writerow([*observation_row(obs, columns), truth.terrain, gait.value])
            if truth.failure:
                break
            due = last_t is None or obs.rgb_t >= last_t + every_s - 1e-6
            if obs.rgb is not None and obs.rgb_t != last_t and due and truth.labels is not None:
                last_t = obs.rgb_t
                name = f"{obs.rgb_t:09.3f}"
                write_png(stage / "rgb" / f"{name}.png", obs.rgb)
                write_png(stage / "labels" / f"{name}.png", truth.labels)
                stamps.append(f"{name}.png,{obs.rgb_t:.3f}")
            if progress:
                progress(min(obs.t - t0, seconds), seconds)
        write_text(stage / "rgb" / "timestamps.csv", "\n".join(stamps) + "\n")
        write_text(stage / "proprio.csv", log.getvalue())
    except BaseException:
        discard_stage(stage, out)
        raise
    commit_stage(stage, out)
    return len(stamps) - 1
