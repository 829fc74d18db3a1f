"""`amco eval scenarios`, the library: statistics against hand-computed values, episodes.jsonl, resume,
errors and dead workers (fake episodes, so these run in seconds), and the words of report.md."""

from __future__ import annotations

import json
import math
import os

import pytest

from amco_cli.evaluation import evaluate as ev
from amco_cli.evaluation import executors
from amco_cli.evaluation.evaluate import EpisodeLog, EpisodeSpec, EvalPlan, done_keys, read_episodes, run_eval
from amco_cli.evaluation.findings import findings, scenario_traits
from amco_cli.evaluation.report import _seed_list, write_all
from amco_cli.evaluation.results_table import aggregate, results_csv, t_interval, wilson_interval


def rec(method: str, scenario: str, seed: int, success: bool = True, failure: str | None = None,
        imu: float = 100.0, vib: float = 5.0, ntl: float = 1.1, error: str | None = None,
        gaits: tuple[str, ...] = ("trot", "trot", "crawl", "trot")) -> dict:
    """A record as a worker writes it (only what the report reads)."""
    r = {"method": method, "scenario": scenario, "seed": seed, "success": success,
         "failure": None if success else (failure or "timeout"), "error": error,
         "normalized_trajectory_length": ntl, "imu_energy_density": imu, "vibration_cost": vib,
         "duration_s": 30.0, "wall_s": 1.0, "time_limit_s": None, "xi_mean": 0.5,
         "track": {"every": 5, "x": [0.0, 1.0, 2.0, 3.0][: len(gaits)], "y": [0.0] * len(gaits), "gait": list(gaits)}}
    if error is not None:
        r = {k: r[k] for k in ("method", "scenario", "seed")} | {"success": False, "failure": "error", "error": error}
    return r


# ---- statistics ------------------------------------------------------------------------------------


def test_wilson_interval_against_hand_computed_values():
    # 8/10, z = 1.959964: centre (0.8 + z²/20)/(1 + z²/10) = 0.716740, half 0.226575
    lo, hi = wilson_interval(8, 10)
    assert lo == pytest.approx(0.490165, abs=1e-5) and hi == pytest.approx(0.943315, abs=1e-5)
    lo, hi = wilson_interval(0, 10)  # z²/(n + z²) = 3.841459 / 13.841459
    assert lo == 0.0 and hi == pytest.approx(0.277533, abs=1e-6)
    lo, hi = wilson_interval(10, 10)
    assert lo == pytest.approx(0.722467, abs=1e-6) and hi == 1.0
    assert all(math.isnan(v) for v in wilson_interval(0, 0))
    lo90, hi90 = wilson_interval(8, 10, 0.90)
    assert 0.490165 < lo90 and hi90 < 0.943315


def test_t_interval_against_hand_computed_values():
    # mean 2.5, s = 1.290994, t(0.975, 3) = 3.182446: half = 3.182446 · 1.290994 / 2 = 2.054260
    s = t_interval([1.0, 2.0, 3.0, 4.0])
    assert (s.mean, s.n) == (2.5, 4)
    assert s.low == pytest.approx(0.445740, abs=1e-5) and s.high == pytest.approx(4.554260, abs=1e-5)
    one = t_interval([7.0, math.nan])  # non-finite values are no values
    assert one.n == 1 and one.mean == 7.0 and math.isnan(one.low) and math.isnan(one.high)
    assert t_interval([]).n == 0 and math.isnan(t_interval([]).mean)


def test_aggregate_costs_over_successes_length_over_all_and_errors_apart():
    records = [
        rec("amco", "scenario1", 0, imu=10.0, vib=1.0, ntl=1.0),
        rec("amco", "scenario1", 1, imu=20.0, vib=3.0, ntl=1.2),
        rec("amco", "scenario1", 2, success=False, failure="sunk", imu=1e6, vib=1e6, ntl=0.4),
        rec("amco", "scenario1", 3, error="RuntimeError: boom"),
        rec("ganav", "scenario1", 0, success=False, failure="collided"),
    ]
    rows = aggregate(records, EvalPlan(["amco", "ganav"], ["scenario1"], [0, 1, 2, 3]))
    a, g = rows
    assert (a.method, a.n, a.errors, a.successes) == ("amco", 3, 1, 2)
    assert a.rate == pytest.approx(2 / 3)
    assert (a.success_low, a.success_high) == pytest.approx(wilson_interval(2, 3))
    assert a.imu.mean == 15.0 and a.imu.n == 2  # the failed trial's 1e6 is left out
    assert a.vib.mean == 2.0 and a.vib.half == pytest.approx(12.706205, rel=1e-6)  # t(0.975, 1) · √2 / √2
    assert a.ntl.mean == pytest.approx((1.0 + 1.2 + 0.4) / 3) and a.ntl.n == 3  # over every valid trial
    assert a.failures["sunk"] == 1 and sum(a.failures.values()) == 1
    assert a.gaits["crawl"] == pytest.approx(0.25) and a.gaits["amble"] == 0.0
    assert g.n == 1 and g.successes == 0 and g.imu.n == 0 and g.failures["collided"] == 1
    csv_text = results_csv(rows)
    header, line = csv_text.splitlines()[:2]
    cols = dict(zip(header.split(","), line.split(","), strict=True))
    assert cols["success_rate"] == "0.666667" and cols["imu_energy_density_mean"] == "15"
    assert cols["errors"] == "1" and cols["failures_sunk"] == "1" and cols["vibration_cost_n"] == "2"
    assert csv_text.splitlines()[2].split(",")[12] == ""  # ganav: no IMU mean without a success


# ---- episodes.jsonl ---------------------------------------------------------------------------------


def test_episode_log_appends_and_survives_a_torn_line(tmp_path):
    path = tmp_path / "episodes.jsonl"
    log = EpisodeLog(path)
    log.append(rec("amco", "s", 0) | {"imu_energy_density": math.nan})
    log.close()
    with path.open("a") as fh:
        fh.write('{"method": "amco", "scen')  # a crash in the middle of a write
    assert [r["seed"] for r in read_episodes(path)] == [0]
    log = EpisodeLog(path)  # the torn line goes before anything is appended after it
    log.append(rec("amco", "s", 1))
    log.close()
    lines = path.read_text().splitlines()
    assert len(lines) == 2 and json.loads(lines[0])["imu_energy_density"] is None
    assert [r["seed"] for r in read_episodes(path)] == [0, 1]


def test_done_keys_retry_errors_and_the_last_record_wins():
    records = [rec("amco", "s", 0), rec("amco", "s", 1, error="boom"), rec("ganav", "s", 0, error="boom"),
               rec("ganav", "s", 0)]
    assert done_keys(records) == {("amco", "s", 0), ("ganav", "s", 0)}


# ---- the eval loop, with fake episodes ----------------------------------------------------------------


def fake_run(calls: list | None = None, crash: set | None = None, fail: set | None = None):
    def run(self, spec: EpisodeSpec) -> dict:
        if calls is not None:
            calls.append(spec.key)
        if crash and spec.key in crash:
            os._exit(7)  # a worker that dies (segfault, OOM kill)
        if fail and spec.key in fail:
            raise RuntimeError("the simulator exploded")
        return rec(spec.method, spec.scenario, spec.seed, success=spec.seed % 2 == 0)

    return run


def test_resume_skips_recorded_episodes_and_retries_errored_ones(tmp_path, monkeypatch):
    calls: list = []
    monkeypatch.setattr(executors.EpisodeRunner, "run", fake_run(calls))
    plan = EvalPlan(["amco", "ganav"], ["flat"], [0, 1])
    first = run_eval(plan, out=tmp_path / "e", executor="inline", figures=False)
    assert (first.ran, first.skipped) == (4, 0)
    assert calls == [("amco", "flat", 0), ("ganav", "flat", 0), ("amco", "flat", 1), ("ganav", "flat", 1)]
    log = EpisodeLog(tmp_path / "e" / "episodes.jsonl")
    log.append(rec("ganav", "flat", 1, error="worker died"))  # its retry is due
    log.close()
    calls.clear()
    progress: list = []
    plan3 = ev.resume_plan(tmp_path / "e", trials=3)
    again = run_eval(plan3, resume=tmp_path / "e", executor="inline", figures=False,
                     progress=lambda d, t, r: progress.append((d, t)))
    assert calls == [("ganav", "flat", 1), ("amco", "flat", 2), ("ganav", "flat", 2)]
    assert (again.ran, again.skipped) == (3, 3)
    assert progress[0] == (3, 6) and progress[-1] == (6, 6)
    assert {(r.method, r.n, r.errors) for r in again.rows} == {("amco", 3, 0), ("ganav", 3, 0)}
    stored = (tmp_path / "e" / "eval.yaml").read_text()
    assert stored.count("executor: inline") == 2 and "- 2" in stored  # both runs; the seeds now 0–2
    calls.clear()
    nothing = run_eval(plan3, resume=tmp_path / "e", executor="inline", figures=False)
    assert calls == [] and nothing.ran == 0


def test_an_episode_that_raises_is_recorded_and_the_eval_goes_on(tmp_path):
    # real episodes in this process: a scenario that does not exist raises in the backend's reset
    plan = EvalPlan(["inbuilt"], ["no_such_scenario", "flat"], [0], overrides=["episode.time_limit_s=1"])
    run = run_eval(plan, out=tmp_path / "e", executor="inline", figures=False)
    recs = {r["scenario"]: r for r in read_episodes(tmp_path / "e" / "episodes.jsonl")}
    bad, good = recs["no_such_scenario"], recs["flat"]
    assert bad["failure"] == "error" and "unknown scenario 'no_such_scenario'" in bad["error"]
    assert "Traceback" in bad["traceback"]
    assert good["error"] is None and good["failure"] == "timeout" and good["duration_s"] == pytest.approx(1.0, abs=0.05)
    assert good["track"]["x"][-1] > good["track"]["x"][0] and len(good["track"]["x"]) == 11  # 51 steps: 0, 5, …, 50
    assert run.errors == 1 and run.ran == 2
    report = (tmp_path / "e" / "report.md").read_text()
    assert "Episodes that raised" in report and "unknown scenario" in report


def test_exceptions_and_a_dead_worker_cost_only_their_own_episode(tmp_path, monkeypatch):
    # fork: the workers inherit the fake episodes (spawned ones would import the real ones)
    monkeypatch.setattr(executors, "limit_threads", lambda: None)
    crash, fail = {("amco", "flat", 1)}, {("ganav", "flat", 2)}
    monkeypatch.setattr(executors.EpisodeRunner, "run", fake_run(crash=crash, fail=fail))
    plan = EvalPlan(["amco", "ganav"], ["flat"], [0, 1, 2])
    run = run_eval(plan, out=tmp_path / "e", executor="process", workers=2, start_method="fork", figures=False)
    recs = {(r["method"], r["seed"]): r for r in read_episodes(tmp_path / "e" / "episodes.jsonl")}
    assert len(recs) == 6 and run.ran == 6 and run.errors == 2
    assert recs[("amco", 1)]["error"] == "worker died (exit code 7) during this episode"
    assert recs[("ganav", 2)]["error"] == "RuntimeError: the simulator exploded"
    assert all(r["error"] is None for k, r in recs.items() if k not in (("amco", 1), ("ganav", 2)))
    assert {r["worker"] for r in recs.values() if r.get("worker")}  # records say which process ran them


def test_report_words_follow_the_numbers(tmp_path):
    plan = EvalPlan(["amco", "amco-no-reliability", "ganav", "pronav", "inbuilt"], ["scenario3", "scenario1"],
                    list(range(10)))
    records = []
    for seed in range(10):
        records += [
            rec("amco", "scenario3", seed, success=seed < 9, imu=100 + seed, vib=5.0 + seed % 2),
            rec("amco-no-reliability", "scenario3", seed, success=seed < 3, failure="collided", imu=300.0),
            rec("ganav", "scenario3", seed, success=seed < 2, failure="collided", imu=400.0 + seed),
            rec("pronav", "scenario3", seed, success=seed < 8, failure="sunk", imu=90.0 + seed, vib=9.0 + seed % 2),
            # scenario1: the inbuilt behaviour wins, and the report must say so
            rec("amco", "scenario1", seed, success=seed < 5, failure="sunk"),
            rec("inbuilt", "scenario1", seed, success=True, imu=50.0 + seed),
        ]
    out = tmp_path / "e"
    out.mkdir()
    log = EpisodeLog(out / "episodes.jsonl")
    for r in records:
        log.append(r)
    log.close()
    rows = write_all(out, plan, [{"executor": "inline", "workers": 1, "ran": 60, "wall_s": 12.0}])
    dark = scenario_traits("scenario3")
    assert dark.dark and not scenario_traits("scenario1").dark and scenario_traits("scenario1").hidden
    f3 = {f.expectation: f for f in findings("scenario3", [r for r in rows if r.scenario == "scenario3"], dark)}
    assert f3["AMCO has the highest success rate"].verdict == "agrees (not significant)"  # 9/10 vs pronav 8/10
    assert f3["without reliability AMCO suffers in the dark"].verdict == "agrees"  # 9/10 vs 3/10, p = 0.02
    assert f3["vision-only (GA-Nav) fails in the dark"].verdict == "agrees"
    assert "collided" in f3["vision-only (GA-Nav) fails in the dark"].ours
    assert f3["AMCO has the lowest IMU energy density"].verdict.startswith("disagrees")  # pronav's 94.5 < 104
    report = (out / "report.md").read_text()
    assert "## scenario3" in report and "## scenario1" in report and "## Ablations" in report
    assert "![scenario3" in report and "(figures/scenario3.png)" in report
    assert (out / "figures" / "scenario3.png").stat().st_size > 10_000
    s1 = report.split("## scenario1")[1].split("##")[0]
    assert "below Inbuilt (10/10)" in s1 and "AMCO's failures: 5 sunk" in s1 and "**disagrees**" in s1
    assert "**10/10 = 100 % [72 %, 100 %]**" in s1  # the best success rate in bold
    assert "Agreement with the paper's shape" in report


def test_a_stopped_eval_is_reported_on_the_seeds_every_method_ran(tmp_path):
    # seeds 0–1 complete, seed 2 has amco only (its ganav episode was running when the eval stopped), 3 not run
    plan = EvalPlan(["amco", "ganav"], ["flat"], [0, 1, 2, 3])
    out = tmp_path / "e"
    out.mkdir()
    log = EpisodeLog(out / "episodes.jsonl")
    for r in [rec("amco", "flat", 0, imu=100.0), rec("ganav", "flat", 0, imu=200.0),
              rec("amco", "flat", 1, imu=110.0), rec("ganav", "flat", 1, imu=210.0, error="RuntimeError: x"),
              rec("amco", "flat", 2, imu=900.0)]:
        log.append(r)
    log.close()
    rows = {r.method: r for r in write_all(out, plan, [{"executor": "inline", "ran": 5, "wall_s": 3.0}], figures=False)}
    assert rows["amco"].n == 2 and rows["amco"].metrics["imu_energy_density"].mean == 105.0  # seed 2's 900 left out
    assert rows["ganav"].n == 1 and rows["ganav"].errors == 1  # an episode that raised still completes its seed
    report = (out / "report.md").read_text()
    assert ("the tables are over the 2 of 4 seeds on which every method ran every scenario (seeds 0–1)" in report
            and "left out of them: 1 record of seed 2 (kept in episodes.jsonl); seed 3 not run" in report)
    assert len(read_episodes(out / "episodes.jsonl")) == 5  # nothing is removed from the records
    # a complete eval, or one that has no complete seed yet, says nothing of the kind
    plan2 = EvalPlan(["amco", "ganav"], ["flat"], [0, 1])
    write_all(out, plan2, [], figures=False)
    assert "stopped part-way" not in (out / "report.md").read_text()
    assert _seed_list([0, 1, 2, 3, 4, 5, 7, 9, 10]) == "0–5, 7, 9–10"


def test_results_csv_carries_every_metric_with_its_interval():
    import csv
    import io

    recs = [{**rec("amco", "flat", s), "imu_energy_per_metre": 10.0 + s, "path_length_m": 9.0} for s in range(3)]
    recs.append({**rec("amco", "flat", 3, success=False), "imu_energy_per_metre": 99.0, "path_length_m": 3.0})
    rows = list(csv.DictReader(io.StringIO(results_csv(aggregate(recs)))))
    r = rows[0]
    for name in ("imu_energy_per_metre", "path_length_m", "imu_energy_density", "normalized_trajectory_length"):
        assert {f"{name}_mean", f"{name}_ci_low", f"{name}_ci_high", f"{name}_n"} <= set(r)
    assert float(r["imu_energy_per_metre_mean"]) == 11.0 and r["imu_energy_per_metre_n"] == "3"  # successes only
    assert float(r["path_length_m_mean"]) == 7.5 and r["path_length_m_n"] == "4"  # all valid trials


def test_report_prints_the_papers_numbers_and_both_readings():
    from amco_cli.evaluation.paper import paper_row
    from amco_cli.evaluation.report import scenario_table

    assert paper_row("amco", "/x/configs/scenarios/scenario1.yaml") == (100, 1.171, 13928, 9.3)
    assert paper_row("inbuilt", "scenario3") == (None, None, None, None) and paper_row("amco", "flat") is None
    recs = [{**rec("amco", "scenario1", s), "imu_energy_per_metre": 7.0, "vibration_cost_trot_reference": 9.0}
            for s in range(2)]
    table = scenario_table(aggregate(recs))
    assert "IMU energy per metre" in table and "vibration cost (trot ref.)" in table
    assert "100 · 1.171 · 13928 · 9.3" in table and "| 7.00 ± 0.00 |" in table and "| 9.00 ± 0.00 |" in table


def test_ground_truth_is_pooled_per_region_and_explains_a_disagreement():
    from amco_cli.evaluation.findings import Traits
    from amco_cli.evaluation.report import ground_table

    def g(s, sink, slip, share):
        return {"s": s, "sinkage_m": sink, "slip_mps": slip, "gait_share": share}

    amble, trot = {"trot": 0.0, "crawl": 0.0, "amble": 1.0}, {"trot": 1.0, "crawl": 0.0, "amble": 0.0}
    recs = [
        {**rec("amco", "x", 0, imu=200.0), "ground": {"wet-sand": g(10.0, 0.06, 0.3, amble)}},
        {**rec("amco", "x", 1, imu=210.0), "ground": {"wet-sand": g(30.0, 0.02, 0.1, trot)}},
        {**rec("ganav", "x", 0, imu=100.0), "ground": {"wet-sand": g(8.0, 0.03, 0.2, trot)}},
        {**rec("ganav", "x", 1, imu=110.0), "ground": {"wet-sand": g(8.0, 0.03, 0.2, trot)}},
    ]
    rows = aggregate(recs)
    a = rows[0].ground["wet-sand"]
    # by hand: 40 s over 2 trials; sinkage (10·0.06 + 30·0.02)/40 = 0.03; slip (3 + 3)/40 = 0.15; amble 10/40
    assert a["s"] == 20.0 and a["sinkage_m"] == pytest.approx(0.03) and a["slip_mps"] == pytest.approx(0.15)
    assert a["gait_share"] == {"trot": 0.75, "crawl": 0.0, "amble": 0.25}
    table = ground_table(rows)
    assert "| wet-sand | 20.0 s · 75 / 0 / 25 · 3.0 cm · 0.15 m/s | 8.0 s · 100 / 0 / 0 · 3.0 cm · 0.20 m/s |" in table
    f = {x.expectation: x for x in findings("x", rows, Traits("x"))}
    ours = f["AMCO has the lowest IMU energy density"].ours
    assert f["AMCO has the lowest IMU energy density"].verdict.startswith("disagrees")
    assert "on wet-sand: AMCO 20.0 s, 75 % trot, sinkage 3.0 cm, slip 0.15 m/s vs GA-Nav 8.0 s" in ours
    assert ground_table(aggregate([rec("amco", "x", 0)])) is None  # no truth (a robot, a log): no table


def test_cpu_time_is_carried_beside_wall_time():
    import csv
    import io

    from amco_cli.evaluation.report import _cpu_line

    recs = [{**rec("amco", "flat", s), "wall_s": 30.0, "cpu_s": 12.0 + 2 * s} for s in range(3)]  # CPU 12, 14, 16
    rows = aggregate(recs)
    (r,) = list(csv.DictReader(io.StringIO(results_csv(rows))))
    assert float(r["wall_s_mean"]) == 30.0 and float(r["cpu_s_mean"]) == 14.0
    assert "cpu_s_mean" not in {k for k in r if k.startswith("cpu_s_") and k != "cpu_s_mean"}  # not a metric
    assert _cpu_line(rows) == ("- episode time: 90 s wall, 42 s CPU in the workers (wall / CPU 2.14: above 1 an "
                               "episode waited for a core, as on a shared or oversubscribed host)")
    assert _cpu_line(aggregate([rec("amco", "flat", 0)])) is None  # records from before: no line


# ---- the report's words (issue 43, item 4) --------------------------------------------------------------------


def _quick_like(tmp_path):
    """What `eval --quick` left: one trial each on scenario1, AMCO fell, GA-Nav and Inbuilt reached the goal."""
    plan = EvalPlan(["amco", "ganav", "inbuilt"], ["scenario1"], [0], quick=True)
    out = tmp_path / "e"
    out.mkdir()
    log = EpisodeLog(out / "episodes.jsonl")
    for r in (rec("amco", "scenario1", 0, success=False, failure="fallen"), rec("ganav", "scenario1", 0, imu=90.0),
              rec("inbuilt", "scenario1", 0, imu=80.0)):
        log.append(r)
    log.close()
    write_all(out, plan, [{"executor": "inline", "workers": 1, "ran": 3, "wall_s": 3.0}], figures=False)
    return (out / "report.md").read_text()


def test_a_claim_reads_the_papers_claim_our_figure_the_verdict(tmp_path):
    report = _quick_like(tmp_path)
    # never the paper's claim stated as a fact and contradicted in the same sentence
    assert "AMCO has the highest success rate: AMCO reached" not in report
    assert ("The paper: AMCO has the highest success rate. Ours: AMCO reached the goal in 0/1 trial, below "
            "GA-Nav (1/1), Inbuilt (1/1)") in report
    assert "Verdict: **disagrees (not significant)**." in report
    assert "| scenario | the paper's claim | our figure | verdict |" in report
    row = next(line for line in report.splitlines() if line.startswith("| scenario1 | AMCO has the highest"))
    assert row.endswith("| disagrees (not significant) |")
    assert "0/1 trials" not in report and "1/1 trials" not in report


def test_counts_are_singular_or_plural_as_they_are():
    from amco_cli.evaluation.findings import Finding, Traits, _paragraph
    from amco_cli.evaluation.report import tally_line

    one = [Finding("s", "AMCO has the highest success rate", "AMCO reached the goal in 0/1 trial",
                   "disagrees (not significant)")]
    text = _paragraph(Traits("s"), one)
    assert ("Of 1 expectation checked, 0 agree with the paper's shape and 1 does not; 1 of these is within what "
            "chance gives") in text
    two = [*one, Finding("s", "x", "y", "agrees")]
    assert "Of 2 expectations checked, 1 agrees with the paper's shape and 1 does not; 1 of these is" in \
        _paragraph(Traits("s"), two)
    assert tally_line(1, 0, 0, 1) == "In all: 0 of 1 expectation agree (0 significantly), 1 disagrees."
    assert tally_line(5, 1, 1, 2) == ("In all: 1 of 5 expectations agrees (1 significantly), 2 disagree, the other 2 "
                                      "are ties or not measurable.")
    assert tally_line(3, 2, 1, 0).endswith("0 disagree, the other is a tie or not measurable.")


# ---- a live line while episodes run (issue 43, item 5) --------------------------------------------------------


def test_a_running_episode_reports_its_simulated_time(tmp_path, monkeypatch):
    monkeypatch.setattr(executors, "TICK_S", 0.0)  # every control step
    heard: list = []
    plan = EvalPlan(["inbuilt"], ["flat"], [0], overrides=["episode.time_limit_s=1"])
    run_eval(plan, out=tmp_path / "e", executor="inline", figures=False,
             running=lambda spec, t: heard.append((spec.key, t)))
    assert heard and {k for k, _ in heard} == {("inbuilt", "flat", 0)}
    ts = [t for _, t in heard]
    assert ts == sorted(ts) and ts[-1] == pytest.approx(1.0, abs=0.05)


def test_process_workers_send_their_episodes_time(tmp_path, monkeypatch):
    monkeypatch.setattr(executors, "limit_threads", lambda: None)

    def run(self, spec, tick=None):
        for t in (1.0, 2.0):
            tick(spec, t)
        return rec(spec.method, spec.scenario, spec.seed)

    monkeypatch.setattr(executors.EpisodeRunner, "run", run)
    heard: list = []
    plan = EvalPlan(["amco", "ganav"], ["flat"], [0])
    r = run_eval(plan, out=tmp_path / "e", executor="process", workers=2, start_method="fork", figures=False,
                 running=lambda spec, t: heard.append((spec.method, t)))
    assert r.ran == 2 and r.errors == 0
    assert sorted(heard) == [("amco", 1.0), ("amco", 2.0), ("ganav", 1.0), ("ganav", 2.0)]


def test_the_eval_line_shows_what_runs_and_what_ended():
    import io

    from rich.console import Console

    from amco_cli.app.cli import EvalProgress
    from amco_cli.app.console import progress_bar

    shown = EvalProgress(progress_bar(Console(file=io.StringIO())), 4)
    shown.report(0, 4, None)
    shown.running(EpisodeSpec("amco", "scenario1", 0), 35.2)
    shown.running(EpisodeSpec("ganav", "scenario1", 0), 40.0)
    assert shown.item() == "running: amco · scenario1 · seed 0 t 35 s, ganav · scenario1 · seed 0 t 40 s"
    shown.report(1, 4, rec("ganav", "scenario1", 0))
    assert shown.item() == "running: amco · scenario1 · seed 0 t 35 s  last: ganav · scenario1 · seed 0: goal"
    shown.prog.stop()
