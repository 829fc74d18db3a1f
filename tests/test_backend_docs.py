"""docs/backends.md names every field a backend fills: it cannot fall behind the dataclasses or the backends."""

from __future__ import annotations

import ast
import dataclasses
import re
from pathlib import Path

import pytest
from amco_pybullet.backend import Truth

from amco_cli.core.backend import Backend, MotionLimits, ScenarioInfo
from amco_cli.core.datatypes import Observation

from .conftest import ROOT

DOC = ROOT / "docs" / "backends.md"


def table_names(text: str) -> set[str]:
    """The names that open a row of a Markdown table as code (``| `name` |`` or ``| `name(...)` ...``)."""
    return {m.group(1) for m in re.finditer(r"^\| `([A-Za-z_][A-Za-z0-9_]*)", text, flags=re.MULTILINE)}


def section(cls_name: str) -> str:
    """The text of the ``###`` section of docs/backends.md whose heading names ``cls_name`` in code."""
    text = DOC.read_text(encoding="utf-8")
    parts = re.split(r"^(?=#{2,3} )", text, flags=re.MULTILINE)
    found = [p for p in parts if p.startswith("### ") and f"`{cls_name}`" in p.splitlines()[0]]
    assert len(found) == 1, f"docs/backends.md: expected one ### section naming `{cls_name}`, found {len(found)}"
    return found[0]


def extra_keys(path: Path) -> set[str]:
    """The ``Observation.extra`` keys one module writes: ``extra={...}``, ``….extra.update({...})`` and
    ``….extra["key"] = ...``."""
    keys: set[str] = set()

    def literal_keys(node: ast.AST) -> set[str]:
        """The string keys of a dict display."""
        if not isinstance(node, ast.Dict):
            return set()
        return {k.value for k in node.keys if isinstance(k, ast.Constant) and isinstance(k.value, str)}

    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Call):
            keys |= {k for kw in node.keywords if kw.arg == "extra" for k in literal_keys(kw.value)}
            f = node.func
            if isinstance(f, ast.Attribute) and f.attr == "update" and getattr(f.value, "attr", None) == "extra":
                keys |= {k for a in node.args for k in literal_keys(a)}
        elif isinstance(node, ast.Assign):
            for t in node.targets:
                if (isinstance(t, ast.Subscript) and getattr(t.value, "attr", None) == "extra"
                        and isinstance(t.slice, ast.Constant)):
                    keys.add(str(t.slice.value))
    return keys


def backend_extra_keys() -> set[str]:
    """Every ``extra`` key any in-repo backend writes (backends/, the toy plugin of tests/plugins/)."""
    files = [*sorted((ROOT / "backends").rglob("*.py")), *sorted((ROOT / "tests" / "plugins").glob("*.py"))]
    return set().union(*(extra_keys(f) for f in files))


@pytest.mark.parametrize("cls", [Observation, ScenarioInfo, MotionLimits, Truth], ids=lambda c: c.__name__)
def test_every_dataclass_field_has_a_row(cls):
    names = table_names(section(cls.__name__))
    missing = [f.name for f in dataclasses.fields(cls) if f.name not in names]
    assert not missing, f"docs/backends.md's {cls.__name__} section has no table row for field(s) {missing}"


def test_every_extra_key_a_backend_writes_has_a_row():
    keys = backend_extra_keys()
    # the scan itself works: the keys the navigator and the episode read are found
    assert {"range_max", "stereo_ranges", "stereo_range_max", "recorded_v", "recorded_omega", "stale"} <= keys, keys
    names = table_names(section("Observation"))
    missing = sorted(keys - names)
    assert not missing, f"docs/backends.md has no row for the extra key(s) {missing}"


def test_every_contract_member_has_a_row():
    names = table_names(DOC.read_text(encoding="utf-8"))
    members = [m for m in ("reset", "step", "period_s", "termination", "scenario_info", "close") if hasattr(Backend, m)]
    missing = [m for m in (*members, "truth", "enforces_limits") if m not in names]
    assert not missing, f"docs/backends.md has no contract row for {missing}"
