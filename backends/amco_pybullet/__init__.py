"""PyBullet quadruped simulator: an A1 walking on outdoor terrains, with camera, proprioception and scenarios."""

from __future__ import annotations

import ctypes
import os
import sys

STATUS = "available"


def _import_pybullet_quietly() -> None:
    """PyBullet prints its build time to C's stdout on import; keep the CLI's output clean.

    C's stdout is made unbuffered and pointed at /dev/null while pybullet loads, so the message
    cannot linger in a buffer that a later fork (OpenCV's import forks) or the exit would flush.
    """
    if "pybullet" in sys.modules:
        return
    sys.stdout.flush()
    libc = ctypes.CDLL(None)
    try:
        c_stdout = ctypes.c_void_p.in_dll(libc, "stdout")
        libc.fflush(c_stdout)
        libc.setvbuf(c_stdout, None, 2, 0)  # _IONBF
    except ValueError:  # not glibc: fall back to flushing
        c_stdout = None
    saved = os.dup(1)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 1)
            import pybullet  # noqa: F401

            libc.fflush(None)
    finally:
        os.dup2(saved, 1)
        os.close(saved)


_import_pybullet_quietly()


def create(config: object) -> object:
    """The simulator backend for a configuration."""
    from .backend import PybulletBackend

    return PybulletBackend(config)  # type: ignore[arg-type]
