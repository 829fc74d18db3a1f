"""`amco eval scenarios --resume DIR` goes on only with the inputs the eval started with (issue 33): a config file,
a method preset or a scenario file edited since is refused in one line naming what changed, before any episode
runs (fake episodes, so these run in seconds)."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import pytest
import yaml

from amco_cli.core import files
from amco_cli.core.errors import UsageError
from amco_cli.evaluation import evaluate as ev
from amco_cli.evaluation import executors
from amco_cli.evaluation.evaluate import EvalPlan, run_eval
from amco_cli.evaluation.plan import _show, first_difference

from .conftest import ROOT


@pytest.fixture()
def episodes(monkeypatch) -> list:
    """Every episode is a fake one that only says it ran (the check comes before any)."""
    calls: list = []

    def run(self, spec):
        calls.append(spec.key)
        return {"method": spec.method, "scenario": spec.scenario, "seed": spec.seed, "success": True, "failure": None,
                "error": None, "normalized_trajectory_length": 1.0, "imu_energy_density": 1.0, "vibration_cost": 1.0,
                "duration_s": 1.0, "wall_s": 0.1, "time_limit_s": None, "track": {"every": 5, "x": [0.0], "y": [0.0],
                                                                                   "gait": ["trot"]}}

    monkeypatch.setattr(executors.EpisodeRunner, "run", run)
    return calls


def _start(tmp_path: Path, plan: EvalPlan) -> Path:
    out = tmp_path / "e"
    run_eval(plan, out=out, executor="inline", figures=False)
    return out


def _refused(out: Path, plan: EvalPlan, episodes: list) -> str:
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    episodes.clear()
    with pytest.raises(UsageError) as exc:
        run_eval(plan, resume=out, executor="inline", figures=False)
    assert episodes == []  # refused before any episode ran
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before  # and before anything was written
    assert out.resolve() not in files._LOCKS
    msg = str(exc.value)
    assert "\n" not in msg
    return msg


def test_an_edited_config_file_is_refused_naming_the_key_and_both_values(tmp_path, episodes):
    config = tmp_path / "mine.yaml"
    config.write_text("planner: {dt: 0.1}\n")
    out = _start(tmp_path, EvalPlan(["inbuilt"], ["flat"], [0], config_files=[str(config)]))
    config.write_text("planner: {dt: 0.2}\n")
    msg = _refused(out, ev.resume_plan(out), episodes)
    assert msg == (f"--resume {out}: config key 'planner.dt' is 0.1 in the run, 0.2 now; "
                   "resume with the run's config or start a new run")
    config.write_text("planner: {dt: 0.1}\n")  # put back: the eval goes on
    again = run_eval(ev.resume_plan(out, trials=2), resume=out, executor="inline", figures=False)
    assert again.ran == 1 and episodes == [("inbuilt", "flat", 1)]


def test_the_cli_says_it_in_one_line(tmp_path, episodes, monkeypatch, capsys):
    from amco_cli.app.cli import main

    config = tmp_path / "mine.yaml"
    config.write_text("episode: {time_limit_s: 5}\n")
    out = _start(tmp_path, EvalPlan(["inbuilt"], ["flat"], [0], config_files=[str(config)]))
    config.write_text("episode: {time_limit_s: 7}\n")
    monkeypatch.setattr(sys, "argv", ["amco", "eval", "scenarios", "--resume", str(out), "--executor", "inline"])
    with pytest.raises(SystemExit) as exit_:
        main()
    err = capsys.readouterr().err.strip()
    assert exit_.value.code == 2 and "\n" not in err and "Traceback" not in err, err
    assert "config key 'episode.time_limit_s' is 5.0 in the run, 7.0 now" in err


def test_an_edited_method_preset_is_refused(tmp_path, episodes):
    preset = tmp_path / "mine.yaml"
    preset.write_text("method: {name: mine, use_reliability: false, maps: [], surface: false, gait: trot}\n")
    out = _start(tmp_path, EvalPlan([str(preset)], ["flat"], [0]))
    preset.write_text("method: {name: mine, use_reliability: false, maps: [general], surface: true, gait: trot}\n")
    msg = _refused(out, ev.resume_plan(out), episodes)
    assert f"method '{preset}': config key 'method.maps' is [] in the run, [\"general\"] now" in msg


def test_an_edited_scenario_file_is_refused(tmp_path, episodes):
    scenario = tmp_path / "flat.yaml"
    shutil.copy(ROOT / "configs" / "scenarios" / "flat.yaml", scenario)
    out = _start(tmp_path, EvalPlan(["inbuilt"], [str(scenario)], [0]))
    scenario.write_text(scenario.read_text().replace("goal: [10, 0]", "goal: [12, 0]"))
    msg = _refused(out, ev.resume_plan(out), episodes)
    assert f"scenario '{scenario}' is not the one the run started with" in msg


def test_unchanged_inputs_go_on_and_what_a_resume_adds_is_recorded(tmp_path, episodes):
    out = _start(tmp_path, EvalPlan(["inbuilt"], ["flat"], [0]))
    inputs = yaml.safe_load((out / "eval.yaml").read_text())["inputs"]
    assert set(inputs["methods"]) == {"inbuilt"} and set(inputs["scenarios"]) == {"flat"}
    assert inputs["methods"]["inbuilt"]["method.name"] == "inbuilt"
    episodes.clear()
    run_eval(ev.resume_plan(out, methods="inbuilt,ganav"), resume=out, executor="inline", figures=False)
    assert episodes == [("ganav", "flat", 0)]
    inputs = yaml.safe_load((out / "eval.yaml").read_text())["inputs"]
    assert set(inputs["methods"]) == {"inbuilt", "ganav"}


def test_an_eval_from_before_the_inputs_were_recorded_checks_its_config(tmp_path, episodes):
    out = _start(tmp_path, EvalPlan(["inbuilt"], ["flat"], [0]))
    data = yaml.safe_load((out / "eval.yaml").read_text())
    del data["inputs"]
    (out / "eval.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    run_eval(ev.resume_plan(out, trials=2), resume=out, executor="inline", figures=False)
    assert "inputs" in yaml.safe_load((out / "eval.yaml").read_text())  # recorded from now on
    conf = yaml.safe_load((out / "config.yaml").read_text())
    del conf["backend"]["spot"]  # another backend's section (installed since) does not count
    conf["planner"]["dt"] = 0.3
    (out / "config.yaml").write_text(yaml.safe_dump(conf, sort_keys=False))
    assert "config key 'planner.dt' is 0.3 in the run, 0.1 now" in _refused(out, ev.resume_plan(out), episodes)
    (out / "config.yaml").unlink()
    assert "no config.yaml" in _refused(out, ev.resume_plan(out), episodes)


def test_the_first_difference_and_how_it_is_shown():
    nan = float("nan")
    assert first_difference({"a": nan, "b": [1, nan], "c": 1}, {"a": nan, "b": [1, nan], "c": 1.0}) is None
    assert first_difference({"a": 1, "b": True}, {"a": 1, "b": 1}) == ("b", True, 1)
    key, then, now = first_difference({"a": 1}, {"a": 1, "z": "x"})
    assert key == "z" and _show(then) == "absent" and _show(now) == "'x'"
    assert _show("y" * 100) == "'" + "y" * 36 + "..." and len(_show(list(range(50)))) == 40


def test_a_scenario_that_did_not_load_is_recorded_once_it_does(tmp_path, episodes):
    out = _start(tmp_path, EvalPlan(["inbuilt"], ["flat", str(tmp_path / "later.yaml")], [0]))
    assert yaml.safe_load((out / "eval.yaml").read_text())["inputs"]["scenarios"][str(tmp_path / "later.yaml")] is None
    shutil.copy(ROOT / "configs" / "scenarios" / "flat.yaml", tmp_path / "later.yaml")
    run_eval(ev.resume_plan(out), resume=out, executor="inline", figures=False)  # not refused: nothing ran on it
    assert yaml.safe_load((out / "eval.yaml").read_text())["inputs"]["scenarios"][str(tmp_path / "later.yaml")]


def test_damaged_inputs_are_a_data_error_naming_eval_yaml(tmp_path, episodes):
    from amco_cli.core.errors import DataError

    out = _start(tmp_path, EvalPlan(["inbuilt"], ["flat"], [0]))
    data = yaml.safe_load((out / "eval.yaml").read_text())
    data["inputs"] = ["not", "a", "mapping"]
    (out / "eval.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(DataError, match=r"eval\.yaml: inputs: expected"):
        run_eval(ev.resume_plan(out), resume=out, executor="inline", figures=False)
    assert out.resolve() not in files._LOCKS
