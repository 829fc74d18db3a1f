"""`amco eval sweep` as a library: dotted paths into a scenario, the values, the derived scenarios, and the sweep
run as an eval with fake episodes (so these run in seconds): outputs per value × method, resume, refusals, stop."""

from __future__ import annotations

import csv
import shutil
from pathlib import Path

import pytest
import yaml

from amco_cli.core import files
from amco_cli.core.errors import UsageError
from amco_cli.evaluation import executors
from amco_cli.evaluation.episode_log import read_episodes
from amco_cli.evaluation.evaluate import EvalInterrupted, EvalPlan, run_eval
from amco_cli.evaluation.sweep import run_sweep
from amco_cli.evaluation.sweep_axis import axis_label
from amco_cli.evaluation.sweep_spec import locate, make_sweep, parse_values, set_value, validate

#: a small course: a named patch with physics, one without a physics mapping, a profile of light, an obstacle
TINY = {
    "name": "tiny", "description": "a short course", "bounds": [-2, 6, -2, 2], "base": "concrete",
    "start": [0, 0, 0], "goal": [1.5, 0], "time_limit_s": 4, "stuck_s": 10,
    "lighting": {"profile": [[0, 1000], [2, 50], [4, 30]]},
    "patches": [{"material": "mud", "rect": [1, 3, -2, 2], "name": "deep-mud", "physics": {"drag": 150.0}},
                {"material": "grass", "rect": [3, 6, -2, 2]}],
    "obstacles": [{"kind": "pole", "at": [4.0, 1.5]}],
}


@pytest.fixture()
def tiny(tmp_path) -> Path:
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(TINY, sort_keys=False))
    return path


def test_paths_address_keys_patches_by_name_and_list_items_by_index():
    data = yaml.safe_load(yaml.safe_dump(TINY))
    assert locate(data, "patches.deep-mud.physics.drag") == (data["patches"][0]["physics"], "drag", True)
    assert locate(data, "patches.grass1.material")[0] is data["patches"][1]  # the parser's own default name
    assert locate(data, "patches.1.rect")[0] is data["patches"][1]  # or its index
    assert locate(data, "lighting.profile.1.1") == (data["lighting"]["profile"][1], 1, True)
    assert locate(data, "obstacles.0.at.0") == (data["obstacles"][0]["at"], 0, True)
    # a leaf the base does not write (it inherits the material's) may be set under an existing mapping
    assert locate(data, "patches.deep-mud.physics.soil_depth") == (data["patches"][0]["physics"], "soil_depth", False)
    assert locate(data, "cell_m") == (data, "cell_m", False)
    set_value(data, "patches.deep-mud.physics.soil_depth", 0.05)
    set_value(data, "time_limit_s", 6.5)  # int → float is a number for a number
    assert data["patches"][0]["physics"] == {"drag": 150.0, "soil_depth": 0.05} and data["time_limit_s"] == 6.5


@pytest.mark.parametrize(("path", "message"), [
    ("patches.deep-mu.physics.drag",
     "--param patches.deep-mu.physics.drag: no 'deep-mu' in patches (names: deep-mud, grass1; or an index 0–1)"),
    ("patches.grass1.physics.soil_depth",
     "--param patches.grass1.physics.soil_depth: no 'physics' in patches.grass1 (keys: material, rect)"),
    ("lightin.lux", "--param lightin.lux: no 'lightin' in the scenario's top level (keys: name, description, "
                    "bounds, base, start, goal, time_limit_s, stuck_s, lighting, patches, obstacles)"),
    ("lighting.profile.3.1", "--param lighting.profile.3.1: no '3' in lighting.profile (an index 0–2)"),
    ("goal.0.x", "--param goal.0.x: goal.0 is a number (1.5), so it holds no 'x'"),
    ("patches..rect", "--param 'patches..rect': expected a dotted path, e.g. patches.deep-mud.physics.soil_depth"),
])
def test_an_unknown_path_names_the_missing_segment_and_the_choices(path, message):
    with pytest.raises(UsageError) as exc:
        locate(TINY, path)
    assert str(exc.value) == message


def test_values_follow_yaml_and_a_wrong_type_or_a_value_given_twice_is_refused(tiny):
    assert parse_values("0.05,2,true,sand,1e-3") == [0.05, 2, True, "sand", 0.001]
    assert parse_values(["0.1", "0.2,0.3"]) == [0.1, 0.2, 0.3]
    for values, needle in (("0.1,0.10", "--values: 0.1 is given twice (0.1, 0.10)"),
                           ("2,2.0", "--values: 2.0 is given twice"), ("", "--values: expected one or more"),
                           ("[1, 2]", "not valid YAML")):
        with pytest.raises(UsageError) as exc:
            parse_values(values)
        assert needle in str(exc.value) and "\n" not in str(exc.value)
    with pytest.raises(UsageError) as exc:
        make_sweep(str(tiny), ["patches.deep-mud.physics.drag"], "100,abc")
    assert str(exc.value) == ("--values abc: patches.deep-mud.physics.drag expects a number, 150.0 in the base "
                              "scenario; got the string 'abc'")
    with pytest.raises(UsageError) as exc:
        make_sweep(str(tiny), ["patches.deep-mud.material"], "true")
    assert str(exc.value) == ("--values true: patches.deep-mud.material expects a string, 'mud' in the base "
                              "scenario; got the boolean true")
    with pytest.raises(UsageError, match="tiny's light is a profile, which the simulator uses instead of lux"):
        make_sweep(str(tiny), ["lighting.lux"], "10,20")  # a sweep that would change nothing


def test_derived_scenarios_set_every_path_and_name_the_value(tiny):
    params = ["lighting.profile.1.1", "lighting.profile.2.1"]
    sweep, docs = make_sweep(str(tiny), params, "5,20.5")
    assert [(p.value, p.text, p.name, p.file) for p in sweep.points] == [
        (5, "5", "tiny@5", "scenarios/tiny@5.yaml"), (20.5, "20.5", "tiny@20.5", "scenarios/tiny@20.5.yaml")]
    assert docs[1]["lighting"]["profile"] == [[0, 1000], [2, 20.5], [4, 20.5]] and docs[1]["name"] == "tiny@20.5"
    assert {k: v for k, v in docs[1].items() if k not in ("lighting", "name")} == \
        {k: v for k, v in TINY.items() if k not in ("lighting", "name")}
    validate(sweep, docs)  # the simulator's parser reads them
    names, _ = make_sweep(str(tiny), ["description"], "a b,a/b")  # file names survive file systems, stay unique
    assert [p.file for p in names.points] == ["scenarios/tiny@0_a-b.yaml", "scenarios/tiny@1_a-b.yaml"]


def test_the_scenario_parser_refuses_a_value_out_of_range_naming_the_field(tiny):
    sweep, docs = make_sweep(str(tiny), ["patches.deep-mud.physics.soil_depth"], "0.1,-0.1")
    with pytest.raises(UsageError) as exc:
        validate(sweep, docs)
    assert str(exc.value) == ("--values -0.1: patches[0].physics.soil_depth: expected a number > 0 m, got -0.1 "
                              "(tiny with patches.deep-mud.physics.soil_depth = -0.1; patches.deep-mud.physics."
                              "soil_depth is a key tiny does not write)")


# ---- the sweep as an eval, with fake episodes -----------------------------------------------------------------


@pytest.fixture()
def episodes(monkeypatch) -> list:
    """Fake episodes: seed 0 reaches the goal, seed 1 gets stuck; the IMU energy per metre is 100 × the drag."""
    calls: list = []

    def run(self, spec):
        calls.append(spec.key)
        drag = yaml.safe_load(Path(spec.scenario).read_text())["patches"][0]["physics"]["drag"]
        ok = spec.seed % 2 == 0
        return {"method": spec.method, "scenario": spec.scenario, "seed": spec.seed, "success": ok,
                "failure": None if ok else "stuck", "error": None, "imu_energy_per_metre": 100.0 * drag + spec.seed,
                "duration_s": 3.0, "wall_s": 0.1, "time_limit_s": None,
                "track": {"every": 5, "x": [0.0], "y": [0.0], "gait": ["trot"]}}

    monkeypatch.setattr(executors.EpisodeRunner, "run", run)
    return calls


def _sweep(tiny: Path, out: Path, **kw):
    args = {"params": ["patches.deep-mud.physics.drag"], "values": "100,200", "methods": "inbuilt,pronav",
            "trials": 2, "out": out, "executor": "inline", "figures": False, **kw}
    return run_sweep(str(tiny), **args)


def test_a_sweep_runs_every_value_and_method_on_the_same_seeds(tmp_path, tiny, episodes):
    out = tmp_path / "s"
    run = _sweep(tiny, out)
    derived = [str((out / f"scenarios/tiny@{v}.yaml").resolve()) for v in ("100", "200")]
    assert episodes == [(m, s, seed) for seed in (0, 1) for s in derived for m in ("inbuilt", "pronav")]
    assert run.eval.ran == 8 and [(x.point.text, x.method) for x in run.rows] == \
        [("100", "inbuilt"), ("100", "pronav"), ("200", "inbuilt"), ("200", "pronav")]
    rows = list(csv.DictReader((out / "sweep.csv").open()))
    assert [(r["param"], r["value"], r["scenario"], r["method"], r["n"], r["successes"], r["failures_stuck"])
            for r in rows] == [("patches.deep-mud.physics.drag", v, f"tiny@{v}", m, "2", "1", "1")
                               for v in ("100", "200") for m in ("inbuilt", "pronav")]
    assert rows[0]["success_rate"] == "0.5" and float(rows[0]["success_ci_low"]) == pytest.approx(0.0945, abs=1e-4)
    assert float(rows[2]["imu_energy_per_metre_mean"]) == 20000.0 and rows[2]["imu_energy_per_metre_n"] == "1"
    stored = yaml.safe_load((out / "sweep.yaml").read_text())["sweep"]
    assert stored["params"] == ["patches.deep-mud.physics.drag"] and stored["values"] == [100, 200]
    assert [s["file"] for s in stored["scenarios"]] == ["scenarios/tiny@100.yaml", "scenarios/tiny@200.yaml"]
    derived_doc = yaml.safe_load((out / "scenarios/tiny@200.yaml").read_text())
    assert derived_doc["name"] == "tiny@200" and derived_doc["patches"][0]["physics"] == {"drag": 200}
    report = (out / "report.md").read_text()
    assert "# AMCO sweep: patches.deep-mud.physics.drag on tiny" in report
    assert "| 200 | ProNav (proprio only) | 1/2 = 50 %" in report
    assert "(figures/sweep.png)" in report and (out / "figures" / "sweep.png").stat().st_size > 10_000
    for name in ("results.csv", "scenarios.md", "eval.yaml", "config.yaml", "episodes.jsonl"):
        assert (out / name).is_file(), name
    assert out.resolve() not in files._LOCKS


def _refused(out: Path, episodes: list, **kw) -> str:
    before = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    episodes.clear()
    with pytest.raises(UsageError) as exc:
        run_sweep(resume=out, executor="inline", figures=False, **kw)
    assert episodes == [] and out.resolve() not in files._LOCKS
    assert {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()} == before
    assert "\n" not in str(exc.value)
    return str(exc.value)


def test_resume_runs_only_what_is_new_and_refuses_a_changed_sweep(tmp_path, tiny, episodes):
    out = tmp_path / "s"
    _sweep(tiny, out)
    episodes.clear()
    assert run_sweep(resume=out, executor="inline", figures=False).eval.ran == 0 and episodes == []
    assert "--values 100, 300 are not the sweep's (100, 200)" in _refused(out, episodes, values="100,300")
    assert "--param patches.deep-mud.physics.friction is not the sweep's (patches.deep-mud.physics.drag)" in \
        _refused(out, episodes, params=["patches.deep-mud.physics.friction"])
    assert "--methods inbuilt are not the sweep's (inbuilt, pronav)" in _refused(out, episodes, methods="inbuilt")
    assert "no --set or --config" in _refused(out, episodes, overrides=["planner.dt=0.2"])
    moved = tmp_path / "moved"
    shutil.copytree(out, moved)
    assert f"the sweep was started in {out.resolve()}" in _refused(moved, episodes)
    original = tiny.read_text()
    tiny.write_text(original.replace("time_limit_s: 4", "time_limit_s: 5"))
    assert f"the base scenario {tiny.resolve()} changed since the sweep started" in _refused(out, episodes)
    tiny.write_text(original)
    with pytest.raises(UsageError, match="a sweep directory"):  # its outputs are a sweep's
        run_eval(EvalPlan(["inbuilt"], ["flat"], [0]), resume=out, executor="inline")
    more = run_sweep(resume=out, values="100,200", trials=3, executor="inline", figures=False)
    assert more.eval.ran == 4 and {k[2] for k in episodes} == {2}  # the same values and methods on seed 2
    assert {x.row.n for x in more.rows} == {3}


def test_a_stopped_sweep_keeps_what_finished_and_an_episode_that_raises_is_recorded(tmp_path, tiny, monkeypatch):
    real = []

    def run(self, spec):
        if len(real) == 5:
            raise KeyboardInterrupt  # Ctrl-C in the sixth episode
        real.append(spec.key)
        if spec.seed == 0 and spec.method == "pronav" and spec.scenario.endswith("@200.yaml"):
            raise RuntimeError("the simulator exploded")
        return {"method": spec.method, "scenario": spec.scenario, "seed": spec.seed, "success": True, "failure": None,
                "error": None, "imu_energy_per_metre": 1.0, "duration_s": 3.0, "wall_s": 0.1, "time_limit_s": None}

    monkeypatch.setattr(executors.EpisodeRunner, "run", run)
    out = tmp_path / "s"
    with pytest.raises(EvalInterrupted) as exc:
        _sweep(tiny, out)
    assert exc.value.run.ran == 5 and exc.value.run.interrupted
    recs = read_episodes(out / "episodes.jsonl")
    assert len(recs) == 5 and sum(r["error"] is not None for r in recs) == 1
    rows = list(csv.DictReader((out / "sweep.csv").open()))  # over seed 0, the seed every value and method ran
    assert [(r["value"], r["method"], r["n"], r["errors"]) for r in rows] == [
        ("100", "inbuilt", "1", "0"), ("100", "pronav", "1", "0"), ("200", "inbuilt", "1", "0"),
        ("200", "pronav", "0", "1")]
    report = (out / "report.md").read_text()
    assert "stopped part-way" in report and "amco eval sweep --resume DIR" in report
    assert "| pronav | tiny@200 | 0 | RuntimeError: the simulator exploded |" in report
    assert out.resolve() not in files._LOCKS


@pytest.mark.parametrize("xs, scale", [([1.0, 5.0, 20.0, 1000.0], "log"), ([0.05, 0.1, 0.35], "linear")])
def test_sweep_figure_is_on_a_log_axis_over_two_decades(monkeypatch, tmp_path, xs, scale):
    """A light swept 1-1,000 lux is drawn on a log axis (the low values are where the curves turn); depths not."""
    from amco_cli.evaluation import figures

    seen = {}
    monkeypatch.setattr(figures, "_save", lambda fig, path, dpi: seen.update(scales={a.get_xscale() for a in fig.axes}))
    zeros = ([0.0] * len(xs), [0.0] * len(xs))
    line = figures.SweepLine("m", xs, [1.0] * len(xs), zeros, [500.0] * len(xs), zeros)
    figures.plot_sweep([line, line], tmp_path / "s.png", "p", "t")
    assert seen["scales"] == {scale}


@pytest.mark.parametrize("at", ["scenario", "eval.yaml", "commit"])
def test_a_sigterm_during_the_set_up_leaves_nothing_resume_cannot_read(tmp_path, tiny, episodes, monkeypatch, at):
    """SIGTERM while a sweep's scenarios are written (issue 45: 565 scenario files, no sweep.yaml, and --resume
    said "not a sweep directory"): the set-up is staged and committed as one, so nothing is left, not even a
    hidden stage; the lock is released; a new sweep on the same --out then runs."""
    from amco_cli.core.errors import Terminated
    from amco_cli.evaluation import plan as plan_mod
    from amco_cli.evaluation import sweep as sweep_mod
    from amco_cli.evaluation import sweep_spec

    real_write, real_plan, real_commit = sweep_spec.write_text, plan_mod._write_plan, sweep_mod.commit_stage
    written: list[str] = []

    def write_text(path, text):
        written.append(Path(path).name)
        if at == "scenario" and len(written) == 3:
            raise Terminated(15)
        real_write(path, text)

    def write_plan(*args, **kwargs):
        if at == "eval.yaml":
            raise Terminated(15)
        real_plan(*args, **kwargs)

    def commit_stage(*args, **kwargs):
        if at == "commit":
            raise Terminated(15)
        real_commit(*args, **kwargs)

    monkeypatch.setattr(sweep_spec, "write_text", write_text)
    monkeypatch.setattr(sweep_mod, "_write_plan", write_plan)
    monkeypatch.setattr(sweep_mod, "commit_stage", commit_stage)
    out = tmp_path / "runs" / "s"
    with pytest.raises(Terminated):
        _sweep(tiny, out, values=",".join(str(100 + 10 * k) for k in range(20)))
    assert episodes == [] and list((tmp_path / "runs").iterdir()) == [] and out.resolve() not in files._LOCKS
    monkeypatch.undo()
    run = _sweep(tiny, out)  # the --out is free again
    assert run.eval.ran == 8 and (out / "sweep.yaml").is_file() and not list(out.parent.glob(".*partial"))
    episodes.clear()
    assert run_sweep(resume=out, executor="inline", figures=False).eval.ran == 0 and episodes == []


@pytest.mark.parametrize("params, text", [
    (["patches.deep-mud.physics.soil_depth"], "firm layer under the deep mud (m)"),  # the published depth sweep
    (["patches.bog-1.physics.soil_depth", "patches.bog-2.physics.soil_depth"], "firm layer under bog 1 and bog 2 (m)"),
    (["lighting.profile.1.1", "lighting.profile.2.1"], "light at the profile's points 1 and 2 (lux)"),
    (["lighting.lux"], "light (lux)"),
    (["patches.mud.physics.friction"], "friction of the mud"),
    (["patches.a.physics.friction", "patches.b.physics.soil_depth"],  # two fields: no words for both, the paths
     "patches.a.physics.friction, patches.b.physics.soil_depth"),
    (["goal.0"], "goal.0"),
])
def test_the_sweep_axis_is_named_in_words_with_its_unit(params, text):
    assert axis_label(params) == text
