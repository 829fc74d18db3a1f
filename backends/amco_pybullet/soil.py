"""A plastic, rate-independent foot-soil law for the toes, and the canopy / mud / water drag on the legs.

Vectorised over the four toes (fl, fr, hl, hr), computed in numpy every physics step and applied with
``applyExternalForce``; Bullet itself has no collision with a soil's surface (only with its firm layer,
``soil_depth`` below), so a shin is never held up by soft ground.

Normal force (Bekker, elastic-plastic, the footprint's state remembered, as in the Soil Contact Model of
Project Chrono), a return mapping each step: F = min(F_prev + K_e·Δz, F_v(z)), F ≥ 0, where

* F_v(z) = p·A, p = (k_c/b + k_phi)·zⁿ (A = π b², b the toe radius) is the virgin loading curve; below
  ``s_lin`` it is continued linearly so that its stiffness stays under the limit an explicit 500 Hz step
  takes (see ``K_VIRGIN_MAX``);
* so loading follows Bekker and unloading / reloading a stiff elastic line F = F(z_max) − K_e·(z_max − z): a
  foot that is unloaded stays in its hole (the give-back is F/K_e);
* a small damping −d·v_z while in contact.

A footprint's memory is kept while the foot is loaded; an unloaded foot that moved more than b sideways
starts a new footprint (virgin soil), which a foot swinging forward below the surface also does (the
pitfall of resetting only above the surface, ../shared/DESIGN.md §7).

Shear (Janosi-Hanamoto): the soil's shear resistance S of a loaded toe grows with its displacement as
dS = (τ_max·A − |S|)/K·dx, which is τ = τ_max·(1 − exp(−j/K)) for a monotonic shear displacement j, with
τ_max·A = c·A + F·tan φ; when the displacement reverses, S falls on a stiff elastic line; |S| never exceeds
τ_max·A (the soil fails and the foot slips).

Legs: drag −drag·depth·v_xy on the lower leg, depth = how deep the leg is inside the stems, the water or
the mud (``drag_height`` − toe bottom). Snag: a foot that is not in contact and swings below the stem tops
is held back by ``snag``·(1 − height/drag_height) N opposite its motion.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from .robot import TOE_RADIUS

# columns of the per-region parameter table (World.region_soil)
SOFT, KEQ, N, C, TANPHI, K, DEPTH, DRAG, DRAG_H, SNAG, SLIN = range(11)
N_COLS = 11

#: elastic unload/reload stiffness (N/m): chatter-free with the explicit 500 Hz joint PD up to ~1e4
#: (../shared/DESIGN.md §7 probe: 5e3 and damping ≤ 10 N·s/m were smooth)
K_ELASTIC = 5.0e3
#: the virgin curve's stiffness is capped near z = 0 (where zⁿ with n < 1 is infinitely stiff)
K_VIRGIN_MAX = 1.0e4
DAMPING = 8.0  # N·s/m, normal, while in contact
SHEAR_DAMPING = 2.0  # N·s/m, tangential, while in contact
K_SHEAR_ELASTIC = 5.0e3  # N/m: elastic line of the shear when the displacement reverses
LEG_IN_CANOPY_MAX = 0.3  # m: depth of a lower leg (calf + toe) in stems or water that counts
SNAG_V0 = 0.05  # m/s: the snag's hold is smoothed below this foot speed (no chatter at rest)
FOOTPRINTS_KEPT = 20000
CONTACT_N = 0.5  # N: a soil force above this sets the foot-contact flag


def s_lin(keq: float, n: float, area: float, k_max: float = K_VIRGIN_MAX) -> float:
    """Sinkage below which the virgin curve is continued linearly: where its slope n·k·A·z^(n−1) is k_max."""
    if keq <= 0.0:
        return 1e-6
    if n >= 1.0:
        return 1e-6
    return max(1e-6, (k_max / (n * keq * area)) ** (1.0 / (n - 1.0)))


def bekker_force(z: np.ndarray | float, keq: np.ndarray | float, n: np.ndarray | float, area: float,
                 zl: np.ndarray | float = 1e-6) -> np.ndarray:
    """Virgin-loading force F = (k_c/b + k_phi)·zⁿ·A (N) of a plate sunk z (m), linear below ``zl``."""
    z = np.maximum(np.asarray(z, dtype=float), 0.0)
    zl = np.asarray(zl, dtype=float)
    return np.asarray(keq) * area * np.where(z > zl, z ** np.asarray(n), zl ** np.asarray(n) * z / zl)


def bekker_sinkage(force: np.ndarray | float, keq: float, n: float, area: float) -> np.ndarray:
    """The sinkage (m) at which a plate of area ``area`` carries ``force`` on the virgin curve."""
    p = np.asarray(force, dtype=float) / area
    return (p / keq) ** (1.0 / n)


class FootSoil:
    """The soil under the four toes: plastic memory, shear anchors, forces of the last step."""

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
