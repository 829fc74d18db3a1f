"""Architecture checks: no import cycles among the project's modules and no function longer than 80 lines.

Both walk the source with ``ast`` rather than importing it. The import graph counts every ``import`` and
``from ... import`` anywhere in a module, lazy ones inside functions included, so an import moved into a
function body cannot hide a cycle; ``if TYPE_CHECKING:`` imports count too.
"""

from __future__ import annotations

import ast
from collections.abc import Iterable, Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: Source roots: each maps a folder to the package prefix of the modules below it ("" = the folder's children
#: are top-level packages).
SOURCE_ROOTS: tuple[tuple[Path, str], ...] = ((ROOT / "amco_cli", "amco_cli"), (ROOT / "backends", ""))
#: The longest a function or method may be, in lines from its ``def`` (decorators excluded) to its last line.
MAX_FUNCTION_LINES = 80


def module_files(roots: Iterable[tuple[Path, str]] = SOURCE_ROOTS) -> dict[str, Path]:
    """Map each module's dotted name to its file, so the checks see the project as Python imports it."""
    found: dict[str, Path] = {}
    for folder, prefix in roots:
        for path in sorted(folder.rglob("*.py")):
            parts = list(path.relative_to(folder).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            name = ".".join(([prefix] if prefix else []) + parts)
            if name:
                found[name] = path
    return found


def _is_package(name: str, files: dict[str, Path]) -> bool:
    """Whether a module is a package (its file is an ``__init__.py``), which decides how relative imports resolve."""
    return files[name].name == "__init__.py"


def _resolve_from(node: ast.ImportFrom, importer: str, files: dict[str, Path]) -> str:
    """The absolute module name a ``from X import ...`` refers to, relative levels resolved against the importer."""
    if not node.level:
        return node.module or ""
    package = importer if _is_package(importer, files) else importer.rpartition(".")[0]
    for _ in range(node.level - 1):
        package = package.rpartition(".")[0]
    return ".".join(part for part in (package, node.module) if part)


def _known_module(name: str, files: dict[str, Path]) -> str | None:
    """The project module an imported name refers to (the name itself or its nearest enclosing module), or None."""
    while name:
        if name in files:
            return name
        name = name.rpartition(".")[0]
    return None


def imported_modules(importer: str, tree: ast.AST, files: dict[str, Path]) -> set[str]:
    """Every project module one module imports, anywhere in its body, so lazy imports count like top-level ones."""
    targets: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = _resolve_from(node, importer, files)
            # `from pkg import name` imports the submodule pkg.name when there is one, else a name of pkg
            names = [f"{base}.{alias.name}" if f"{base}.{alias.name}" in files else base for alias in node.names]
        else:
            continue
        targets.update(m for n in names if (m := _known_module(n, files)) is not None)
    return targets


def import_graph(files: dict[str, Path]) -> dict[str, set[str]]:
    """The project's module graph: each module and the project modules it imports."""
    return {
        name: imported_modules(name, ast.parse(path.read_text(encoding="utf-8"), filename=str(path)), files)
        for name, path in files.items()
    }


def strongly_connected(graph: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's strongly connected components of a graph (iterative, so deep graphs do not hit the recursion limit)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    components: list[list[str]] = []
    for start in sorted(graph):
        if start in index:
            continue
        work: list[tuple[str, Iterator[str]]] = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph.get(child, ())))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                components.append(sorted(component))
    return components


def import_cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Every import cycle: each strongly connected component of more than one module, and each self-import."""
    cycles = [c for c in strongly_connected(graph) if len(c) > 1]
    cycles += [[name] for name, targets in graph.items() if name in targets]
    return sorted(cycles)


def cycle_path(component: list[str], graph: dict[str, set[str]]) -> list[str]:
    """One shortest import chain from the component's first module back to itself, so a report shows a real path."""
    start, members = component[0], set(component)
    parent: dict[str, str] = {}
    frontier = [start]
    while frontier:
        nxt = []
        for node in frontier:
            for child in sorted(graph[node] & members):
                if child == start:
                    path = [node]
                    while path[-1] != start:
                        path.append(parent[path[-1]])
                    return [start, *reversed(path[:-1]), start] if node != start else [start, start]
                if child not in parent:
                    parent[child] = node
                    nxt.append(child)
        frontier = nxt
    raise ValueError(f"{component} is not a cycle")


def long_functions(path: Path, limit: int = MAX_FUNCTION_LINES) -> list[tuple[int, str, int]]:
    """Each function or method (nested ones too) over the limit, as (line, qualified name, length), to be split."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    found: list[tuple[int, str, int]] = []

    def visit(node: ast.AST, scope: str) -> None:
        """Walk the tree keeping the enclosing names, so a report names the method and not only the line."""
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
                name = f"{scope}.{child.name}" if scope else child.name
                if not isinstance(child, ast.ClassDef):
                    length = child.end_lineno - child.lineno + 1
                    if length > limit:
                        found.append((child.lineno, name, length))
                visit(child, name)
            else:
                visit(child, scope)

    visit(tree, "")
    return sorted(found)


# --- the checks on the project ------------------------------------------------------------------------------


def test_no_import_cycles():
    """No project module reaches itself through imports, lazy ones included."""
    graph = import_graph(module_files())
    cycles = import_cycles(graph)
    report = [f"{', '.join(c)}: e.g. {' -> '.join(cycle_path(c, graph))}" for c in cycles]
    assert not cycles, "import cycles (the modules of each, and one chain through them):\n" + "\n".join(report)


def test_no_long_functions():
    """No function or method in amco_cli/ or backends/ is longer than MAX_FUNCTION_LINES lines."""
    report = [
        f"{path.relative_to(ROOT)}:{line} {name} ({length} lines)"
        for path in sorted(set(module_files().values()))
        for line, name, length in long_functions(path)
    ]
    assert not report, f"functions over {MAX_FUNCTION_LINES} lines:\n" + "\n".join(report)


# --- the checkers can fail ----------------------------------------------------------------------------------


def _write(root: Path, files: dict[str, str]) -> None:
    """Write a synthetic package tree for the checker tests."""
    for rel, text in files.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(text, encoding="utf-8")


def test_cycle_checker_finds_lazy_relative_and_self_imports(tmp_path):
    """Cycles closed by a lazy relative import inside a function, by `from pkg import module`, by an import under
    TYPE_CHECKING, and a self-import are all found; a one-way import is not reported."""
    _write(
        tmp_path,
        {
            "pkg/__init__.py": "",
            "pkg/a.py": "from . import b\n",
            "pkg/b.py": "def f():\n    from .a import thing\n    return thing\n",
            "pkg/sub/__init__.py": "",
            "pkg/sub/c.py": "from pkg import d\n",
            "pkg/d.py": "import pkg.sub.c as c\n",
            "pkg/e.py": "def g():\n    import pkg.e\n",
            "pkg/f.py": "from .a import x\nfrom ..outside import y\n",
            "pkg/g.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .h import H\n",
            "pkg/h.py": "from pkg.g import G\n",
        },
    )
    files = module_files([(tmp_path / "pkg", "pkg")])
    graph = import_graph(files)
    assert graph["pkg.f"] == {"pkg.a"}  # a one-way import, and one of a module outside the project
    assert import_cycles(graph) == [["pkg.a", "pkg.b"], ["pkg.d", "pkg.sub.c"], ["pkg.e"], ["pkg.g", "pkg.h"]]
    assert cycle_path(["pkg.d", "pkg.sub.c"], graph) == ["pkg.d", "pkg.sub.c", "pkg.d"]
    assert cycle_path(["pkg.e"], graph) == ["pkg.e", "pkg.e"]


def test_cycle_checker_top_level_roots(tmp_path):
    """Under a root whose children are top-level packages (backends/), a cycle across two of them is found."""
    _write(
        tmp_path,
        {
            "one/__init__.py": "from two.mod import x\n",
            "two/__init__.py": "",
            "two/mod.py": "def h():\n    import one\n",
        },
    )
    assert import_cycles(import_graph(module_files([(tmp_path, "")]))) == [["one", "two.mod"]]


def test_long_function_checker_finds_nested_and_methods(tmp_path):
    """A long nested function and a long async method are found with their line and length; short ones are not."""
    n = MAX_FUNCTION_LINES
    body = "".join(f"        x{i} = {i}\n" for i in range(n))  # n lines at the depth of a nested body
    source = (
        "def short():\n    return 1\n"  # lines 1-2
        f"def outer():\n    def inner():\n{body}    return inner\n"  # outer: lines 3 to n + 5
        f"class K:\n    async def method(self):\n{body}"  # method: line n + 7 to 2n + 7
    )
    path = tmp_path / "mod.py"
    path.write_text(source, encoding="utf-8")
    assert long_functions(path) == [(3, "outer", n + 3), (4, "outer.inner", n + 1), (n + 7, "K.method", n + 1)]
    assert long_functions(path, limit=n + 3) == []
