"""The foot-soil law (issue 13): a plate of one toe's size against Bekker's curve, plastic memory, the firm
layer, a standing robot's sinkage against its weight, gaits ordered by per-foot pressure, and the canopy snag.

Every run is deterministic (PyBullet DIRECT, fixed seeds) and short.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest
from amco_pybullet import locomotion as loco
from amco_pybullet.backend import PybulletBackend
from amco_pybullet.robot import STAND_Q, TIME_STEP, TOE_RADIUS, A1Robot, configure_physics
from amco_pybullet.scenario import load_library, load_soils, parse_scenario, single_terrain
from amco_pybullet.soil import DEPTH, K_ELASTIC, KEQ, FootSoil, N, bekker_force, bekker_sinkage
from amco_pybullet.world import World

from amco_cli import Command, Gait
from amco_cli.core.config import load_config

AREA = math.pi * TOE_RADIUS**2


def one_terrain(client: int, material: str, **physics) -> World:
    data = single_terrain(material, length=4.0, width=2.0)
    if physics:
        data["patches"] = [{"material": material, "rect": [-3.0, 4.0, -1.0, 1.0], "physics": physics}]
    lib = load_library()
    return World(client, parse_scenario(data, "test", lib), lib, seed=0, soils=load_soils())


class Plate:
    """A free toe-sized sphere pressed into the soil by a vertical load (no gravity): a plate-sinkage test."""

    def __init__(self, material: str, **physics) -> None:
        self.c = p.connect(p.DIRECT)
        configure_physics(self.c)
        p.setGravity(0, 0, 0, physicsClientId=self.c)
        self.world = one_terrain(self.c, material, **physics)
        col = p.createCollisionShape(p.GEOM_SPHERE, radius=TOE_RADIUS, physicsClientId=self.c)
        self.body = p.createMultiBody(0.3, col, -1, basePosition=[0, 0, TOE_RADIUS + 1e-4], physicsClientId=self.c)
        p.changeDynamics(self.body, -1, linearDamping=0, angularDamping=0, physicsClientId=self.c)
        self.soil = FootSoil(n_feet=1)
        self.prm = self.world.soil_at(np.array([0.0]), np.array([0.0]))

    def press(self, load: float, seconds: float, ramp: bool = True) -> float:
        """Apply ``load`` N (ramped from the current load when ``ramp``), return the final sinkage (m)."""
        n = round(seconds / TIME_STEP)
        start = getattr(self, "load", 0.0)
        for k in range(n):
            f = start + (load - start) * min(1.0, (k + 1) / (0.7 * n)) if ramp else load
            pos, _ = p.getBasePositionAndOrientation(self.body, physicsClientId=self.c)
            vel, _ = p.getBaseVelocity(self.body, physicsClientId=self.c)
            toe, _ = self.soil.step(np.array([pos]), np.array([vel]), self.prm)
            force = toe[0] + np.array([0.0, 0.0, -f])
            p.applyExternalForce(self.body, -1, force.tolist(), pos, p.WORLD_FRAME, physicsClientId=self.c)
            p.stepSimulation(physicsClientId=self.c)
        self.load = load
        return float(self.soil.sinkage[0])

    def close(self) -> None:
        self.world.close()
        p.disconnect(self.c)


@pytest.mark.parametrize("material", ["sand", "mud"])
def test_plate_sinkage_follows_bekker(material):
    plate = Plate(material, soil_depth=0.5)
    keq, n = plate.prm[0, KEQ], plate.prm[0, N]
    try:
        for load in (10.0, 20.0, 40.0):
            z = plate.press(load, 0.6)
            assert z == pytest.approx(float(bekker_sinkage(load, keq, n, AREA)), rel=0.05), load
    finally:
        plate.close()


def test_unloading_keeps_the_sinkage():
    plate = Plate("sand")
    try:
        deep = plate.press(40.0, 0.6)
        light = plate.press(5.0, 0.6)
        assert deep - light <= (40.0 - 5.0) / K_ELASTIC + 1e-3  # only the elastic give-back
        assert light > 0.7 * deep
        again = plate.press(40.0, 0.6)
        assert again == pytest.approx(deep, abs=1e-3)  # reloading to the same load does not sink further
        more = plate.press(60.0, 0.6)
        keq, n = plate.prm[0, KEQ], plate.prm[0, N]
        assert more == pytest.approx(float(bekker_sinkage(60.0, keq, n, AREA)), rel=0.05)  # back on the curve
    finally:
        plate.close()


def test_deep_mud_stops_at_the_firm_layer():
    plate = Plate("mud", soil_depth=0.05)
    keq, n = plate.prm[0, KEQ], plate.prm[0, N]
    try:
        assert bekker_sinkage(60.0, keq, n, AREA) > 0.15  # this load would sink 15+ cm without the layer
        z = plate.press(60.0, 1.0)
        assert plate.prm[0, DEPTH] == 0.05
        assert 0.045 < z < 0.055
    finally:
        plate.close()


def test_standing_robot_sinks_as_its_weight_says():
    c = p.connect(p.DIRECT)
    try:
        configure_physics(c)
        world = one_terrain(c, "sand")
        robot = A1Robot(c, start_pos=(0.0, 0.0, loco.BODY_HEIGHT + TOE_RADIUS + 0.002))
        soil = FootSoil()
        n = round(1.5 / TIME_STEP)
        for k in range(n):  # gravity ramped in over 1 s: a quasi-static load, no drop
            p.setGravity(0, 0, -9.81 * min(1.0, k / (0.65 * n)), physicsClientId=c)
            st = robot.read_state()
            robot.apply_torques(robot.pd_torques(STAND_Q, st))
            prm = world.soil_at(st.foot_pos[:, 0], st.foot_pos[:, 1])
            toe, _ = soil.step(st.foot_pos, st.foot_vel, prm)
            for k in range(4):
                p.applyExternalForce(robot.body_id, robot.foot_links[k], toe[k].tolist(),
                                     st.foot_pos[k].tolist(), p.WORLD_FRAME, physicsClientId=c)
            p.stepSimulation(physicsClientId=c)
        weight = robot.MASS * 9.81
        assert soil.normal.sum() == pytest.approx(weight, rel=0.05)  # the soil, not a shin, carries it
        keq, n = prm[0, KEQ], prm[0, N]
        expected = float(bekker_sinkage(weight / 4, keq, n, AREA))
        # each foot on the virgin curve at its own load; the mean near the quarter-weight sinkage
        for k in range(4):
            assert soil.sinkage[k] == pytest.approx(float(bekker_sinkage(soil.normal[k], keq, n, AREA)), rel=0.1)
        assert float(np.mean(soil.sinkage)) == pytest.approx(expected, rel=0.25)
        world.close()
    finally:
        p.disconnect(c)


def test_bekker_curve_is_the_published_form():
    keq = 0.99e3 / TOE_RADIUS + 1528.43e3  # dry sand, Wong 2008
    z = 0.03
    assert float(bekker_force(z, keq, 1.1, AREA)) == pytest.approx(keq * z**1.1 * AREA)


@pytest.fixture(scope="module")
def sim():
    b = PybulletBackend(load_config(overrides=["backend.pybullet.camera_hz=0"]))
    yield b
    b.close()


def walk_stats(sim, scenario, gait: Gait, v: float, seconds: float = 6.0) -> dict:
    """Walk; per footprint (one stance of one foot, from the soil model at 500 Hz) its peak soil load and its
    deepest sinkage, after 2 s; mean speed."""
    sim.reset(scenario, 0)
    x = []
    for k in range(round(seconds * 50)):
        sim.step(Command(v, 0.0, gait))
        if k == 100:
            sim.soil.footprints.clear()
        if k >= 100:
            x.append(sim.truth().position[0])
    assert sim.truth().failure is None
    loads, sinks = np.array(sim.soil.footprints).T
    return {"load": float(loads.mean()), "sink": float(sinks.mean()), "speed": (x[-1] - x[0]) / ((len(x) - 1) / 50)}


def test_sinkage_per_gait_orders_as_per_foot_pressure(sim):
    runs = ((Gait.TROT, 0.4), (Gait.AMBLE, 0.4), (Gait.CRAWL, 0.09))
    stats = {g.value: walk_stats(sim, "terrain:sand", g, v) for g, v in runs}
    # The clock crawl stood on three feet with its centre of pressure swayed between them: less peak load per
    # footprint than the trot's diagonal pairs (53.8 vs 58.7 N). The static walk puts the COM into each support
    # triangle and shifts it across at 2 m/s², so a foot carries 0.6 W at its peak: 72.7 vs 58.7 N
    # (docs/scenarios.md "The crawl as a static walk", a finding left to the reference issue). What the law
    # guarantees for any gait is the order below.
    # pairs more than 1 N apart (2 N until the crawl's attitude term brought the three gaits within 1.6 N)
    pairs = [(a, b) for a in stats for b in stats if a < b and abs(stats[a]["load"] - stats[b]["load"]) > 1.0]
    assert pairs, stats  # some gaits load their feet differently
    for a, b in pairs:  # the same plastic law for every gait: more load per foot, deeper footprints
        assert (stats[a]["load"] > stats[b]["load"]) == (stats[a]["sink"] > stats[b]["sink"]), stats


def test_a_snag_slows_a_low_swing_more_than_a_high_one(sim, monkeypatch):
    bush = {"material": "bush", "rect": [0.5, 20.0, -3.0, 3.0]}
    course = {
        "name": "bush", "bounds": [-3.0, 22.0, -3.0, 3.0], "base": "concrete", "start": [0.0, 0.0, 0.0],
        "goal": None, "time_limit_s": 100, "stuck_s": 100, "patches": [bush], "obstacles": [],
    }
    speeds = {}
    for lift in (0.04, 0.12):
        monkeypatch.setitem(loco.GAIT_PARAMS, "trot", {**loco.GAIT_PARAMS["trot"], "lift": lift})
        speeds[lift] = walk_stats(sim, course, Gait.TROT, 0.5)["speed"]
    assert speeds[0.04] < 0.9 * speeds[0.12], speeds
