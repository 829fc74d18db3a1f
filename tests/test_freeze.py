"""The freeze outcome (issue 42): the rule on hand-made sequences, the planner's kept evaluation, the episode loop
ending ``frozen`` with the planner's view, and `amco navigate` writing and naming freeze.json (and, at a time-out,
timeout.json)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from amco_cli.core.backend import BackendBase, ScenarioInfo
from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Gait, Observation
from amco_cli.planning.navigator import Navigator
from amco_cli.planning.planner import DwaPlanner, Evaluation
from amco_cli.runtime.episode import run_episode
from amco_cli.runtime.freeze import FreezeWatch

from .conftest import ROOT, run_amco


def _feed(watch: FreezeWatch, steps: list[tuple[float, float, float, float, int | None]]) -> list[bool]:
    return [watch.add(*s) for s in steps]


def test_standing_still_for_the_window_is_a_freeze():
    # window 2 s, a step every 0.5 s, v = 0, no progress, no turn: frozen from t = 2.0 (the run spans the window)
    got = _feed(FreezeWatch(2.0), [(0.5 * k, 0.0, 5.0, 0.0, 40) for k in range(6)])
    assert got == [False, False, False, False, True, True]


def test_a_command_above_the_threshold_restarts_the_window():
    # 0.03 m/s at t = 1.0 (≥ 0.02): the slow run starts again at t = 1.5, so the first freeze is at t = 3.5
    steps = [(0.5 * k, 0.03 if k == 2 else 0.01, 5.0, 0.0, 40) for k in range(9)]
    assert _feed(FreezeWatch(2.0), steps) == [False] * 7 + [True, True]


def test_every_arc_blocked_at_most_steps_is_not_a_freeze():
    # every sampled arc collides at 3 of the window's 5 steps: boxed in, not frozen; at 2 of 5 it is a freeze
    assert not any(_feed(FreezeWatch(2.0), [(0.5 * k, 0.0, 5.0, 0.0, 0 if k % 5 in (0, 2, 4) else 40)
                                            for k in range(5)]))
    assert _feed(FreezeWatch(2.0), [(0.5 * k, 0.0, 5.0, 0.0, 0 if k in (1, 3) else 40) for k in range(5)])[-1] is True
    # blocked at every step: never frozen
    assert not any(_feed(FreezeWatch(2.0), [(0.5 * k, 0.0, 5.0, 0.0, 0) for k in range(12)]))
    # the rotate rule's steps (feasible None) count as open
    assert _feed(FreezeWatch(2.0), [(0.5 * k, 0.0, 5.0, 0.0, None) for k in range(5)])[-1] is True


def test_a_blocked_step_now_and_then_does_not_restart_the_window():
    # random-0-014 (pass 4 of the freeze hunt): a robot dithering at an obstacle's edge meets a blocked step every
    # 0.5–2 s; one blocked step at t = 1.0 used to restart the window (first freeze at t = 3.5), now it is at t = 2.0
    steps = [(0.5 * k, 0.0, 5.0, 0.0, 0 if k == 2 else 40) for k in range(9)]
    assert _feed(FreezeWatch(2.0), steps) == [False] * 4 + [True] * 5
    # the blocked steps leave the window with their time: 2 blocked of 5, then 3 of 5 (boxed in), then 2 of 5
    steps = [(0.5 * k, 0.0, 5.0, 0.0, 0 if k in (1, 3, 5) else 40) for k in range(8)]
    assert _feed(FreezeWatch(2.0), steps) == [False] * 4 + [True, False, True, True]


def test_turning_or_gaining_on_the_goal_is_progress():
    # 0.15 rad/s for 2 s is 0.3 rad ≥ 0.2: turning on the spot is no freeze; 0.05 rad/s (0.1 rad) is
    turning = [(0.5 * k, 0.0, 5.0, 0.075 * k, 40) for k in range(9)]
    assert not any(_feed(FreezeWatch(2.0), turning))
    dithering = [(0.5 * k, 0.0, 5.0, 0.025 * k, 40) for k in range(5)]
    assert _feed(FreezeWatch(2.0), dithering)[-1] is True
    # 0.06 m/s of progress for 2 s is 0.12 m ≥ 0.10 (no freeze); 0.04 m/s is 0.08 m (a freeze)
    assert not any(_feed(FreezeWatch(2.0), [(0.5 * k, 0.0, 5.0 - 0.03 * k, 0.0, 40) for k in range(9)]))
    assert _feed(FreezeWatch(2.0), [(0.5 * k, 0.0, 5.0 - 0.02 * k, 0.0, 40) for k in range(5)])[-1] is True


def test_the_heading_is_unwrapped_across_pi():
    # yaw 3.10 → 3.14 → −3.10 (+0.04 rad a step, across ±π): 0.16 rad net, a freeze; read raw it would be 6.2 rad
    yaws = [3.10 + 0.04 * k for k in range(5)]
    yaws = [(y + math.pi) % (2 * math.pi) - math.pi for y in yaws]
    assert _feed(FreezeWatch(2.0), [(0.5 * k, 0.0, 5.0, y, 40) for k, y in enumerate(yaws)])[-1] is True


def test_the_best_samples_show_each_term_of_j():
    ev = Evaluation(v=np.array([0.1, 0.2, 0.0]), omega=np.array([0.0, 0.1, -0.1]),
                    goal_m=np.array([2.0, 1.0, 3.0]), heading_rad=np.array([0.2, 0.4, 0.0]),
                    obs_m=np.array([0.0, 0.5, 0.0]), sur=np.array([40.0, 60.0, 20.0]),
                    total=np.array([7.0, 5.0, 8.2]), collide=np.array([False, True, False]),
                    weights=(2.4, 3.2, 0.05, 0.5))
    best = ev.best(2)
    assert [b["v"] for b in best] == [0.1, 0.0]  # collision-free first, by J
    b = best[0]
    assert b["J_goal"] == pytest.approx(4.8) and b["J_heading"] == pytest.approx(0.24)
    assert b["J_obs"] == 0.0 and b["J_sur"] == pytest.approx(2.0) and b["collides"] is False
    assert ev.best(5)[-1]["collides"] is True


def test_the_planner_keeps_its_last_evaluation_and_its_terms_make_j():
    cfg = load_config()
    planner = DwaPlanner(cfg.planner)
    obstacles = np.array([[1.0, 0.2], [1.2, -0.4]])
    V, W = planner.window(0.3, 0.0, Gait.TROT, 0.02)
    J, collide = planner.objective(V, W, (4.0, 1.0), obstacles, None, Gait.TROT)
    ev = planner.last
    assert ev is not None and ev.total is J and np.array_equal(ev.collide, collide)
    p = cfg.planner
    again = (p.beta_goal * (ev.goal_m + p.heading_weight * ev.heading_rad) + p.beta_obs * ev.obs_m
             + p.beta_sur * ev.sur)
    assert np.array_equal(again, J)  # the same operations: the same bits


def _still(t: float, ring_m: float | None) -> Observation:
    z = np.zeros(12)
    if ring_m is None:
        return Observation(t, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (0.0, 0.0, 0.0))
    # obstacles all around, closer than the robot's radius: every arc collides
    return Observation(t, z, z, z, np.ones(4, dtype=bool), 5.0, 48.0, (0.0, 0.0, 0.0), ranges=np.full(72, ring_m),
                       range_angles=np.linspace(-math.pi, math.pi, 72, endpoint=False), extra={"range_max": 10.0})


class Still(BackendBase):
    """A robot that never moves, whatever it is told; its scenario names a stuck window of ``stuck_s``."""

    period_s = 0.02

    def __init__(self, stuck_s: float | None, ring_m: float | None = None) -> None:
        self.stuck_s, self.ring_m, self.n = stuck_s, ring_m, 0

    def _obs(self) -> Observation:
        return _still(self.n * self.period_s, self.ring_m)

    def reset(self, scenario, seed, options=None):
        self.n = 0
        return self._obs()

    def step(self, command):
        self.n += 1
        return self._obs()

    def scenario_info(self):
        return ScenarioInfo("still", (5.0, 0.0), 30.0, stuck_s=self.stuck_s)


SLOW = ["planner.v_max=0.01", "planner.v_max_crawl=0.01", "planner.v_max_amble=0.01"]


@pytest.fixture()
def slow_inbuilt():
    """The inbuilt method with every gait held to 0.01 m/s: a planner that stands (below 0.02 m/s) in open ground."""
    cfg = load_config([ROOT / "configs/methods/inbuilt.yaml"], SLOW)
    return cfg, Navigator.from_config(cfg, 0.02)


def test_the_episode_ends_frozen_with_the_planners_view(slow_inbuilt):
    cfg, nav = slow_inbuilt
    r = run_episode(Still(1.0), nav, nav.model, cfg.episode, scenario=None, seed=0, time_limit_s=3.0)
    assert r.failure == "frozen" and not r.success
    assert r.steps[-1].t == pytest.approx(1.0, abs=0.021)
    view = r.freeze
    assert view is not None and view["t"] == pytest.approx(1.0, abs=0.021) and view["pose"] == [0.0, 0.0, 0.0]
    assert view["dwa"]["feasible"] > 0 and len(view["dwa"]["best"]) == 5
    assert {"J_goal", "J_heading", "J_obs", "J_sur"} <= set(view["dwa"]["best"][0])
    assert view["command"]["v"] < 0.02 and "route" in view and "rotate" in view and view["ground"]["cell_m"] > 0


def test_no_stuck_window_or_every_arc_blocked_is_no_freeze(slow_inbuilt):
    cfg, nav = slow_inbuilt
    r = run_episode(Still(None), nav, nav.model, cfg.episode, scenario=None, seed=0, time_limit_s=1.5)
    assert r.failure == "timeout" and r.freeze is None  # a replayed log, a real robot: no window, no rule
    p = r.timeout_view["progress"]  # explained as a time-out instead: it stood (no gain, no path, no turn)
    assert (p["gained_m"], p["path_m"], p["net_turn_rad"]) == (0.0, 0.0, 0.0) and p["v_mean"] < 0.02
    nav = Navigator.from_config(cfg, 0.02)
    r = run_episode(Still(1.0, ring_m=0.3), nav, nav.model, cfg.episode, scenario=None, seed=0, time_limit_s=1.5)
    assert r.failure == "timeout" and r.freeze is None  # boxed in: blocked, not frozen


def _open_course(tmp_path, time_limit_s: float, stuck_s: float):
    """An open concrete course 6 m long with the given limits, and the run folder beside it."""
    course = tmp_path / "open.yaml"
    course.write_text(json.dumps({
        "name": "open", "bounds": [-3, 12, -4, 4], "base": "concrete", "start": [0, 0, 0], "goal": [6, 0],
        "time_limit_s": time_limit_s, "stuck_s": stuck_s, "patches": [], "obstacles": []}))
    return course, tmp_path / "run"


def test_navigate_writes_and_names_the_freeze_file(tmp_path):
    course, out = _open_course(tmp_path, 30, 2)
    proc = run_amco("navigate", "--scenario", str(course), "--method", "inbuilt", "--out", str(out),
                    *[a for s in SLOW for a in ("--set", s)])
    assert proc.returncode == 4, proc.stderr
    assert "failed: frozen" in proc.stdout
    line = [s for s in proc.stdout.splitlines() if "froze" in s and "freeze.json" in s]
    assert len(line) == 1 and str(out / "freeze.json") in line[0].replace("\n", "")
    m = json.loads((out / "metrics.json").read_text())
    assert m["failure"] == "frozen" and m["explanation"] == "freeze.json" and "freeze" not in m
    view = json.loads((out / "freeze.json").read_text())
    assert view["t"] == pytest.approx(2.0, abs=0.021) and view["dwa"]["best"] and view["route"]["xy"]
    assert not list(out.glob(".*.tmp*"))  # written atomically


def test_navigate_writes_and_names_the_timeout_file(tmp_path):
    course, out = _open_course(tmp_path, 2, 10)
    proc = run_amco("navigate", "--scenario", str(course), "--method", "inbuilt", "--out", str(out))
    assert proc.returncode == 4, proc.stderr
    assert "failed: the scenario's time limit ran out" in proc.stdout
    line = [s for s in proc.stdout.splitlines() if "time ran out" in s and "timeout.json" in s]
    assert len(line) == 1 and str(out / "timeout.json") in line[0].replace("\n", "")
    m = json.loads((out / "metrics.json").read_text())
    assert m["failure"] == "timeout" and m["explanation"] == "timeout.json"
    assert "timeout_view" not in m and "freeze" not in m and not (out / "freeze.json").exists()
    view = json.loads((out / "timeout.json").read_text())
    assert view["t"] == pytest.approx(2.0, abs=0.021) and view["dwa"]["best"] and view["route"]["xy"]
    assert view["progress"]["window_s"] == pytest.approx(2.0, abs=0.021) and view["progress"]["gained_m"] > 0
    assert not list(out.glob(".*.tmp*"))  # written atomically


def test_the_eval_counts_a_freeze_and_writes_its_explanation_beside_the_records(tmp_path):
    from amco_cli.evaluation.evaluate import EPISODES, FREEZES, TIMEOUTS, EpisodeLog, _Sink, read_episodes
    from amco_cli.evaluation.results_table import aggregate, results_csv

    base = {"success": False, "error": None, "normalized_trajectory_length": 1.0, "duration_s": 12.0}
    recs = [{"method": "amco", "scenario": "/x/held_out.yaml", "seed": 0, "failure": "frozen",
             "freeze": {"t": 11.5, "pose": [1.0, 2.0, 0.1]}, **base},
            {"method": "amco", "scenario": "/x/held_out.yaml", "seed": 1, "failure": "timeout", **base},
            {"method": "amco", "scenario": "/x/held_out.yaml", "seed": 2, "failure": "timeout",
             "timeout_view": {"t": 12.0, "progress": {"gained_m": 0.1}}, **base}]
    sink = _Sink(EpisodeLog(tmp_path / EPISODES), None, 0, 3)
    for r in recs:
        sink(dict(r))
    sink.log.close()
    got = read_episodes(tmp_path / EPISODES)
    name = f"{FREEZES}/amco__held_out__seed0.json"
    assert got[0]["explanation"] == name and "freeze" not in got[0] and "explanation" not in got[1]
    assert json.loads((tmp_path / name).read_text()) == {"t": 11.5, "pose": [1.0, 2.0, 0.1]}
    name = f"{TIMEOUTS}/amco__held_out__seed2.json"  # a time-out's view travels the same way, into timeouts/
    assert got[2]["explanation"] == name and "timeout_view" not in got[2] and "freeze" not in got[2]
    assert json.loads((tmp_path / name).read_text()) == {"t": 12.0, "progress": {"gained_m": 0.1}}
    assert not (tmp_path / FREEZES / "amco__held_out__seed2.json").exists()
    (row,) = aggregate(got)
    assert row.failures["frozen"] == 1 and row.failures["timeout"] == 2 and row.failures["other"] == 0
    header, line = results_csv([row]).splitlines()
    cols = dict(zip(header.split(","), line.split(","), strict=True))
    assert cols["failures_frozen"] == "1" and cols["failures_timeout"] == "2"
