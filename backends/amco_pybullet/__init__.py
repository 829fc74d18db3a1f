"""PyBullet quadruped simulator: an A1 walking on outdoor terrains, with camera, proprioception and scenarios."""

from __future__ import annotations

import sys
from pathlib import Path

from amco_cli.core.backend import BackendPlugin, ScenarioInfo

from .config import PybulletConfig
from .limits import LIMITS
from .quiet import quiet_c_output


def _import_pybullet_quietly() -> None:
    """PyBullet prints its build time on import (to C's stderr in this build); keep the CLI's output clean."""
    if "pybullet" in sys.modules:
        return
    with quiet_c_output():
        import pybullet  # noqa: F401


_import_pybullet_quietly()


def create(config: object) -> object:
    """The simulator backend for a configuration."""
    from .backend import PybulletBackend

    return PybulletBackend(config)  # type: ignore[arg-type]


def describe_scenario(name: str) -> ScenarioInfo:
    """A scenario file's goal, time limit and layout, without starting the simulator (UsageError if unknown)."""
    from .scenario import load_library, load_scenario, look_colors

    library = load_library()
    sc = load_scenario(name, library)
    return ScenarioInfo(sc.name, sc.goal, sc.time_limit_s, sc, look_colors(library), stuck_s=sc.stuck_s)


def random_scenario(seed: int, index: int) -> dict:
    """Course ``index`` of ``seed`` of the freeze hunt's generator (random_courses.py), as a scenario mapping."""
    from .random_courses import random_course

    return random_course(seed, index)


PLUGIN = BackendPlugin(
    name="pybullet",
    create=create,  # type: ignore[arg-type]
    description=(__doc__ or "").strip().splitlines()[0],
    config_class=PybulletConfig,
    defaults=Path(__file__).with_name("defaults.yaml"),
    requires=("pybullet",),
    scenario=describe_scenario,
    limits=LIMITS,
    default_scenario="scenario1",  # the paper's scenario 1: what `amco navigate` runs without --scenario
    random_scenario=random_scenario,  # amco eval scenarios --random N --seed S
)
