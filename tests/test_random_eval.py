"""`amco eval scenarios --random N --seed S` (issue 42 item 3): an eval on generated courses, written beside its
results and rerunnable; its resume reads them back; the same seed draws the same courses; one-line refusals."""

from __future__ import annotations

import json
import shutil
import sys

import pytest
import yaml
from amco_pybullet.random_courses import random_course

from amco_cli.app.cli import main
from amco_cli.evaluation.plan import random_spec
from amco_cli.evaluation.random_eval import course_text, draw_courses, write_courses

from .conftest import run_amco

#: one pytest-xdist worker runs this module: its module fixture is built once
pytestmark = pytest.mark.xdist_group("random_eval")

#: 2 courses × Inbuilt (no camera) × 1 trial, 2 simulated seconds each: no goal (8 m or more away) is reached
ARGS = ["eval", "scenarios", "--random", "2", "--seed", "0", "--methods", "inbuilt", "--trials", "1",
        "--set", "episode.time_limit_s=2"]


def _run_main(monkeypatch, capsys, *args: str) -> tuple[int, str]:
    monkeypatch.setattr(sys, "argv", ["amco", *args])
    with pytest.raises(SystemExit) as exit_:
        main()
    return int(exit_.value.code or 0), capsys.readouterr().err


def _one_line(code: int, err: str, needle: str) -> None:
    assert code == 2 and "Traceback" not in err and err.count("\n") == 1, err
    assert err.startswith("amco: error:") and needle in err, err


@pytest.fixture(scope="module")
def random_eval(tmp_path_factory):
    out = tmp_path_factory.mktemp("random") / "e"
    proc = run_amco(*ARGS, "--executor", "process", "--workers", "1", "--out", str(out), timeout=300)
    return out, proc


def test_an_eval_on_two_generated_courses(random_eval):
    out, proc = random_eval
    assert proc.returncode == 0, proc.stderr
    assert "2 episodes in" in proc.stdout and "scenarios/" in proc.stdout
    files = [(out / "scenarios" / f"random-0-00{k}.yaml").resolve() for k in (0, 1)]
    for k, f in enumerate(files):  # each course as the generator draws it, rerunnable alone
        assert yaml.safe_load(f.read_text()) == random_course(0, k)
    plan = yaml.safe_load((out / "eval.yaml").read_text())["plan"]
    assert plan["random"] == {"n": 2, "seed": 0} and plan["scenarios"] == [str(f) for f in files]
    recs = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert sorted((r["scenario"], r["method"], r["seed"], r["failure"]) for r in recs) == [
        (str(f), "inbuilt", 0, "timeout") for f in files]
    assert all(r["time_limit_s"] == 2.0 and r["error"] is None for r in recs)
    report = (out / "report.md").read_text()
    assert "## random-0-000" in report and "## random-0-001" in report
    assert "generated courses (`--random 2 --seed 0`)" in report


def test_its_resume_reads_the_courses_back(random_eval):
    out, proc = random_eval
    assert proc.returncode == 0, proc.stderr
    stamps = {f: f.stat().st_mtime_ns for f in (out / "scenarios").iterdir()}
    again = run_amco("eval", "scenarios", "--resume", str(out), "--executor", "inline")
    assert again.returncode == 0, again.stderr
    assert "0 episodes in" in again.stdout and "2 already recorded" in again.stdout
    more = run_amco("eval", "scenarios", "--resume", str(out), "--random", "2", "--seed", "0", "--trials", "2",
                    "--executor", "inline")  # the eval's own --random is accepted; --trials extends it
    assert more.returncode == 0, more.stderr
    assert "2 episodes in" in more.stdout and "2 already recorded" in more.stdout
    assert {f: f.stat().st_mtime_ns for f in (out / "scenarios").iterdir()} == stamps  # nothing drawn again
    recs = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert sorted(r["seed"] for r in recs) == [0, 0, 1, 1]


def test_the_same_seed_draws_the_same_courses(tmp_path):
    a, b = draw_courses(random_spec(3, 7)), draw_courses(random_spec(3, 7))
    assert a == b and len({d["name"] for d in a}) == 3
    assert draw_courses(random_spec(2, 7)) == a[:2]  # course k does not depend on how many are drawn
    assert draw_courses(random_spec(1, 8))[0] != a[0]
    pa, pb = write_courses(tmp_path / "a", random_spec(3, 7), a), write_courses(tmp_path / "b", random_spec(3, 7), b)
    assert [open(p, "rb").read() for p in pa] == [open(p, "rb").read() for p in pb]  # the same bytes
    assert open(pa[1], encoding="utf-8").read() == course_text(a[1], random_spec(3, 7), 1)


@pytest.mark.parametrize(("args", "needle"), [
    (["--random", "2", "--scenarios", "two_patch"],
     "--random 2 --seed 0 generates the eval's scenarios: give --scenarios or --random, not both"),
    (["--seed", "3"], "--seed 3 is the seed of the generated courses: use it with --random N"),
    (["--random", "0"], "--random 0: expected at least 1 course"),
    (["--random", "2", "--seed", "-1"], "--seed -1: expected an integer >= 0"),
    (["--random", "2", "--methods", "nope"], "unknown method 'nope'"),
])
def test_refusals_are_one_line_and_leave_nothing(tmp_path, monkeypatch, capsys, args, needle):
    _one_line(*_run_main(monkeypatch, capsys, "eval", "scenarios", *args, "--out", str(tmp_path / "e")), needle)
    assert not (tmp_path / "e").exists()


def test_resume_refusals_are_one_line(random_eval, tmp_path, monkeypatch, capsys):
    out, proc = random_eval
    assert proc.returncode == 0, proc.stderr

    def refused(where, *args: str, needle: str) -> None:
        _one_line(*_run_main(monkeypatch, capsys, "eval", "scenarios", "--resume", str(where), *args), needle)

    refused(out, "--random", "3", needle="--random 3 --seed 0 is not the eval's (--random 2 --seed 0)")
    refused(out, "--scenarios", "two_patch", needle="--scenarios: the eval runs the courses it generated")
    moved = tmp_path / "moved"
    shutil.copytree(out, moved)
    refused(moved, needle=f"the eval was started in {out.resolve()}")
    course = out / "scenarios" / "random-0-001.yaml"
    text = course.read_text()
    try:
        course.write_text(text.replace("time_limit_s: 60.0", "time_limit_s: 61.0"))
        refused(out, needle="is not the one the run started with (its file changed)")
        course.unlink()
        refused(out, needle="scenarios/random-0-001.yaml is missing")
    finally:
        course.write_text(text)
    named = tmp_path / "named"
    named.mkdir()
    (named / "eval.yaml").write_text(yaml.safe_dump({"plan": {"methods": ["inbuilt"], "scenarios": ["two_patch"],
                                                              "seeds": [0]}, "runs": []}))
    refused(named, "--random", "2", needle="the eval runs named scenarios, not generated courses")
