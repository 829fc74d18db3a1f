"""A sweep's definition: its base scenario, the dotted paths it sets, its values and the scenarios they derive.

A parameter is a dotted path into the scenario's YAML (docs/eval.md, "Sweeps"): mapping keys by name, items of a
list of mappings with a ``name`` (``patches``) by that name, other list items by index (``lighting.profile.1.1``:
the lux of the profile's second point). Several paths may be given: each is set to the same value. Each value
gives one derived scenario, ``scenarios/<stem>@<value>.yaml`` with ``name: <stem>@<value>``, checked by the
simulator's own scenario parser before anything is created (amco_cli.evaluation.sweep runs them).
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from amco_cli.core.errors import AmcoError, DataError, UsageError, short_repr
from amco_cli.core.files import load_yaml_text, read_yaml, write_text
from amco_cli.core.plugins import plugin
from amco_cli.core.resources import project_root, shipped_input
from amco_cli.evaluation.plan import EVAL_BACKEND, SWEEP, _same, _split

#: Where the derived scenarios are written, inside the sweep's directory.
SCENARIO_DIR = "scenarios"


# ---- values -------------------------------------------------------------------------------------------------


def kind(value: Any) -> str:
    """What a YAML value is, for a message and for the type check (int and float are both numbers)."""
    if isinstance(value, bool):
        return "true or false"
    if isinstance(value, int | float):
        return "a number"
    if isinstance(value, str):
        return "a string"
    if value is None:
        return "null"
    return "a list" if isinstance(value, list) else "a mapping" if isinstance(value, dict) else type(value).__name__


def value_text(value: Any) -> str:
    """A value as the sweep names it: ``0.09``, ``true``, ``sand`` (YAML's spelling of it)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _scalar(token: str) -> Any:
    """One value of --values by YAML's scalar rules, plus ``1e-3`` (a number, which YAML 1.1 reads as a string)."""
    try:
        value = load_yaml_text(token, f"--values {token}")
    except DataError as exc:
        raise UsageError(str(exc)) from None
    if isinstance(value, list | dict):
        raise UsageError(f"--values {token}: expected a number, true / false or a string, not {kind(value)}")
    if isinstance(value, str):
        try:
            number = float(value)
        except ValueError:
            return value
        return number if math.isfinite(number) else value
    if isinstance(value, float) and not math.isfinite(value):
        raise UsageError(f"--values {token}: expected a finite number")
    if not isinstance(value, bool | int | float | str) and value is not None:  # a YAML date: the text it was
        return token
    return value


def same_value(a: Any, b: Any) -> bool:
    """Whether two values of a sweep are the same: 1 is 1.0, but true is not 1 nor "1" 1."""
    return _same(a, b) or (kind(a) == kind(b) == "a number" and a == b)


def parse_values(values: str | list[str] | None) -> list[Any]:
    """--values ``a,b,c`` (or repeated) → the values, each by YAML's scalar rules; a value given twice is refused."""
    tokens = _split(values) or []
    if not tokens:
        raise UsageError("--values: expected one or more values, comma-separated (e.g. --values 0.05,0.1,0.2)")
    out: list[Any] = []
    for token in tokens:
        value = _scalar(token)
        if any(same_value(value, v) for v in out):
            raise UsageError(f"--values: {value_text(value)} is given twice ({', '.join(tokens)})")
        out.append(value)
    return out


# ---- paths into a scenario's YAML ---------------------------------------------------------------------------


def _item_names(items: list[Any], patches: bool) -> list[str | None]:
    """The name of each item of a list (None for one without): its ``name``, or for ``patches`` the parser's own
    default ``<material><index>``."""
    names: list[str | None] = []
    for i, item in enumerate(items):
        if isinstance(item, dict) and "name" in item:
            names.append(str(item["name"]))
        elif patches and isinstance(item, dict) and "material" in item:
            names.append(f"{item['material']}{i}")
        else:
            names.append(None)
    return names


def _listed(names: list[str], limit: int = 30) -> str:
    shown = ", ".join(names[:limit])
    return shown + (f", … ({len(names)} in all)" if len(names) > limit else "")


def _choices(node: Any, patches: bool) -> str:
    """What a path may name at a level, for the unknown-path message."""
    if isinstance(node, dict):
        return f"keys: {_listed([str(k) for k in node])}" if node else "an empty mapping"
    if not node:
        return "an empty list"
    named = [n for n in _item_names(node, patches) if n is not None]
    index = f"an index 0–{len(node) - 1}"
    return f"names: {_listed(named)}; or {index}" if named else index


def _list_index(items: list[Any], segment: str, patches: bool) -> int | None:
    """An item of a list by its name, else by its index (None if neither)."""
    names = _item_names(items, patches)
    if segment in names:
        return names.index(segment)
    if re.fullmatch(r"[0-9]+", segment) and int(segment) < len(items):
        return int(segment)
    return None


def locate(data: Any, path: str) -> tuple[Any, Any, bool]:
    """Where a dotted path points in a scenario's YAML: (the mapping or list holding it, its key or index, whether
    it is there). The last segment may be new in a mapping that exists (a patch's ``physics.soil_depth`` inherited
    from its material): the scenario parser decides whether it is legal. Any other missing segment is a one-line
    UsageError naming it and what that level holds."""
    segments = path.split(".")
    if not path or any(not s for s in segments):
        raise UsageError(f"--param {path!r}: expected a dotted path, e.g. patches.deep-mud.physics.soil_depth")
    node, walked = data, []
    for i, segment in enumerate(segments):
        last = i == len(segments) - 1
        where = ".".join(walked) or "the scenario's top level"
        patches = walked == ["patches"]
        if isinstance(node, dict):
            key = next((k for k in node if str(k) == segment), None)
            if key is None:
                if last:
                    return node, segment, False
                raise UsageError(f"--param {path}: no {segment!r} in {where} ({_choices(node, patches)})")
        elif isinstance(node, list):
            key = _list_index(node, segment, patches)
            if key is None:
                raise UsageError(f"--param {path}: no {segment!r} in {where} ({_choices(node, patches)})")
        else:
            raise UsageError(f"--param {path}: {where} is {kind(node)} ({short_repr(node, 40)}), "
                             f"so it holds no {segment!r}")
        if last:
            return node, key, True
        node = node[key]
        walked.append(segment)
    raise AssertionError("unreachable")  # the loop returns on its last segment


def set_value(data: Any, path: str, value: Any) -> None:
    """Set the dotted path to the value in place, refusing (one line) a value whose type differs from the one there
    (a number for a number, int or float; true / false; a string); null, or a key not written yet, is left to the
    scenario parser."""
    container, key, exists = locate(data, path)
    if exists:
        old = container[key]
        if old is not None and value is not None and kind(old) != kind(value):
            now = "" if isinstance(old, list | dict) else f", {short_repr(old, 40)} in the base scenario"
            raise UsageError(f"--values {value_text(value)}: {path} expects {kind(old)}{now}; got {_describe(value)}")
    container[key] = value


def _describe(value: Any) -> str:
    """A value with its type, for a message: the string 'abc', the number 3, the boolean true."""
    if isinstance(value, str):
        return f"the string {short_repr(value, 40)}"
    if isinstance(value, bool | int | float):
        return f"the {'boolean' if isinstance(value, bool) else 'number'} {value_text(value)}"
    return value_text(value)


# ---- the sweep: its base scenario, paths, values and derived scenarios --------------------------------------


@dataclass(frozen=True)
class SweepPoint:
    """One value of the sweep and the scenario it derives."""

    value: Any
    text: str  # the value as the sweep names it (value_text)
    name: str  # the derived scenario's name: <stem>@<text>
    file: str  # its file, relative to the sweep's directory: scenarios/<stem>@<text>.yaml (made file-system safe)


@dataclass
class Sweep:
    """A sweep's definition, as sweep.yaml stores it."""

    scenario: str  # the base scenario as given (a name or a path)
    file: Path  # its YAML
    digest: str  # of its content, which a resume must find unchanged
    params: list[str]
    points: list[SweepPoint] = field(default_factory=list)
    new_keys: list[str] = field(default_factory=list)  # paths whose last key the base does not write (not stored)

    @property
    def stem(self) -> str:
        return self.file.stem

    @property
    def values(self) -> list[Any]:
        return [p.value for p in self.points]

    def to_dict(self) -> dict[str, Any]:
        return {"scenario": self.scenario, "file": str(self.file), "digest": self.digest, "params": self.params,
                "values": self.values,
                "scenarios": [{"value": p.value, "text": p.text, "name": p.name, "file": p.file} for p in self.points]}

    @classmethod
    def from_dict(cls, data: Any, where: str) -> Sweep:
        """A sweep from sweep.yaml, each field checked (DataError naming the field)."""
        if not isinstance(data, dict):
            raise DataError(f"{where}: expected a mapping")
        for key in ("scenario", "file", "digest"):
            if not isinstance(data.get(key), str):
                raise DataError(f"{where}: {key}: expected a string")
        params, points = data.get("params"), data.get("scenarios")
        if not isinstance(params, list) or not params or not all(isinstance(p, str) for p in params):
            raise DataError(f"{where}: params: expected a list of dotted paths")
        keys = ("value", "text", "name", "file")
        if not isinstance(points, list) or not points or not all(
                isinstance(p, dict) and all(k in p for k in keys) and all(isinstance(p[k], str) for k in keys[1:])
                for p in points):
            raise DataError(f"{where}: scenarios: expected a list of mappings with value, text, name and file")
        return cls(data["scenario"], Path(data["file"]), data["digest"], list(params),
                   [SweepPoint(p["value"], p["text"], p["name"], p["file"]) for p in points])


def scenario_file(name: str) -> Path:
    """The YAML of a scenario given as ``eval scenarios`` takes it: a name of configs/scenarios/ or a .yaml path."""
    p = Path(name).expanduser()
    if p.suffix in (".yaml", ".yml"):
        p = shipped_input(p)
        if not p.is_file():
            raise UsageError(f"--scenario {name}: no such scenario file")
        return p.resolve()
    folder = project_root() / "configs" / "scenarios"
    path = folder / f"{name}.yaml"
    if not path.is_file():
        known = sorted(q.stem for q in folder.glob("*.yaml"))
        raise UsageError(f"unknown scenario {name!r} (expected one of {', '.join(known)} or a .yaml path)")
    return path


def content_digest(data: Any) -> str:
    """A 16-character digest of a YAML document's content (key order and comments aside)."""
    try:
        text = json.dumps(data, sort_keys=True, default=str)
    except TypeError:  # keys of several types cannot be sorted
        text = json.dumps(data, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.+-]+", "-", text).strip("-.")[:60]


def _points(stem: str, values: list[Any]) -> list[SweepPoint]:
    """The derived scenarios' names and files: ``<stem>@<value>``, made file-system safe; by index as well where two
    values would share a file name."""
    texts = [value_text(v) for v in values]
    slugs = [_slug(t) for t in texts]
    safe_stem = _slug(stem) or "scenario"
    if len(set(slugs)) != len(slugs) or not all(slugs):
        slugs = [f"{k}_{s}".rstrip("_") for k, s in enumerate(slugs)]
    return [SweepPoint(v, t, f"{stem}@{t}", f"{SCENARIO_DIR}/{safe_stem}@{s}.yaml")
            for v, t, s in zip(values, texts, slugs, strict=True)]


def make_sweep(scenario: str, params: list[str], values: str | list[str]) -> tuple[Sweep, list[dict[str, Any]]]:
    """The sweep and its derived scenarios (in memory): every path resolved and every value type-checked against
    the base scenario, one line for the first problem; nothing is written."""
    file = scenario_file(scenario)
    base = read_yaml(file)
    if not isinstance(base, dict):
        raise DataError(f"{file}: expected a mapping (a scenario)")
    params = list(dict.fromkeys(p.strip() for p in _split(params) or [] if p.strip())) if params else []
    if not params:
        raise UsageError("--param: expected a dotted path into the scenario, e.g. patches.deep-mud.physics.soil_depth")
    if "name" in params:
        raise UsageError("--param name: the sweep names each derived scenario itself (<scenario>@<value>)")
    light = base.get("lighting")
    if "lighting.lux" in params and isinstance(light, dict) and light.get("profile"):
        raise UsageError(f"--param lighting.lux: {file.stem}'s light is a profile, which the simulator uses instead "
                         "of lux (a sweep of it would change nothing); sweep the profile's lux, e.g. "
                         "--param lighting.profile.1.1")
    parsed = parse_values(values)
    new_keys = [p for p in params if not locate(base, p)[2]]
    sweep = Sweep(scenario, file, content_digest(base), params, _points(file.stem, parsed), new_keys)
    docs = []
    for point in sweep.points:
        doc = copy.deepcopy(base)
        for path in params:
            set_value(doc, path, point.value)
        doc["name"] = point.name
        docs.append(doc)
    return sweep, docs


def scenario_text(sweep: Sweep, point: SweepPoint, doc: dict[str, Any]) -> str:
    """A derived scenario's file: where it comes from, then the YAML."""
    head = f"# amco eval sweep: {sweep.file} with {', '.join(sweep.params)} = {point.text}\n"
    return head + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, allow_unicode=True, width=120)


def validate(sweep: Sweep, docs: list[dict[str, Any]]) -> None:
    """Each derived scenario read by the simulator's own parser (from a temporary folder, so a refused value leaves
    nothing behind): a value out of range is one UsageError naming the value and the parser's field."""
    describe = plugin(EVAL_BACKEND).scenario
    if describe is None:
        return
    with tempfile.TemporaryDirectory(prefix="amco-sweep-") as tmp:
        for point, doc in zip(sweep.points, docs, strict=True):
            path = Path(tmp) / Path(point.file).name
            path.write_text(scenario_text(sweep, point, doc), encoding="utf-8")
            try:
                describe(str(path))
            except AmcoError as exc:
                msg = str(exc).replace(f"{path}: ", "").replace(str(path), point.file)
                new = "".join(f"; {k} is a key {sweep.stem} does not write" for k in sweep.new_keys)
                raise UsageError(f"--values {point.text}: {msg} ({sweep.stem} with "
                                 f"{', '.join(sweep.params)} = {point.text}{new})") from None


def write_scenarios(out: Path, sweep: Sweep, docs: list[dict[str, Any]]) -> list[str]:
    """The derived scenarios and sweep.yaml, written atomically into the sweep's directory; their absolute paths."""
    for point, doc in zip(sweep.points, docs, strict=True):
        write_text(out / point.file, scenario_text(sweep, point, doc))
    write_text(out / SWEEP, yaml.safe_dump({"sweep": sweep.to_dict()}, sort_keys=False, allow_unicode=True))
    return [str((out / p.file).resolve()) for p in sweep.points]


def read_sweep(out: Path) -> Sweep:
    """sweep.yaml of a sweep directory (UsageError when there is none)."""
    path = out / SWEEP
    if not path.is_file():
        raise UsageError(f"--resume {out}: not a sweep directory (no {SWEEP})")
    data = read_yaml(path)
    return Sweep.from_dict(data.get("sweep") if isinstance(data, dict) else None, str(path))
