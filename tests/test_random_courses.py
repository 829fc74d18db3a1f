"""The freeze hunt's random courses (issue 42 item 3): seeded, valid in the scenario schema, a feasible route from
start to goal, every kind of ground; and a one-course hunt with tools/hunt_freezes.py."""

from __future__ import annotations

import importlib.util
import json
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


def _hunt_tool():
    spec = importlib.util.spec_from_file_location("hunt_freezes", ROOT / "tools" / "hunt_freezes.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    return tool


def test_a_one_course_hunt_lists_what_did_not_reach_the_goal(tmp_path):
    tool = _hunt_tool()
    rows = tool.hunt(tmp_path / "h", 1, 0, ["inbuilt"], time_limit_s=2.0, executor="inline")
    # 2 s: no course's goal (8 m or more away) is within reach, so the one episode ran out of its time
    assert [(r["course"], r["method"], r["seed"], r["failure"]) for r in rows] == [
        ("random-0-000", "inbuilt", 0, "timeout")]
    (row,) = rows  # explained: the eval wrote its view into timeouts/, the row reads its J term and last seconds
    assert row["explanation"] == "timeouts/inbuilt__random-0-000__seed0.json"
    view = json.loads((tmp_path / "h" / "eval" / row["explanation"]).read_text())
    assert row["gained_10s_m"] == round(view["progress"]["gained_m"], 3) and row["path_10s_m"] > 0
    assert row["dominant_term"].split()[0] in ("goal", "heading", "obs", "sur") and row["gaits_10s"]
    md = (tmp_path / "h" / "hunt.md").read_text()
    assert md.startswith("# Freeze hunt: 1 episodes; 0 frozen, 0 stuck, 1 timeout")
    assert f"| {row['dominant_term']} | {row['gained_10s_m']:+.2f} m gained in 2 s, path " in md
    course = tmp_path / "h" / "eval" / "scenarios" / "random-0-000.yaml"  # written by the eval (--random 1 --seed 0)
    assert yaml.safe_load(course.read_text()) == random_course(0, 0)
    assert (tmp_path / "h" / "hunt.csv").read_text().splitlines()[0] == ",".join(tool.COLUMNS)
    again = tool.hunt(tmp_path / "h", 1, 0, ["inbuilt"], time_limit_s=2.0, executor="inline")  # resumed: nothing new
    assert again == rows
    assert len((tmp_path / "h" / "eval" / "episodes.jsonl").read_text().splitlines()) == 1


def test_the_hunt_names_the_dominant_term_of_j_and_the_last_seconds():
    tool = _hunt_tool()
    best = {"J": 5.0, "J_goal": 1.0, "J_heading": 0.2, "J_obs": 0.3, "J_sur": 3.5}
    view = {"dwa": {"evaluated": True, "best": [best, {**best, "J_goal": 9.0}]},
            "progress": {"window_s": 10.0, "gained_m": 0.01234, "path_m": 0.05, "v_mean": 0.011, "omega_abs_mean": 0.4,
                         "gaits": {"trot": 0.75, "crawl": 0.25}}}
    cols = tool.view_columns(view)  # the best sample (the first) only: sur holds J, 70 %
    assert cols == {"dominant_term": "sur 70%", "window_10s_s": 10.0, "gained_10s_m": 0.012, "path_10s_m": 0.05,
                    "v_mean_10s": 0.011, "omega_abs_mean_10s": 0.4, "gaits_10s": "trot 75% crawl 25%"}
    view["dwa"]["evaluated"] = False  # the rotate rule turned that step: the DWA's last best, marked so
    assert tool.dominant_term(view) == "rotating; sur 70%"
    assert tool.dominant_term({"dwa": None}) == "" and tool.view_columns(None)["gained_10s_m"] == ""
    assert tool.view_columns({"dwa": {"best": [best]}})["gained_10s_m"] == ""  # a freeze's view: no progress
