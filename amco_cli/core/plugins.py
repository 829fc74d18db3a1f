"""The installed backends: checking what a plugin needs, listing them, and creating one from a configuration.

Which plugins there are (entry points of the group ``amco.backends``, or :func:`register_plugin` in-process) is
``amco_cli.core.registry``; its functions are read from here as well. A plugin that fails to load is listed with
its error and never breaks the others.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from amco_cli.core.backend import Backend, BackendPlugin, Recorder, ScenarioInfo
from amco_cli.core.config import Config, check_limits, load_config
from amco_cli.core.errors import UsageError
from amco_cli.core.motion_gate import limit_motion
from amco_cli.core.registry import broken_plugins, origin, plugin, plugins
from amco_cli.core.registry import defaults as defaults
from amco_cli.core.registry import register_plugin as register_plugin
from amco_cli.core.registry import unregister_plugin as unregister_plugin


@dataclass(frozen=True)
class BackendInfo:
    """One installed backend as ``amco backends`` lists it."""

    name: str
    target: str
    description: str
    status: str


def requirement_problems(p: BackendPlugin) -> dict[str, str]:
    """The modules a plugin needs that do not import here, each with why: not installed, or installed but
    failing to import (a broken or mismatched extra raises ImportError from inside the package)."""
    return {m: why for m in p.requires if (why := import_problem(m)) is not None}


def import_problem(module: str) -> str | None:
    """None when ``module`` imports; else "not installed" or "fails to import (ImportError: ...)", one line."""
    try:
        if importlib.util.find_spec(module) is None:
            return "not installed"
    except (ImportError, ValueError):
        return "not installed"
    try:
        importlib.import_module(module)
    except ImportError as exc:  # present but broken: a missing shared library, a mismatched dependency
        first = (str(exc).strip().splitlines() or [""])[0]
        return f"fails to import ({type(exc).__name__}: {first})"
    return None


def missing_requirements(p: BackendPlugin) -> list[str]:
    """The modules a plugin needs that do not import here (missing or broken)."""
    return list(requirement_problems(p))


def install_hint(p: BackendPlugin) -> str:
    """``pip install 'amco[spot]'`` for a plugin with an extra, else the missing modules themselves."""
    what = p.extra or " ".join(missing_requirements(p)) or p.name
    return f"pip install '{what}'"


def _needs(p: BackendPlugin, problems: dict[str, str]) -> str:
    """'rosbags (not installed): pip install ...' — what is wrong with each module, and the fix."""
    return ", ".join(f"{m} ({why})" for m, why in problems.items()) + f": {install_hint(p)}"


def check_requirements(p: BackendPlugin) -> None:
    """UsageError naming the pip command when a plugin's dependencies are missing or broken."""
    problems = requirement_problems(p)
    if problems:
        raise UsageError(f"the {p.name} backend needs {_needs(p, problems)}")


def list_backends() -> list[BackendInfo]:
    """Installed backends with their description and status (what is missing, and the fix)."""
    out = []
    for name, p in sorted(plugins().items()):
        missing = missing_requirements(p)
        status = "available" if not missing else f"needs {install_hint(p)}"
        out.append(BackendInfo(name, origin(name) or "?", p.description, status))
    for name, (target, error) in sorted(broken_plugins().items()):
        if name not in plugins():
            out.append(BackendInfo(name, target, "", error))
    return sorted(out, key=lambda b: b.name)


def load_backend(name: str, config: Config | None = None) -> Backend:
    """Create the backend registered as ``name`` (``config=None``: configs/default.yaml), behind the gate that
    clips every command to the plugin's declared ``limits`` (core.motion_gate; a backend that enforces them
    itself, Spot, comes back as it is)."""
    p = plugin(name)
    check_requirements(p)
    cfg = config if config is not None else load_config()
    check_limits(cfg, name)
    return limit_motion(p.create(cfg), p.limits)


def scenario_info(backend_name: str, scenario: str | None) -> ScenarioInfo | None:
    """What backend ``backend_name`` knows of ``scenario`` without starting it (None: nothing)."""
    if not scenario:
        return None
    p = plugins().get(backend_name)
    if p is None or p.scenario is None:
        return None
    return p.scenario(scenario)


def make_recorder(path: Path, config: Config) -> Recorder:
    """The recorder an installed plugin offers for ``path``'s suffix (``--record FILE.mcap``)."""
    return recorder_factory(path)(path, config)


def recorder_factory(path: Path) -> Callable[[Path, Config], Recorder]:
    """Which recorder would write ``path``; UsageError (with the install command) before anything is made."""
    suffix = path.suffix.lower()
    offers = {s: p for p in plugins().values() for s in p.recorders}
    if suffix not in offers:
        known = ", ".join(sorted(offers)) or "none installed"
        raise UsageError(f"--record {path}: no recorder for '{suffix}' files (known: {known})")
    p = offers[suffix]
    problems = requirement_problems(p)
    if problems:
        raise UsageError(f"--record {path} needs {_needs(p, problems)}")
    return p.recorders[suffix]
