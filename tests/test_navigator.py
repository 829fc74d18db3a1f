"""The AMCO navigator closes the loop in the simulator: it reaches the goal of easy scenarios."""

from __future__ import annotations

import pytest

from amco_cli import load_backend
from amco_cli.config import load_config
from amco_cli.navigator import Navigator
from amco_cli.paths import resource
from amco_cli.proprio import EllipseModel
from amco_cli.reliability import estimator_from_config
from amco_cli.segmentation import make_segmenter


@pytest.mark.parametrize("scenario", ["flat", "two_patch"])
def test_amco_reaches_the_goal(scenario):
    cfg = load_config()
    sim = load_backend("pybullet", cfg)
    try:
        obs = sim.reset(scenario, 0)
        goal = sim.scenario.goal
        nav = Navigator(
            cfg,
            EllipseModel.load(resource(cfg.perception.ellipses)),
            make_segmenter(str(resource(cfg.perception.segmenter))),
            estimator_from_config(cfg.perception.reliability),
            1 / cfg.backend.pybullet.step_hz,
        )
        decision = None
        while obs.t < 40.0:
            decision = nav.act(obs, goal)
            obs = sim.step(decision.command)
            assert sim.truth().failure is None
            if decision.distance_to_goal < 0.5:
                break
        assert decision is not None and decision.distance_to_goal < 0.5, obs.pose
        assert 0.0 <= decision.xi <= 1.0 and decision.maps is not None
    finally:
        sim.close()
