"""The shape of the configuration: one dataclass per section, each key's type and declared range.

The shape is what the backend contract (``amco_cli.core.backend``: a plugin creates a backend from a
:class:`Config`) and the loader (``amco_cli.core.config``, which merges, coerces and range-checks
configs/default.yaml, a user's files and ``--set`` overrides into it) both need. It lives here, below
both, so the loader can ask the installed plugins for their sections while the contract names the
configuration without importing the loader. Code reads these names from ``amco_cli.core.config``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields, is_dataclass
from typing import Any, Literal

import yaml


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
    route_rotate_deg: float = ranged(0.0, 180.0, "deg", open_lo=True, default=90.0)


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
    """The scenario to run (None: the backend's own default) and an optional goal (x, y) in the odometry frame."""

    name: str | None
    goal: list[float] | None


@dataclass
class EpisodeConfig:
    """When an episode ends, and the watchdog."""

    goal_tolerance_m: float = positive("m", 100.0)
    time_limit_s: float | None = positive("s", 86_400.0)
    stale_observation_s: float = positive("s", 3600.0)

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
