"""Seeded random courses in the scenario schema (issue 42 item 3): the freeze hunt's ground.

``random_course(seed, index)`` returns a scenario mapping (what a scenario YAML holds) drawn from
``numpy.random.default_rng([seed, index])``, so course ``index`` of seed ``seed`` is the same on every machine and
does not depend on how many others were drawn. Each course holds, over a base of stable ground: beds of every
walkable material of the library, some with a path of another material through them (a gravel path in a granular
bed, the combination behind the freeze of issue 42), some looking like another material (look-alikes), obstacles
of every kind, and daylight or a dusk light profile. Start and goal always have a feasible route: on a 0.1 m grid
the goal is reachable from the start through cells clear of every obstacle by the robot's radius (a flood fill,
vectorized with ``scipy.ndimage.label``); obstacles that would cut it are drawn again, then dropped.
Water (the robot sinks) is left out of the beds.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from scipy import ndimage

from .scenario import OBSTACLE_KINDS, load_library

#: m: the clearance a route cell keeps from every obstacle's edge (the planner's ROBOT_RADIUS)
ROBOT_RADIUS_M = 0.35
#: m: the feasibility grid's cell
GRID_M = 0.1
#: the materials beds are drawn from (all the library's, less water, where the robot sinks)
EXCLUDED = ("water",)
#: lux: daylight, and the dusk range a light profile draws from (docs/scenarios.md)
DAYLIGHT_LUX = 10_000.0
DUSK_LUX = (10.0, 100.0)
#: radius (m) of each obstacle kind as the scenario schema defaults it
RADIUS = {"tree": 0.2, "pole": 0.06, "bush": 0.5, "boulder": 0.4}


def _round(v: float) -> float:
    return round(float(v), 2)


def route_exists(bounds: tuple[float, float, float, float], start: tuple[float, float], goal: tuple[float, float],
                 obstacles: list[dict[str, Any]], clearance: float = ROBOT_RADIUS_M) -> bool:
    """Whether the goal is reachable from the start on a :data:`GRID_M` grid of the bounds through cells whose centre
    keeps ``clearance`` from every obstacle's edge (8-connected)."""
    x0, x1, y0, y1 = bounds
    xs = np.arange(x0 + GRID_M / 2, x1, GRID_M)
    ys = np.arange(y0 + GRID_M / 2, y1, GRID_M)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    free = np.ones(gx.shape, dtype=bool)
    for o in obstacles:
        r = o.get("radius", RADIUS[o["kind"]]) + clearance
        free &= (gx - o["at"][0]) ** 2 + (gy - o["at"][1]) ** 2 > r * r
    lab, _ = ndimage.label(free, structure=np.ones((3, 3), dtype=int))

    def cell(p: tuple[float, float]) -> tuple[int, int]:
        return (min(int((p[0] - x0) / GRID_M), len(xs) - 1), min(int((p[1] - y0) / GRID_M), len(ys) - 1))

    a, b = lab[cell(start)], lab[cell(goal)]
    return bool(a != 0 and a == b)


def _bed(rng: np.random.Generator, materials: list[str], length: float, half_w: float, i: int) -> list[dict]:
    """One bed across part of the course, maybe a look-alike, maybe with a path of another material through it."""
    w = float(rng.uniform(2.0, min(6.0, length - 1.0)))
    bx0 = float(rng.uniform(1.0, max(1.0, length - w)))
    h = float(rng.uniform(2.0, 2 * half_w))
    by0 = float(rng.uniform(-half_w, half_w - h))
    rect = [_round(bx0), _round(bx0 + w), _round(by0), _round(by0 + h)]
    mat = str(rng.choice(materials))
    bed: dict[str, Any] = {"material": mat, "rect": rect, "name": f"bed{i}-{mat}"}
    if rng.random() < 0.3:  # a look-alike: it behaves as its material, looks like another
        bed["look"] = str(rng.choice([m for m in materials if m != mat]))
        bed["name"] += f"-looks-{bed['look']}"
    out = [bed]
    if rng.random() < 0.5:  # a path through the bed, along x or along y, maybe with a corner
        pm = str(rng.choice([m for m in materials if m != mat]))
        pw = float(rng.uniform(0.6, 1.2))
        if rng.random() < 0.5:
            py = float(rng.uniform(rect[2], rect[3] - pw))
            leg = [rect[0], rect[1], _round(py), _round(py + pw)]
        else:
            px = float(rng.uniform(rect[0], rect[1] - pw))
            leg = [_round(px), _round(px + pw), rect[2], rect[3]]
        out.append({"material": pm, "rect": leg, "name": f"path{i}-{pm}"})
        if rng.random() < 0.5:  # a corner: a second leg across the first
            py = float(rng.uniform(rect[2], rect[3] - pw))
            out.append({"material": pm, "rect": [rect[0], _round(rect[0] + w / 2), _round(py), _round(py + pw)],
                        "name": f"path{i}-{pm}-corner"})
    return out


def _obstacles(rng: np.random.Generator, length: float, half_w: float, start: tuple[float, float],
               goal: tuple[float, float], bounds: tuple[float, float, float, float]) -> list[dict]:
    """0–4 obstacles of every kind, none within 1 m of the start or the goal, none cutting the route."""
    out: list[dict] = []
    for _ in range(int(rng.integers(0, 5))):
        for _try in range(10):
            kind = str(rng.choice(OBSTACLE_KINDS))
            at = [_round(rng.uniform(1.0, length)), _round(rng.uniform(-half_w + 0.3, half_w - 0.3))]
            near = min(math.dist(at, start), math.dist(at, goal)) < 1.0 + RADIUS[kind]
            if not near and route_exists(bounds, start, goal, [*out, {"kind": kind, "at": at}]):
                out.append({"kind": kind, "at": at})
                break
    return out


def random_course(seed: int, index: int = 0, *, time_limit_s: float = 60.0, stuck_s: float = 10.0,
                  library: dict | None = None) -> dict[str, Any]:
    """Course ``index`` of ``seed``: a scenario mapping (see the module docstring)."""
    rng = np.random.default_rng([int(seed), int(index)])
    lib = library if library is not None else load_library()
    materials = [m for m in lib if m not in EXCLUDED]
    length = float(rng.uniform(8.0, 16.0))
    half_w = float(rng.uniform(3.0, 5.0))
    bounds = (-3.0, _round(length + 3.0), -_round(half_w), _round(half_w))
    start = (0.0, 0.0)
    goal = (_round(length), _round(rng.uniform(-half_w / 2, half_w / 2)))
    patches = [p for i in range(int(rng.integers(2, 6))) for p in _bed(rng, materials, length, bounds[3], i)]
    obstacles = _obstacles(rng, length, bounds[3], start, goal, bounds)
    if rng.random() < 0.6:
        lighting: dict[str, Any] = {"lux": DAYLIGHT_LUX}
    else:  # a light profile: dusk somewhere along the course
        xs = sorted(rng.uniform(0.0, length, 2).tolist())
        lighting = {"profile": [[_round(xs[0]), _round(rng.uniform(*DUSK_LUX) * 10)],
                                [_round(xs[1] + 0.01), _round(rng.uniform(*DUSK_LUX))]]}
    return {
        "name": f"random-{seed}-{index:03d}",
        "description": f"random course {index} of seed {seed} (backends/amco_pybullet/random_courses.py)",
        "bounds": list(bounds), "base": str(rng.choice(["concrete", "asphalt"])),
        "start": [start[0], start[1], 0.0], "goal": list(goal),
        "time_limit_s": float(time_limit_s), "stuck_s": float(stuck_s),
        "patches": patches, "obstacles": obstacles, "lighting": lighting,
    }


def write_courses(folder: str | Path, count: int, seed: int, **options: Any) -> list[Path]:
    """Courses 0 … count−1 of ``seed`` as YAML files in ``folder`` (random-<seed>-<k>.yaml), each written atomically;
    their paths, so that each is rerunnable with ``amco navigate --scenario PATH``."""
    from amco_cli.core.files import write_text

    lib = load_library()
    out = []
    for k in range(count):
        course = random_course(seed, k, library=lib, **options)
        path = Path(folder) / f"{course['name']}.yaml"
        write_text(path, yaml.safe_dump(course, sort_keys=False))
        out.append(path)
    return out
