"""PyBullet quadruped simulator: an A1 walking on outdoor terrains, with camera, proprioception and scenarios."""

from __future__ import annotations

import ctypes
import os
import sys

STATUS = "available"


def _import_pybullet_quietly() -> None:
    """PyBullet prints its build time to stdout on import; keep the CLI's output clean."""
    if "pybullet" in sys.modules:
        return
    sys.stdout.flush()
    libc = ctypes.CDLL(None)
    libc.fflush(None)
    saved = os.dup(1)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 1)
            import pybullet  # noqa: F401

            libc.fflush(None)  # the message sits in C's stdout buffer: flush it here
    finally:
        os.dup2(saved, 1)
        os.close(saved)


_import_pybullet_quietly()


def create(config: object) -> object:
    """The simulator backend for a configuration."""
    from .backend import PybulletBackend

    return PybulletBackend(config)  # type: ignore[arg-type]
