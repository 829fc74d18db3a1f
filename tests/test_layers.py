"""The core's layers import only the layers below them, and never a backend package (issue 12)."""

from __future__ import annotations

import ast
from pathlib import Path

import amco_cli

PACKAGE = Path(amco_cli.__file__).parent
#: Bottom up; a module may import its own layer and those listed before it. ``examples`` (what a third party writes
#: on the backend contract, shipped for docs/backends.md) comes last: no layer of AMCO imports it.
LAYERS = ("core", "perception", "mapping", "planning", "runtime", "evaluation", "app", "examples")
BACKEND_PACKAGES = ("amco_pybullet", "amco_spot", "amco_replay")
#: Each layer's config sections, declared beside the code that reads them (issue 43): the one upward import allowed,
#: from the module that assembles the configuration tree; they import nothing of AMCO but the field helpers.
SECTION_MODULES = tuple(f"amco_cli.{layer}.config" for layer in LAYERS[1:-2])
TREE = Path("core") / "config_schema.py"
FIELDS = "amco_cli.core.config_fields"


def _imports(path: Path) -> list[str]:
    """Every module a file imports, also inside functions (lazy imports count too)."""
    names = []
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module:
            if node.level:
                raise AssertionError(f"{path}: relative import of {node.module!r}; write amco_cli.<layer>.<module>")
            names.append(node.module)
            if node.module == "amco_cli":
                names += [f"amco_cli.{a.name}" for a in node.names]
    return names


def _layer_of(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "amco_cli" and parts[1] in LAYERS else None


def _modules():
    return sorted(p for p in PACKAGE.rglob("*.py") if p.parent != PACKAGE)


def test_every_module_sits_in_a_layer():
    # _startup.py: the console script's early signal handler, run first by the package's __init__ (stdlib only), so
    # that a stop while the layers are still loading is one line (issue 45); it belongs to no layer by design
    loose = [p.name for p in PACKAGE.glob("*.py") if p.name not in ("__init__.py", "_startup.py")]
    assert loose == [], f"modules outside a layer: {loose}"
    assert not [n for n in _imports(PACKAGE / "_startup.py") if n.startswith("amco")]  # stdlib only
    assert {p.relative_to(PACKAGE).parts[0] for p in _modules()} == set(LAYERS)


def test_no_layer_imports_one_above_it():
    bad = []
    for path in _modules():
        own = LAYERS.index(path.relative_to(PACKAGE).parts[0])
        for name in _imports(path):
            layer = _layer_of(name)
            if path.relative_to(PACKAGE) == TREE and name in SECTION_MODULES:
                continue
            if layer is not None and LAYERS.index(layer) > own:
                bad.append(f"{path.relative_to(PACKAGE)} imports {name}")
    assert bad == []


def test_core_library_never_imports_a_backend():
    bad = [
        f"{path.relative_to(PACKAGE)} imports {name}"
        for path in [*_modules(), PACKAGE / "__init__.py"]
        for name in _imports(path)
        if name.split(".")[0] in BACKEND_PACKAGES
    ]
    assert bad == []


def test_the_config_sections_of_the_layers_import_only_the_field_helpers():
    """The core assembles the configuration tree from the layers' sections without importing any of their code."""
    found = sorted(".".join(("amco_cli", *p.relative_to(PACKAGE).with_suffix("").parts))
                   for p in PACKAGE.glob("*/config.py") if p.parent.name != "core")
    assert found == sorted(SECTION_MODULES)
    bad = [f"{name} imports {imp}"
           for name in SECTION_MODULES
           for imp in _imports(PACKAGE / name.split(".")[1] / "config.py")
           if imp.split(".")[0] == "amco_cli" and imp != FIELDS]
    assert bad == []
