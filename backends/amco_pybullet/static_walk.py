"""The crawl as a static walk: one leg at a time, the COM inside the other three feet's triangle before it lifts.

What a legged-robotics engineer calls a static walk (McGhee & Frank 1968; free_gait's ``BaseAuto``; legged_control's
``static_walk``; ../shared/DESIGN.md §7 "The crawl as a static walk"), driven by events rather than by a clock
(docs/scenarios.md "The crawl as a static walk" has the numbers):

1. **Shift.** The body moves only while four feet stand: a minimum-jerk path (peak acceleration ``A_SHIFT``,
   re-planned at the control rate) that carries the trunk forward by the step's share of the stride and into the
   triangle of the three feet that stay down — from their *measured* positions — ``SUPPORT_MARGIN`` inside it and
   where each of them carries ``LOAD_SHARE`` of the weight by statics.
2. **Gate, unload.** The leg unloads only once the measured COM is ``GATE_MARGIN`` inside (after ``T_WAIT`` the shift
   is planned again on the feet measured then, at most ``RESHIFTS`` times); its force share ramps to zero over
   ``T_UNLOAD``, and it lifts once it carries less than ``LIFT_LOAD`` and each of the others ``CARRY_LOAD``.
3. **Swing**, ``T_SWING`` long, the trunk standing still: a cycloid to a foothold half a stride ahead, its apex
   ``CLEARANCE`` above where the foot first touched the ground (not where it sank to), so a sunk foot clears its hole.
4. **Touch-down on load.** The swing ends when the foot carries ``TD_LOAD`` (from ``TD_FROM`` of it on); a foot that
   finds no ground keeps reaching down at ``REACH_RATE`` for at most ``REACH_MAX``. It stands where it landed.
5. **Stance by force** (every physics step): the weight and the moment of the legs' horizontal forces are shared
   over the stance feet by the weighted least-norm solution, support first (``stance_forces``); each stance leg
   applies its share as τ = Jᵀf with a stiff horizontal impedance (heading frame) and a compliant length: a spring
   to the posture's length that on four feet leaves the twist to the shared forces, so an uneven foothold does not
   unload a diagonal; with fewer than three feet loaded nothing lengthens a leg to level the trunk.

The clock gaits (trot, amble) keep their own law (locomotion.GaitController); the controller hands the legs to this
walk once every foot stands and the stance has settled, and takes them back between two of its steps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .legs import HIP_LIST, NOM, leg_fk, leg_ik

TWO_PI = 2.0 * math.pi
#: the step sequence of a lateral-sequence walk (Spot's crawl "moves only one foot at a time"): hl → fl → hr → fr
NEXT_LEG = {2: 0, 0: 3, 3: 1, 1: 2}


def triangle_margin(px: float, py: float, tri: list[tuple[float, float]], drift: tuple[float, float] = (0.0, 0.0)
                    ) -> float:
    """Signed distance (m) of (px, py) to the nearest edge of the triangle ``tri``: positive inside (McGhee & Frank's
    static stability margin); with ``drift``, the smaller of the margins before and after the point moves by it."""
    (ax, ay), (bx, by), (cx, cy) = tri
    sgn = 1.0 if (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) > 0.0 else -1.0
    out = math.inf
    for (x0, y0), (x1, y1) in (((ax, ay), (bx, by)), ((bx, by), (cx, cy)), ((cx, cy), (ax, ay))):
        ex, ey = x1 - x0, y1 - y0
        el = math.hypot(ex, ey) or 1e-9
        nx, ny = -sgn * ey / el, sgn * ex / el
        m = nx * (px - x0) + ny * (py - y0)
        d = nx * drift[0] + ny * drift[1]
        m = m + d if d < 0.0 else m
        out = m if m < out else out
    return out


def support_target(px: float, py: float, tri: list[tuple[float, float]], margin: float, drift: tuple[float, float],
                   share: float = 0.0) -> tuple[float, float]:
    """The point nearest (px, py) that lies ``margin`` inside the triangle ``tri`` — and, with ``share``, where each
    foot carries at least that share of the weight (the point's barycentric coordinates, its static loads) — and
    stays so when it moves by ``drift``: the triangle's edges moved inwards by the larger of the margin and the
    share of the opposite vertex's height, and further by the drift's outward component. Where that leaves no room,
    the triangle's incentre."""
    (ax, ay), (bx, by), (cx, cy) = tri
    cross = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    sgn = 1.0 if cross > 0.0 else -1.0
    lines = []  # inward unit normal n and offset c of each edge: n·p ≥ c inside
    for (x0, y0), (x1, y1) in (((ax, ay), (bx, by)), ((bx, by), (cx, cy)), ((cx, cy), (ax, ay))):
        ex, ey = x1 - x0, y1 - y0
        el = math.hypot(ex, ey) or 1e-9
        nx, ny = -sgn * ey / el, sgn * ex / el
        out_drift = -(nx * drift[0] + ny * drift[1])  # how far the drift carries the point towards this edge
        m = share * abs(cross) / el  # the opposite vertex's height over this edge, times the share
        m = margin if margin > m else m
        lines.append((nx, ny, nx * x0 + ny * y0 + m + (out_drift if out_drift > 0.0 else 0.0)))
    if all(nx * px + ny * py >= c for nx, ny, c in lines):
        return px, py
    verts = []  # the shrunk triangle: pairwise intersections of the moved edges
    for k in range(3):
        n1x, n1y, c1 = lines[k]
        n2x, n2y, c2 = lines[(k + 1) % 3]
        det = n1x * n2y - n1y * n2x
        if abs(det) < 1e-12:
            return _incentre(tri)
        verts.append(((c1 * n2y - c2 * n1y) / det, (n1x * c2 - n2x * c1) / det))
    # room is left only if the moved edges' triangle lies on the inner side of all three (past the inradius they
    # still form a triangle, but one outside every half-plane)
    gx = (verts[0][0] + verts[1][0] + verts[2][0]) / 3.0
    gy = (verts[0][1] + verts[1][1] + verts[2][1]) / 3.0
    if any(nx * gx + ny * gy < c - 1e-12 for nx, ny, c in lines):
        return _incentre(tri)
    best, bd = verts[0], math.inf
    for k in range(3):
        (x0, y0), (x1, y1) = verts[k], verts[(k + 1) % 3]
        ex, ey = x1 - x0, y1 - y0
        ll = ex * ex + ey * ey
        u = ((px - x0) * ex + (py - y0) * ey) / ll if ll > 0.0 else 0.0
        u = 0.0 if u < 0.0 else 1.0 if u > 1.0 else u
        qx, qy = x0 + u * ex, y0 + u * ey
        d2 = (qx - px) ** 2 + (qy - py) ** 2
        if d2 < bd:
            best, bd = (qx, qy), d2
    return best


def _incentre(tri: list[tuple[float, float]]) -> tuple[float, float]:
    (ax, ay), (bx, by), (cx, cy) = tri
    a = math.hypot(bx - cx, by - cy)
    b = math.hypot(ax - cx, ay - cy)
    c = math.hypot(ax - bx, ay - by)
    s = a + b + c or 1e-9
    return (a * ax + b * bx + c * cx) / s, (a * ay + b * by + c * cy) / s


def min_jerk_step(p0: float, v0: float, a0: float, p1: float, t_rem: float, dt: float) -> tuple[float, float, float]:
    """Position, rate and acceleration ``dt`` along the minimum-jerk path (a quintic) from (p0, v0, a0) that comes to
    rest at ``p1`` in ``t_rem``: the path is planned again from where it is whenever its end point moves, so a
    target that moves (the feet walk on while the trunk shifts) is followed smoothly."""
    T = t_rem
    d = p1 - p0
    c3 = (20.0 * d - 12.0 * v0 * T - 3.0 * a0 * T * T) / (2.0 * T ** 3)
    c4 = (-30.0 * d + 16.0 * v0 * T + 3.0 * a0 * T * T) / (2.0 * T ** 4)
    c5 = (12.0 * d - 6.0 * v0 * T - a0 * T * T) / (2.0 * T ** 5)
    t = dt if dt < T else T
    p = p0 + t * (v0 + t * (0.5 * a0 + t * (c3 + t * (c4 + t * c5))))
    v = v0 + t * (a0 + t * (3.0 * c3 + t * (4.0 * c4 + t * 5.0 * c5)))
    a = a0 + t * (6.0 * c3 + t * (12.0 * c4 + t * 20.0 * c5))
    return p, v, a


def stance_forces(feet: list[tuple[int, float, float, float]], fz: float, mx: float, my: float,
                  f_min: float = 0.0) -> list[float]:
    """Vertical force per foot (N, leg order): the weighted least-norm solution of Σf = ``fz``, Σf·x = ``my``,
    Σf·y = ``mx`` over ``feet`` = (leg, weight, x, y) with x, y relative to the COM, min Σ f²/w. Support comes
    first: the moments are scaled down until every foot of full weight keeps ``f_min`` (the centre of pressure stays
    inside the support polygon, as a balance QP's force bounds keep it), then clipped at 0 and rescaled to ``fz``.
    Three feet: the forces the moments fix; four: the least-norm share (no diagonal unloaded)."""
    out = [0.0] * 4
    s0 = s1 = s2 = s11 = s12 = s22 = 0.0
    for _, w, x, y in feet:
        s0 += w
        s1 += w * x
        s2 += w * y
        s11 += w * x * x
        s12 += w * x * y
        s22 += w * y * y
    if s0 <= 0.0:
        return out
    s11 += 1e-6 * s0  # (two feet leave the moments' system singular: a regularisation too small to move three)
    s22 += 1e-6 * s0
    c00 = s11 * s22 - s12 * s12
    c01 = s2 * s12 - s1 * s22
    c02 = s1 * s12 - s2 * s11
    c11 = s0 * s22 - s2 * s2
    c12 = s1 * s2 - s0 * s12
    c22 = s0 * s11 - s1 * s1
    det = s0 * c00 + s1 * c01 + s2 * c02
    # the weight's share (λ of (fz, 0, 0)) and the moments' (λ of (0, my, mx)), superposed with a scale α ≤ 1
    g0, g1, g2 = c00 * fz / det, c01 * fz / det, c02 * fz / det
    h0 = (c01 * my + c02 * mx) / det
    h1 = (c11 * my + c12 * mx) / det
    h2 = (c12 * my + c22 * mx) / det
    alpha = 1.0
    for _, w, x, y in feet:
        if w < 0.999:
            continue
        f0 = w * (g0 + g1 * x + g2 * y)
        f1 = w * (h0 + h1 * x + h2 * y)
        if f0 + alpha * f1 < f_min and f1 < 0.0:
            alpha = (f0 - f_min) / -f1 if f0 > f_min else 0.0
    a0, a1, a2 = g0 + alpha * h0, g1 + alpha * h1, g2 + alpha * h2
    tot, low = 0.0, False
    for i, w, x, y in feet:
        f = w * (a0 + a1 * x + a2 * y)
        if f < (f_min if w >= 0.999 else 0.0):  # under its bound: f_min at full weight, 0 while its share ramps
            low = True
        f = f if f > 0.0 else 0.0
        out[i] = f
        tot += f
    if low and len(feet) == 4:  # (only then: four feet that all meet their bounds are left as they are)
        fs = _twist(feet, [w * (a0 + a1 * x + a2 * y) for _, w, x, y in feet], f_min)
        tot = 0.0
        for (i, _, _, _), f in zip(feet, fs, strict=True):
            f = f if f > 0.0 else 0.0
            out[i] = f
            tot += f
    if tot > 0.0:
        k = fz / tot
        for i, _, _, _ in feet:
            out[i] *= k
    return out


def _twist(feet: list[tuple[int, float, float, float]], fs: list[float], f_min: float) -> list[float]:
    """Four feet: the forces ``fs`` moved along the twist — the one load pattern t with Σt = Σt·x = Σt·y = 0, which
    changes neither the total nor a moment — by the least amount that gives every foot of full weight ``f_min`` and
    every other foot ≥ 0; where no amount does, the amount that leaves the worst foot best off. A balance QP's force
    bounds would do the same: the least-norm share had left a foot that had just landed 0.09 W while the COM stood
    at the last triangle's centroid (docs/scenarios.md "The load check met")."""
    (_, _, x0, y0), (_, _, x1, y1), (_, _, x2, y2), (_, _, x3, y3) = feet
    # t_k = (−1)^k · the minor of the 3 × 4 matrix [1; x; y] without column k: its null vector
    t = [x2 * y3 - x3 * y2 - x1 * y3 + x3 * y1 + x1 * y2 - x2 * y1,
         -(x2 * y3 - x3 * y2 - x0 * y3 + x3 * y0 + x0 * y2 - x2 * y0),
         x1 * y3 - x3 * y1 - x0 * y3 + x3 * y0 + x0 * y1 - x1 * y0,
         -(x1 * y2 - x2 * y1 - x0 * y2 + x2 * y0 + x0 * y1 - x1 * y0)]
    lows = [f_min if w >= 0.999 else 0.0 for _, w, _, _ in feet]
    lo, hi = _twist_range(fs, t, lows)
    if lo <= hi:
        lam = lo if lo > 0.0 else hi if hi < 0.0 else 0.0
    else:  # infeasible: the amount where the worst foot's shortfall is smallest (a crossing of two bounds)
        best, lam = -math.inf, 0.0
        for a in range(4):
            for b in range(4):
                if t[a] > 0.0 > t[b]:
                    cand = ((fs[b] - lows[b]) - (fs[a] - lows[a])) / (t[a] - t[b])  # equal shortfalls
                    worst = min(fs[k] + cand * t[k] - lows[k] for k in range(4))
                    if worst > best:
                        best, lam = worst, cand
    return [f + lam * tk for f, tk in zip(fs, t, strict=True)]


def _twist_range(fs: list[float], t: list[float], lows: list[float]) -> tuple[float, float]:
    """The interval of amounts λ for which every foot keeps fs + λ·t ≥ its bound (lo > hi: none)."""
    lo, hi = -math.inf, math.inf
    for f, tk, b in zip(fs, t, lows, strict=True):
        if tk > 1e-12:
            v = (b - f) / tk
            lo = v if v > lo else lo
        elif tk < -1e-12:
            v = (b - f) / tk
            hi = v if v < hi else hi
        elif f < b:
            return math.inf, -math.inf
    return lo, hi


@dataclass(slots=True)
class Step:
    """The step in progress: which leg, in which phase, since when, and what was planned for it."""

    leg: int = 2
    phase: str = "shift"  # shift -> unload -> swing -> reach -> (touch-down) shift of the next leg
    t: float = 0.0  # s in this phase
    s1: tuple[float, float] = (0.0, 0.0)  # the shift's end point (trunk frame, planned again at the control rate)
    t_shift: float = 0.0  # when the shift is planned to end (s into the phase)
    reshifts: int = 0
    lift_xy: tuple[float, float] = (0.0, 0.0)  # the swing's start (trunk frame, unshifted) and world heights
    z_lift: float = 0.0
    z_apex: float = 0.0
    z_land: float = 0.0
    z_reach: float = 0.0  # how far below z_land the foot reaches (m)
    z_first: float | None = None  # world height of the swinging toe at its first contact
    t_swing: float = 0.2  # s: this swing's duration (as long as its lift needs at A_SWING_Z)
    t_carry: float = 0.0  # s the other three feet have carried CARRY_LOAD without a break, in this unload


class StaticWalk:
    """The crawl's step sequencer and stance law; owned by a GaitController, whose sensing, foot targets (trunk
    frame), trunk shift and leg IK it shares. Call :meth:`control` once per physics step while active.

    The body moves only while four feet stand (free_gait's order: base motion, then the step): every step's shift
    carries the trunk forward by the step's share of the stride (``progress``) and sideways into the next support
    triangle at once; during unload and swing the trunk stands over the three feet, so the static margin it had at
    lift-off holds through the swing."""

    # --- body shift (McGhee & Frank 1968: the static stability margin; free_gait BaseAuto's supportMargin) -------
    # m: the planned COM's distance inside the three-foot triangle, at least; issue 40's check asks 2 cm of the
    # measured COM through every swing, and the whole robot's COM moves ~1 cm with the swing leg
    SUPPORT_MARGIN = 0.04
    # ... and where each of the three feet carries this share of the weight by statics (the COM's barycentric
    # coordinates in the triangle): the check asks 15 % of every stance foot through the swing, whose own motion
    # moves ±10 % of the weight between the feet. A margin alone did not hold it: with a stride the triangle
    # stretches, and 5.5 cm of margin left the far foot 17 %. Swept 0.22 / 0.25 / 0.28 on the bank course, then
    # (the load check, 2026-12-25) 0.26 / 0.28 / 0.30 / 0.32 / 0.333 with the force tracking: the swing takes
    # 0.09–0.13 of the weight off the swinging leg's diagonal foot, and a third — the triangle's centroid — is the
    # most statics gives every foot (docs/scenarios.md "The load check met")
    LOAD_SHARE = 0.333
    GATE_MARGIN = 0.03  # m: the measured COM's margin a leg waits for before it lifts
    # m/s²: the shift's peak acceleration. Its inertial force moves the centre of pressure by h/g·a = 0.25/9.81·2
    # = 5.1 cm, inside the four-foot polygon from a COM 6 cm inside one side (13.2 cm half-track), and needs 0.2·W
    # of friction, under the 0.45 of the wettest bog (mech_crossclass). Swept 2 / 3 / 4 on the bank course: 3 rolled
    # the trunk 21° on dry sand (a foot sinking under the shifted load), 2 rolled it 10° (docs/scenarios.md)
    A_SHIFT = 2.0
    T_SHIFT_MIN = 0.15  # s
    T_WAIT = 0.25  # s: how long a leg waits for its gate before the shift is planned again on the feet measured then
    RESHIFTS = 2  # re-shifts before the leg lifts all the same (a walk that cannot stall)
    T_REM_MIN = 0.06  # s: a shift past its planned end still follows its end point this fast
    REPLAN_EVERY = 10  # physics steps: the shift's end point is planned at the 50 Hz control rate (legged_control's
    # MPC runs at ~100 Hz, its whole-body control at 500 Hz: planning slower than the joint loop, as here)
    # --- progress: each step's shift carries the trunk this far forward ----------------------------------------------
    # m: a foot's stride is four steps' progress, and it may reach STRIDE_REACH (0.15 m) fore and aft of its nominal
    # point: 2·0.15 / 4
    PROGRESS_MAX = 0.075
    K_PROGRESS = 0.5  # the step's progress corrects this share of the last steps' speed error
    #: rad: the largest turn of one step (≈ 0.07 rad/s at the 0.65–0.75 s steps); swept 2026-12-24, no source: a turn
    #: in place after a walk (gravel, rocks, sand, mud × seeds 0–3) fell 4/16 unbounded (0.13 rad), 1/16 at 0.08, 0/16
    #: at 0.05
    YAW_STEP_MAX = 0.05
    #: rad/s: the turn's peak rate over the shift, the planner's ω_max; a turn that needs longer lengthens the shift.
    #: A 0.05 rad turn over a 0.16 s shift (0.59 rad/s peak) set the trunk's yaw ringing on the feet's horizontal
    #: stiffness and moved the stance loads with it; swept 0.2 / 0.3 / 0.4 on the load check (0.4 failed 2 swings)
    YAW_RATE_MAX = 0.2
    # --- lift-off and swing ----------------------------------------------------------------------------------------
    T_UNLOAD = 0.06  # s: the leaving foot's force share ramps to zero (the clock crawl's LOAD_OUT: 0.08 × 0.8 s)
    LIFT_LOAD = 0.06  # fraction of the weight the leaving foot may still carry when it lifts ...
    CARRY_LOAD = 0.18  # ... once each of the other three carries this much (issue 40's check asks 15 % in swing)
    # s: ... without a break for this long: a landing spike (0.48 W) had opened the gate at one instant while the
    # foot that had landed still bounced. Swept 0 / 0.05 / 0.08 (failing swings, seeds 0–1, four grounds: 8 / 3 / 1)
    T_CARRY = 0.08
    T_SWING = 0.2  # s: the clock crawl's swing (1 Hz, duty 0.8)
    CLEARANCE = 0.06  # m: the swing's apex, toe centre above the surface the foot stood on (toe bottom 4 cm)
    # m/s²: the swing's peak vertical acceleration, the flat swing's own (2π²·CLEARANCE/T_SWING²; no new free
    # value): a foot sunk 5–9 cm lifts 11–15 cm, and in 0.2 s its reaction at the hip took its diagonal's load, so a
    # deep lift's swing lasts longer (bank 9 cm, seed 0: 81 % of swings met the load check → 94 %)
    A_SWING_Z = 2.0 * math.pi ** 2 * CLEARANCE / T_SWING ** 2
    LIFT_MIN = 0.03  # m: the apex is at least this far above the lift-off height
    LAND_BELOW = 0.01  # m: the swing aims this far below the surface the foot stood on, so it lands on load
    TD_LOAD = 0.10  # fraction of the weight that ends a swing (from TD_FROM of it on)
    TD_FROM = 0.6
    REACH_RATE = 0.25  # m/s: a late foot keeps reaching down ...
    REACH_MAX = 0.10  # m: ... this far below its planned landing height at most
    T_LOAD_IN = 0.05  # s: a landed foot's force share ramps in
    LOADED_N = 3.0  # N: a stance foot carrying more than this is on the ground ...
    OFF_GROUND_SHARE = 0.2  # ... else its weight in the force distribution is scaled by this (it reaches, lightly)
    F_MIN = 0.15  # fraction of the weight every loaded stance foot keeps before the horizontal forces' moment is served
    # (and on four feet along the twist, stance_forces); a stance foot off the ground (not the leaving one) presses
    # for it with this much however little the distribution gives it: a hind foot unloaded by its shift had floated
    # 5.6 cm up and rolled the trunk 8.2° on the bank (docs/scenarios.md "The load check met", change 8)
    # --- force tracking (legged_control's whole-body control tracks its planned contact forces): while a leg swings,
    # each loaded stance foot adds K_FORCE × (planned − measured load), the load low-passed over T_FORCE. The plan's
    # loads were not the ground's — the leg springs' levelling moments and the legs' dynamics set those. No published
    # gain for this robot: swept 0 / 0.5 / 1 / 1.5 / 2 / 2.5 / 4 and the filter 2 / 5 / 10 ms on the load check
    K_FORCE = 1.5
    T_FORCE = 0.01  # s
    # --- stance by force: the weight (and the moment of the legs' horizontal forces) distributed over the loaded
    # feet as feed-forward, the posture held by compliant leg lengths --------------------------------------------
    # N/m: each stance leg's length spring. Three legs give the trunk 6000 N/m of height stiffness (3.5 Hz with
    # 12.5 kg) and ~105 N·m/rad of roll stiffness; on four feet a foothold 4 cm off the others' plane moves
    # K_Z·4/4 cm = 20 N of load (a quarter of the weight is 31 N): an uneven foothold does not unload a diagonal
    K_Z = 2000.0
    D_Z = 100.0  # N·s/m: height damping ratio 0.55 on three legs
    # the trunk levels this share of the stance feet's tilt (the clock crawl's K_ATT_P_STATIC = 2 left a third:
    # 1 − 1/(1 + 2)); only over three loaded feet or more
    LEVEL = 2.0 / 3.0
    T_ZBAR = 0.1  # s: the footholds' mean height is low-passed over this long
    T_BLEND_IN = 0.3  # s: at the hand-over from the clock the legs' length targets start at their lengths, and
    # reach the posture's over this long (an unblended hand-over on rocks bounced the robot off the ground)
    K_XY = 3000.0  # N/m: horizontal foot stiffness, the joint PD's (Kp 200 N·m/rad over a 0.26 m lever)
    D_XY = 40.0  # N·s/m
    SLIP_MAX = 0.02  # m: a stance foot this far from its target has slid: the target moves with it (60 N at most)
    LEG_MAX = 0.36  # m: a stance leg longer than this (hip to toe, vertical) is pulled back (soft limit)
    K_LEG_MAX = 3000.0  # N/m
    T_STEP0 = 0.6  # s: the first step's duration estimate

    def __init__(self, ctrl: object) -> None:
        self.ctrl = ctrl
        self.active = False
        self.step = Step()
        self.t_step = self.T_STEP0  # s: a step's duration (shift to touch-down), averaged
        self.progress = 0.0  # m: the forward progress planned for this step
        self.path = [0.0, 0.0]  # the trunk's mean position over the feet (trunk frame, as the shift)
        self.foot_err = [(0.0, 0.0)] * 4  # measured minus target stance foot (trunk frame) when the step began
        self.surface = [None] * 4  # world height of each leg's last first contact (toe centre)
        self.since_td = [1.0] * 4  # s since each leg's touch-down
        self.time = 0.0
        self.loads = [0.0] * 4
        self.load_lp = [0.0] * 4  # N: each foot's measured load, low-passed over T_FORCE (the force tracking's)
        self.shift_rate = [0.0, 0.0]  # the shift's rate and acceleration (trunk frame)
        self.shift_acc = [0.0, 0.0]
        self._replan_in = 0
        self.yaw_step = 0.0  # rad the trunk turns over the feet during this step's shift
        self.foothold_z = [0.0] * 4  # world height of each stance foot while it was last loaded (m)
        self.hold_z = [-0.27] * 4  # each stance leg's length target (trunk frame, m)
        self.zbar = 0.0  # m: the footholds' mean height, low-passed
        self.z_off = [0.0] * 4  # m: each leg's length target's offset from the hand-over, decaying
        self._blend_in = False
        self.step_start = (0.0, 0.0, 0.0)  # time and base x, y when the step began (the achieved speed)
        self.v_meas = 0.0
        self._yaw_cs = (1.0, 0.0)
        self._zs = [0.0] * 4
        self._quat = (0.0, 0.0, 0.0, 1.0)
        self._asked = False  # a clock gait asked for the legs this physics step (can_hand_back)

    # ------------------------------------------------------------------ hand-over
    def activate(self, state: object) -> None:
        """Take the legs over from the clock (every leg stands): the first step is the foot furthest behind its
        nominal point."""
        c = self.ctrl
        behind = [NOM[i][0] - c.feet[i][0] for i in range(4)]
        leg = max(range(4), key=lambda i: behind[i])
        self.active = True
        c.swing[:] = [False] * 4
        feet_h, _ = self._measured(state)  # every foot stands where it is
        for i in range(4):
            c.feet[i][0] = feet_h[i][0] + c.shift[0]
            c.feet[i][1] = feet_h[i][1] + c.shift[1]
        zs = state.foot_pos[:, 2].tolist()
        self.foothold_z = list(zs)
        self.zbar = sum(zs) / 4.0
        self._blend_in = True
        for i in range(4):
            self.surface[i] = c.z_td[i] if c.z_td[i] is not None else zs[i]
        self.path = [c.shift[0], c.shift[1]]
        self.shift_rate = [0.0, 0.0]
        self.shift_acc = [0.0, 0.0]
        self.v_meas = 0.0
        # the achieved speed is measured from here: the walk's clock stood still while the clock gaits walked, so the
        # last step's start (time, x, y) would read the trot's metres over the walk's milliseconds — 67 m/s after
        # RFC's trot → crawl switch in scenario4 seed 3, which planned no progress for 9 s and ended "stuck"
        self.step_start = (self.time, float(state.base_pos[0]), float(state.base_pos[1]))
        self._begin_step(leg, state)

    def can_hand_back(self) -> bool:
        """Every foot stands and the trunk stands over the four feet's centre: the clock gaits may take the legs.
        Asked between two swings, the walk first shifts the trunk from the step's triangle to the centre of the four
        measured feet (``centre``, at ``A_SHIFT``), which also loads the foot that landed last with the others: handed
        back in the middle of a step, the trot had started with the COM at a triangle's centroid and a foot landed
        0.3 s before in deep mud (3 of its 9 cm sunk), and fell within 0.2 s (RFC, scenario4 seed 3, at 40 s)."""
        st = self.step
        self._asked = True
        if st.phase == "centre":
            return st.t >= st.t_shift
        if st.phase in ("shift", "unload"):
            st.phase, st.t, st.t_shift = "centre", 0.0, math.inf  # planned on the feet measured at the next step
        return False

    def deactivate(self) -> None:
        self.active = False
        self.ctrl.swing[:] = [False] * 4

    # ------------------------------------------------------------------ one physics step
    def control(self, state: object, standing: bool) -> list[float]:
        """Joint torques (12, Spot order) for this physics step; ``standing``: no motion commanded (no step starts)."""
        c = self.ctrl
        dt = c.dt
        self.time += dt
        st = self.step
        st.t += dt
        loads = self.loads = state.foot_force.tolist()
        lp, a_lp = self.load_lp, dt / (self.T_FORCE + dt)
        lp[0] += a_lp * (loads[0] - lp[0])
        lp[1] += a_lp * (loads[1] - lp[1])
        lp[2] += a_lp * (loads[2] - lp[2])
        lp[3] += a_lp * (loads[3] - lp[3])
        weight = c.MASS * 9.81
        feet_h, com = self._measured(state)
        zs = self._zs
        leg = st.leg
        swing = c.swing
        for i in range(4):
            if not swing[i]:
                self.since_td[i] += dt
        # --- the step's events --------------------------------------------------------------------------------
        if st.phase == "centre":
            if not self._asked:  # the crawl is asked for again before the hand-back: the step goes on
                st.phase = "shift"
                self._plan_shift(feet_h, com, start=True)
            elif st.t_shift == math.inf:  # the shift to the four feet's centre, on the feet measured now
                self._plan_centre(feet_h, com)
        self._asked = False
        if st.phase == "shift":
            if standing and st.t < 2.0 * dt:  # nothing commanded: stand, and start the step afresh when asked
                self.progress = 0.0
                self.yaw_step = 0.0
            self._replan_in -= 1
            if self._replan_in <= 0:  # the shift's end point, planned again at the control rate
                self._replan_in = self.REPLAN_EVERY
                self._plan_shift(feet_h, com)
            if st.t >= st.t_shift and not standing:
                tri = [feet_h[k] for k in range(4) if k != leg]
                if triangle_margin(com[0], com[1], tri) >= self.GATE_MARGIN or st.reshifts > self.RESHIFTS:
                    st.phase, st.t, st.t_carry = "unload", 0.0, 0.0
                elif st.t >= st.t_shift + self.T_WAIT:  # re-shift: on the feet measured now
                    n = st.reshifts + 1
                    self._plan_shift(feet_h, com, start=True)
                    st.reshifts = n
            elif standing:
                st.t = 0.0
        elif st.phase == "unload":
            self._unload_event(loads, weight, zs, dt)
        elif st.phase in ("swing", "reach"):
            self._swing_event(state, loads, weight, zs, dt)
        # --- the trunk shift (a minimum-jerk path to the planned point) and the turn over the feet ---------------
        st = self.step
        sh, shv, rate, acc = c.shift, c.shift_v, self.shift_rate, self.shift_acc
        dyaw = 0.0
        if st.phase in ("shift", "centre"):
            t_rem = st.t_shift - st.t
            t_rem = t_rem if t_rem > self.T_REM_MIN else self.T_REM_MIN
            for k in (0, 1):
                sh[k], rate[k], acc[k] = min_jerk_step(sh[k], rate[k], acc[k], st.s1[k], t_rem, dt)
            if st.t <= st.t_shift and st.phase == "shift":
                u = st.t / st.t_shift
                dyaw = self.yaw_step * 30.0 * u * u * (1.0 - u) * (1.0 - u) * dt / st.t_shift
        else:
            rate[0] = rate[1] = acc[0] = acc[1] = 0.0
        shv[0], shv[1] = rate[0], rate[1]
        return self._torques(state, feet_h, com, zs, weight, dyaw)

    def _unload_event(self, loads: list[float], weight: float, zs: list[float], dt: float) -> None:
        """The leg lifts once it carries < ``LIFT_LOAD`` and the other three have carried ``CARRY_LOAD`` for
        ``T_CARRY`` without a break (or ``T_WAIT`` after its unload ended)."""
        st = self.step
        leg = st.leg
        carry = self.CARRY_LOAD * weight
        if all(loads[k] >= carry for k in range(4) if k != leg):
            st.t_carry += dt
        else:
            st.t_carry = 0.0
        if st.t >= self.T_UNLOAD and ((loads[leg] < self.LIFT_LOAD * weight and st.t_carry >= self.T_CARRY)
                                      or st.t >= self.T_UNLOAD + self.T_WAIT):
            self._lift(zs)

    def _swing_event(self, state: object, loads: list[float], weight: float, zs: list[float], dt: float) -> None:
        """The swing's first contact, its touch-down on load, and the reach past its end."""
        st = self.step
        leg = st.leg
        s = st.t / st.t_swing
        if st.z_first is None and state.foot_contact[leg] and s >= 0.3:
            st.z_first = zs[leg]
        if (s >= self.TD_FROM and loads[leg] >= self.TD_LOAD * weight) or (
                st.phase == "reach" and st.z_reach >= self.REACH_MAX):
            self._touch_down(state, zs)
        elif st.phase == "swing" and s >= 1.0:
            st.phase = "reach"
        if st.phase == "reach":
            st.z_reach += self.REACH_RATE * dt

    # ------------------------------------------------------------------ measurement and planning
    def _measured(self, state: object) -> tuple[list[tuple[float, float]], tuple[float, float]]:
        """Feet (x, y) in the heading frame relative to the trunk, from their measured positions, and the whole
        robot's COM there (the A1's at its stand pose)."""
        c = self.ctrl
        self._quat = x, y, z, w = state.base_quat.tolist()
        yaw = math.atan2(2.0 * (x * y + z * w), 1.0 - 2.0 * (y * y + z * z))
        cy, sy = math.cos(yaw), math.sin(yaw)
        self._yaw_cs = (cy, sy)  # (the stance law's heading frame, this step)
        bx, by, _ = state.base_pos.tolist()
        feet, zs = [], []
        for fx, fy, fz in state.foot_pos.tolist():
            dx, dy = fx - bx, fy - by
            feet.append((cy * dx + sy * dy, -sy * dx + cy * dy))
            zs.append(fz)
        self._zs = zs  # (the feet's world heights, this step)
        return feet, (c.COM_OFFSET[0], c.COM_OFFSET[1])

    def _begin_step(self, leg: int, state: object) -> None:
        """A new step of ``leg``: its progress and turn from the commanded speed and yaw rate (corrected by the speed
        the last steps achieved), and its shift planned on the feet measured now."""
        c = self.ctrl
        now = self.time
        bx, by = float(state.base_pos[0]), float(state.base_pos[1])
        t0, x0, y0 = self.step_start
        if now > t0 + 1e-6 and self.active:
            x, y, z, w = state.base_quat.tolist()
            yaw = math.atan2(2.0 * (x * y + z * w), 1.0 - 2.0 * (y * y + z * z))
            v = (math.cos(yaw) * (bx - x0) + math.sin(yaw) * (by - y0)) / (now - t0)
            self.v_meas += 0.5 * (v - self.v_meas)
            self.t_step += 0.3 * (min(now - t0, 2.0) - self.t_step)
        self.step_start = (now, bx, by)
        v_ref, w_ref = c.v_ref, c.w_ref
        prog = v_ref * self.t_step + self.K_PROGRESS * (v_ref - self.v_meas) * self.t_step
        # the correction tracks the commanded speed and never reverses the commanded direction: a command that drops
        # to 0 from a walk stops the steps, it does not step back (the backward step it planned, −4.4 cm, fell on mud
        # on 6 of 6 seeds: RFC's fall in scenario4 seed 3, docs/scenarios.md "Fixed 2026-12-24: no backward step")
        lo, hi = (0.0, self.PROGRESS_MAX) if v_ref >= 0.0 else (-self.PROGRESS_MAX, 0.0)
        self.progress = lo if prog < lo else hi if prog > hi else prog
        # the trunk's turn over the feet in one step, bounded: a turn in place on poor foothold (ω 0.2 rad/s, 0.13 rad a
        # step) fell on 4 of 16 method-free walks, 1 of 16 at 0.08 rad, 0 at YAW_STEP_MAX (docs/scenarios.md)
        yaw = w_ref * self.t_step
        self.yaw_step = -self.YAW_STEP_MAX if yaw < -self.YAW_STEP_MAX else min(yaw, self.YAW_STEP_MAX)
        # rebase: the feet targets and the shift relative to the trunk's mean path (keeps the numbers small)
        px, py = self.path
        for f in c.feet:
            f[0] -= px
            f[1] -= py
        c.shift[0] -= px
        c.shift[1] -= py
        self.path = [self.progress, 0.0]
        self.step = Step(leg=leg)
        c.freq = 1.0 / (4.0 * self.t_step)  # what the controller's other readers see: a cycle of four steps
        c.duty = 1.0 - self.T_SWING / (4.0 * self.t_step)
        self._plan_shift(*self._measured(state), start=True)
        self._replan_in = self.REPLAN_EVERY

    def _plan_shift(self, feet_h: list, com: tuple[float, float], start: bool = False) -> None:
        """The shift's end point for the step's leg: the point nearest the trunk's mean path (the last position
        advanced by this step's progress) that lies ``SUPPORT_MARGIN`` inside the triangle of the other three
        measured feet. ``start``: also the shift's duration, from its length at ``A_SHIFT``."""
        c = self.ctrl
        st = self.step
        sh = c.shift
        # the stance feet relative to the unshifted trunk (where the controller's targets live): their targets, moved
        # by where they were measured when the step began (or re-shifted) — not measured afresh, which would feed the
        # trunk's own sway and tilt back into its target
        feet = c.feet
        if start:
            self.foot_err = [(feet_h[k][0] + sh[0] - feet[k][0], feet_h[k][1] + sh[1] - feet[k][1]) for k in range(4)]
        err = self.foot_err
        tri = [(feet[k][0] + err[k][0], feet[k][1] + err[k][1]) for k in range(4) if k != st.leg]
        px, py = support_target(com[0] + self.path[0], com[1] + self.path[1], tri, self.SUPPORT_MARGIN, (0.0, 0.0),
                                self.LOAD_SHARE)
        st.s1 = (px - com[0], py - com[1])
        if start:
            dist = math.hypot(st.s1[0] - sh[0], st.s1[1] - sh[1])
            # long enough for its length at A_SHIFT (a quintic's peak acceleration is 5.77·d/T²) and for its turn at
            # YAW_RATE_MAX (the turn's profile 30u²(1 − u)² peaks at 1.875 × its mean rate)
            st.t_shift = max(self._shift_time(dist), 1.875 * abs(self.yaw_step) / self.YAW_RATE_MAX)
            st.t = 0.0

    def _plan_centre(self, feet_h: list, com: tuple[float, float]) -> None:
        """The hand-back's shift: the COM to the centre of the four measured feet (the frame of ``_plan_shift``)."""
        c = self.ctrl
        st = self.step
        sh = c.shift
        cx = sum(feet_h[k][0] + sh[0] for k in range(4)) / 4.0  # the measured feet, relative to the unshifted trunk
        cy = sum(feet_h[k][1] + sh[1] for k in range(4)) / 4.0
        st.s1 = (cx - com[0], cy - com[1])
        dist = math.hypot(st.s1[0] - sh[0], st.s1[1] - sh[1])
        st.t_shift = self._shift_time(dist)
        st.t = 0.0

    def _shift_time(self, dist: float) -> float:
        """A shift's duration for its length ``dist`` at the peak acceleration ``A_SHIFT`` (at least T_SHIFT_MIN)."""
        return max(self.T_SHIFT_MIN, math.sqrt(5.7735 * dist / self.A_SHIFT))

    def _lift(self, zs: list[float]) -> None:
        c = self.ctrl
        st = self.step
        leg = st.leg
        surf = self.surface[leg] if self.surface[leg] is not None else zs[leg]
        st.phase, st.t = "swing", 0.0
        st.lift_xy = (c.feet[leg][0], c.feet[leg][1])
        st.z_lift = zs[leg]
        st.z_apex = max(surf + self.CLEARANCE, zs[leg] + self.LIFT_MIN)
        st.z_land = surf - self.LAND_BELOW
        st.z_reach = 0.0
        st.z_first = None
        # the swing lasts as long as its lift needs at the flat swing's peak vertical acceleration (a cosine lift of dz
        # in T peaks at 2π²·dz/T²): a sunk foot's deep lift no longer takes its diagonal's load with it
        dz = max(st.z_apex - st.z_lift, st.z_apex - st.z_land)
        st.t_swing = max(self.T_SWING, math.sqrt(2.0 * math.pi ** 2 * dz / self.A_SWING_Z))
        c.swing[leg] = True
        c.z_td[leg] = None
        c.sink[leg] = 0.0

    def _touch_down(self, state: object, zs: list[float]) -> None:
        c = self.ctrl
        st = self.step
        leg = st.leg
        feet_h, _ = self._measured(state)  # the foot stands where it landed (a rock's flank may have stopped it early)
        c.feet[leg][0] = feet_h[leg][0] + c.shift[0]
        c.feet[leg][1] = feet_h[leg][1] + c.shift[1]
        self.surface[leg] = st.z_first if st.z_first is not None else zs[leg]
        c.z_td[leg] = self.surface[leg]
        self.foothold_z[leg] = zs[leg]
        c.swing[leg] = False
        self.since_td[leg] = 0.0
        self._begin_step(NEXT_LEG[leg], state)

    # ------------------------------------------------------------------ torques
    def _torques(self, state: object, feet_h: list, com: tuple[float, float], zs: list[float], weight: float,
                 dyaw: float) -> list[float]:
        """Foot targets, then joint torques: joint PD on the swing leg, τ = Jᵀ F on the stance legs (stance by
        force; F in the trunk frame, from the heading frame's horizontal forces and the world's vertical ones)."""
        c = self.ctrl
        sv = c._sv
        q_swing = self._targets(state, dyaw)
        q, dq, kin, ff, spring, (cyw, syw) = self._stance(state, feet_h, com, zs, weight)
        r20, r21, r22 = sv.r20, sv.r21, sv.r22
        qx, qy, qz, qw = self._quat  # (from this step's _measured)
        r00, r01, r02 = 1.0 - 2.0 * (qy * qy + qz * qz), 2.0 * (qx * qy - qz * qw), 2.0 * (qx * qz + qy * qw)
        r10, r11, r12 = 2.0 * (qx * qy + qz * qw), 1.0 - 2.0 * (qx * qx + qz * qz), 2.0 * (qy * qz - qx * qw)
        q_des = c.q_des
        tau = [0.0] * 12
        kp, kd = c.KP_SWING, c.KD_SWING
        for i in range(4):
            j = 3 * i
            if kin[i] is None:  # the swing leg
                for k in (0, 1, 2):
                    q_des[j + k] = qk = q_swing[i][k]
                    tau[j + k] = kp * (qk - q[j + k]) - kd * dq[j + k]
                continue
            q_des[j:j + 3] = q[j:j + 3]  # (a stance leg is held by force: its set point is where it is)
            pz, (ja, jb, jc), vzl, hx_, hy_, _ = kin[i]
            f = ff[i]
            wx, wy, wz = cyw * hx_ - syw * hy_, syw * hx_ + cyw * hy_, -f  # world frame, then the trunk's: Rᵀ·w
            fx = r00 * wx + r10 * wy + r20 * wz
            fy = r01 * wx + r11 * wy + r21 * wz
            fzl = r02 * wx + r12 * wy + r22 * wz + spring[i] - self.D_Z * vzl
            if pz < -self.LEG_MAX:
                fzl += self.K_LEG_MAX * (-self.LEG_MAX - pz)
            tau[j] = ja[0] * fx + ja[1] * fy + ja[2] * fzl
            tau[j + 1] = jb[0] * fx + jb[1] * fy + jb[2] * fzl
            tau[j + 2] = jc[0] * fx + jc[1] * fy + jc[2] * fzl
        return tau

    def _targets(self, state: object, dyaw: float) -> list:
        """The swing foot on its path (its joint set points returned, leg order) and the stance feet turned by this
        step's ``dyaw`` about the trunk's centre."""
        c = self.ctrl
        sv = c._sv
        st = self.step
        sin, cos = math.sin, math.cos
        r20, r21, r22 = sv.r20, sv.r21, sv.r22
        feet, swing = c.feet, c.swing
        shx, shy = c.shift[0] + c.COM_X, c.shift[1]
        bz = float(state.base_pos[2])
        cd, sd = cos(dyaw), sin(dyaw)
        # the foothold: half a stride (two steps' progress) ahead of the trunk's mean position, turned by two steps'
        # turn, so the foot's stance is centred on its nominal point
        ahead, turn = 2.0 * self.progress, 2.0 * self.yaw_step
        reach = c.STRIDE_REACH
        px0, py0 = self.path
        q_swing: list = [None] * 4
        for i in range(4):
            f = feet[i]
            if swing[i]:
                nx, ny = NOM[i]
                s = st.t / st.t_swing
                s = 1.0 if s > 1.0 else s
                sig = s - sin(TWO_PI * s) / TWO_PI
                lx0, ly0 = st.lift_xy
                # the foothold within the leg's reach of where the trunk stands (the shift holds the trunk back for a
                # front swing: planned from the mean path alone it lay 0.22 m past nominal at the first steps, and the
                # foot reached for it into the air)
                fx = nx - turn * ny + px0 + ahead
                lo_x, hi_x = c.shift[0] + nx - reach, c.shift[0] + nx + reach
                fx = lo_x if fx < lo_x else hi_x if fx > hi_x else fx
                f[0] = lx0 + (fx - lx0) * sig
                f[1] = ly0 + (ny + turn * nx + py0 - ly0) * sig
                z1 = st.z_lift if s < 0.5 else st.z_land
                zw = z1 + (st.z_apex - z1) * 0.5 * (1.0 - cos(TWO_PI * s)) - st.z_reach
                px, py = f[0] - shx, f[1] - shy
                pz = (zw - bz - r20 * px - r21 * py) / (r22 if r22 > 0.2 else 0.2)
                hxo, hyo, hzo, d = HIP_LIST[i]
                q_swing[i] = leg_ik(px - hxo, py - hyo, pz - hzo, d)[:3]
            elif dyaw:  # the trunk turns over the standing feet: they turn the other way about its centre
                dx, dy = f[0] - shx, f[1] - shy
                f[0] = shx + cd * dx + sd * dy
                f[1] = shy - sd * dx + cd * dy
        return q_swing

    def _shares(self, state: object, feet_h: list, com: tuple[float, float], zs: list[float]) -> tuple:
        """Each stance foot's force share (ramped as it leaves or lands, small while off the ground) and length
        stiffness, whether three feet or more carry the trunk, and the footholds' mean height to hold it over."""
        c = self.ctrl
        st = self.step
        swing, loads = c.swing, self.loads
        rows, hs, n = [], 0.0, 0
        kz = [0.0] * 4  # each stance leg's length stiffness: ramped with its force share as it leaves or lands
        for i in range(4):
            if swing[i]:
                continue
            if st.phase == "unload" and i == st.leg:
                u = st.t / self.T_UNLOAD
                w = 1.0 - (u * u * (3.0 - 2.0 * u) if u < 1.0 else 1.0)
            else:
                u = self.since_td[i] / self.T_LOAD_IN
                w = u * u * (3.0 - 2.0 * u) if u < 1.0 else 1.0
            if loads[i] > self.LOADED_N:
                self.foothold_z[i] = zs[i]  # where the loaded foot stands (a foot that leaves the ground keeps it)
                hs += zs[i]
                n += 1
            else:  # a stance foot off the ground (a hole, a rock's flank) reaches for it with a small share
                w *= self.OFF_GROUND_SHARE
            kz[i] = self.K_Z * w
            w = w if w > 0.02 else 0.02
            rows.append((i, w, feet_h[i][0] - com[0], feet_h[i][1] - com[1]))
        if n:
            c.h_meas = float(state.base_pos[2]) - hs / n
        level = n >= 3  # posture by leg length only over three loaded feet or more
        # the height the trunk is held over: the four footholds' mean (a swinging foot keeps its last), low-passed,
        # so a foot that lifts or lands does not step the trunk's height target
        fz_ = self.foothold_z
        self.zbar += c.dt / (self.T_ZBAR + c.dt) * (0.25 * (fz_[0] + fz_[1] + fz_[2] + fz_[3]) - self.zbar)
        zbar = self.zbar
        return rows, kz, level, zbar

    def _stance(self, state: object, feet_h: list, com: tuple[float, float], zs: list[float], weight: float
                ) -> tuple:
        """The stance law: each stance leg's force share and length stiffness, its horizontal force (heading frame)
        and length spring, and the vertical feed-forward forces that carry the weight and balance the horizontal
        forces' moment over the loaded feet. Returns (q, dq, per-leg kinematics or None, forces, springs, yaw)."""
        c = self.ctrl
        st = self.step
        sv = c._sv
        feet, swing, loads = c.feet, c.swing, self.loads
        shx, shy = c.shift[0] + c.COM_X, c.shift[1]
        rows, kz, level, zbar = self._shares(state, feet_h, com, zs)
        # the stance legs' horizontal forces: what each leg pushes its foot with towards its target, in the heading
        # frame (a stiff horizontal impedance on the foot's position relative to the trunk centre; the trunk's tilt
        # does not move a standing foot there). The ground's reactions act at the feet, SWAY_H below the COM, and
        # their moment is balanced by the vertical forces
        q = state.q.tolist()
        dq = state.dq.tolist()
        cyw, syw = self._yaw_cs  # (from this step's _measured)
        bvx, bvy, _ = state.base_lin_vel.tolist()
        fvel = state.foot_vel.tolist()
        kin: list = [None] * 4
        sfx = sfy = 0.0
        decay = 1.0 - c.dt / self.T_BLEND_IN
        for i in range(4):
            if swing[i]:
                continue
            j = 3 * i
            (_, _, pz), jac = leg_fk(q[j], q[j + 1], q[j + 2], HIP_LIST[i][3])
            ja, jb, jc = jac
            vzl = ja[2] * dq[j] + jb[2] * dq[j + 1] + jc[2] * dq[j + 2]
            rvx, rvy = fvel[i][0] - bvx, fvel[i][1] - bvy
            hvx, hvy = cyw * rvx + syw * rvy, -syw * rvx + cyw * rvy
            ex, ey = feet[i][0] - shx - feet_h[i][0], feet[i][1] - shy - feet_h[i][1]
            e2 = ex * ex + ey * ey
            if e2 > self.SLIP_MAX * self.SLIP_MAX:  # a foot that slid (a rock's flank): its target follows it, so
                k = 1.0 - self.SLIP_MAX / math.sqrt(e2)  # the leg does not drag the trunk after it
                feet[i][0] -= k * ex
                feet[i][1] -= k * ey
                ex -= k * ex
                ey -= k * ey
            hx_ = self.K_XY * ex - self.D_XY * hvx
            hy_ = self.K_XY * ey - self.D_XY * hvy
            if level:  # the leg length that puts the trunk h_ref over the feet, tilted (1 − LEVEL) of their plane
                z_des = -sv.h_ref + self.LEVEL * (self.foothold_z[i] - zbar)
            else:  # fewer than three loaded feet: nothing lengthens a leg to level the trunk; each keeps its length
                z_des = self.hold_z[i]
            self.hold_z[i] = z_des
            if self._blend_in:  # the hand-over: each leg's length target starts where the leg is
                self.z_off[i] = pz - z_des
            z_des += self.z_off[i]
            self.z_off[i] *= decay
            kin[i] = (pz, jac, vzl, hx_, hy_, z_des)
            sfx += hx_
            sfy += hy_
        self._blend_in = False
        hc = c.SWAY_H
        f_min = self.F_MIN * weight
        ff = stance_forces(rows, weight * c.FF_GAIN, hc * sfy, hc * sfx, f_min)
        spring = [0.0] * 4
        leaving = st.leg if st.phase == "unload" else -1
        tracking = swing[0] or swing[1] or swing[2] or swing[3]
        lp, k_force, loaded_n = self.load_lp, self.K_FORCE, self.LOADED_N
        for i in range(4):
            ki = kin[i]
            if ki is None:
                continue
            sp = kz[i] * (ki[5] - ki[0])
            if loads[i] > loaded_n:
                spring[i] = sp
                if tracking:  # force tracking: the foot pushes harder where the ground carries less than planned
                    f = ff[i] + k_force * (ff[i] - lp[i])
                    ff[i] = f if f > 0.0 else 0.0  # (the ground only pushes)
            else:  # a stance foot off the ground is never drawn up (it only reaches down), and presses for the
                spring[i] = sp if sp < 0.0 else 0.0  # ground with f_min (not the foot that leaves)
                if i != leaving and ff[i] < f_min:
                    ff[i] = f_min
        if not tracking:  # four feet down: the springs hold heave, roll and pitch, not the twist (fl + hr against
            tw = 0.25 * (spring[0] - spring[1] - spring[2] + spring[3])  # fr + hl), which the feed-forward shares
            spring = [spring[0] - tw, spring[1] + tw, spring[2] + tw, spring[3] - tw]
        return q, dq, kin, ff, spring, (cyw, syw)
