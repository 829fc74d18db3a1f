"""A third party's backend (issue 43, item 7): the default scenario is the backend's own, a blind backend is said
so once, and the example backend that ships in the package drives an episode."""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping
from typing import Any

import pytest
from typer.testing import CliRunner

from amco_cli.app.cli import app
from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Command, Gait, Observation
from amco_cli.core.errors import UsageError
from amco_cli.core.plugins import load_backend, register_plugin, unregister_plugin
from amco_cli.examples import point_backend

from .plugins.toy_backend import PLUGIN as TOY
from .plugins.toy_backend import ToyBackend, describe

RESETS: list[Any] = []


class StrictToy(ToyBackend):
    """The toy backend, refusing a scenario it does not know (as a careful plugin does) and blind (no ranges)."""

    def reset(self, scenario: str | None, seed: int, options: Mapping[str, Any] | None = None) -> Observation:
        RESETS.append(scenario)
        if scenario is not None:
            describe(scenario)  # UsageError for anything but "line"
        return super().reset(scenario, seed, options)


@pytest.fixture()
def strict():
    RESETS.clear()
    register_plugin(dataclasses.replace(TOY, name="toy", create=StrictToy))
    yield
    unregister_plugin("toy")


@pytest.fixture()
def point():
    register_plugin(point_backend.PLUGIN)
    yield point_backend.PLUGIN
    unregister_plugin("point")


def test_plain_navigate_passes_no_scenario_to_a_plugin(strict, tmp_path):
    out = tmp_path / "run"
    r = CliRunner().invoke(app, ["navigate", "--backend", "toy", "--method", "inbuilt", "--out", str(out)])
    assert r.exit_code == 0, r.output
    assert RESETS == [None]  # not the simulator's default name "scenario1"
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["success"] is True and metrics.get("scenario") in (None, "line")


def test_the_simulator_keeps_its_default_scenario(monkeypatch, tmp_path):
    import amco_cli.app.navigate_command as nc

    seen: list[Any] = []

    def fake(cfg, backend, scenario, **kw):
        seen.append((backend, scenario))
        raise UsageError("stop here")

    monkeypatch.setattr(nc, "navigate", fake)
    CliRunner().invoke(app, ["navigate", "--out", str(tmp_path / "r")])
    CliRunner().invoke(app, ["navigate", "--set", "scenario.name=flat", "--out", str(tmp_path / "r")])
    assert seen == [("pybullet", "scenario1"), ("pybullet", "flat")]


def test_a_backend_without_obstacle_sensor_is_said_once(strict, tmp_path):
    r = CliRunner().invoke(app, ["navigate", "--backend", "toy", "--method", "inbuilt", "--out", str(tmp_path / "r")])
    assert r.exit_code == 0, r.output
    assert r.output.count("reports no obstacle ranges") == 1, r.output


def test_the_shipped_example_backend_runs(point, tmp_path):
    cfg = load_config(None, ["backend.name=point"])
    with load_backend("point", cfg) as b:
        obs = b.reset(None, 0)
        assert b.scenario_info().goal == (3.0, 0.0) and obs.ranges is not None
        for _ in range(10):
            obs = b.step(Command(5.0, 0.0, Gait.TROT))  # the gate clips 5 m/s to the plugin's 1.0
        assert obs.pose[0] == pytest.approx(10 * 1.0 / 20.0)
        with pytest.raises(UsageError, match="unknown point scenario"):
            b.reset("scenario1", 0)
    out = tmp_path / "run"
    r = CliRunner().invoke(app, ["navigate", "--backend", "point", "--method", "inbuilt", "--out", str(out)])
    assert r.exit_code == 0, r.output
    assert "no obstacle ranges" not in r.output
    assert json.loads((out / "metrics.json").read_text())["success"] is True
