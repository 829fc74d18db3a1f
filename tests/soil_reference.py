"""The foot-soil law in its vectorised numpy form, as backends/amco_pybullet/soil.py had it until issue 31.

Kept as the readable reference that the float version (FootSoil.step_rows) must match bit for bit
(tests/test_soil_exact.py). Not used by the simulator.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np
from amco_pybullet.robot import TOE_RADIUS
from amco_pybullet.soil import (
    CONTACT_N,
    DAMPING,
    DRAG,
    DRAG_H,
    FOOTPRINTS_KEPT,
    K_ELASTIC,
    K_SHEAR_ELASTIC,
    KEQ,
    LEG_IN_CANOPY_MAX,
    SHEAR_DAMPING,
    SLIN,
    SNAG,
    SNAG_V0,
    SOFT,
    TANPHI,
    C,
    K,
    N,
)


class ReferenceFootSoil:
    """The foot-soil law as it was written in numpy (vectorised over the toes) before it moved to floats."""

    def __init__(self, n_feet: int = 4, radius: float = TOE_RADIUS) -> None:
        self.n = n_feet
        self.b = radius
        self.area = math.pi * radius * radius
        self.reset()

    def reset(self) -> None:
        """Forget every footprint."""
        n = self.n
        self.s_max = np.zeros(n)  # deepest sinkage of each toe's current footprint (m)
        self.f_el = np.zeros(n)  # elastic-plastic soil force under each toe (N), before damping
        self.s_prev = np.zeros(n)  # sinkage in the last step (m)
        self.peak = np.zeros(n)  # largest soil force of each toe's current footprint (N)
        #: (peak soil force N, deepest sinkage m) of every finished footprint, the latest FOOTPRINTS_KEPT
        self.footprints: deque[tuple[float, float]] = deque(maxlen=FOOTPRINTS_KEPT)
        self.print_xy = np.full((n, 2), np.inf)  # where the footprint is
        self.shear = np.zeros((n, 2))  # shear resistance the soil has built up under each toe (N, along its shear)
        self.prev_xy = np.zeros((n, 2))
        self.loaded = np.zeros(n, dtype=bool)  # the soil carried the toe in the last step
        self.sinkage = np.zeros(n)  # toe bottom below the undisturbed surface (m), soft ground only
        self.normal = np.zeros(n)  # soil normal force on each toe in the last step (N)
        self.soft = np.zeros(n, dtype=bool)

    def step(self, pos: np.ndarray, vel: np.ndarray, prm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Forces for one physics step: (4, 3) on the toes and (4, 3) on the lower legs, world frame.

        ``pos``, ``vel``: toe-sphere centres and their velocities (4, 3); ``prm``: the region parameter rows
        under each toe (4, N_COLS)."""
        b, area = self.b, self.area
        if not prm[:, (SOFT, DRAG, SNAG)].any():  # rigid ground under every toe: nothing to compute
            if self.loaded.any() or self.sinkage.any():
                self.loaded[:] = False
                self.normal[:] = 0.0
                self.sinkage[:] = 0.0
                self.soft[:] = False
            zero = np.zeros((self.n, 3))
            return zero, zero
        cols = prm.T  # parameter columns as rows (views)
        soft = cols[SOFT] > 0.0
        zb = pos[:, 2] - b  # toe bottom; every soil surface is at z = 0
        s = -zb
        xy = pos[:, :2]
        vxy = vel[:, :2]
        loaded = self.loaded
        s_max = self.s_max
        # new footprint: an unloaded toe that moved more than b sideways (or left soft ground)
        d = xy - self.print_xy
        new = ~loaded & (((d * d).sum(axis=1) > b * b) | ~soft)
        if new.any():
            done = new & (self.peak > 0.0)
            for i in np.flatnonzero(done):  # a footprint ends: keep its peak load and deepest sinkage
                self.footprints.append((float(self.peak[i]), float(s_max[i])))
            self.peak[new] = 0.0
            s_max[new] = 0.0
            self.f_el[new] = 0.0
            self.print_xy[new] = xy[new]
        # elastic-plastic return mapping: an elastic trial F + K_e·dz, capped by Bekker's virgin curve F_v(z),
        # so loading follows Bekker, unloading and reloading the elastic line, and a foot in a new footprint
        # below the surface (a trench) is pressed only when it moves down
        zl = cols[SLIN]
        sp = np.maximum(s, 0.0)
        f_v = (cols[KEQ] * area) * np.where(sp > zl, sp ** cols[N], zl ** cols[N] * sp / zl)
        inside = soft & (s > 0.0)
        f_el = np.minimum(self.f_el + K_ELASTIC * (sp - np.maximum(self.s_prev, 0.0)), f_v)
        f_el = np.maximum(f_el, 0.0) * inside
        self.f_el = f_el
        self.s_prev = s
        self.s_max = np.where(inside, np.maximum(s_max, s), s_max)
        fn = np.maximum(f_el - DAMPING * vel[:, 2], 0.0) * (f_el > 0.0)
        contact = fn > 0.0
        self.peak = np.maximum(self.peak, fn)
        self.print_xy[contact] = xy[contact]  # a loaded foot that slides drags its footprint along
        # Janosi-Hanamoto shear, incremental: dS = (τ_max·A − |S|)/K · dx while the shear grows (exactly
        # τ = τ_max·(1 − exp(−j/K)) for a monotonic displacement j), a stiff elastic line when it reverses,
        # |S| ≤ τ_max·A (beyond that the soil fails and the foot slips)
        tau_a = cols[C] * area + fn * cols[TANPHI]
        was = (contact & loaded)[:, None]
        dx = (xy - self.prev_xy) * was
        sh = self.shear * was
        smag = np.sqrt((sh * sh).sum(axis=1))
        k_t = np.where((dx * sh).sum(axis=1) >= 0.0, np.maximum(tau_a - smag, 0.0) / cols[K], K_SHEAR_ELASTIC)
        sh = sh + k_t[:, None] * dx
        smag = np.sqrt((sh * sh).sum(axis=1))
        sh = sh * (np.minimum(1.0, tau_a / np.maximum(smag, 1e-9)) * contact)[:, None]
        self.shear = sh
        self.prev_xy = xy.copy()
        toe = np.empty((self.n, 3))
        toe[:, :2] = -sh - (SHEAR_DAMPING * contact)[:, None] * vxy
        toe[:, 2] = fn
        # snag: a foot not carried by the soil, swinging below the stem tops
        h, snag = cols[DRAG_H], cols[SNAG]
        swinging = ~contact & (snag > 0.0) & (zb < h)
        if swinging.any():
            frac = np.minimum(np.maximum(1.0 - np.maximum(zb, 0.0) / np.maximum(h, 1e-6), 0.0), 1.0)
            sp = np.sqrt((vxy * vxy).sum(axis=1))
            toe[:, :2] -= (snag * frac * swinging / (sp + SNAG_V0))[:, None] * vxy
        # drag of stems, water or mud on the lower leg, by how deep the leg is inside it
        leg = np.zeros((self.n, 3))
        drag = cols[DRAG]
        if drag.any():
            depth = np.minimum(np.maximum(h - zb, 0.0), LEG_IN_CANOPY_MAX)  # (np.clip's wrapper: ~2 µs a call)
            leg[:, :2] = -(drag * depth)[:, None] * vxy
        self.loaded = contact
        self.normal = fn
        self.soft = soft
        self.sinkage = np.maximum(s, 0.0) * soft
        return toe, leg

    @property
    def contact(self) -> np.ndarray:
        """Toes the soil carried in the last step (sets the foot-contact flags)."""
        return self.normal > CONTACT_N
