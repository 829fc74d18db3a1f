"""Typed configuration: configs/default.yaml, a user's YAML file and ``--set a.b=c`` overrides.

``configs/default.yaml`` is the single source of every value; the dataclasses of
``amco_cli.core.config_schema`` only give the shape and the types, so a key that is unknown or of the
wrong type fails with a one-line error that names it. This module is the loader that merges, coerces
and range-checks them, with each installed backend's own section (``amco_cli.core.registry``); the
shape's names are read from here as well (``from amco_cli.core.config import Config``).

The shape sits in its own module because the backend contract needs it too (a plugin creates a backend
from a :class:`Config`), and the loader needs the plugins: with both in one module, config, registry and
contract would import each other.
"""

from __future__ import annotations

import difflib
import math
import types
import typing
from dataclasses import fields, is_dataclass
from pathlib import Path
from typing import Any, Literal, Union, get_args, get_origin, get_type_hints

from amco_cli.core.config_fields import Range as Range
from amco_cli.core.config_fields import positive as positive
from amco_cli.core.config_fields import ranged as ranged
from amco_cli.core.config_schema import BackendConfig as BackendConfig
from amco_cli.core.config_schema import CameraConfig as CameraConfig
from amco_cli.core.config_schema import Config as Config
from amco_cli.core.config_schema import CostConfig as CostConfig
from amco_cli.core.config_schema import EpisodeConfig as EpisodeConfig
from amco_cli.core.config_schema import EvalConfig as EvalConfig
from amco_cli.core.config_schema import FeatureConfig as FeatureConfig
from amco_cli.core.config_schema import GaitPatchConfig as GaitPatchConfig
from amco_cli.core.config_schema import HistoryConfig as HistoryConfig
from amco_cli.core.config_schema import MethodConfig as MethodConfig
from amco_cli.core.config_schema import PerceptionConfig as PerceptionConfig
from amco_cli.core.config_schema import PlannerConfig as PlannerConfig
from amco_cli.core.config_schema import ProprioMapConfig as ProprioMapConfig
from amco_cli.core.config_schema import ReferenceConfig as ReferenceConfig
from amco_cli.core.config_schema import ReliabilityConfig as ReliabilityConfig
from amco_cli.core.config_schema import RunConfig as RunConfig
from amco_cli.core.config_schema import ScenarioConfig as ScenarioConfig
from amco_cli.core.datatypes import GAIT_NAMES, parse_signal
from amco_cli.core.errors import DataError, UsageError
from amco_cli.core.errors import short_repr as _short
from amco_cli.core.files import YamlTooLarge, load_yaml_text, read_yaml
from amco_cli.core.registry import defaults, plugins
from amco_cli.core.resources import project_root


def method_config_path(name: str) -> Path:
    """configs/methods/NAME.yaml, or NAME itself when it is a YAML file."""
    if name.endswith((".yaml", ".yml")):
        return Path(name)
    path = project_root() / "configs" / "methods" / f"{name}.yaml"
    if not path.is_file():
        known = sorted(p.stem for p in (project_root() / "configs" / "methods").glob("*.yaml"))
        raise UsageError(f"unknown method {name!r} (known: {', '.join(known)}; or a YAML file)")
    return path


def default_config_path() -> Path:
    """configs/default.yaml of the project."""
    return project_root() / "configs" / "default.yaml"


def _read_yaml(path: Path) -> dict[str, Any]:
    if not path.exists():
        raise UsageError(f"{path}: config file not found")
    try:
        data = read_yaml(path)  # safe, bounded in size and aliases, UTF-8
    except DataError as exc:
        raise UsageError(str(exc)) from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise UsageError(f"{path}: expected a mapping of config sections at the top level")
    return data


def _merge(base: dict[str, Any], update: dict[str, Any], source: str, prefix: str = "") -> None:
    """Deep-merge ``update`` into ``base``; keys must already exist in ``base``."""
    for key, value in update.items():
        dotted = f"{prefix}{key}"
        if key not in base:
            close = difflib.get_close_matches(str(key), [str(k) for k in base], n=1)
            hint = f" (did you mean '{prefix}{close[0]}'?)" if close else ""
            raise UsageError(f"{source}: unknown config key '{dotted}'{hint}")
        if isinstance(base[key], dict) and isinstance(value, dict):
            _merge(base[key], value, source, dotted + ".")
        elif isinstance(base[key], dict) and value is not None:
            raise UsageError(f"{source}: config key '{dotted}' is a section, not a value")
        else:
            base[key] = value


def parse_override(text: str) -> tuple[list[str], Any]:
    """``a.b=c`` → (["a", "b"], c) with c read as YAML (numbers, booleans, lists)."""
    if "=" not in text:
        raise UsageError(f"--set {text!r}: expected KEY.PATH=VALUE")
    key, raw = text.split("=", 1)
    parts = [p for p in key.strip().split(".") if p]
    if not parts:
        raise UsageError(f"--set {text!r}: empty key")
    try:
        value = load_yaml_text(raw, f"--set {key.strip()}") if raw.strip() else ""
    except YamlTooLarge as exc:  # an alias bomb is refused, not taken as the text of a string
        raise UsageError(str(exc)) from None
    except DataError:
        value = raw
    return parts, value


def _nest(parts: list[str], value: Any) -> dict[str, Any]:
    out: Any = value
    for p in reversed(parts):
        out = {p: out}
    return out


def _type_name(tp: Any) -> str:
    origin = get_origin(tp)
    if origin is Literal:
        return "one of " + ", ".join(repr(a) for a in get_args(tp))
    if origin in (Union, types.UnionType):
        return " or ".join(_type_name(a) for a in get_args(tp))
    if origin is list:
        return f"a list of {_type_name(get_args(tp)[0])}"
    if tp is type(None):
        return "null"
    if is_dataclass(tp):
        return "a section"
    return getattr(tp, "__name__", str(tp))


def _coerce(tp: Any, value: Any, key: str) -> Any:
    origin = get_origin(tp)
    bad = UsageError(f"config key '{key}': expected {_type_name(tp)}, got {_short(value)}")
    if is_dataclass(tp):
        if not isinstance(value, dict):
            raise bad
        return _build(tp, value, key)
    if origin in (Union, types.UnionType):
        args = get_args(tp)
        if value is None and type(None) in args:
            return None
        for arg in args:
            if arg is type(None):
                continue
            try:
                return _coerce(arg, value, key)
            except UsageError:
                continue
        raise bad
    if origin is Literal:
        if value in get_args(tp):
            return value
        raise bad
    if origin is list:
        if not isinstance(value, list | tuple):
            raise bad
        (arg,) = get_args(tp)
        return [_coerce(arg, v, f"{key}[{i}]") for i, v in enumerate(value)]
    if tp is bool:
        if isinstance(value, bool):
            return value
        raise bad
    if tp is int:
        if isinstance(value, int) and not isinstance(value, bool):
            return value
        raise bad
    if tp is float:
        if isinstance(value, int | float) and not isinstance(value, bool):
            if not math.isfinite(value):  # .inf would switch a limit off, .nan every comparison
                raise UsageError(f"config key '{key}': expected a finite number, got {_short(value)}")
            return float(value)
        raise bad
    if tp is str:
        if isinstance(value, str):
            return value
        raise bad
    if tp is Any:
        return value
    raise TypeError(f"unsupported config type {tp!r} at {key}")


def _build_backend(data: dict[str, Any]) -> BackendConfig:
    """``backend``: ``name`` and one section per installed plugin, each built into its own dataclass."""
    found = plugins()
    name = data.get("name")
    if not isinstance(name, str):
        raise UsageError(f"config key 'backend.name': expected a backend name, got {_short(name)}")
    sections: dict[str, Any] = {}
    for key, value in data.items():
        if key == "name":
            continue
        p = found.get(key)
        if p is None:  # _merge already refused unknown keys; a section of a plugin that is gone is kept as is
            sections[key] = value
        elif p.config_class is not None:
            if not isinstance(value, dict):
                raise UsageError(f"config key 'backend.{key}': expected a section, got {_short(value)}")
            sections[key] = _build(p.config_class, value, f"backend.{key}")
        else:
            sections[key] = value
    return BackendConfig(name, sections)


def _build(cls: type, data: dict[str, Any], prefix: str) -> Any:
    if cls is BackendConfig:
        return _build_backend(data)
    hints = get_type_hints(cls)
    names = [f.name for f in fields(cls)]
    for key in data:
        if key not in names:
            dotted = f"{prefix}.{key}" if prefix else str(key)
            raise UsageError(f"unknown config key '{dotted}'")
    kwargs = {}
    for f in fields(cls):
        name = f.name
        dotted = f"{prefix}.{name}" if prefix else name
        if name not in data:
            raise UsageError(f"config key '{dotted}' is missing")
        kwargs[name] = _coerce(hints[name], data[name], dotted)
        if (rng := f.metadata.get("range")) is not None:
            _check_range(kwargs[name], rng, dotted)
    return cls(**kwargs)


def _check_range(value: Any, rng: Range, key: str) -> None:
    """UsageError naming the key and its declared range when a number (or a list's item) lies outside it."""
    items = value if isinstance(value, list) else [value]
    for i, v in enumerate(items):
        if v is None or not isinstance(v, int | float) or isinstance(v, bool):
            continue
        if not rng.holds(v):
            where = f"{key}[{i}]" if isinstance(value, list) else key
            raise UsageError(f"config key '{where}': expected a value in {rng.text()}, got {_short(v)}")


def check_seed(seed: int | None, option: str = "--seed") -> None:
    """A seed given on the command line: the declared range of run.seed, checked as navigate checks its ``--seed``
    (one line naming the option, before anything is made), not numpy's "expected non-negative integer"."""
    if seed is None:
        return
    rng = next(f.metadata["range"] for f in fields(RunConfig) if f.name == "seed")
    if not rng.holds(seed):
        raise UsageError(f"{option}: expected a value in {rng.text()} (the range of run.seed), got {_short(seed)}")


def declared_ranges(cls: type | None = None, prefix: str = "") -> list[tuple[str, Any, Range]]:
    """(key, type, range) of every key with a declared range: the core sections and the installed backends'."""
    if cls is None:
        rows = declared_ranges(Config, "")
        for name, p in sorted(plugins().items()):
            if p.config_class is not None:
                rows += declared_ranges(p.config_class, f"backend.{name}")
        return rows
    rows = []
    hints = get_type_hints(cls)
    for f in fields(cls):
        dotted = f"{prefix}.{f.name}" if prefix else f.name
        tp = hints[f.name]
        if is_dataclass(tp) and tp is not BackendConfig:
            rows += declared_ranges(tp, dotted)
        elif (rng := f.metadata.get("range")) is not None:
            rows.append((dotted, tp, rng))
    return rows


def schema() -> list[tuple[str, str, str]]:
    """(key, type, range) as text, every declared range (``python -m amco_cli.core.config`` prints the table of
    docs/safety.md)."""
    return [(key, _type_name(tp), rng.text()) for key, tp, rng in declared_ranges()]


if __name__ == "__main__":
    print("| key | type | range |\n|---|---|---|")
    for row in schema():
        print("| `{}` | {} | {} |".format(*row))


#: How a method picks its gait: from the cost map's patch (eq. 2), the PCA point (ProNav), a random
#: forest (RFC), or one fixed gait — the names of amco_cli/planning/gaits.py's policies.
METHOD_GAITS = ("map", "pca", "rfc", *GAIT_NAMES)

#: The cost-map layers a method may enable (``method.maps``): amco_cli/mapping/layers.py.
MAP_LAYERS = ("general", "history", "proprio")
#: planner.route: a minimum-cost route over the ground grid (the DWA follows its look-ahead point), or the DWA alone
ROUTE_MODES = ("grid", "none")


#: The most (v, ω) samples × rollout steps one DWA plan may score (see _check).
PLAN_MAX_SAMPLE_STEPS = 500_000


def _check(cfg: Config) -> None:
    """What one key's declared range cannot say: lengths of lists, names, and bounds between keys."""
    p = cfg.perception

    def need(ok: bool, key: str, what: str) -> None:
        if not ok:
            raise UsageError(f"config key '{key}': expected {what}")

    need(len(p.reliability.rho) == 3, "perception.reliability.rho", "3 weights (R, G, B)")
    need(len(p.reliability.lambdas) == 4, "perception.reliability.lambdas", "4 weights λ1..λ4")
    need(len(p.features.signals) >= 2, "perception.features.signals", "at least 2 signals")
    need(len(p.features.stats) >= 1, "perception.features.stats", "at least 1 statistic")
    for key, names in (("signals", p.features.signals), ("stats", p.features.stats)):  # a name twice is fitted twice
        twice = next((n for i, n in enumerate(names) if n in names[:i]), None)
        need(twice is None, f"perception.features.{key}", f"each name at most once ({_short(twice)} is given twice)")
    pl = cfg.planner
    need(0 < pl.v_max_crawl <= pl.v_max, "planner.v_max_crawl", "0 < v_max_crawl <= v_max")
    need(0 < pl.v_max_amble <= pl.v_max, "planner.v_max_amble", "0 < v_max_amble <= v_max")
    need(0 < pl.dt <= pl.horizon_s, "planner.dt", "a step in (0, horizon_s]")
    need(0 < pl.grid_cell_m < pl.grid_size_m, "planner.grid_cell_m", "a cell size in (0, grid_size_m)")
    need(pl.grid_size_m / pl.grid_cell_m <= 1000, "planner.grid_size_m",
         "at most 1000 cells of grid_cell_m a side (a 1000 × 1000 grid)")
    steps = pl.horizon_s / pl.dt * (pl.v_max / min(pl.v_max_crawl, pl.v_max_amble))
    slow = "v_max_crawl" if pl.v_max_crawl <= pl.v_max_amble else "v_max_amble"  # the gait whose rollouts are longest
    need(steps <= 10_000, "planner.dt",
         f"at most 10,000 rollout steps per sample (horizon_s / dt × v_max / {slow}: got {steps:.0f})")
    # One plan's work is samples × steps: 2,048,000 took 1.3 s and 1.1 GB here (64 × 128 samples, dt 0.01), so a
    # 10 Hz planner falls 13× behind; 500,000 bounds a plan near 0.3 s and 0.3 GB (the default is 6,300).
    need(pl.v_samples * pl.omega_samples * steps <= PLAN_MAX_SAMPLE_STEPS, "planner.v_samples",
         f"v_samples × omega_samples × rollout steps at most {PLAN_MAX_SAMPLE_STEPS:,} "
         f"(got {pl.v_samples} × {pl.omega_samples} × {steps:.0f}; steps = horizon_s / dt × v_max / {slow})")
    need(pl.route in ROUTE_MODES, "planner.route", "one of " + ", ".join(ROUTE_MODES))
    need(pl.grid_cell_m <= pl.route_cell_m < pl.grid_size_m / 4, "planner.route_cell_m",
         "a cell size in [grid_cell_m, grid_size_m / 4)")
    need(cfg.method.gait in METHOD_GAITS, "method.gait", "one of " + ", ".join(METHOD_GAITS))
    for i, name in enumerate(cfg.method.maps):
        need(name in MAP_LAYERS, f"method.maps[{i}]", "a map layer: " + ", ".join(MAP_LAYERS))
    need(len(set(cfg.method.maps)) == len(cfg.method.maps), "method.maps", "each layer at most once")
    check_limits(cfg)
    if cfg.scenario.goal is not None:
        need(len(cfg.scenario.goal) == 2, "scenario.goal", "[x, y] in metres")
    for i, s in enumerate(p.features.signals):
        try:
            parse_signal(s)
        except ValueError as exc:
            raise UsageError(f"config key 'perception.features.signals[{i}]': {exc}") from None


def check_limits(cfg: Config, backend: str | None = None) -> None:
    """The planner may not command more than the robot's hard limits (the backend plugin's MotionLimits)."""
    p = plugins().get(backend or cfg.backend.name)
    lim = p.limits if p is not None else None
    if lim is None:
        return
    pl = cfg.planner
    for key, value, bound, unit in (
        ("planner.v_max", pl.v_max, lim.v_max, "m/s"),
        ("planner.omega_max", pl.omega_max, lim.omega_max, "rad/s"),
        ("planner.accel_v", pl.accel_v, lim.accel_v, "m/s²"),
        ("planner.accel_omega", pl.accel_omega, lim.accel_omega, "rad/s²"),
    ):
        if bound is not None and value > bound:
            raise UsageError(f"config key '{key}': {value:g} {unit} exceeds the {p.name} robot's hard limit "
                             f"{bound:g} {unit} ({lim.source})")


def load_config(
    path: str | Path | typing.Sequence[str | Path] | None = None, overrides: typing.Iterable[str] = ()
) -> Config:
    """Defaults, then ``path`` (YAML files of the same shape, in order), then ``--set`` overrides."""
    default_path = default_config_path()
    data = _read_yaml(default_path)
    backend = data.setdefault("backend", {})
    for name, p in plugins().items():  # each installed backend brings its own section and defaults
        backend.setdefault(name, defaults(p))
    paths = [] if path is None else [path] if isinstance(path, str | Path) else list(path)
    for one in paths:
        _merge(data, _read_yaml(Path(one)), str(one))
    for text in overrides:
        parts, value = parse_override(text)
        _merge(data, _nest(parts, value), f"--set {text}")
    cfg = _build(Config, data, "")
    _check(cfg)
    return cfg
