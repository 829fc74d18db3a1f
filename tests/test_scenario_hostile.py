"""Hostile scenario files (issue 33): every value is checked before anything is built, and a bad one is ONE line
naming the file and the key and what was expected: never a traceback, a hang or a silent accept."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
import yaml
from amco_pybullet.scenario import (
    MAX_GRID_CELLS,
    MAX_OBSTACLES,
    grid_cells,
    load_library,
    load_scenario,
    parse_scenario,
    single_terrain,
)

from amco_cli.core.errors import DataError
from amco_cli.core.resources import project_root

LIB = load_library()
NAN, INF = math.nan, math.inf
FILE = "hostile.yaml"


def base(**changes: object) -> dict:
    doc = {"name": "hostile", "bounds": [-3, 20, -5, 5], "base": "concrete", "start": [0, 0, 0], "goal": [16, 0]}
    doc.update(changes)
    return doc


def rejects(doc: dict, *words: str) -> str:
    """The one-line DataError parse_scenario gives, checked to name the file and each of ``words``."""
    with pytest.raises(DataError) as exc:
        parse_scenario(doc, FILE, LIB)
    msg = str(exc.value)
    assert msg.startswith(f"{FILE}: ") and "\n" not in msg and len(msg) < 300, msg
    for w in words:
        assert w in msg, (w, msg)
    return msg


def pole(**kw: object) -> dict:
    return {"kind": "pole", "at": [2, 0], **kw}


SHIPPED = sorted((project_root() / "configs" / "scenarios").glob("*.yaml"))


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_every_shipped_scenario_still_loads(path: Path):
    assert SHIPPED
    sc = load_scenario(str(path), LIB)
    assert grid_cells(sc.bounds, sc.cell_m) < MAX_GRID_CELLS / 5  # comfortably inside the limit
    assert len(sc.obstacles) < MAX_OBSTACLES / 50


def test_single_terrain_courses_still_parse():
    for material in LIB:
        parse_scenario(single_terrain(material), f"terrain:{material}", LIB)


# ---- tracebacks before ------------------------------------------------------------------------------------------
def test_infinite_bounds_name_bounds():
    rejects(base(bounds=[-3, INF, -5, 5]), "bounds", "finite numbers")


def test_nan_bounds_name_bounds_not_the_start():
    msg = rejects(base(bounds=[-3, NAN, -5, 5]), "bounds", "finite numbers")
    assert "start" not in msg


def test_obstacle_radius_not_a_number():
    rejects(base(obstacles=[pole(radius="big")]), "obstacles[0].radius", "expected a number", "'big'")


def test_obstacle_radius_negative_or_zero():
    rejects(base(obstacles=[pole(radius=-1)]), "obstacles[0].radius", "(0, ")
    rejects(base(obstacles=[pole(radius=0)]), "obstacles[0].radius")


def test_obstacle_height_checked():
    rejects(base(obstacles=[pole(height=-2)]), "obstacles[0].height")
    rejects(base(obstacles=[pole(height=1e9)]), "obstacles[0].height", "100")
    rejects(base(obstacles=[pole(height=NAN)]), "obstacles[0].height", "finite")


def test_a_1e9_m_world_is_refused():
    rejects(base(bounds=[-1e9, 1e9, -1e9, 1e9]), "bounds", "10,000 m")


def test_a_world_beyond_the_grid_cell_limit_is_refused():
    rejects(base(bounds=[-3, 5000, -50, 50]), "bounds", "grid cells", f"{MAX_GRID_CELLS:,}")


def test_a_microscopic_cell_is_refused():
    rejects(base(cell_m=1e-6), "cell_m", "grid cells", f"{MAX_GRID_CELLS:,}")


def test_cell_m_checked():
    rejects(base(cell_m=0), "cell_m", "> 0")
    rejects(base(cell_m=NAN), "cell_m", "finite")


# ---- hangs before -----------------------------------------------------------------------------------------------
def test_ten_thousand_poles_are_refused_with_the_limit():
    rejects(base(obstacles=[pole()] * 10_000), "obstacles", "10,000", f"at most {MAX_OBSTACLES:,}")


def test_the_obstacle_limit_itself_parses():
    sc = parse_scenario(base(obstacles=[pole()] * MAX_OBSTACLES), FILE, LIB)
    assert len(sc.obstacles) == MAX_OBSTACLES


def test_too_many_patches_and_light_points():
    rejects(base(patches=[{"material": "sand", "rect": [0, 1, 0, 1]}] * 5000), "patches", "at most")
    profile = [[x / 1000, 100] for x in range(5000)]
    rejects(base(lighting={"profile": profile}), "lighting.profile", "at most")


def test_patches_cutting_the_ground_into_too_many_bodies_fail_before_building():
    """A lattice of thin strips parses (few patches) but would be ~10,000 ground bodies: the world refuses it
    before it creates any body."""
    import pybullet as p
    from amco_pybullet.world import MAX_GROUND_RECTS, World

    strips = [{"material": "sand", "rect": [-3 + i * 0.2, -2.9 + i * 0.2, -5, 5]} for i in range(115)]
    strips += [{"material": "grass", "rect": [-3, 20, -5 + j * 0.2, -4.9 + j * 0.2]} for j in range(50)]
    sc = parse_scenario(base(patches=strips, cell_m=0.1), FILE, LIB)
    cid = p.connect(p.DIRECT)
    try:
        with pytest.raises(DataError, match=rf"^{FILE}: patches: .* at most {MAX_GROUND_RECTS:,}"):
            World(cid, sc, LIB, seed=0)
        assert p.getNumBodies(physicsClientId=cid) == 0
    finally:
        p.disconnect(cid)


# ---- silent accepts before --------------------------------------------------------------------------------------
def test_nan_in_a_patch_rect():
    rejects(base(patches=[{"material": "sand", "rect": [0, NAN, -1, 1]}]), "patches[0].rect", "finite")


def test_a_patch_outside_the_bounds():
    rejects(base(patches=[{"material": "sand", "rect": [0, 1e6, -1, 1]}]), "patches[0].rect", "inside the bounds")


def test_nan_goal_and_far_goal():
    rejects(base(goal=[NAN, 0]), "goal", "finite")
    rejects(base(goal=[1e6, 0]), "goal", "outside the bounds")


def test_start_checked():
    rejects(base(start=[0, 0, NAN]), "start", "finite")
    rejects(base(start=[0, 0, INF]), "start", "finite")
    rejects(base(start=[50, 0, 0]), "start", "outside the bounds")


@pytest.mark.parametrize("lux", [INF, NAN, -5, 0, 1e12])
def test_lux_checked(lux):
    rejects(base(lighting={"lux": lux}), "lighting.lux")


def test_light_profile_checked():
    rejects(base(lighting={"profile": [[0, 50], [NAN, 20]]}), "lighting.profile", "finite")
    rejects(base(lighting={"profile": [[0, 50], [4, INF]]}), "lighting.profile", "finite")
    rejects(base(lighting={"profile": [[0, 50], [4, -1]]}), "lighting.profile[1]", "> 0 lux")
    rejects(base(lighting={"profile": [[4, 50], [0, 20]]}), "lighting.profile[1]", "increasing")
    rejects(base(lighting={"profile": [[0, 50], [1e6, 20]]}), "lighting.profile[1]", "outside the bounds")


def test_obstacle_radius_bounded_by_the_world():
    rejects(base(obstacles=[pole(radius=1e9)]), "obstacles[0].radius", "half the bounds")
    # 11.5 m (half the 23 m bounds) passes the radius bound; it is refused only because the start lies inside it
    rejects(base(obstacles=[pole(radius=11.5)]), "start", "lies inside")
    assert parse_scenario(base(obstacles=[pole(radius=1.5)]), FILE, LIB).obstacles[0].radius == 1.5


def test_obstacle_outside_the_bounds_and_unknown_keys():
    rejects(base(obstacles=[{"kind": "tree", "at": [1e6, 0]}]), "obstacles[0].at", "outside the bounds")
    rejects(base(obstacles=[pole(radus=0.3)]), "obstacles[0]", "unknown key 'radus'")
    rejects(base(obstacles=[{"kind": ["tree"], "at": [2, 0]}]), "obstacles[0].kind")


@pytest.mark.parametrize(
    ("key", "value", "expected"),
    [
        ("friction", -5, ">= 0"),
        ("friction", NAN, "finite"),
        ("friction", INF, "finite"),
        ("drag", -1, ">= 0"),
        ("drag_height", -0.1, ">= 0"),
        ("snag", -3, ">= 0"),
        ("bumps", -0.01, ">= 0"),
        ("bump_scale", 0, "> 0"),
        ("jitter", 1.5, "[0, 1)"),
        ("jitter", -0.1, "[0, 1)"),
        ("soil_depth", 0, "> 0"),
        ("soil_depth", INF, "finite"),
    ],
)
def test_physics_overrides_checked(key, value, expected):
    patch = {"material": "sand", "rect": [0, 2, -1, 1], "physics": {key: value}}
    rejects(base(patches=[patch]), f"patches[0].physics.{key}", expected)


def test_stiffness_and_damping_checked():
    patch = {"material": "concrete", "rect": [0, 2, -1, 1], "physics": {"stiffness": -1e5, "damping": 100}}
    rejects(base(patches=[patch]), "physics.stiffness", "> 0")
    patch["physics"] = {"stiffness": 1e5, "damping": NAN}
    rejects(base(patches=[patch]), "physics.damping", "finite")


@pytest.mark.parametrize(
    "changes",
    [
        {"time_limit_s": INF},
        {"time_limit_s": NAN},
        {"stuck_s": -1},
        {"time_limit_s": 10**400},  # an int beyond any float
        {"time_limit_s": True},
    ],
)
def test_times_checked(changes):
    (key,) = changes
    rejects(base(**changes), key)


# ---- shapes and messages ----------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("changes", "words"),
    [
        ({"obstacles": 5}, ("obstacles", "expected a list")),
        ({"patches": {"a": 1}}, ("patches", "expected a list")),
        ({"patches": ["sand"]}, ("patches[0]", "mapping")),
        ({"base": ["concrete"]}, ("base", "unknown material")),
        ({"patches": [{"material": {"x": 1}, "rect": [0, 1, 0, 1]}]}, ("patches[0].material", "unknown material")),
        ({1: 2, "zz": 3}, ("unknown key '1'",)),
        ({"bounds": [-3, 20, -5]}, ("bounds", "4 finite numbers")),
        ({"bounds": "everywhere"}, ("bounds", "4 finite numbers")),
    ],
)
def test_wrong_shapes_are_one_line(changes, words):
    rejects({**base(), **changes}, *words)


def test_messages_cut_long_user_values():
    msg = rejects(base(base="x" * 5000), "base", "unknown material")
    assert "x" * 41 not in msg
    msg = rejects(base(bounds=[-3, NAN] + [0] * 5000), "bounds")
    assert len(msg) < 200


def test_a_hostile_file_on_disk_names_the_file(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(base(obstacles=[pole(radius="big")])))
    where = re.escape(str(f))
    with pytest.raises(DataError, match=rf"^{where}: obstacles\[0\]\.radius: expected a number, got 'big'$"):
        load_scenario(str(f), LIB)
    f.write_text("name: x\nbounds: [-3, .inf, -5, 5]\nbase: concrete\nstart: [0, 0, 0]\nlighting: {lux: .nan}\n")
    with pytest.raises(DataError, match=rf"^{where}: bounds: expected a list of 4 finite numbers"):
        load_scenario(str(f), LIB)


def test_the_terrain_library_is_checked_too(tmp_path):
    from amco_pybullet.scenario import load_soils

    text = (project_root() / "configs" / "terrains.yaml").read_text()
    bad = tmp_path / "terrains.yaml"
    bad.write_text(text.replace("friction: 0.9,", "friction: -0.9,", 1))
    with pytest.raises(DataError, match=r"materials\.concrete\.physics\.friction: expected a number >= 0"):
        load_library(bad)
    bad.write_text(text.replace("tile_m: 1.0}", "tile_m: 0}", 1))
    with pytest.raises(DataError, match=r"materials\.concrete\.look\.tile_m"):
        load_library(bad)
    bad.write_text(text.replace("n: 1.10,", "n: .nan,", 1))
    with pytest.raises(DataError, match=r"soils\.dry_sand\.n: expected a finite number"):
        load_soils(bad)


def test_an_unknown_texture_pattern_is_one_line_when_the_library_loads(tmp_path):
    """Not a ValueError from textures.py when the world is built: the library names the material and the patterns."""
    import yaml as _yaml
    from amco_pybullet.scenario import load_library

    from amco_cli.core.resources import project_root

    data = _yaml.safe_load((project_root() / "configs" / "terrains.yaml").read_text())
    data["materials"]["grass"]["look"]["pattern"] = "plaid"
    f = tmp_path / "terrains.yaml"
    f.write_text(_yaml.safe_dump(data))
    with pytest.raises(DataError) as err:
        load_library(f)
    msg = str(err.value)
    assert "\n" not in msg and "grass" in msg and "pattern" in msg and "'plaid'" in msg and "blades" in msg, msg
