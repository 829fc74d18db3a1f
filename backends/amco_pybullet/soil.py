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

Trunk (:class:`TrunkSoil`): when the feet sink further than the legs can clear, the trunk's bottom face meets the
soil. It is a plate (Bekker's law, as for the plates his parameters were measured with: b the plate's smaller
dimension, here the trunk's width) with the same return mapping and the same Janosi-Hanamoto shear, on a grid of
points that share its area; nothing else of the trunk or the thighs meets the soil (the bulldozing resistance of
the soil ahead of a ploughing body is not modelled).

Legs: drag −drag·depth·v_xy on the lower leg, depth = how deep the leg is inside the stems, the water or
the mud (``drag_height`` − toe bottom). Snag: a foot that is not in contact and swings below the stem tops
is held back by ``snag``·(1 − height/drag_height) N opposite its motion.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from .robot import TOE_RADIUS, TRUNK_COM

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
    """The soil under the four toes: plastic memory, shear anchors, forces of the last step.

    The law runs on plain floats, one toe at a time (``step_rows``): on four toes numpy's per-call overhead was
    most of its cost, 500 times a second. It is the same arithmetic, operation for operation, as the vectorised
    form it replaced (kept in tests/soil_reference.py and checked against it bit for bit on random steps). The
    state is read as arrays through the properties below.
    """

    def __init__(self, n_feet: int = 4, radius: float = TOE_RADIUS) -> None:
        self.n = n_feet
        self.b = radius
        self.area = math.pi * radius * radius
        self.reset()

    def reset(self) -> None:
        """Forget every footprint."""
        n = self.n
        self._s_max = [0.0] * n  # deepest sinkage of each toe's current footprint (m)
        self._f_el = [0.0] * n  # elastic-plastic soil force under each toe (N), before damping
        self._s_prev = [0.0] * n  # sinkage in the last step (m)
        self._peak = [0.0] * n  # largest soil force of each toe's current footprint (N)
        #: (peak soil force N, deepest sinkage m) of every finished footprint, the latest FOOTPRINTS_KEPT
        self.footprints: deque[tuple[float, float]] = deque(maxlen=FOOTPRINTS_KEPT)
        self._print_xy = [(math.inf, math.inf)] * n  # where the footprint is
        self._shear = [(0.0, 0.0)] * n  # shear resistance the soil has built up under each toe (N, along its shear)
        self._prev_xy = [(0.0, 0.0)] * n
        self._loaded = [False] * n  # the soil carried the toe in the last step
        self._sinkage = [0.0] * n  # toe bottom below the undisturbed surface (m), soft ground only
        self._normal = [0.0] * n  # soil normal force on each toe in the last step (N)
        self._soft = [False] * n
        self._zero = [(0.0, 0.0, 0.0)] * n

    # the state as arrays (the backend's truth, tests, tools/probe_terrain.py)
    @property
    def sinkage(self) -> np.ndarray:
        """Toe bottom below the undisturbed surface (m), soft ground only, per toe."""
        return np.array(self._sinkage)

    @property
    def normal(self) -> np.ndarray:
        """Soil normal force on each toe in the last step (N)."""
        return np.array(self._normal)

    @property
    def loaded(self) -> np.ndarray:
        """Toes the soil carried in the last step (any force)."""
        return np.array(self._loaded, dtype=bool)

    @property
    def soft(self) -> np.ndarray:
        """Toes over soft ground in the last step."""
        return np.array(self._soft, dtype=bool)

    @property
    def contact(self) -> np.ndarray:
        """Toes the soil carried in the last step (sets the foot-contact flags)."""
        return np.array([f > CONTACT_N for f in self._normal], dtype=bool)

    def contact_list(self) -> list[bool]:
        """:attr:`contact` as a list (the backend's per-step read)."""
        return [f > CONTACT_N for f in self._normal]

    def step(self, pos: np.ndarray, vel: np.ndarray, prm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Forces for one physics step: (4, 3) on the toes and (4, 3) on the lower legs, world frame.

        ``pos``, ``vel``: toe-sphere centres and their velocities (4, 3); ``prm``: the region parameter rows
        under each toe (4, N_COLS)."""
        toe, leg = self.step_rows(np.asarray(pos, dtype=float).tolist(), np.asarray(vel, dtype=float).tolist(),
                                  np.asarray(prm, dtype=float).tolist())
        return np.array(toe, dtype=float).reshape(self.n, 3), np.array(leg, dtype=float).reshape(self.n, 3)

    def step_rows(self, pos: list, vel: list, prm: list) -> tuple[list, list]:
        """:meth:`step` on plain rows: ``pos``, ``vel`` one (x, y, z) per toe, ``prm`` one parameter row per toe;
        returns one (fx, fy, fz) per toe for the toes and for the lower legs."""
        n = self.n
        if not any(r[SOFT] or r[DRAG] or r[SNAG] for r in prm):  # rigid ground under every toe: nothing to do
            if any(self._loaded) or any(self._sinkage):
                self._loaded = [False] * n
                self._normal = [0.0] * n
                self._sinkage = [0.0] * n
                self._soft = [False] * n
            return self._zero, self._zero
        rows = [self._toe(i, prm[i], pos[i], vel[i]) for i in range(n)]
        (toe_out, leg_out, self._s_max, self._f_el, self._peak, self._print_xy, self._shear, self._loaded,
         self._normal, self._soft, self._sinkage) = (list(c) for c in zip(*rows, strict=True))
        b = self.b
        self._s_prev = [-(pos[i][2] - b) for i in range(n)]
        self._prev_xy = [(pos[i][0], pos[i][1]) for i in range(n)]
        return toe_out, leg_out

    def _toe(self, i: int, r: list, p: tuple, v: tuple) -> tuple:
        """One toe's step: (toe force, leg force, and its new s_max, f_el, peak, print, shear, loaded, normal,
        soft, sinkage), from its row ``r``, position ``p`` and velocity ``v``."""
        b, area = self.b, self.area
        x, y, z = p
        vx, vy, vz = v
        soft = r[SOFT] > 0.0
        zb = z - b  # toe bottom; every soil surface is at z = 0
        s = -zb
        loaded = self._loaded[i]
        s_max, f_el0, peak = self._s_max[i], self._f_el[i], self._peak[i]
        px, py = self._print_xy[i]
        # new footprint: an unloaded toe that moved more than b sideways (or left soft ground)
        dpx, dpy = x - px, y - py
        if not loaded and (dpx * dpx + dpy * dpy > b * b or not soft):
            if peak > 0.0:  # a footprint ends: keep its peak load and deepest sinkage
                self.footprints.append((peak, s_max))
            peak = s_max = f_el0 = 0.0
            px, py = x, y
        # elastic-plastic return mapping: an elastic trial F + K_e·dz, capped by Bekker's virgin curve F_v(z),
        # so loading follows Bekker, unloading and reloading the elastic line, and a foot in a new footprint
        # below the surface (a trench) is pressed only when it moves down
        zl, ex = r[SLIN], r[N]
        sp = s if s >= 0.0 else 0.0
        f_v = (r[KEQ] * area) * (sp**ex if sp > zl else zl**ex * sp / zl)
        inside = soft and s > 0.0
        sp0 = self._s_prev[i]
        trial = f_el0 + K_ELASTIC * (sp - (sp0 if sp0 >= 0.0 else 0.0))
        f_el = trial if trial <= f_v else f_v
        f_el = (f_el if f_el >= 0.0 else 0.0) * inside
        s_max_n = (s_max if s_max >= s else s) if inside else s_max
        fd = f_el - DAMPING * vz
        fn = (fd if fd >= 0.0 else 0.0) * (f_el > 0.0)
        contact = fn > 0.0
        peak_n = peak if peak >= fn else fn
        print_n = (x, y) if contact else (px, py)  # a loaded foot that slides drags its footprint along
        hx, hy = self._shear_step(i, r, x, y, fn, contact and loaded)
        damp = SHEAR_DAMPING * contact
        tx, ty = -hx - damp * vx, -hy - damp * vy
        h, snag = r[DRAG_H], r[SNAG]
        if not contact and snag > 0.0 and zb < h:  # snag: a foot not carried by the soil, swinging below the stems
            zp = zb if zb >= 0.0 else 0.0
            frac = 1.0 - zp / (h if h >= 1e-6 else 1e-6)
            frac = frac if frac >= 0.0 else 0.0
            frac = frac if frac <= 1.0 else 1.0
            speed = math.sqrt(vx * vx + vy * vy)
            g = snag * frac * 1.0 / (speed + SNAG_V0)
            tx, ty = tx - g * vx, ty - g * vy
        drag = r[DRAG]
        if drag:  # drag of stems, water or mud on the lower leg, by how deep the leg is inside it
            depth = h - zb
            depth = depth if depth >= 0.0 else 0.0
            depth = depth if depth <= LEG_IN_CANOPY_MAX else LEG_IN_CANOPY_MAX
            k_d = drag * depth
            leg = (-k_d * vx, -k_d * vy, 0.0)
        else:
            leg = (0.0, 0.0, 0.0)
        return ((tx, ty, fn), leg, s_max_n, f_el, peak_n, print_n, (hx, hy), contact, fn, soft, sp * soft)

    def _shear_step(self, i: int, r: list, x: float, y: float, fn: float, was: bool) -> tuple[float, float]:
        """Janosi-Hanamoto shear, incremental: dS = (τ_max·A − |S|)/K · dx while the shear grows (exactly
        τ = τ_max·(1 − exp(−j/K)) for a monotonic displacement j), a stiff elastic line when it reverses,
        |S| ≤ τ_max·A (beyond that the soil fails and the foot slips); ``was``: loaded now and in the last step."""
        tau_a = r[C] * self.area + fn * r[TANPHI]
        qx, qy = self._prev_xy[i]
        dx, dy = (x - qx) * was, (y - qy) * was
        hx, hy = self._shear[i]
        hx, hy = hx * was, hy * was
        smag = math.sqrt(hx * hx + hy * hy)
        if dx * hx + dy * hy >= 0.0:
            gap = tau_a - smag
            k_t = (gap if gap >= 0.0 else 0.0) / r[K]
        else:
            k_t = K_SHEAR_ELASTIC
        hx, hy = hx + k_t * dx, hy + k_t * dy
        smag = math.sqrt(hx * hx + hy * hy)
        lim = tau_a / (smag if smag >= 1e-9 else 1e-9)
        cap = (1.0 if 1.0 <= lim else lim) * (fn > 0.0)
        return hx * cap, hy * cap




#: The A1 trunk's collision box (a1.urdf, m: length, width, height): the plate that meets the soil.
TRUNK_BOX = (0.267, 0.194, 0.114)
#: Points along the trunk's length and width on its bottom face; each carries an equal share of its area.
TRUNK_GRID = (4, 3)
#: Bekker's b for the trunk plate: its smaller dimension (m).
TRUNK_PLATE_B = min(TRUNK_BOX[0], TRUNK_BOX[1])


def trunk_points() -> list[tuple[float, float, float]]:
    """The trunk plate's points in the base (inertial) frame: the centres of an equal-area grid on the bottom face
    of the collision box, whose frame is the link's (the inertial frame's origin is TRUNK_COM from it)."""
    (lx, ly, lz), (nx, ny) = TRUNK_BOX, TRUNK_GRID
    xs = [lx * ((i + 0.5) / nx - 0.5) for i in range(nx)]
    ys = [ly * ((j + 0.5) / ny - 0.5) for j in range(ny)]
    cx, cy, cz = (float(v) for v in TRUNK_COM)
    return [(x - cx, y - cy, -lz / 2.0 - cz) for x in xs for y in ys]


class TrunkSoil:
    """The soil under the trunk's bottom face: :class:`FootSoil`'s law on the plate's points, each point a
    circle of the plate's area share (its return mapping, damping and shear), with the trunk's own parameter rows
    (World.trunk_rows: Bekker's k_c/b + k_phi at b = TRUNK_PLATE_B, no drag, no snag).

    The backend calls :meth:`step` only while a point can be below the surface (``reach``) or one was loaded."""

    def __init__(self) -> None:
        self.points = trunk_points()
        n = len(self.points)
        self.point_area = TRUNK_BOX[0] * TRUNK_BOX[1] / n
        self.law = FootSoil(n, radius=math.sqrt(self.point_area / math.pi))
        #: the farthest a plate point lies from the base origin (m): with the base higher than this above every
        #: soil surface (z = 0), no point can touch it
        self.reach = max(math.sqrt(x * x + y * y + z * z) for x, y, z in self.points)

    def reset(self) -> None:
        """Forget the trunk's prints."""
        self.law.reset()

    @property
    def engaged(self) -> bool:
        """Some plate point was carried by the soil in the last step."""
        return any(self.law._loaded)

    @property
    def load(self) -> float:
        """The soil's normal force on the trunk in the last step (N)."""
        return float(sum(self.law._normal))

    def world_points(self, pos: list, rot: list, lin: list, ang: list) -> tuple[list, list]:
        """The plate points' world positions and velocities: ``pos`` and ``lin`` the base's position and linear
        velocity, ``rot`` its rotation matrix (rows), ``ang`` its angular velocity, all in the world frame."""
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rot
        px, py, pz = pos
        vx, vy, vz = lin
        wx, wy, wz = ang
        out_p, out_v = [], []
        for bx, by, bz in self.points:
            ox = r00 * bx + r01 * by + r02 * bz
            oy = r10 * bx + r11 * by + r12 * bz
            oz = r20 * bx + r21 * by + r22 * bz
            out_p.append((px + ox, py + oy, pz + oz))
            out_v.append((vx + wy * oz - wz * oy, vy + wz * ox - wx * oz, vz + wx * oy - wy * ox))
        return out_p, out_v

    def step(self, points: list, vels: list, rows: list) -> list:
        """One physics step: the soil's force (fx, fy, fz) on each plate point, world frame (FootSoil.step_rows,
        the points lifted by the law's radius, which it takes off again as a toe's bottom)."""
        b = self.law.b
        lifted = [(x, y, z + b) for x, y, z in points]
        toe, _ = self.law.step_rows(lifted, vels, rows)
        return toe
