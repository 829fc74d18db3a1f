"""AMCO: adaptive multimodal coupling of vision and proprioception for quadruped navigation."""

from amco_cli import _startup

_startup.install()  # first: a stop while the `amco` command loads is one line (the console script only)

from amco_cli.core.config import Config, load_config  # noqa: E402
from amco_cli.core.datatypes import Command, Gait, Observation  # noqa: E402
from amco_cli.core.plugins import load_backend  # noqa: E402

__all__ = ["Command", "Config", "Gait", "Observation", "load_backend", "load_config"]
__version__ = "0.1.0"
