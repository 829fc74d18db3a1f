"""Where the project's shipped resources (configs/, datasets/, models/) live.

The *resource root* is the folder that holds ``configs/default.yaml``, ``datasets/`` and ``models/``;
relative resource paths in configs (``models/seg/default.pt``) are relative to it. It is, first found:

1. ``$AMCO_HOME`` when set (an error if it holds no ``configs/default.yaml``: a set override never
   falls back silently);
2. the checkout this code runs from (an editable install, or ``PYTHONPATH`` pointing at the repo);
3. the resources a wheel installs as package data, ``amco_cli/data/`` (see setup.py).
"""

from __future__ import annotations

import os
from importlib.resources import files
from pathlib import Path

from amco_cli.core.errors import UsageError

#: The file whose presence marks a resource root.
MARKER = Path("configs") / "default.yaml"


def _is_root(path: Path) -> bool:
    return (path / MARKER).is_file()


def _checkout() -> Path | None:
    """The repo root above this package, when it is a checkout (has pyproject.toml and configs/)."""
    root = Path(__file__).resolve().parents[2]
    return root if (root / "pyproject.toml").is_file() and _is_root(root) else None


def _installed() -> Path | None:
    """``amco_cli/data/`` of an installed wheel, when it is a real folder (it is for a pip install)."""
    data = files("amco_cli").joinpath("data")
    return data if isinstance(data, Path) and _is_root(data) else None


def project_root() -> Path:
    """The resource root: ``$AMCO_HOME``, else the checkout, else the installed package data."""
    env = os.environ.get("AMCO_HOME")
    if env:
        root = Path(env).expanduser()
        if not _is_root(root):
            raise UsageError(f"AMCO_HOME={env}: no {MARKER} there; point it at an AMCO checkout or unset it")
        return root
    root = _checkout() or _installed()
    if root is None:
        raise UsageError(
            f"cannot find AMCO's {MARKER} (neither in a checkout nor in the installed package): "
            "reinstall AMCO or set AMCO_HOME to a checkout"
        )
    return root


def root_source() -> str:
    """Which rule found :func:`project_root`: ``$AMCO_HOME``, the checkout, or the installed package."""
    if os.environ.get("AMCO_HOME"):
        return "$AMCO_HOME"
    return "the checkout" if _checkout() is not None else "the installed package"


def resource(relative: str | Path) -> Path:
    """A path relative to the resource root; absolute paths and existing relative paths pass through."""
    p = Path(relative).expanduser()
    if p.is_absolute() or p.exists():
        return p
    return project_root() / p


#: The resource root's folders that a user's relative input path may name (``datasets/sample_scenes/rgb``).
SHIPPED_DIRS = ("configs", "datasets", "models")


def shipped_input(path: str | Path) -> Path:
    """An input path as the user gave it, or the shipped file it names when it is not in the current folder.

    ``datasets/sample_scenes/rgb`` means the folder in the current directory when there is one; otherwise, and
    only for paths under ``configs/``, ``datasets/`` or ``models/``, the one shipped in the resource root, so the
    README's commands run from any folder on an installed wheel. Anything else is returned unchanged, so an
    error still names the path that was typed.
    """
    p = Path(path).expanduser()
    if p.is_absolute() or p.exists() or not p.parts or p.parts[0] not in SHIPPED_DIRS:
        return p
    try:
        candidate = project_root() / p
    except UsageError:
        return p
    return candidate if candidate.exists() else p
