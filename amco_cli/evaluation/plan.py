"""An eval's plan: methods × scenarios × seeds (trial i on seed i for every method), eval.yaml, resume."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import yaml

from amco_cli.core.config import load_config, method_config_path
from amco_cli.core.errors import DataError, UsageError
from amco_cli.core.files import read_yaml, write_text
from amco_cli.core.plugins import check_requirements, plugin

#: The eval is the paper's comparison in simulation: every episode runs on this backend.
EVAL_BACKEND = "pybullet"


PLAN = "eval.yaml"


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

    def episodes(self) -> list[EpisodeSpec]:
        """Trial-major order: an eval stopped half-way has every method on the same seeds."""
        return [EpisodeSpec(m, s, seed) for seed in self.seeds for s in self.scenarios for m in self.methods]

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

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
                   strings("config_files", False), quick, every, float(conf))


def _split(values: str | list[str] | None) -> list[str] | None:
    """``a,b`` or [a, b] → [a, b]; None stays None."""
    if values is None:
        return None
    items = values.split(",") if isinstance(values, str) else [v for x in values for v in x.split(",")]
    out = [v.strip() for v in items if v.strip()]
    return out or None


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
) -> EvalPlan:
    """The plan from the command line's choices and the ``eval`` section of the configuration."""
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
    )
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


def _write_plan(out: Path, plan: EvalPlan, runs: list[dict[str, Any]]) -> None:
    write_text(out / PLAN, yaml.safe_dump({"plan": plan.to_dict(), "runs": runs}, sort_keys=False))


def resume_plan(out: str | Path, methods: str | list[str] | None = None, scenarios: str | list[str] | None = None,
                trials: int | None = None) -> EvalPlan:
    """The stored plan of an eval directory, with the methods, scenarios or trials given now replacing its own."""
    plan, _ = _read_plan(Path(out))
    if _split(methods):
        plan.methods = _split(methods)  # type: ignore[assignment]
    if _split(scenarios):
        plan.scenarios = [_abs_scenario(s) for s in _split(scenarios)]  # type: ignore[union-attr]
    if trials is not None:
        if trials < 1:
            raise UsageError(f"--trials {trials}: expected at least 1 trial")
        plan.seeds = list(range(trials))
    return plan

