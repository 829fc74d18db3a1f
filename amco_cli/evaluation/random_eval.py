"""An eval on generated courses (``amco eval scenarios --random N --seed S``, issue 42 item 3).

The courses are drawn by the eval's simulator (its plugin's ``random_scenario``: course ``k`` of seed ``S`` is the
same on every machine and does not depend on ``N``), each read by the simulator's own parser from a temporary
folder before anything is created, then written into the new eval directory's ``scenarios/<name>.yaml`` with the
plan (``random: {n, seed}`` in eval.yaml). A resume reads those files and draws nothing
(plan.random_resumed); each file reruns alone with ``amco navigate --scenario DIR/scenarios/<name>.yaml``.
"""

from __future__ import annotations

import re
import tempfile
from pathlib import Path
from typing import Any

import yaml

from amco_cli.core.errors import AmcoError, UsageError
from amco_cli.core.files import write_text
from amco_cli.core.plugins import plugin
from amco_cli.evaluation.plan import COURSES, EVAL_BACKEND, random_text

__all__ = ["course_text", "draw_courses", "write_courses"]


def course_text(doc: dict[str, Any], spec: dict[str, int], index: int) -> str:
    """A generated course's file: where it comes from, how to rerun it, then its YAML."""
    head = (f"# amco eval scenarios {random_text(spec)}: course {index} of seed {spec['seed']}; "
            f"rerun it with amco navigate --scenario <this file>\n")
    return head + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, allow_unicode=True, width=120)


def _file_name(doc: dict[str, Any], index: int) -> str:
    name = doc.get("name")
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_.+-]+", name):
        raise UsageError(f"--random: course {index} has no file-safe name ({name!r}): the generator is broken")
    return f"{name}.yaml"


def draw_courses(spec: dict[str, int]) -> list[dict[str, Any]]:
    """Courses 0 … n−1 of the seed (``spec``: plan.random_spec), each checked by the simulator's parser; UsageError
    (one line) when the backend draws none or a course does not parse. Nothing is written."""
    p = plugin(EVAL_BACKEND)
    if p.random_scenario is None:
        raise UsageError(f"--random: the {EVAL_BACKEND} backend draws no random courses")
    docs = [p.random_scenario(spec["seed"], k) for k in range(spec["n"])]
    names = [_file_name(d, k) for k, d in enumerate(docs)]
    if len(set(names)) != len(names):
        raise UsageError(f"--random: two courses of {random_text(spec)} share a name: the generator is broken")
    if p.scenario is None:
        return docs
    with tempfile.TemporaryDirectory(prefix="amco-random-") as tmp:
        for k, (doc, name) in enumerate(zip(docs, names, strict=True)):
            path = Path(tmp) / name
            path.write_text(course_text(doc, spec, k), encoding="utf-8")
            try:
                p.scenario(str(path))
            except AmcoError as exc:
                raise UsageError(f"--random: course {k} ({name}) of {random_text(spec)} does not parse: "
                                 f"{str(exc).replace(str(path), name)}") from None
    return docs


def write_courses(out_dir: Path, spec: dict[str, int], docs: list[dict[str, Any]]) -> list[str]:
    """The drawn courses, each written atomically into ``out_dir/scenarios/``; their absolute paths (the plan's
    scenarios, in course order)."""
    paths = []
    for k, doc in enumerate(docs):
        path = out_dir / COURSES / _file_name(doc, k)
        write_text(path, course_text(doc, spec, k))
        paths.append(str(path.resolve()))
    return paths
