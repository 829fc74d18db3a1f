"""An eval's plan: methods × scenarios × seeds (trial i on seed i for every method), eval.yaml, resume.

An eval of generated courses (``--random N --seed S``) records ``random: {n, seed}`` in its plan; its scenarios are
the course files it wrote into its own ``scenarios/`` when it started (amco_cli.evaluation.random_eval), which a
resume reads and never draws again (:func:`random_resumed`).

An eval's inputs are fixed when it starts: config.yaml holds the configuration it resolved, and eval.yaml's
``inputs`` what each method's preset changes in it and a digest of each scenario. ``--resume`` refuses a
plan whose configuration, method presets or scenarios resolve differently now (:func:`check_resume`), so
that no eval mixes episodes of two configurations.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import yaml

from amco_cli.core.config import Config, load_config, method_config_path
from amco_cli.core.errors import AmcoError, DataError, UsageError, short_repr
from amco_cli.core.files import read_yaml, write_text
from amco_cli.core.plugins import check_requirements, plugin

#: The eval is the paper's comparison in simulation: every episode runs on this backend.
EVAL_BACKEND = "pybullet"


PLAN = "eval.yaml"

#: Where an eval of generated courses writes them (one YAML per course, named by its scenario name).
COURSES = "scenarios"

#: The most courses one ``--random`` eval draws.
MAX_RANDOM = 10_000

#: A sweep directory's own description (amco_cli.evaluation.sweep): base scenario, parameter paths and values.
SWEEP = "sweep.yaml"

#: The configuration an eval resolved when it started (its --config files and --set overrides, no method).
CONFIG = "config.yaml"


@dataclass(frozen=True, order=True)
class EpisodeSpec:
    """One episode of the plan."""

    method: str
    scenario: str
    seed: int

    @property
    def key(self) -> tuple[str, str, int]:
        return (self.method, self.scenario, self.seed)



@dataclass
class EvalPlan:
    """What an eval runs, and the configuration every episode of it shares."""

    methods: list[str]
    scenarios: list[str]
    seeds: list[int]
    overrides: list[str] = field(default_factory=list)  # --set, after the method preset and config files
    config_files: list[str] = field(default_factory=list)  # --config (absolute paths)
    quick: bool = False
    track_every: int = 5
    confidence: float = 0.95
    random: dict[str, int] | None = None  # --random N --seed S: {"n": N, "seed": S}; scenarios: the courses written

    def episodes(self) -> list[EpisodeSpec]:
        """Trial-major order: an eval stopped half-way has every method on the same seeds."""
        return [EpisodeSpec(m, s, seed) for seed in self.seeds for s in self.scenarios for m in self.methods]

    def to_dict(self) -> dict[str, Any]:
        """The plan as eval.yaml holds it (``random`` only in an eval of generated courses)."""
        data = asdict(self)
        if self.random is None:
            del data["random"]
        return data

    @classmethod
    def from_dict(cls, data: dict[str, Any], where: str = "eval plan") -> EvalPlan:
        """A plan from eval.yaml, each field checked (DataError naming the field and what was expected)."""
        if not isinstance(data, dict):
            raise DataError(f"{where}: 'plan' must be a mapping")

        def strings(key: str, required: bool = True) -> list[str]:
            v = data.get(key, [] if not required else None)
            if not isinstance(v, list) or not all(isinstance(x, str) for x in v) or (required and not v):
                raise DataError(f"{where}: plan.{key}: expected a list of names")
            return v

        seeds = data.get("seeds")
        if not isinstance(seeds, list) or not seeds or not all(type(x) is int for x in seeds):
            raise DataError(f"{where}: plan.seeds: expected a list of integers")
        quick, every, conf = data.get("quick", False), data.get("track_every", 5), data.get("confidence", 0.95)
        if not isinstance(quick, bool):
            raise DataError(f"{where}: plan.quick: expected true or false")
        if type(every) is not int or every < 1:
            raise DataError(f"{where}: plan.track_every: expected an integer >= 1")
        if isinstance(conf, bool) or not isinstance(conf, int | float) or not 0 < conf < 1:
            raise DataError(f"{where}: plan.confidence: expected a number in (0, 1)")
        return cls(strings("methods"), strings("scenarios"), seeds, strings("overrides", False),
                   strings("config_files", False), quick, every, float(conf), _random_field(data, where))


def _random_field(data: dict[str, Any], where: str) -> dict[str, int] | None:
    """plan.random: absent (named scenarios) or ``{n: N >= 1, seed: S >= 0}``."""
    value = data.get("random")
    if value is None:
        return None
    if (not isinstance(value, dict) or set(value) != {"n", "seed"}
            or not all(type(value[k]) is int for k in value) or value["n"] < 1 or value["seed"] < 0):
        raise DataError(f"{where}: plan.random: expected a mapping of n (>= 1) and seed (>= 0)")
    return {"n": value["n"], "seed": value["seed"]}


def random_spec(n: int, seed: int = 0) -> dict[str, int]:
    """``--random N --seed S`` as the plan records it, each checked (UsageError)."""
    if n < 1:
        raise UsageError(f"--random {n}: expected at least 1 course")
    if n > MAX_RANDOM:
        raise UsageError(f"--random {n}: at most {MAX_RANDOM} courses in one eval")
    if seed < 0:
        raise UsageError(f"--seed {seed}: expected an integer >= 0")
    return {"n": int(n), "seed": int(seed)}


def random_text(spec: dict[str, int]) -> str:
    """``--random N --seed S``, as the command line gives it."""
    return f"--random {spec['n']} --seed {spec['seed']}"


def _split(values: str | list[str] | None) -> list[str] | None:
    """``a,b`` or [a, b] → [a, b]; None stays None."""
    if values is None:
        return None
    items = values.split(",") if isinstance(values, str) else [v for x in values for v in x.split(",")]
    out = [v.strip() for v in items if v.strip()]
    return out or None


def _given(values: str | list[str] | None, option: str) -> None:
    """An option given with no name in it (``--methods ''`` or ``','``) is refused: it ran the default set."""
    if values is not None and _split(values) is None:
        raise UsageError(f"{option} {short_repr(values if isinstance(values, str) else ','.join(values))}: "
                         "expected at least one name")


def _abs_scenario(name: str) -> str:
    """A scenario YAML given by path travels to the workers as an absolute path; names stay names."""
    p = Path(name)
    if p.suffix in (".yaml", ".yml") and p.exists():
        return str(p.resolve())
    return name


def make_plan(
    methods: str | list[str] | None = None,
    scenarios: str | list[str] | None = None,
    trials: int | None = None,
    *,
    quick: bool = False,
    overrides: list[str] | None = None,
    config_files: list[str | Path] | None = None,
    random: dict[str, int] | None = None,
) -> EvalPlan:
    """The plan from the command line's choices and the ``eval`` section of the configuration. ``random``
    (:func:`random_spec`): the scenarios are generated courses, drawn and written when the eval's directory is made
    (evaluate.run_eval); the plan's scenarios stay empty until then, and ``scenarios`` may not be given."""
    _given(methods, "--methods")
    _given(scenarios, "--scenarios")
    if random is not None and _split(scenarios):
        raise UsageError(f"{random_text(random)} generates the eval's scenarios: give --scenarios or --random, "
                         "not both")
    files = [str(Path(f).resolve()) for f in (config_files or [])]
    user = list(overrides or [])
    cfg = load_config(files, user)
    ev = cfg.eval
    n = trials if trials is not None else (ev.quick_trials if quick else ev.trials)
    if n < 1:
        raise UsageError(f"--trials {n}: expected at least 1 trial")
    if ev.track_every < 1:
        raise UsageError("config key 'eval.track_every': expected an integer >= 1")
    if not 0.0 < ev.confidence < 1.0:
        raise UsageError("config key 'eval.confidence': expected a value in (0, 1)")
    # --quick cuts trials, methods and scenarios, never the episodes' time limits: a crawl still has time to arrive
    plan = EvalPlan(
        methods=_split(methods) or list(ev.quick_methods if quick else ev.methods),
        scenarios=[_abs_scenario(s) for s in
                   (_split(scenarios) or list(ev.quick_scenarios if quick else ev.scenarios))],
        seeds=list(range(n)),
        overrides=user,
        config_files=files,
        quick=quick,
        track_every=ev.track_every,
        confidence=ev.confidence,
        random=dict(random) if random is not None else None,
    )
    if random is not None:
        plan.scenarios = []
    for name, values in (("--methods", plan.methods), ("--scenarios", plan.scenarios)):
        if len(set(values)) != len(values):
            raise UsageError(f"{name}: a name is given twice ({', '.join(values)})")
    return plan


def check_plan(plan: EvalPlan) -> None:
    """Fail before any episode runs on a method or scenario that does not exist (UsageError)."""
    for m in plan.methods:
        method_config_path(m)
    load_config([method_config_path(plan.methods[0]), *plan.config_files], plan.overrides)
    sim = plugin(EVAL_BACKEND)
    check_requirements(sim)
    for s in plan.scenarios:
        if sim.scenario is not None:
            sim.scenario(s)


def _read_plan(out: Path) -> tuple[EvalPlan, dict[str, Any]]:
    path = out / PLAN
    if not path.is_file():
        raise UsageError(f"--resume {out}: not an eval directory (no {PLAN})")
    data = read_yaml(path) or {}
    if not isinstance(data, dict) or "plan" not in data:
        raise DataError(f"{path}: not an eval plan (no 'plan' section)")
    runs = data.get("runs") or []
    if not isinstance(runs, list) or not all(isinstance(r, dict) for r in runs):
        raise DataError(f"{path}: runs: expected a list of mappings")
    return EvalPlan.from_dict(data["plan"], str(path)), data


def _write_plan(out: Path, plan: EvalPlan, runs: list[dict[str, Any]], inputs: dict[str, Any] | None = None) -> None:
    data: dict[str, Any] = {"plan": plan.to_dict()}
    if inputs is not None:
        data["inputs"] = inputs
    data["runs"] = runs
    write_text(out / PLAN, yaml.safe_dump(data, sort_keys=False))


def resume_plan(out: str | Path, methods: str | list[str] | None = None, scenarios: str | list[str] | None = None,
                trials: int | None = None, random: dict[str, int] | None = None) -> EvalPlan:
    """The stored plan of an eval directory, with the methods, scenarios or trials given now replacing its own.
    An eval of generated courses keeps its courses (``scenarios`` refused, ``random`` checked: :func:`random_resumed`);
    ``random`` given to an eval of named scenarios is refused."""
    _given(methods, "--methods")
    _given(scenarios, "--scenarios")
    plan, _ = _read_plan(Path(out))
    if plan.random is not None:
        if _split(scenarios):
            raise UsageError(f"--resume {out}: --scenarios: the eval runs the courses it generated "
                             f"({random_text(plan.random)}); resume without --scenarios or start a new eval")
        plan.scenarios = random_resumed(Path(out), plan, random)
    elif random is not None:
        random_resumed(Path(out), plan, random)  # refused: the eval runs named scenarios
    if _split(methods):
        plan.methods = _split(methods)  # type: ignore[assignment]
    if _split(scenarios):
        plan.scenarios = [_abs_scenario(s) for s in _split(scenarios)]  # type: ignore[union-attr]
    if trials is not None:
        if trials < 1:
            raise UsageError(f"--trials {trials}: expected at least 1 trial")
        plan.seeds = list(range(trials))
    return plan



def random_resumed(out: Path, stored: EvalPlan, random: dict[str, int] | None) -> list[str]:
    """The course files of an eval of generated courses, to resume it: ``random`` (given now) must be the eval's
    own, and its files must be where it wrote them (its records name them by absolute path). Nothing is drawn again:
    a changed generator cannot change an eval that started (an edited file is refused by :func:`check_resume`)."""
    fix = "start a new eval"
    if stored.random is None:
        given = random_text(random) if random is not None else "--random"
        raise UsageError(f"--resume {out}: {given}: the eval runs named scenarios, not generated courses; "
                         "resume without --random or start a new eval")
    if random is not None and random != stored.random:
        raise UsageError(f"--resume {out}: {random_text(random)} is not the eval's ({random_text(stored.random)}); "
                         f"resume without it or {fix}")
    here = [str((out / COURSES / Path(s).name).resolve()) for s in stored.scenarios]
    if stored.scenarios != here:
        raise UsageError(f"--resume {out}: the eval was started in {Path(stored.scenarios[0]).parent.parent} (its "
                         f"records name its courses by path); resume it there or {fix}")
    for s in here:
        if not Path(s).is_file():
            raise UsageError(f"--resume {out}: {COURSES}/{Path(s).name} is missing; restore it or {fix}")
    return here


# ---- what an eval started with, and what --resume refuses -----------------------------------------

_ABSENT = object()


def _flat(data: Any, prefix: str = "") -> dict[str, Any]:
    """Nested mappings → {dotted key: value} (lists and empty mappings are values)."""
    if not isinstance(data, dict) or not data:
        return {prefix.rstrip("."): data} if prefix else {}
    out: dict[str, Any] = {}
    for key, value in data.items():
        out.update(_flat(value, f"{prefix}{key}."))
    return out


def _counts(key: str) -> bool:
    """Whether a key of the resolved configuration can change an eval's episodes: the sections that
    installed backends other than the eval's bring (backend.spot, backend.replay) cannot."""
    parts = key.split(".")
    return not (parts[0] == "backend" and len(parts) > 2 and parts[1] != EVAL_BACKEND)


def config_tree(cfg: Config) -> dict[str, Any]:
    """The resolved configuration as it is written to config.yaml and read back, by dotted key."""
    return {k: v for k, v in _flat(yaml.safe_load(cfg.to_yaml())).items() if _counts(k)}


def _same(a: Any, b: Any) -> bool:
    """Equal as configuration values: NaN is NaN and 1 is 1.0, but true is not 1 nor "1" 1."""
    if isinstance(a, bool) or isinstance(b, bool):
        return type(a) is type(b) and a == b
    if isinstance(a, int | float) and isinstance(b, int | float):
        return a == b or (math.isnan(a) and math.isnan(b))
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    return type(a) is type(b) and a == b


def first_difference(then: dict[str, Any], now: dict[str, Any]) -> tuple[str, Any, Any] | None:
    """The first dotted key whose value differs (absent on one side counts), with both values."""
    for key in [*then, *(k for k in now if k not in then)]:
        a, b = then.get(key, _ABSENT), now.get(key, _ABSENT)
        if not _same(a, b):
            return key, a, b
    return None


def _show(value: Any, limit: int = 40) -> str:
    if value is _ABSENT:
        return "absent"
    text = repr(value) if isinstance(value, str) else json.dumps(value, default=str)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _method_changes(method: str, plan: EvalPlan, base: dict[str, Any]) -> dict[str, Any]:
    """What the method's preset changes in the eval's configuration: the keys of its episodes' configuration
    (preset, then the eval's --config files and --set overrides) whose values differ from config.yaml's."""
    cfg = load_config([method_config_path(method), *plan.config_files], plan.overrides)
    tree = config_tree(cfg)
    return {k: v for k, v in tree.items() if not _same(base.get(k, _ABSENT), v)}


def _scenario_digest(name: str) -> str | None:
    """A digest of the scenario as the eval's simulator reads it (its layout, physics and colours), without
    the file's path: an edited scenario file changes it, a moved checkout does not."""
    describe = plugin(EVAL_BACKEND).scenario
    if describe is None:
        return None
    info = describe(name)
    layout = info.layout
    data: Any = asdict(layout) if dataclasses.is_dataclass(layout) and not isinstance(layout, type) else repr(layout)
    if isinstance(data, dict):
        data.pop("source", None)
    text = json.dumps({"name": info.name, "goal": info.goal, "time_limit_s": info.time_limit_s, "layout": data,
                       "colors": info.colors}, sort_keys=True, default=repr)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _or_none(what: Callable[[], Any]) -> Any:
    """A method or scenario that does not load has its episodes recorded as errors (and retried by a resume):
    its input is recorded as None, to be recorded once it loads."""
    try:
        return what()
    except AmcoError:
        return None


def plan_inputs(plan: EvalPlan, base: Config | None = None) -> dict[str, Any]:
    """eval.yaml's ``inputs``: per method what its preset changes, per scenario a digest (see check_resume)."""
    tree = config_tree(base if base is not None else load_config(plan.config_files, plan.overrides))
    return {"methods": {m: _or_none(lambda m=m: _method_changes(m, plan, tree)) for m in plan.methods},
            "scenarios": {s: _or_none(lambda s=s: _scenario_digest(s)) for s in plan.scenarios}}


def _recorded(stored: dict[str, Any], where: Path) -> tuple[dict[str, Any], dict[str, Any]]:
    """eval.yaml's inputs (none in an eval started before they were recorded: only config.yaml is checked)."""
    inputs = stored.get("inputs") or {}
    methods = (inputs.get("methods") or {}) if isinstance(inputs, dict) else None
    scenarios = (inputs.get("scenarios") or {}) if isinstance(inputs, dict) else None
    if not isinstance(methods, dict) or not isinstance(scenarios, dict) or not all(
            v is None or isinstance(v, dict) for v in methods.values()):
        raise DataError(f"{where}: inputs: expected a mapping of methods and one of scenarios")
    return methods, scenarios


def check_resume(out: str | Path, plan: EvalPlan, stored: dict[str, Any]) -> dict[str, Any]:
    """Refuse (UsageError) to resume the eval in ``out`` with ``plan`` when the configuration it resolves now
    differs from config.yaml, a method's preset or a scenario from what eval.yaml recorded: the new episodes
    would not be those of the eval. Returns the inputs to store: the recorded ones, and those of the methods
    and scenarios the plan adds. ``stored``: eval.yaml's data. Nothing is created or run before this check.
    """
    out = Path(out)
    path = out / CONFIG
    fix = "resume with the run's config or start a new run"
    if not path.is_file():
        raise UsageError(f"--resume {out}: no {CONFIG}, the configuration the eval started with; start a new eval")
    then_data = read_yaml(path)
    if not isinstance(then_data, dict):
        raise DataError(f"{path}: not a configuration (expected a mapping of sections)")
    then = {k: v for k, v in _flat(then_data).items() if _counts(k)}
    base = load_config(plan.config_files, plan.overrides)
    now = config_tree(base)
    if (diff := first_difference(then, now)) is not None:
        key, a, b = diff
        raise UsageError(f"--resume {out}: config key '{key}' is {_show(a)} in the run, {_show(b)} now; {fix}")
    methods, scenarios = _recorded(stored, out / PLAN)
    new_methods: dict[str, Any] = {}
    for m in plan.methods:
        if methods.get(m) is None:  # added now, or it did not load then (its episodes were errors)
            new_methods[m] = _or_none(lambda m=m: _method_changes(m, plan, now))
            continue
        changes = _method_changes(m, plan, now)
        was = {k: methods[m].get(k, now.get(k, _ABSENT)) for k in {**methods[m], **changes}}
        is_ = {k: changes.get(k, now.get(k, _ABSENT)) for k in was}
        if (diff := first_difference(was, is_)) is not None:
            key, a, b = diff
            raise UsageError(f"--resume {out}: method {m!r}: config key '{key}' is {_show(a)} in the run, "
                             f"{_show(b)} now (its preset changed); {fix}")
    new_scenarios: dict[str, Any] = {}
    for s in plan.scenarios:
        if scenarios.get(s) is None:
            new_scenarios[s] = _or_none(lambda s=s: _scenario_digest(s))
        elif scenarios[s] != _scenario_digest(s):
            raise UsageError(f"--resume {out}: scenario {s!r} is not the one the run started with (its file "
                             "changed); restore it or start a new run")
    return {"methods": {**methods, **new_methods}, "scenarios": {**scenarios, **new_scenarios}}
