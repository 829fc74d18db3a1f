"""Terrain library and scenario files of the simulator (schema: docs/scenarios.md)."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from amco_cli.core.errors import DataError, UsageError, short_repr
from amco_cli.core.files import read_yaml
from amco_cli.core.resources import project_root
from amco_cli.core.terrain import Label

from .textures import PATTERNS

#: a user's value for an error line, cut to 40 characters
_short = functools.partial(short_repr, limit=40)


@dataclass(frozen=True)
class Physics:
    """How a ground behaves under the feet (see configs/terrains.yaml)."""

    friction: float
    stiffness: float | None
    damping: float | None
    drag: float
    drag_height: float
    bumps: float
    bump_scale: float
    jitter: float
    soil: str | None = None  # a soil of the library's `soils:` table (plastic foot-soil law); None: no soil law
    soil_depth: float = 0.5  # m of soft soil over a rigid firm layer
    snag: float = 0.0  # N: stems' hold on a swinging foot at the ground, falling linearly to 0 at drag_height
    soil_scale: float = 1.0  # per-seed jitter of the soil's moduli (set by the world, not in YAML)


@dataclass(frozen=True)
class Soil:
    """Bekker pressure-sinkage and Mohr-Coulomb / Janosi-Hanamoto shear parameters, SI units."""

    name: str
    k_c: float  # N/m^(n+1)
    k_phi: float  # N/m^(n+2)
    n: float
    c: float  # Pa
    phi_deg: float
    K: float  # m, shear deformation modulus
    source: str = ""


@dataclass(frozen=True)
class Look:
    """How a ground looks: base colour, pattern, contrast and tile size of its texture."""

    color: tuple[int, int, int]
    pattern: str
    contrast: float
    tile_m: float


@dataclass(frozen=True)
class Material:
    """A terrain material: its AMCO label, physics and look."""

    name: str
    label: Label
    physics: Physics
    look: Look


PHYSICS_KEYS = tuple(k for k in Physics.__dataclass_fields__ if k != "soil_scale")
OPTIONAL_PHYSICS = {"soil": None, "soil_depth": 0.5, "snag": 0.0}
SOIL_KEYS = ("k_c", "k_phi", "n", "c", "phi", "K")
LABELS = {
    "stable": Label.STABLE,
    "granular": Label.GRANULAR,
    "poor_foothold": Label.POOR_FOOTHOLD,
    "high_resistance": Label.HIGH_RESISTANCE,
    "water": Label.WATER,
}


def _unknown(keys: Any) -> str:
    """The first of some unknown keys, for a message (YAML keys need not be strings), cut to 40 characters."""
    k = sorted(map(str, keys))[0]
    return k if len(k) <= 40 else k[:37] + "..."


def _need(d: Any, key: str, where: str) -> Any:
    if not isinstance(d, dict) or key not in d:
        raise DataError(f"{where}: missing key '{key}'")
    return d[key]


def _text(v: Any, key: str, where: str, *, empty: bool = False) -> str:
    """A name or description: a string (a list or a mapping named a scenario by its repr: issue 45)."""
    if not isinstance(v, str) or not (empty or v.strip()):
        raise DataError(f"{where}: {key}: expected {'a' if empty else 'a non-empty'} string, got {_short(v)}")
    return v


def _finite(v: Any) -> float | None:
    """v as a float if it is a finite number (YAML int or float; no bool, string, NaN or infinity), else None."""
    if isinstance(v, bool) or not isinstance(v, int | float):
        return None
    try:
        x = float(v)
    except OverflowError:  # an int beyond any float
        return None
    return x if math.isfinite(x) else None


def _num(v: Any, where: str, allow_none: bool = False) -> float | None:
    """A finite number, else a DataError naming the key."""
    if v is None and allow_none:
        return None
    x = _finite(v)
    if x is None:
        kind = "a finite number" if isinstance(v, int | float) and not isinstance(v, bool) else "a number"
        raise DataError(f"{where}: expected {kind}, got {_short(v)}")
    return x


@dataclass(frozen=True)
class Range:
    """The declared range of a numeric value (always finite); an open end excludes its bound."""

    lo: float = -math.inf
    hi: float = math.inf
    lo_open: bool = False
    hi_open: bool = False
    unit: str = ""

    def text(self) -> str:
        """What the value must be, for a message."""
        u = f" {self.unit}" if self.unit else ""
        if self.lo == -math.inf and self.hi == math.inf:
            return f"a finite number{u}"
        if self.hi == math.inf:
            return f"a number {'>' if self.lo_open else '>='} {self.lo:g}{u}"
        if self.lo == -math.inf:
            return f"a number {'<' if self.hi_open else '<='} {self.hi:g}{u}"
        return f"a number in {'(' if self.lo_open else '['}{self.lo:g}, {self.hi:g}{')' if self.hi_open else ']'}{u}"

    def check(self, v: Any, where: str, allow_none: bool = False) -> float | None:
        """The value as a float if it lies in the range (None if allowed), else a DataError naming the key."""
        x = _num(v, where, allow_none)
        if x is None:
            return None
        if x < self.lo or x > self.hi or (self.lo_open and x == self.lo) or (self.hi_open and x == self.hi):
            raise DataError(f"{where}: expected {self.text()}, got {_short(v)}")
        return x


#: The physically required range of each physics value (every one finite; see configs/terrains.yaml)
PHYSICS_RANGES = {
    "friction": Range(0.0),  # Coulomb coefficient
    "stiffness": Range(0.0, lo_open=True),  # or null (rigid)
    "damping": Range(0.0),  # or null (rigid)
    "drag": Range(0.0),
    "drag_height": Range(0.0, unit="m"),
    "bumps": Range(0.0, unit="m"),
    "bump_scale": Range(0.0, lo_open=True, unit="m"),
    "jitter": Range(0.0, 1.0, hi_open=True),  # relative ±: 1 or more could turn a friction negative
    "soil_depth": Range(0.0, lo_open=True, unit="m"),
    "snag": Range(0.0, unit="N"),
}
#: The same for a soil's published parameters (units as in the YAML): k_c may be negative in Bekker fits
SOIL_RANGES = {
    "k_c": Range(),
    "k_phi": Range(),
    "n": Range(0.0, lo_open=True),
    "c": Range(0.0, unit="kPa"),
    "phi": Range(0.0, 90.0, hi_open=True, unit="deg"),
    "K": Range(0.0, lo_open=True, unit="m"),
}


def _physics(d: dict, where: str, base: Physics | None = None) -> Physics:
    if not isinstance(d, dict):
        raise DataError(f"{where}: expected a mapping of physics values")
    unknown = set(d) - set(PHYSICS_KEYS)
    if unknown:
        raise DataError(f"{where}: unknown physics key '{_unknown(unknown)}' (known: {', '.join(PHYSICS_KEYS)})")
    values: dict[str, Any] = {}
    for k in PHYSICS_KEYS:
        if k in d and k == "soil":
            if d[k] is not None and not isinstance(d[k], str):
                raise DataError(f"{where}.soil: expected the name of a soil or null, got {_short(d[k])}")
            values[k] = d[k]
        elif k in d:
            values[k] = PHYSICS_RANGES[k].check(d[k], f"{where}.{k}", allow_none=k in ("stiffness", "damping"))
        elif base is not None:
            values[k] = getattr(base, k)
        elif k in OPTIONAL_PHYSICS:
            values[k] = OPTIONAL_PHYSICS[k]
        else:
            raise DataError(f"{where}: missing key '{k}'")
    if (values["stiffness"] is None) != (values["damping"] is None):
        raise DataError(f"{where}: stiffness and damping are both numbers or both null")
    return Physics(**values)


def _read_yaml(path: Path) -> Any:
    """The terrain library's YAML (safe, bounded, UTF-8: one line naming the file otherwise)."""
    if not path.is_file():
        raise UsageError(f"{path}: terrain library not found")
    return read_yaml(path)


def load_soils(path: str | Path | None = None) -> dict[str, Soil]:
    """The library's `soils:` table in SI units (the YAML holds kN, kPa and degrees as published)."""
    path = Path(path) if path else project_root() / "configs" / "terrains.yaml"
    data = _read_yaml(path)
    soils = (data.get("soils") if isinstance(data, dict) else None) or {}
    if not isinstance(soils, dict):
        raise DataError(f"{path}: soils: expected a mapping of soil names to parameters")
    out = {}
    for name, d in soils.items():
        where = f"{path}: soils.{_unknown([name])}"
        v = {k: SOIL_RANGES[k].check(_need(d, k, where), f"{where}.{k}") for k in SOIL_KEYS}
        out[str(name)] = Soil(
            str(name), v["k_c"] * 1e3, v["k_phi"] * 1e3, v["n"], v["c"] * 1e3, v["phi"], v["K"],  # type: ignore[operator]
            str(d.get("source", "")),
        )
    return out


def _look(look: Any, where: str) -> Look:
    """A material's look: color [r, g, b] (0–255), pattern, contrast >= 0, tile_m > 0."""
    if not isinstance(look, dict) or not {"color", "pattern", "contrast", "tile_m"} <= set(look):
        raise DataError(f"{where}: expected color [r, g, b], pattern, contrast, tile_m")
    color = look["color"]
    if (not isinstance(color, list | tuple) or len(color) != 3
            or not all(isinstance(c, int) and not isinstance(c, bool) and 0 <= c <= 255 for c in color)):
        raise DataError(f"{where}.color: expected [r, g, b] of integers 0–255, got {_short(color)}")
    if not isinstance(look["pattern"], str) or look["pattern"] not in PATTERNS:
        raise DataError(f"{where}.pattern: expected a texture pattern ({', '.join(PATTERNS)}), "
                        f"got {_short(look['pattern'])}")
    contrast = Range(0.0).check(look["contrast"], f"{where}.contrast")
    tile = Range(0.0, lo_open=True, unit="m").check(look["tile_m"], f"{where}.tile_m")
    return Look(tuple(color), look["pattern"], contrast, tile)  # type: ignore[arg-type]


def load_library(path: str | Path | None = None) -> dict[str, Material]:
    """Read the terrain library (default: configs/terrains.yaml)."""
    path = Path(path) if path else project_root() / "configs" / "terrains.yaml"
    data = _read_yaml(path)
    soils = (data.get("soils") if isinstance(data, dict) else None) or {}
    soils = set(soils) if isinstance(soils, dict) else set()
    mats = _need(data, "materials", str(path))
    if not isinstance(mats, dict):
        raise DataError(f"{path}: materials: expected a mapping of material names to materials")
    out = {}
    for name, m in mats.items():
        where = f"{path}: materials.{_unknown([name])}"
        label = _need(m, "label", where)
        if not isinstance(label, str) or label not in LABELS:
            raise DataError(f"{where}.label: expected one of {', '.join(LABELS)}, got {_short(label)}")
        lk = _look(_need(m, "look", where), f"{where}.look")
        phys = _physics(_need(m, "physics", where), f"{where}.physics")
        if phys.soil is not None and phys.soil not in soils:
            known = ", ".join(sorted(soils))
            raise DataError(f"{where}.physics.soil: unknown soil {_short(phys.soil)} (soils: {known})")
        out[str(name)] = Material(str(name), LABELS[label], phys, lk)
    return out


@dataclass(frozen=True)
class Patch:
    """A rectangle of one material; later patches cover earlier ones."""

    material: str
    rect: tuple[float, float, float, float]  # x0, x1, y0, y1 (m)
    look: str | None = None  # another material's look (wet sand: look sand)
    physics: dict[str, float | None] = field(default_factory=dict)  # overrides
    name: str = ""


@dataclass(frozen=True)
class Obstacle:
    """A static obstacle body: tree, pole, bush or boulder."""

    kind: str
    x: float
    y: float
    radius: float
    height: float


DAYLIGHT_LUX = 10_000.0  # overcast daylight; direct sun is ~100,000 lx, dusk 10–100, Spot's cameras "above 2 lux"


@dataclass(frozen=True)
class Lighting:
    """Scene illuminance in lux, constant or piecewise linear in the robot's x (the cameras' light)."""

    lux: float = DAYLIGHT_LUX
    profile: tuple[tuple[float, float], ...] = ()  # (x, lux) points

    def at(self, x: float) -> float:
        """Illuminance (lux) where the robot is."""
        if not self.profile:
            return self.lux
        xs = [p[0] for p in self.profile]
        ls = [p[1] for p in self.profile]
        return float(np.interp(x, xs, ls))

    @property
    def min_lux(self) -> float:
        """The darkest light on the course."""
        return min(p[1] for p in self.profile) if self.profile else self.lux


@dataclass(frozen=True)
class Scenario:
    """A course: ground patches, obstacles, lighting, start, goal and limits."""

    name: str
    description: str
    bounds: tuple[float, float, float, float]
    base: str
    start: tuple[float, float, float]  # x, y, yaw
    goal: tuple[float, float] | None
    time_limit_s: float
    stuck_s: float
    cell_m: float
    patches: tuple[Patch, ...]
    obstacles: tuple[Obstacle, ...]
    lighting: Lighting
    source: str = ""


OBSTACLE_KINDS = ("tree", "pole", "bush", "boulder")
OBSTACLE_KEYS = ("kind", "at", "radius", "height")
PATCH_KEYS = ("material", "rect", "look", "physics", "name")
SCENARIO_KEYS = (
    "name",
    "description",
    "bounds",
    "base",
    "start",
    "goal",
    "time_limit_s",
    "stuck_s",
    "cell_m",
    "patches",
    "obstacles",
    "lighting",
)

# Limits of a scenario file (docs/safety.md): what a course may hold before the simulator builds anything. The
# shipped scenarios are far inside them (largest: flat, 33 m x 10 m = 0.13 M cells; 34 patches; 9 obstacles).
#: m, the finest grid the world lays over the bounds whatever cell_m is: the firm layer under soils
#: (world.FIRM_RES_M) and the rock heightfields
GROUND_RES_M = 0.05
#: cells of the finest grid over the bounds (at GROUND_RES_M, or cell_m where finer): 1 M is ~2,500 m² (e.g.
#: 100 m x 25 m), a world that builds in ~8 s and ~2 GB even all rocks (each eval worker builds its own);
#: 7.5x the largest shipped course. Without it a 1e9 m world or cell_m 1e-6 asked for GiB to PiB of grids.
MAX_GRID_CELLS = 1_000_000
#: m, every coordinate of the bounds (so everything inside them) within this of the origin: the renderer and
#: the texture coordinates work in 32-bit floats, whose steps are ~1 mm at 10 km
MAX_COORD_M = 10_000.0
#: obstacles of a scenario: one Bullet body each; 1,000 poles already make a physics step ~8x slower, and
#: 10,000 made the simulator hang
MAX_OBSTACLES = 1_000
#: patches of a scenario (the ground bodies they cut are bounded by world.MAX_GROUND_RECTS)
MAX_PATCHES = 1_000
#: points of a lighting profile
MAX_LIGHT_POINTS = 1_000
#: m, the tallest obstacle (the tallest trees are ~115 m; the course's camera sees a few metres up)
MAX_OBSTACLE_HEIGHT_M = 100.0
#: lx, the brightest scene light: twice direct sunlight (~100,000 lx)
MAX_LUX = 200_000.0


def _floats(v: Any, n: int, where: str) -> tuple[float, ...]:
    """n finite numbers, else a DataError naming the key."""
    xs = tuple(_finite(x) for x in v) if isinstance(v, list | tuple) and len(v) == n else ()
    if len(xs) != n or None in xs:
        raise DataError(f"{where}: expected a list of {n} finite numbers, got {_short(v)}")
    return xs  # type: ignore[return-value]


def _positive(v: Any, where: str) -> float:
    """A finite number > 0 (seconds, metres), else a DataError naming the key."""
    x = _num(v, where)
    if x is None or x <= 0:
        raise DataError(f"{where}: expected a number > 0, got {_short(v)}")
    return x


def _items(v: Any, where: str, limit: int) -> list:
    """A list of at most ``limit`` entries (null: none), else a DataError naming the key and the limit."""
    if v is None:
        return []
    if not isinstance(v, list):
        raise DataError(f"{where}: expected a list, got {_short(v)}")
    if len(v) > limit:
        raise DataError(f"{where}: {len(v):,} entries, at most {limit:,} allowed")
    return v


def grid_cells(bounds: tuple[float, float, float, float], cell_m: float) -> float:
    """How many cells the finest grid over the bounds has (GROUND_RES_M, or cell_m where finer), as a float
    (no overflow: a bound on the arrays the world allocates)."""
    x0, x1, y0, y1 = bounds
    res = min(cell_m, GROUND_RES_M)
    return ((x1 - x0) / res + 1.0) * ((y1 - y0) / res + 1.0)


def _check_size(bounds: tuple[float, float, float, float], cell_m: float, where: str) -> None:
    """A DataError naming bounds or cell_m if the world's grids would exceed MAX_GRID_CELLS."""
    n = grid_cells(bounds, cell_m)
    if n > MAX_GRID_CELLS:
        x0, x1, y0, y1 = bounds
        key = "cell_m" if cell_m < GROUND_RES_M else "bounds"
        res = min(cell_m, GROUND_RES_M)
        raise DataError(
            f"{where}: {key}: a {x1 - x0:g} m x {y1 - y0:g} m world at {res:g} m cells has {n:.3g} grid cells, "
            f"at most {MAX_GRID_CELLS:,} allowed (~{MAX_GRID_CELLS * GROUND_RES_M**2:,.0f} m² at {GROUND_RES_M} m)"
        )


def _inside(
    xy: tuple[float, ...], bounds: tuple[float, float, float, float], where: str, strict: bool = True
) -> None:
    """A DataError naming the key if the point (x, y) is not inside the bounds (strict: not on their edge)."""
    x0, x1, y0, y1 = bounds
    x, y = xy[0], xy[1]
    inside = (x0 < x < x1 and y0 < y < y1) if strict else (x0 <= x <= x1 and y0 <= y <= y1)
    if not inside:
        raise DataError(f"{where}: ({x:g}, {y:g}) lies outside the bounds [{x0:g}, {x1:g}, {y0:g}, {y1:g}]")


def _bounds(v: Any, where: str) -> tuple[float, float, float, float]:
    """[x0, x1, y0, y1]: finite, ordered, within MAX_COORD_M of the origin."""
    b = _floats(v, 4, f"{where}: bounds")
    x0, x1, y0, y1 = b
    if x0 >= x1 or y0 >= y1:
        raise DataError(f"{where}: bounds: expected [x0, x1, y0, y1] with x0 < x1 and y0 < y1")
    if max(abs(c) for c in b) > MAX_COORD_M:
        raise DataError(f"{where}: bounds: expected coordinates within ±{MAX_COORD_M:,.0f} m of the origin")
    return b  # type: ignore[return-value]


def _outside_obstacle(where: str, w: str, ob: Obstacle, points: dict[str, Any]) -> None:
    """A start or goal inside an obstacle is a one-line DataError (issue 45: a robot started inside a tree was
    accepted)."""
    for key, xy in points.items():
        if xy is not None and math.hypot(xy[0] - ob.x, xy[1] - ob.y) <= ob.radius:
            raise DataError(f"{where}: {key}: ({xy[0]:g}, {xy[1]:g}) lies inside {w} (a {ob.kind} of radius "
                            f"{ob.radius:g} m at ({ob.x:g}, {ob.y:g}))")


def parse_scenario(data: dict, where: str, library: dict[str, Material]) -> Scenario:
    """A Scenario from its YAML mapping, every key checked: every number finite, lengths > 0, every position
    inside the bounds, the world's size and its lists within the limits above (one line naming the key)."""
    if not isinstance(data, dict):
        raise DataError(f"{where}: expected a mapping")
    unknown = set(data) - set(SCENARIO_KEYS)
    if unknown:
        raise DataError(f"{where}: unknown key '{_unknown(unknown)}' (known: {', '.join(SCENARIO_KEYS)})")

    def material(name: Any, key: str) -> str:
        if not isinstance(name, str) or name not in library:
            raise DataError(f"{where}: {key}: unknown material {_short(name)} (library: {', '.join(library)})")
        return name

    bounds = _bounds(_need(data, "bounds", where), where)
    cell_m = _positive(data.get("cell_m", 0.25), f"{where}: cell_m")
    _check_size(bounds, cell_m, where)
    x0, x1, y0, y1 = bounds
    start = _floats(_need(data, "start", where), 3, f"{where}: start")
    _inside(start, bounds, f"{where}: start")
    goal = data.get("goal")
    if goal is not None:
        goal = _floats(goal, 2, f"{where}: goal")
        _inside(goal, bounds, f"{where}: goal")

    patches = []
    for i, p in enumerate(_items(data.get("patches"), f"{where}: patches", MAX_PATCHES)):
        w = f"{where}: patches[{i}]"
        if not isinstance(p, dict):
            raise DataError(f"{w}: expected a mapping with material and rect")
        extra = set(p) - set(PATCH_KEYS)
        if extra:
            raise DataError(f"{w}: unknown key '{_unknown(extra)}' (known: {', '.join(PATCH_KEYS)})")
        rect = _floats(_need(p, "rect", w), 4, f"{w}.rect")
        if rect[0] >= rect[1] or rect[2] >= rect[3]:
            raise DataError(f"{w}.rect: expected [x0, x1, y0, y1] with x0 < x1 and y0 < y1")
        if rect[0] < x0 or rect[1] > x1 or rect[2] < y0 or rect[3] > y1:
            raise DataError(f"{w}.rect: expected a rectangle inside the bounds [{x0:g}, {x1:g}, {y0:g}, {y1:g}]")
        mat = material(_need(p, "material", w), f"patches[{i}].material")
        look = material(p["look"], f"patches[{i}].look") if p.get("look") is not None else None
        overrides = p.get("physics") or {}
        _physics(overrides, f"{w}.physics", library[mat].physics)  # validates keys, types and ranges
        patches.append(Patch(mat, rect, look, dict(overrides), _text(p.get("name", f"{mat}{i}"), "name", w)))  # type: ignore[arg-type]

    # an obstacle is at most as wide as the world
    radius_range = Range(0.0, max(x1 - x0, y1 - y0) / 2, lo_open=True, unit="m (half the bounds' longer side)")
    height_range = Range(0.0, MAX_OBSTACLE_HEIGHT_M, lo_open=True, unit="m")
    obstacles = []
    for i, o in enumerate(_items(data.get("obstacles"), f"{where}: obstacles", MAX_OBSTACLES)):
        w = f"{where}: obstacles[{i}]"
        kind = _need(o, "kind", w)
        if not isinstance(kind, str) or kind not in OBSTACLE_KINDS:
            raise DataError(f"{w}.kind: expected one of {', '.join(OBSTACLE_KINDS)}, got {_short(kind)}")
        extra = set(o) - set(OBSTACLE_KEYS)
        if extra:
            raise DataError(f"{w}: unknown key '{_unknown(extra)}' (known: {', '.join(OBSTACLE_KEYS)})")
        at = _floats(_need(o, "at", w), 2, f"{w}.at")
        _inside(at, bounds, f"{w}.at", strict=False)
        default_r = {"tree": 0.2, "pole": 0.06, "bush": 0.5, "boulder": 0.4}[kind]
        default_h = {"tree": 4.0, "pole": 2.5, "bush": 0.9, "boulder": 0.6}[kind]
        radius = radius_range.check(o.get("radius", default_r), f"{w}.radius")
        height = height_range.check(o.get("height", default_h), f"{w}.height")
        obstacles.append(Obstacle(kind, at[0], at[1], radius, height))  # type: ignore[arg-type]
        _outside_obstacle(where, w, obstacles[-1], {"start": start, "goal": goal})
    return Scenario(
        name=_text(_need(data, "name", where), "name", where),
        description=_text(data.get("description", ""), "description", where, empty=True),
        bounds=bounds,
        base=material(_need(data, "base", where), "base"),
        start=start,  # type: ignore[arg-type]
        goal=goal,
        time_limit_s=_positive(data.get("time_limit_s", 120.0), f"{where}: time_limit_s"),
        stuck_s=_positive(data.get("stuck_s", 10.0), f"{where}: stuck_s"),
        cell_m=cell_m,
        patches=tuple(patches),
        obstacles=tuple(obstacles),
        lighting=_lighting(data.get("lighting") or {}, where, bounds),
        source=where,
    )


def _lighting(light: Any, where: str, bounds: tuple[float, float, float, float] | None = None) -> Lighting:
    """``lighting: {lux: L}`` or ``{profile: [[x, lux], ...]}``: every illuminance in (0, MAX_LUX], the profile's
    x increasing (and inside the bounds' x range where given)."""
    if not isinstance(light, dict):
        raise DataError(f"{where}: lighting: expected a mapping with lux and/or profile")
    if "gain" in light:
        raise DataError(f"{where}: lighting.gain: light is given in lux now (lighting: {{lux: 10000}}; dusk 10–100)")
    unknown = set(light) - {"lux", "profile"}
    if unknown:
        raise DataError(f"{where}: lighting: unknown key '{_unknown(unknown)}' (known: lux, profile)")

    def illuminance(v: Any, key: str) -> float:
        x = _num(v, f"{where}: {key}")
        if x <= 0 or x > MAX_LUX:  # type: ignore[operator]
            raise DataError(f"{where}: {key}: illuminance must be > 0 lux and <= {MAX_LUX:,.0f} lux, got {_short(v)}")
        return x  # type: ignore[return-value]

    lux = illuminance(light.get("lux", DAYLIGHT_LUX), "lighting.lux")
    points = _items(light.get("profile"), f"{where}: lighting.profile", MAX_LIGHT_POINTS)
    profile = []
    for i, pt in enumerate(points):
        x, lx = _floats(pt, 2, f"{where}: lighting.profile[{i}]")
        if profile and x <= profile[-1][0]:
            raise DataError(f"{where}: lighting.profile[{i}]: expected x increasing along the profile, got {x:g}")
        if bounds is not None and not bounds[0] <= x <= bounds[1]:
            span = f"[{bounds[0]:g}, {bounds[1]:g}]"
            raise DataError(f"{where}: lighting.profile[{i}]: x {x:g} lies outside the bounds' x range {span}")
        profile.append((x, illuminance(lx, f"lighting.profile[{i}]")))
    return Lighting(lux, tuple(profile))


def scenario_path(name: str) -> Path:
    """configs/scenarios/<name>.yaml, or a path to a YAML file."""
    p = Path(name)
    if p.suffix in (".yaml", ".yml"):
        return p
    return project_root() / "configs" / "scenarios" / f"{name}.yaml"


def load_scenario(name: str, library: dict[str, Material] | None = None) -> Scenario:
    """A scenario by name (configs/scenarios/) or path."""
    path = scenario_path(name)
    if not path.is_file():
        known = sorted(q.stem for q in (project_root() / "configs" / "scenarios").glob("*.yaml"))
        raise UsageError(f"unknown scenario {name!r} (expected one of {', '.join(known)} or a .yaml path)")
    data = read_yaml(path)
    return parse_scenario(data, str(path), library or load_library())


def single_terrain(material: str, length: float = 60.0, width: float = 6.0) -> dict:
    """The mapping of a scenario made of one material, for data collection and tests."""
    return {
        "name": f"only-{material}",
        "description": f"{material} only",
        "bounds": [-3.0, length, -width / 2, width / 2],
        "base": material,
        "start": [0.0, 0.0, 0.0],
        "goal": None,
        "time_limit_s": 1e9,
        "stuck_s": 1e9,
        "patches": [],
        "obstacles": [],
    }


def with_overrides(physics: Physics, overrides: dict[str, float | None]) -> Physics:
    """Physics with a patch's overrides applied."""
    return replace(physics, **overrides)


def look_colors(library: dict) -> dict[str, tuple[int, int, int]]:
    """Each material's base texture colour (sRGB), so figures colour a patch as the camera sees it."""
    return {name: tuple(int(c) for c in m.look.color) for name, m in library.items()}
