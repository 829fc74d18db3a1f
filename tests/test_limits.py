"""Hard motion limits that no configuration can switch off (issue 16)."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest
from amco_pybullet import PLUGIN as PYBULLET

from amco_cli.core.backend import Backend, BackendBase, GroundTruth, MotionLimits
from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Command, Gait
from amco_cli.core.errors import UsageError
from amco_cli.core.motion_gate import MotionGate, limit_motion, unwrapped
from amco_cli.core.plugins import load_backend

from .conftest import ROOT


@pytest.mark.parametrize("key", ["planner.v_max", "planner.accel_v", "backend.spot.v_max", "perception.grid_n"])
@pytest.mark.parametrize("value", [".inf", ".nan", "-.inf"])
def test_non_finite_numbers_are_refused(key, value):
    if key == "perception.grid_n":
        value = "1e400"  # YAML reads it as inf: an int key refuses a float anyway
    with pytest.raises(UsageError, match=f"config key '{key}'"):
        load_config(None, [f"{key}={value}"])


def test_planner_cannot_exceed_the_simulated_robot():
    with pytest.raises(UsageError, match=r"'planner.v_max': 5 m/s exceeds the pybullet robot's hard limit 0.8 m/s"):
        load_config(None, ["planner.v_max=5"])
    with pytest.raises(UsageError, match=r"'planner.omega_max'.*hard limit 1 rad/s"):
        load_config(None, ["planner.omega_max=3"])


def test_limits_are_checked_again_when_the_backend_is_loaded():
    cfg = load_config(None, ["backend.name=replay", "planner.v_max=1.2"])  # replay drives nothing: no limits
    with pytest.raises(UsageError, match="hard limit"):
        load_backend("pybullet", cfg)


def test_clip_keeps_the_gait_and_the_sign():
    lim = MotionLimits(0.8, 1.0, 1.0, 2.0)
    c = lim.clip(Command(5.0, -3.0, Gait.CRAWL))
    assert (c.v, c.omega, c.gait) == (0.8, -1.0, Gait.CRAWL)
    same = Command(0.3, 0.1)
    assert lim.clip(same) is same


def test_simulator_clips_every_command():
    sim = load_backend("pybullet", load_config(overrides=["backend.pybullet.camera_hz=0"]))
    try:
        assert isinstance(sim, MotionGate) and isinstance(sim, Backend) and isinstance(sim, GroundTruth)
        assert sim.motion_limits is PYBULLET.limits
        sim.reset("flat", 0)
        sim.step(Command(4.0, 2.5))
        assert (sim.command.v, sim.command.omega) == (0.8, 1.0)  # what the simulator applied
        sim.step(Command(-4.0, -2.5, Gait.CRAWL))
        assert (sim.command.v, sim.command.omega, sim.command.gait) == (-0.8, -1.0, Gait.CRAWL)
        assert limit_motion(sim, PYBULLET.limits) is sim  # never gated (clipped) twice
        # the gate is the one clip: behind it, the simulator applies a command as given
        sim.unwrapped.step(Command(0.9, 0.0))
        assert sim.command.v == 0.9
        with sim as entered:
            assert entered is sim  # `with load_backend(...) as b` drives the gated backend
    finally:
        sim.close()


def test_the_gate_clips_each_command_once_before_the_backend():
    seen: list[Command] = []

    class Spy(BackendBase):
        def reset(self, scenario, seed, options=None):
            return None

        def step(self, command):
            seen.append(command)

    lim = MotionLimits(0.5, 0.25)
    gated = limit_motion(Spy(), lim)
    assert isinstance(gated, MotionGate) and not isinstance(gated, GroundTruth) and unwrapped(gated) is not gated
    gated.step(Command(3.0, -1.0, Gait.AMBLE))
    gated.step(Command(0.1, 0.1))
    assert seen == [Command(0.5, -0.25, Gait.AMBLE), Command(0.1, 0.1)]
    assert limit_motion(Spy(), None).__class__ is Spy  # no declared limits: nothing to gate

    class Enforcing(Spy):
        enforces_limits = True

    itself = Enforcing()
    assert limit_motion(itself, lim) is itself  # it clips every command itself (Spot): the gate lets it be


def test_a_replay_takes_no_command_and_declares_no_limits():
    from amco_replay import PLUGIN as REPLAY
    from amco_replay.backend import ReplayBackend

    assert REPLAY.limits is None
    assert type(load_backend("replay", load_config())) is ReplayBackend  # nothing to clip: the log is what happened


def test_each_limit_is_written_once_in_its_plugins_declaration():
    from amco_pybullet.limits import LIMITS
    from amco_pybullet.locomotion import GaitController

    assert PYBULLET.limits is LIMITS
    # the controller reads the declaration: its fastest gait is the hard limit, its command ramps the accelerations
    assert GaitController.V_MAX["trot"] == max(GaitController.V_MAX.values()) == LIMITS.v_max
    assert (GaitController.ACCEL, GaitController.ALPHA_ACCEL) == (LIMITS.accel_v, LIMITS.accel_omega)
    made, literal = limit_literals()
    # one MotionLimits(...) per plugin, the shipped example backend (amco_cli/examples) included
    assert made == {"amco_pybullet/limits.py", "amco_spot/limits.py", "amco_cli/examples/point_backend.py"}, made
    assert not literal, f"a speed or yaw-rate limit written as a number outside a plugin's limits.py: {literal}"
    spot = ROOT / "backends" / "amco_spot"
    sixteen = [f.name for f in sorted(spot.glob("*.py")) if 1.6 in _numbers(f)]
    assert sixteen == ["limits.py"], sixteen  # Spot's 1.6 m/s: once


def _numbers(path: Path) -> set[float]:
    """Every numeric literal in one module."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return {n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and type(n.value) in (int, float)}


def _copies_a_limit(value: ast.expr, hard: set[float]) -> bool:
    """A number, or a mapping holding a declared hard limit as a number (``{"trot": 0.8, ...}``)."""
    if isinstance(value, ast.Constant):
        return True
    return isinstance(value, ast.Dict) and any(isinstance(v, ast.Constant) and v.value in hard for v in value.values)


def limit_literals() -> tuple[set[str], list[str]]:
    """Where ``MotionLimits(...)`` is called, and every name or keyword like ``v_max`` / ``OMEGA_MAX`` given a number
    (or a mapping holding a hard limit) outside those modules (amco_cli/ and backends/)."""
    from amco_spot.limits import LIMITS as SPOT

    hard = {PYBULLET.limits.v_max, PYBULLET.limits.omega_max, SPOT.v_max, SPOT.omega_max}
    made, literal = set(), []
    limit_name = re.compile(r"(v|omega)_max", re.IGNORECASE)
    backends = ROOT / "backends"
    for path in sorted([*(ROOT / "amco_cli").rglob("*.py"), *backends.rglob("*.py")]):
        rel = path.relative_to(backends if path.is_relative_to(backends) else ROOT).as_posix()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            func = getattr(node, "func", None)
            if isinstance(node, ast.Call) and getattr(func, "id", getattr(func, "attr", "")) == "MotionLimits":
                made.add(rel)
            pairs = []
            if isinstance(node, ast.Assign):
                pairs = [(t.id, node.value) for t in node.targets if isinstance(t, ast.Name)]
            elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name) and node.value is not None:
                pairs = [(node.target.id, node.value)]
            elif isinstance(node, ast.Call):
                pairs = [(k.arg or "", k.value) for k in node.keywords]
            for name, value in pairs:
                # a plugin's limits.py, or the shipped one-file example backend, whose MotionLimits is its declaration
                own = rel.endswith("/limits.py") or rel == "amco_cli/examples/point_backend.py"
                if limit_name.search(name) and _copies_a_limit(value, hard) and not own:
                    literal.append(f"{rel}:{node.lineno} {name}")
    return made, literal
