"""The backend plugins of this process: those the entry-point group ``amco.backends`` names, and those
:func:`register_plugin` adds in-process (a notebook, a test).

An entry point names a :class:`~amco_cli.core.backend.BackendPlugin` (``name = "package:PLUGIN"``). A plugin that
fails to load is kept aside with its error and never breaks the others. This is the part of the plugin machinery
that the config loader needs (each plugin's section and defaults), so it sits below the loader; creating a backend
from a loaded configuration, the requirement checks and the listings are ``amco_cli.core.plugins``, above it.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Mapping
from importlib.metadata import entry_points
from pathlib import Path
from typing import Any

from amco_cli.core.backend import GROUP, BackendPlugin
from amco_cli.core.errors import UsageError
from amco_cli.core.files import read_yaml

_REGISTERED: dict[str, BackendPlugin] = {}
_TARGETS: dict[str, str] = {}  # entry-point targets ("amco_spot:PLUGIN") by backend name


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
    broken = broken_plugins()
    if name in broken:
        raise UsageError(f"backend {name!r} {broken[name][1]}")
    known = ", ".join(sorted(found)) or "none"
    raise UsageError(f"unknown backend {name!r} (installed: {known})")


def broken_plugins() -> dict[str, tuple[str, str]]:
    """(entry-point target, error) of each installed plugin that fails to load, so listings can show why."""
    return _entry_point_plugins()[1]


def origin(name: str) -> str | None:
    """Where the usable plugin ``name`` comes from: its entry-point target, or "registered in-process"."""
    if name in _REGISTERED:
        return "registered in-process"
    return _TARGETS.get(name)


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
