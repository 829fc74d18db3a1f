"""The installed backends: plugins found through the entry-point group ``amco.backends``.

An entry point names a :class:`~amco_cli.core.backend.BackendPlugin` (``name = "package:PLUGIN"``).
:func:`register_plugin` adds one in-process (a notebook, a test). A plugin that fails to load is
listed with its error and never breaks the others.
"""

from __future__ import annotations

import functools
import importlib.util
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from importlib.metadata import entry_points
from pathlib import Path
from typing import TYPE_CHECKING, Any

from amco_cli.core.backend import GROUP, Backend, BackendPlugin, Recorder, ScenarioInfo
from amco_cli.core.errors import UsageError
from amco_cli.core.files import read_yaml

if TYPE_CHECKING:
    from amco_cli.core.config import Config

_REGISTERED: dict[str, BackendPlugin] = {}
_TARGETS: dict[str, str] = {}  # entry-point targets ("amco_spot:PLUGIN") by backend name


@dataclass(frozen=True)
class BackendInfo:
    """One installed backend as ``amco backends`` lists it."""

    name: str
    target: str
    description: str
    status: str


@functools.cache
def _entry_point_plugins() -> tuple[dict[str, BackendPlugin], dict[str, tuple[str, str]]]:
    """Plugins of the installed entry points, and (target, error) of those that fail to load."""
    _TARGETS.clear()
    good: dict[str, BackendPlugin] = {}
    bad: dict[str, tuple[str, str]] = {}
    for ep in entry_points(group=GROUP):
        try:
            obj = ep.load()
        except Exception as exc:  # a broken plugin must not break the others
            bad[ep.name] = (ep.value, f"fails to load: {type(exc).__name__}: {exc}")
            continue
        if not isinstance(obj, BackendPlugin):  # an older entry point naming a factory: its module's PLUGIN
            module = sys.modules.get(ep.module)
            found = getattr(module, "PLUGIN", None)
            if isinstance(found, BackendPlugin):
                obj = found
            elif callable(obj):
                obj = BackendPlugin(name=ep.name, create=obj, description=_first_line(module))
            else:
                bad[ep.name] = (ep.value, f"fails to load: {ep.value} is not an amco BackendPlugin")
                continue
        good[ep.name] = obj
        _TARGETS[ep.name] = ep.value
    return good, bad


def _first_line(module: object) -> str:
    lines = (getattr(module, "__doc__", None) or "").strip().splitlines()
    return lines[0] if lines else ""


def register_plugin(plugin: BackendPlugin) -> None:
    """Make ``plugin`` available in this process, beside (or instead of) an installed one of that name."""
    _REGISTERED[plugin.name] = plugin


def unregister_plugin(name: str) -> None:
    """Undo :func:`register_plugin` (tests)."""
    _REGISTERED.pop(name, None)


def plugins() -> dict[str, BackendPlugin]:
    """Every usable backend plugin by name (in-process registrations win over entry points)."""
    return {**_entry_point_plugins()[0], **_REGISTERED}


def plugin(name: str) -> BackendPlugin:
    """The plugin registered as ``name``, or a UsageError that lists the installed ones."""
    found = plugins()
    if name in found:
        return found[name]
    broken = _entry_point_plugins()[1]
    if name in broken:
        raise UsageError(f"backend {name!r} {broken[name][1]}")
    known = ", ".join(sorted(found)) or "none"
    raise UsageError(f"unknown backend {name!r} (installed: {known})")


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


def defaults(p: BackendPlugin) -> dict[str, Any]:
    """A plugin's ``backend.<name>`` defaults as plain data (a YAML file is read with safe_load)."""
    raw = p.defaults
    if raw is None:
        return {}
    if isinstance(raw, Mapping):
        return _plain(raw)
    path = Path(raw)
    data = read_yaml(path)
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise UsageError(f"{path}: the defaults of backend {p.name!r} must be a mapping")
    return data


def _plain(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    return value


def list_backends() -> list[BackendInfo]:
    """Installed backends with their description and status (what is missing, and the fix)."""
    out = []
    for name, p in sorted(plugins().items()):
        missing = missing_requirements(p)
        status = "available" if not missing else f"needs {install_hint(p)}"
        target = _TARGETS.get(name) if name not in _REGISTERED else "registered in-process"
        out.append(BackendInfo(name, target or "?", p.description, status))
    for name, (target, error) in sorted(_entry_point_plugins()[1].items()):
        if name not in plugins():
            out.append(BackendInfo(name, target, "", error))
    return sorted(out, key=lambda b: b.name)


def load_backend(name: str, config: Config | None = None) -> Backend:
    """Create the backend registered as ``name`` (``config=None``: configs/default.yaml)."""
    from amco_cli.core.config import check_limits, load_config

    p = plugin(name)
    check_requirements(p)
    cfg = config if config is not None else load_config()
    check_limits(cfg, name)
    return p.create(cfg)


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
