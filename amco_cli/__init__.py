"""AMCO: adaptive multimodal coupling of vision and proprioception for quadruped navigation."""

from .backends import load_backend
from .config import Config, load_config
from .types import Command, Gait, Observation

__all__ = ["Command", "Config", "Gait", "Observation", "load_backend", "load_config"]
__version__ = "0.1.0"
