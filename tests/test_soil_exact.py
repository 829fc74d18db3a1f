"""The foot-soil law on floats (issue 31) is the numpy law it replaced, on random steps: to the last bit up to numpy
2.3; numpy 2.4's vectorised exp/power differ from libm's in the last bits (seen at step 407 of this walk), so the
comparison allows 1e-12 relative — far below anything the law's own numbers resolve."""

from __future__ import annotations

import numpy as np
import pytest
from amco_pybullet.scenario import load_library, load_soils, parse_scenario
from amco_pybullet.soil import FootSoil
from amco_pybullet.world import World

from .soil_reference import ReferenceFootSoil


@pytest.fixture(scope="module")
def rows() -> np.ndarray:
    """The parameter rows of real regions: concrete, dry sand, wet sandy loam, grass (canopy and snag), mud."""
    import pybullet as p

    data = {"name": "rows", "bounds": [-1, 9, -1, 1], "base": "concrete", "start": [0, 0, 0], "goal": [8, 0],
            "patches": [{"material": "sand", "rect": [1, 2, -1, 1]},
                        {"material": "sand", "rect": [3, 4, -1, 1], "physics": {"soil": "sandy_loam_32",
                                                                                 "drag": 80.0}},
                        {"material": "grass", "rect": [5, 6, -1, 1]},
                        {"material": "mud", "rect": [7, 8, -1, 1]}]}
    lib = load_library()
    c = p.connect(p.DIRECT)
    try:
        world = World(c, parse_scenario(data, "test", lib), lib, seed=0, soils=load_soils())
        out = world.region_soil.copy()
        world.close()
    finally:
        p.disconnect(c)
    assert out.shape[0] == 5 and out[:, 0].sum() >= 2  # two soft soils at least
    return out


def _same(a, b) -> bool:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.allclose(a, b, rtol=1e-12, atol=1e-12))


def test_the_float_law_is_the_numpy_law(rows: np.ndarray) -> None:
    rng = np.random.default_rng(31)
    fast, ref = FootSoil(), ReferenceFootSoil()
    base = np.array([[0.0, 0.1], [0.0, -0.1], [-0.3, 0.1], [-0.3, -0.1]])
    phase = np.array([0.0, 0.5, 0.5, 0.0]) * 2 * np.pi
    region = rng.integers(0, len(rows), 4)
    for step in range(20_000):
        # toes stepping at 2.5 Hz (down to 4 cm below the surface, up to 4 cm above) while sliding forward, with
        # noise: pressing in, unloading, lifting out, new footprints, slip, and changes of ground
        t = step * 0.002
        z = 0.02 - 0.04 * np.sin(2 * np.pi * 2.5 * t + phase) + rng.normal(0.0, 0.002, 4)
        xy = base + np.array([0.3 * t, 0.0]) + rng.normal(0.0, 0.003, (4, 2))
        pos = np.column_stack([xy, z])
        vel = np.column_stack([rng.normal(0.3, 0.2, 4), rng.normal(0.0, 0.2, 4),
                               -0.04 * 2 * np.pi * 2.5 * np.cos(2 * np.pi * 2.5 * t + phase)])
        if step % 97 == 0:
            region = rng.integers(0, len(rows), 4)
        if step % 1013 == 0:
            region[:] = 0  # every toe on rigid ground for a step: the shortcut
        prm = rows[region]
        toe_f, leg_f = fast.step(pos, vel, prm)
        toe_r, leg_r = ref.step(pos, vel, prm)
        assert _same(toe_f, toe_r) and _same(leg_f, leg_r), step
        assert _same(fast.sinkage, ref.sinkage) and _same(fast.normal, ref.normal), step
        assert _same(fast.contact, ref.contact) and _same(fast.loaded, ref.loaded), step
    assert len(fast.footprints) == len(ref.footprints) > 250, len(fast.footprints)
    assert _same(list(fast.footprints), list(ref.footprints))
