"""The shape of the configuration: the ``Config`` tree, one dataclass per section, each key's type and declared range.

Each section is declared beside the code that reads it: ``perception/config.py`` (camera, features, reference,
reliability), ``mapping/config.py`` (costs, history, proprio_map), ``planning/config.py`` (gait_patch, planner,
method), ``runtime/config.py`` (episode), ``evaluation/config.py`` (eval), each backend's in its plugin. Here are
the core's own (backend, scenario, run), the ``perception`` section that gathers the perception, mapping and
planning keys of configs/default.yaml's ``perception:`` block, and the tree; the layers' sections are imported
(they import nothing of AMCO but ``core/config_fields.py``, the helpers every section is declared with) and
re-exported, so ``amco_cli.core.config`` names them all as before.

The shape is what the backend contract (``amco_cli.core.backend``: a plugin creates a backend from a
:class:`Config`) and the loader (``amco_cli.core.config``, which merges, coerces and range-checks
configs/default.yaml, a user's files and ``--set`` overrides into it) both need. It lives here, below
both, so the loader can ask the installed plugins for their sections while the contract names the
configuration without importing the loader. Code reads these names from ``amco_cli.core.config``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields, is_dataclass
from typing import Any

import yaml

from amco_cli.core.config_fields import Range as Range
from amco_cli.core.config_fields import positive as positive
from amco_cli.core.config_fields import ranged as ranged
from amco_cli.evaluation.config import EvalConfig as EvalConfig
from amco_cli.mapping.config import CostConfig as CostConfig
from amco_cli.mapping.config import HistoryConfig as HistoryConfig
from amco_cli.mapping.config import ProprioMapConfig as ProprioMapConfig
from amco_cli.perception.config import CameraConfig as CameraConfig
from amco_cli.perception.config import FeatureConfig as FeatureConfig
from amco_cli.perception.config import ReferenceConfig as ReferenceConfig
from amco_cli.perception.config import ReliabilityConfig as ReliabilityConfig
from amco_cli.planning.config import GaitPatchConfig as GaitPatchConfig
from amco_cli.planning.config import MethodConfig as MethodConfig
from amco_cli.planning.config import PlannerConfig as PlannerConfig
from amco_cli.runtime.config import EpisodeConfig as EpisodeConfig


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
class RunConfig:
    """Where outputs go, the seed, and the networks' threads."""

    root: str
    name: str
    seed: int = ranged(0, 2**32 - 1)  # numpy's seeds are unsigned 32-bit words
    threads: int = ranged(0, 256)  # 0: torch's default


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
