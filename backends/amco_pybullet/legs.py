"""The A1's leg geometry that both gait laws share: the feet's nominal points, the hips' offsets, and the analytic
forward and inverse kinematics of one leg (abduction about x, then hip and knee about the abducted y axis)."""

from __future__ import annotations

import math

import numpy as np

from .robot import ABD_OFFSET, CALF_LENGTH, HIP_OFFSETS, THIGH_LENGTH, TRUNK_COM

BODY_HEIGHT = 0.27  # trunk centre above the toe-sphere centres (m)
NOMINAL_FEET = np.array([[0.183, 0.132], [0.183, -0.132], [-0.183, 0.132], [-0.183, -0.132]])  # x, y from the trunk
#: the feet's nominal points (x, y), and per leg the hip joint relative to the base (inertial) frame that PyBullet
#: reports with the abduction offset (x, y, z, d)
NOM = [tuple(r) for r in NOMINAL_FEET.tolist()]
_K_IK = 1.0 / (2.0 * THIGH_LENGTH * CALF_LENGTH)  # (multiplied, as the clock gaits' IK always did: the same bits)
HIP_LIST = [(*h, d) for h, d in zip((HIP_OFFSETS - TRUNK_COM).tolist(), ABD_OFFSET.tolist(), strict=True)]


def leg_fk(hx: float, hy: float, kn: float, d: float) -> tuple[tuple[float, float, float], tuple]:
    """Foot position relative to the hip joint (trunk frame) and the leg's Jacobian columns ∂p/∂(hx, hy, kn) from the
    measured joint angles (A1: abduction about x, then hip and knee about the abducted y axis, ``d`` the abduction
    offset). The inverse of locomotion.GaitController._leg_ik."""
    l1, l2 = THIGH_LENGTH, CALF_LENGTH
    s1, c1 = math.sin(hy), math.cos(hy)
    s12, c12 = math.sin(hy + kn), math.cos(hy + kn)
    sx, cx = math.sin(hx), math.cos(hx)
    xp = -l1 * s1 - l2 * s12
    zp = -l1 * c1 - l2 * c12
    py = d * cx - zp * sx
    pz = d * sx + zp * cx
    j_hx = (0.0, -pz, py)
    j_hy = (zp, xp * sx, -xp * cx)
    j_kn = (-l2 * c12, -l2 * s12 * sx, l2 * s12 * cx)
    return (xp, py, pz), (j_hx, j_hy, j_kn)


def leg_ik(lx: float, ly: float, lz: float, d: float) -> tuple[float, float, float, float]:
    """Joint angles (hx, hy, kn) that put the foot at (lx, ly, lz) from the hip joint (trunk frame), and the foot's
    height in the abducted leg plane (negative): the A1's analytic leg IK, the inverse of :func:`leg_fk`."""
    l1, l2 = THIGH_LENGTH, CALF_LENGTH
    r2 = ly * ly + lz * lz - d * d
    zp = -math.sqrt(r2 if r2 > 1e-6 else 1e-6)
    hx = math.atan2(lz, ly) - math.atan2(zp, d)
    c2 = (lx * lx + r2 - (l1 * l1 + l2 * l2)) * _K_IK
    c2 = -1.0 if c2 < -1.0 else 0.999 if c2 > 0.999 else c2
    kn = -math.acos(c2)
    hy = math.atan2(-lx, -zp) - math.atan2(l2 * math.sin(kn), l1 + l2 * c2)
    return hx, hy, kn, zp
