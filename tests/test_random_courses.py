"""The freeze hunt's random courses (issue 42 item 3): seeded, valid in the scenario schema, a feasible route from
start to goal, every kind of ground; and a one-course hunt with tools/hunt_freezes.py."""

from __future__ import annotations

import importlib.util
import math

import yaml
from amco_pybullet.random_courses import random_course, route_exists, write_courses
from amco_pybullet.scenario import load_library, parse_scenario

from .conftest import ROOT


def test_a_course_is_its_seed_and_index():
    lib = load_library()
    assert random_course(3, 5, library=lib) == random_course(3, 5, library=lib)
    assert random_course(3, 5, library=lib) != random_course(3, 6, library=lib) != random_course(4, 5, library=lib)
    assert random_course(3, 5, library=lib)["name"] == "random-3-005"


def test_every_course_is_valid_routable_and_the_set_covers_every_kind_of_ground():
    lib = load_library()
    seen = {"path": 0, "corner": 0, "look": 0, "obstacles": 0, "profile": 0}
    materials: set[str] = set()
    for k in range(40):
        c = random_course(11, k, library=lib)
        sc = parse_scenario(c, f"course {k}", lib)  # the schema's own checks
        start, goal = tuple(c["start"][:2]), tuple(c["goal"])
        assert route_exists(sc.bounds, start, goal, c["obstacles"])
        assert all(min(math.dist(o["at"], start), math.dist(o["at"], goal)) >= 1.0 for o in c["obstacles"])
        assert "water" not in {p["material"] for p in c["patches"]}
        materials |= {p["material"] for p in c["patches"]}
        seen["path"] += any(p["name"].startswith("path") for p in c["patches"])
        seen["corner"] += any(p["name"].endswith("corner") for p in c["patches"])
        seen["look"] += any("look" in p for p in c["patches"])
        seen["obstacles"] += bool(c["obstacles"])
        seen["profile"] += "profile" in c["lighting"]
    assert all(seen.values()), seen
    assert materials == set(lib) - {"water"}


def test_route_exists_sees_a_wall_and_its_gap():
    bounds = (-1.0, 6.0, -2.0, 2.0)
    wall = [{"kind": "boulder", "at": [3.0, y], "radius": 0.4} for y in (-2.0, -1.2, -0.4, 0.4, 1.2, 2.0)]
    assert not route_exists(bounds, (0.0, 0.0), (5.0, 0.0), wall)
    gap = [o for o in wall if o["at"][1] != 0.4 and o["at"][1] != -0.4]  # 2.4 m between centres 1.2 m apart: open
    assert route_exists(bounds, (0.0, 0.0), (5.0, 0.0), gap)


def test_courses_are_written_rerunnable(tmp_path):
    (path,) = write_courses(tmp_path, 1, 2)
    assert path.name == "random-2-000.yaml" and yaml.safe_load(path.read_text()) == random_course(2, 0)


def test_a_one_course_hunt_lists_what_did_not_reach_the_goal(tmp_path):
    spec = importlib.util.spec_from_file_location("hunt_freezes", ROOT / "tools" / "hunt_freezes.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    rows = tool.hunt(tmp_path / "h", 1, 0, ["inbuilt"], time_limit_s=2.0, executor="inline")
    # 2 s: no course's goal (8 m or more away) is within reach, so the one episode ran out of its time
    assert [(r["course"], r["method"], r["seed"], r["failure"]) for r in rows] == [
        ("random-0-000", "inbuilt", 0, "timeout")]
    md = (tmp_path / "h" / "hunt.md").read_text()
    assert md.startswith("# Freeze hunt: 1 episodes; 0 frozen, 0 stuck, 1 timeout")
    course = tmp_path / "h" / "eval" / "scenarios" / "random-0-000.yaml"  # written by the eval (--random 1 --seed 0)
    assert yaml.safe_load(course.read_text()) == random_course(0, 0)
    assert (tmp_path / "h" / "hunt.csv").read_text().splitlines()[0] == ",".join(tool.COLUMNS)
    again = tool.hunt(tmp_path / "h", 1, 0, ["inbuilt"], time_limit_s=2.0, executor="inline")  # resumed: nothing new
    assert again == rows
    assert len((tmp_path / "h" / "eval" / "episodes.jsonl").read_text().splitlines()) == 1
