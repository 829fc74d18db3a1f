"""The episode runner's termination and safety rules, on a scripted backend whose readings we control.

The navigator is the real one (inbuilt method: no networks), so what is checked is the loop itself:
the watchdog's zero velocity on a stale observation, and that every way of ending keeps the record.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from amco_cli.core.backend import BackendBase
from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Command, Observation
from amco_cli.core.errors import EndOfLog, RobotError
from amco_cli.planning.navigator import Navigator
from amco_cli.runtime.episode import run_episode

from .conftest import ROOT


def _obs(t: float, x: float) -> Observation:
    z = np.zeros(12)
    return Observation(t, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (x, 0.0, 0.0))


class Scripted(BackendBase):
    """Moves 1 cm per step; from ``freeze_after`` steps on, returns the same reading (a stale link)."""

    period_s = 0.02

    def __init__(
        self, freeze_after: int | None = None, end_after: int | None = None, fail: BaseException | None = None
    ):
        self.freeze_after, self.end_after, self.fail = freeze_after, end_after, fail
        self.commands: list[Command] = []
        self.n = 0

    def reset(self, scenario, seed, options=None):
        self.n = 0
        return _obs(0.0, 0.0)

    def step(self, command: Command) -> Observation:
        self.commands.append(command)
        self.n += 1
        if self.end_after is not None and self.n >= self.end_after:
            if self.fail is not None:
                raise self.fail
            raise EndOfLog()
        if self.freeze_after is not None and self.n > self.freeze_after:
            time.sleep(0.002)  # a robot link paces its readings; a frozen one keeps answering the same
        k = self.n if self.freeze_after is None else min(self.n, self.freeze_after)
        return _obs(k * self.period_s, 0.01 * k)


@pytest.fixture()
def inbuilt():
    cfg = load_config([ROOT / "configs/methods/inbuilt.yaml"], ["episode.stale_observation_s=0.05"])
    nav = Navigator.from_config(cfg, 0.02)
    return cfg, nav


def test_goal_reached_ends_with_success(inbuilt):
    cfg, nav = inbuilt
    r = run_episode(Scripted(), nav, nav.model, cfg.episode, scenario=None, seed=0, goal=(0.3, 0.0))
    # 1 cm per step: within 0.5 m of (0.3, 0) from the first step
    assert r.success and r.failure is None and len(r.steps) == 1
    assert r.metrics["success"] is True


def test_time_limit(inbuilt):
    cfg, nav = inbuilt
    r = run_episode(Scripted(), nav, nav.model, cfg.episode, scenario=None, seed=0, goal=(50.0, 0.0), time_limit_s=1.0)
    assert not r.success and r.failure == "timeout"
    assert r.steps[-1].t == pytest.approx(1.0, abs=0.021)
    assert r.metrics["path_length_m"] == pytest.approx(0.5, abs=0.011)  # 50 steps of 1 cm


def test_a_time_limit_asked_for_is_a_stop_and_the_scenarios_a_failure(inbuilt):
    """Issue 43: --time-limit (time_limit_asked) ends the episode "stopped" (reason time_limit), not "timeout"."""
    from amco_cli.runtime.result_record import outcome_of, result_record

    cfg, nav = inbuilt
    r = run_episode(Scripted(), nav, nav.model, cfg.episode, scenario=None, seed=0, goal=(50.0, 0.0),
                    time_limit_s=0.5, time_limit_asked=True)
    assert r.outcome == "stopped" and r.stopped == "time_limit" and r.failure is None and not r.success
    rec = result_record(r)
    assert (rec["outcome"], rec["stop_reason"], rec["success"], rec["failure"]) == ("stopped", "time_limit", False,
                                                                                    None)
    assert outcome_of(r.success, r.failure, r.stopped) == ("stopped: the time limit asked for (--time-limit) reached",
                                                           0)
    r = run_episode(Scripted(), nav, nav.model, cfg.episode, scenario=None, seed=0, goal=(50.0, 0.0),
                    time_limit_s=0.5)
    assert r.outcome == "failed" and r.failure == "timeout" and r.stopped is None
    assert result_record(r)["outcome"] == "failed" and result_record(r)["stop_reason"] is None
    assert outcome_of(r.success, r.failure, r.stopped) == ("failed: the scenario's time limit ran out", 4)
    assert outcome_of(False, None, "log_end") == ("stopped: the log ended", 0)


def test_a_timeout_carries_the_planners_view_and_its_last_seconds_never_a_freeze(inbuilt):
    """Issue 42 for time-outs: the scenario's limit running out keeps Navigator.explain's view with a progress
    summary in ``timeout_view`` (``freeze`` stays None); the caller's own limit (a stop) keeps none."""
    from amco_cli.runtime.result_record import FREEZE_KEY, TIMEOUT_KEY, result_record

    cfg, nav = inbuilt
    r = run_episode(Scripted(), nav, nav.model, cfg.episode, scenario=None, seed=0, goal=(50.0, 0.0), time_limit_s=1.0)
    assert r.failure == "timeout" and r.freeze is None
    view = r.timeout_view
    assert view is not None and view["t"] == pytest.approx(1.0, abs=0.021) and view["dwa"]["best"]
    assert {"pose", "goal", "command", "route", "ground", "rotate"} <= set(view)
    p = view["progress"]  # 1 s of record, shorter than the window: all of it, 1 cm a step straight at the goal
    assert p["window_s"] == pytest.approx(1.0, abs=0.021) and p["from_t"] == 0.0
    assert p["gained_m"] == pytest.approx(0.5, abs=0.011) and p["path_m"] == pytest.approx(p["gained_m"])
    assert p["v_mean"] > 0 and p["net_turn_rad"] == 0.0 and sum(p["gaits"].values()) == pytest.approx(1.0, abs=0.01)
    rec = result_record(r)
    assert rec[TIMEOUT_KEY] is view and FREEZE_KEY not in rec
    r = run_episode(Scripted(), nav, nav.model, cfg.episode, scenario=None, seed=0, goal=(50.0, 0.0),
                    time_limit_s=0.5, time_limit_asked=True)
    assert r.stopped == "time_limit" and r.timeout_view is None and TIMEOUT_KEY not in result_record(r)


def test_the_progress_summary_reads_the_last_ten_seconds():
    """15 s of record: 5 s walking 0.5 m/s in trot, then 10 s creeping 2 cm/s in crawl while turning 0.1 rad/s
    across ±π; the summary covers only the creep and turn."""
    from amco_cli.runtime.episode import StepRecord, recent_progress

    steps, walked = [], []
    for k in range(16):
        x = 0.5 * min(k, 5) + 0.02 * max(k - 5, 0)
        yaw = math.remainder(3.0 + 0.1 * max(k - 5, 0), 2 * math.pi)
        steps.append(StepRecord(float(k), x, 0.0, yaw, 0.5 if k < 5 else 0.02, 0.0 if k < 5 else 0.1,
                                "trot" if k < 5 else "crawl", math.nan))
        walked.append("trot" if k <= 5 else "crawl")
    p = recent_progress(steps, walked, (20.0, 0.0))
    assert (p["window_s"], p["from_t"], p["to_t"]) == (10.0, 5.0, 15.0)
    assert p["gained_m"] == pytest.approx(0.2) and p["path_m"] == pytest.approx(0.2)
    assert p["net_turn_rad"] == pytest.approx(1.0) and p["v_mean"] == pytest.approx(0.02)
    assert p["omega_abs_mean"] == pytest.approx(0.1) and p["gaits"] == {"crawl": 1.0}
    short = recent_progress(steps[:4], walked[:4], (20.0, 0.0))  # shorter than the window: all of it
    assert short["window_s"] == 3.0 and short["gained_m"] == pytest.approx(1.5) and short["gaits"] == {"trot": 1.0}
    assert recent_progress([], [], (1.0, 0.0)) == {"window_s": 0.0}


def test_watchdog_zero_velocity_then_log_end(inbuilt):
    cfg, nav = inbuilt
    backend = Scripted(freeze_after=40, end_after=200)
    r = run_episode(backend, nav, nav.model, cfg.episode, scenario=None, seed=0, goal=(50.0, 0.0))
    # the log's end is a stop, not a failure of the robot (issue 43)
    assert r.failure is None and r.stopped == "log_end" and r.outcome == "stopped" and not r.success
    moving = [c for c in backend.commands[:40] if c.v > 0]
    assert moving, "the navigator drove while readings were fresh"
    # stale_observation_s = 50 ms of wall time: the last commands sent on the frozen reading are zero
    assert backend.commands[-1].v == 0.0 and backend.commands[-1].omega == 0.0
    assert r.stale_stops == 1
    assert len(r.steps) == 41  # only fresh readings are recorded


@pytest.mark.parametrize(
    ("fail", "failure"),
    [(RobotError("lease taken by another client"), "robot_error"), (KeyboardInterrupt(), "interrupted"),
     (ValueError("boom"), "error")],
)
def test_every_way_of_ending_keeps_the_record(inbuilt, fail, failure):
    cfg, nav = inbuilt
    backend = Scripted(end_after=30, fail=fail)
    r = run_episode(backend, nav, nav.model, cfg.episode, scenario=None, seed=0, goal=(50.0, 0.0))
    assert r.failure == failure and r.exception is fail
    assert len(r.steps) == 30 and not math.isnan(r.metrics["path_length_m"])
    if failure != "robot_error":  # a simulator/robot that still answers is told to stand still
        assert backend.commands[-1] == Command.stop(backend.commands[-2].gait)


def test_a_stop_dropped_on_its_way_ends_the_episode_at_the_next_step(inbuilt, monkeypatch):
    """A KeyboardInterrupt raised inside a weakref callback is dropped by Python; the CLI's hook
    (core.interrupts.install) notes it instead of printing Python's "Exception ignored … Traceback", so the loop
    raises it at its next step (the robot is told to stand); any other dropped exception is still reported."""
    import sys
    import weakref

    from amco_cli.core import interrupts

    class Node:
        pass

    def ctrl_c() -> None:  # Python's Ctrl-C handler, landing inside a finalizer
        raise KeyboardInterrupt

    def other() -> None:
        raise ValueError("a finalizer's own bug")

    reported: list[type] = []
    monkeypatch.setattr(sys, "unraisablehook", lambda u: reported.append(type(u.exc_value)))
    interrupts.install()
    cfg, nav = inbuilt
    node, spare = Node(), Node()
    weakref.finalize(node, ctrl_c)
    weakref.finalize(spare, other)
    del node, spare  # the finalizers raise: Python hands both to the hook and goes on
    assert isinstance(interrupts.pending(), KeyboardInterrupt)
    assert reported == [ValueError]  # the stop is not printed as a traceback; the other error is
    backend = Scripted(end_after=200)
    r = run_episode(backend, nav, nav.model, cfg.episode, scenario=None, seed=0, goal=(50.0, 0.0))
    assert r.failure == "interrupted" and interrupts.pending() is None
    assert len(r.steps) == 0 and backend.commands[-1] == Command.stop(backend.commands[-1].gait)
