"""Typed configuration: configs/default.yaml, a user's YAML file and ``--set a.b=c`` overrides.

``configs/default.yaml`` is the single source of every value; the dataclasses below only give
the shape and the types, so a key that is unknown or of the wrong type fails with a one-line
error that names it.

Why one module of ~540 lines: every section's shape sits in one place, beside the one loader that
merges, coerces and range-checks it, so a key is found, typed and validated in the same file.
"""

from __future__ import annotations

import difflib
import math
import types
import typing
from dataclasses import asdict, dataclass, field, fields, is_dataclass
from pathlib import Path
from typing import Any, Literal, Union, get_args, get_origin, get_type_hints

import yaml

from amco_cli.core.datatypes import parse_signal
from amco_cli.core.errors import DataError, UsageError
from amco_cli.core.errors import short_repr as _short
from amco_cli.core.files import YamlTooLarge, load_yaml_text, read_yaml
from amco_cli.core.resources import project_root


@dataclass(frozen=True)
class Range:
    """A numeric key's declared range (and unit), checked when the configuration loads: the schema of docs/safety.md.

    ``lo``/``hi`` None: unbounded on that side; ``open_lo``/``open_hi``: the bound itself is excluded. Resource-shaped
    keys (samples, beams, cells, pixels, threads) carry an upper bound of what a machine can hold, stated here rather
    than met as a MemoryError."""

    lo: float | None = None
    hi: float | None = None
    unit: str = ""
    open_lo: bool = False
    open_hi: bool = False

    def holds(self, v: float) -> bool:
        if self.lo is not None and (v < self.lo or (self.open_lo and v == self.lo)):
            return False
        return not (self.hi is not None and (v > self.hi or (self.open_hi and v == self.hi)))

    def text(self) -> str:
        def num(v: float) -> str:
            return str(int(v)) if float(v).is_integer() and abs(v) < 1e15 else f"{v:g}"

        lo = "-∞" if self.lo is None else num(self.lo)
        hi = "∞" if self.hi is None else num(self.hi)
        left = "(" if self.open_lo or self.lo is None else "["
        right = ")" if self.open_hi or self.hi is None else "]"
        return f"{left}{lo}, {hi}{right}" + (f" {self.unit}" if self.unit else "")


def ranged(lo: float | None = None, hi: float | None = None, unit: str = "", *, open_lo: bool = False,
           open_hi: bool = False, **kw: Any) -> Any:
    """A dataclass field with a declared :class:`Range` (``kw``: ``default=`` and the other ``field`` options)."""
    return field(metadata={"range": Range(lo, hi, unit, open_lo, open_hi)}, **kw)


def positive(unit: str = "", hi: float | None = None, **kw: Any) -> Any:
    """A field whose value must be > 0 (and at most ``hi``)."""
    return ranged(0.0, hi, unit, open_lo=True, **kw)


@dataclass
class CameraConfig:
    """Pinhole camera on the robot: image size, intrinsics (px) and mounting (m, degrees)."""

    width: int = ranged(8, 4096, "px")
    height: int = ranged(8, 4096, "px")
    fx: float = positive("px")
    fy: float = positive("px")
    cx: float = ranged(0.0, 4096.0, "px")
    cy: float = ranged(0.0, 4096.0, "px")
    mount_height: float = positive("m", 10.0)
    mount_forward: float = ranged(-5.0, 5.0, "m")
    pitch_deg: float = ranged(-89.0, 89.0, "°", open_lo=True, open_hi=True)


@dataclass
class FeatureConfig:
    """Which raw signals make a proprioceptive window, and how a window becomes a vector."""

    signals: list[str]
    stats: list[Literal["mean", "std", "min", "max", "ptp"]]
    window_s: float = positive("s", 60.0)
    hop_s: float = positive("s", 60.0)


@dataclass
class ReferenceConfig:
    """The stable reference that features are standardized against (ProNav)."""

    terrain: str
    gait: str


@dataclass
class CostConfig:
    """Costs (0–255) of labels that are not terrain."""

    obstacle: float = ranged(0.0, 255.0)
    water: float = ranged(0.0, 255.0)
    unknown: float = ranged(0.0, 255.0)


@dataclass
class ReliabilityConfig:
    """Eq. 4: ξ = λ1·r_mean + λ2·r_luma + λ3·r_hwt + λ4·O."""

    rho: list[float] = ranged(0.0, 1.0)
    lambdas: list[float] = ranged(0.0, 1.0)
    haar_threshold: float = positive(hi=255.0)
    haar_min_zero: float = ranged(0.0, 1.0)
    blur_net: str | None


@dataclass
class HistoryConfig:
    """Eq. 3: α and the bounded window of felt costs per terrain."""

    alpha: float = ranged(0.0, 1000.0)
    window_s: float = positive("s", 3600.0)
    rate_hz: float = positive("Hz", 100.0)


@dataclass
class ProprioMapConfig:
    """Eq. 5: U (a moderate terrain's cost), δ (cost per unit of s) and the ground range over which it fades."""

    U: float = ranged(0.0, 255.0)
    delta: float = ranged(0.0, 1e4)
    range_m: float = positive("m", 100.0)


@dataclass
class GaitPatchConfig:
    """Eq. 2: the ground patch ahead of the robot whose predominant terrain picks the gait."""

    ahead_m: float = ranged(0.0, 20.0, "m")
    size_m: float = positive("m", 20.0)


@dataclass
class PerceptionConfig:
    """Everything that turns an observation into the four cost maps, ξ and g*."""

    grid_n: int = ranged(1, 512, "px")
    gamma: float = ranged(0.0, 1e6)
    rescale_units: bool = field()
    ellipses: str = field()
    ellipse_confidence: float = ranged(0.0, 1.0, open_lo=True, open_hi=True)
    reference: ReferenceConfig
    features: FeatureConfig
    costs: CostConfig
    reliability: ReliabilityConfig
    history: HistoryConfig
    proprio_map: ProprioMapConfig
    gait_patch: GaitPatchConfig
    camera: CameraConfig
    segmenter: str
    image_timeout_s: float = positive("s", 60.0)


@dataclass
class PlannerConfig:
    """Eq. 7–9: DWA-style sampling and the objective's weights."""

    v_max: float = positive("m/s", 10.0)
    v_max_crawl: float = positive("m/s", 10.0)
    v_max_amble: float = positive("m/s", 10.0)
    omega_max: float = positive("rad/s", 10.0)
    beta_goal: float = ranged(0.0, 1e3)
    beta_obs: float = ranged(0.0, 1e3)
    beta_sur: float = ranged(0.0, 1e3)
    horizon_s: float = positive("s", 60.0)
    horizon_m: float = ranged(0.0, 50.0, "m")
    heading_weight: float = ranged(0.0, 100.0, "m/rad")
    dt: float = ranged(0.01, 10.0, "s")  # rollout steps: horizon / dt of them, times every sample
    v_samples: int = ranged(2, 64)
    omega_samples: int = ranged(2, 128)
    accel_v: float = positive("m/s²", 100.0)
    accel_omega: float = positive("rad/s²", 100.0)
    grid_cell_m: float = ranged(0.02, 5.0, "m")
    grid_size_m: float = positive("m", 100.0)  # with grid_cell_m: at most 1000 × 1000 cells (_check)
    view_range_m: float = positive("m", 100.0)
    route: str = "grid"
    route_cell_m: float = ranged(0.02, 5.0, "m", default=0.2)
    route_lookahead_m: float = positive("m", 50.0, default=2.0)
    route_hysteresis: float = ranged(0.0, 1.0, open_hi=True, default=0.05)
    route_hz: float = positive("Hz", 100.0, default=10.0)


@dataclass
class MethodConfig:
    """Which method drives, and which AMCO terms it uses (paper §V-B)."""

    name: str
    use_reliability: bool
    maps: list[str]
    surface: bool
    gait: str
    rfc_data: list[str]
    rfc_trees: int = ranged(1, 10_000)
    obstacles: Literal["lidar", "stereo"] = field()


@dataclass
class BackendConfig:
    """Which backend runs, and one section per installed backend (``backend.<name>``).

    Each section's shape, types and defaults come from the backend's own plugin
    (:class:`~amco_cli.core.backend.BackendPlugin`), so a third-party backend brings its own keys;
    ``cfg.backend.pybullet`` reads a section like an attribute.
    """

    name: str
    sections: dict[str, Any] = field(default_factory=dict)

    def __getattr__(self, key: str) -> Any:
        sections = self.__dict__.get("sections", {})
        if key in sections:
            return sections[key]
        raise AttributeError(f"no config section 'backend.{key}' (installed backends: {', '.join(sections)})")

    def to_dict(self) -> dict[str, Any]:
        """``{name, <backend>: {...}, ...}``: the YAML shape."""
        return {"name": self.name, **{k: asdict(v) if is_dataclass(v) else v for k, v in self.sections.items()}}


@dataclass
class ScenarioConfig:
    """The scenario to run and an optional goal (x, y) in the odometry frame."""

    name: str
    goal: list[float] | None


@dataclass
class EpisodeConfig:
    """When an episode ends, and the watchdog."""

    goal_tolerance_m: float = positive("m", 100.0)
    time_limit_s: float | None = positive("s", 86_400.0)
    stale_observation_s: float = positive("s", 3600.0)


def method_config_path(name: str) -> Path:
    """configs/methods/NAME.yaml, or NAME itself when it is a YAML file."""
    if name.endswith((".yaml", ".yml")):
        return Path(name)
    path = project_root() / "configs" / "methods" / f"{name}.yaml"
    if not path.is_file():
        known = sorted(p.stem for p in (project_root() / "configs" / "methods").glob("*.yaml"))
        raise UsageError(f"unknown method {name!r} (known: {', '.join(known)}; or a YAML file)")
    return path


@dataclass
class RunConfig:
    """Where outputs go, the seed, and the networks' threads."""

    root: str
    name: str
    seed: int = ranged(0, 2**32 - 1)  # numpy's seeds are unsigned 32-bit words
    threads: int = ranged(0, 256)  # 0: torch's default


@dataclass
class EvalConfig:
    """`amco eval scenarios`: what runs by default, --quick, and what each episode's record keeps."""

    methods: list[str]
    scenarios: list[str]
    trials: int = ranged(1, 100_000)
    quick_trials: int = ranged(1, 100_000)
    quick_methods: list[str] = field()
    quick_scenarios: list[str] = field()
    track_every: int = ranged(1, 100_000)
    confidence: float = ranged(0.0, 1.0, open_lo=True, open_hi=True)


@dataclass
class Config:
    """The whole resolved configuration."""

    perception: PerceptionConfig
    planner: PlannerConfig
    method: MethodConfig
    backend: BackendConfig
    scenario: ScenarioConfig
    episode: EpisodeConfig
    run: RunConfig
    eval: EvalConfig

    def to_dict(self) -> dict[str, Any]:
        """Plain data, as written to a run directory."""
        return {f.name: self.backend.to_dict() if f.name == "backend" else asdict(getattr(self, f.name))
                for f in fields(self)}

    def to_yaml(self) -> str:
        """The resolved configuration as YAML text."""
        return yaml.safe_dump(self.to_dict(), sort_keys=False)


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
    from amco_cli.core.plugins import plugins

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


def declared_ranges(cls: type | None = None, prefix: str = "") -> list[tuple[str, Any, Range]]:
    """(key, type, range) of every key with a declared range: the core sections and the installed backends'."""
    from amco_cli.core.plugins import plugins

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
METHOD_GAITS = ("map", "pca", "rfc", "trot", "crawl", "amble")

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
    pl = cfg.planner
    need(0 < pl.v_max_crawl <= pl.v_max, "planner.v_max_crawl", "0 < v_max_crawl <= v_max")
    need(0 < pl.v_max_amble <= pl.v_max, "planner.v_max_amble", "0 < v_max_amble <= v_max")
    need(0 < pl.dt <= pl.horizon_s, "planner.dt", "a step in (0, horizon_s]")
    need(0 < pl.grid_cell_m < pl.grid_size_m, "planner.grid_cell_m", "a cell size in (0, grid_size_m)")
    need(pl.grid_size_m / pl.grid_cell_m <= 1000, "planner.grid_size_m",
         "at most 1000 cells of grid_cell_m a side (a 1000 × 1000 grid)")
    steps = pl.horizon_s / pl.dt * (pl.v_max / min(pl.v_max_crawl, pl.v_max_amble))
    need(steps <= 10_000, "planner.dt",
         "at most 10,000 rollout steps per sample (horizon_s / dt, longer for a slower gait)")
    # One plan's work is samples × steps: 2,048,000 took 1.3 s and 1.1 GB here (64 × 128 samples, dt 0.01), so a
    # 10 Hz planner falls 13× behind; 500,000 bounds a plan near 0.3 s and 0.3 GB (the default is 6,300).
    need(pl.v_samples * pl.omega_samples * steps <= PLAN_MAX_SAMPLE_STEPS, "planner.v_samples",
         f"v_samples × omega_samples × rollout steps at most {PLAN_MAX_SAMPLE_STEPS:,} "
         f"(got {pl.v_samples} × {pl.omega_samples} × {steps:.0f})")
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
    from amco_cli.core.plugins import plugins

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
    from amco_cli.core.plugins import defaults, plugins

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
