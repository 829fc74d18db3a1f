"""Disclosed experiments, not shipped code (their results: docs/results/windup-check-2026-12-25/README.md and
docs/results/diagonal-check-2026-12-25/README.md).

With ``AMCO_FOOTED_INTEGRALS=1`` and this folder on ``PYTHONPATH``, every Python process (the eval's spawned workers
too) runs the trot's and the amble's speed, lateral and yaw integrals only while two or more feet touch the ground
(conditional integration, the textbook anti-windup: a stride cannot change the trunk's speed while it is in the air).
Every other line of ``GaitController._stride`` runs as shipped; the gains are set to zero on the instance for the
steps without footing and put back after them.

With ``AMCO_BETTER_DIAGONAL=1``, a trot that takes the legs from the static walk swings first the diagonal pair that
leaves the better support: the one whose two other feet's line passes nearer the whole robot's COM (the shipped
clock always swings fl + hr first). The clock then starts at 0.5 instead of 0, which keeps every leg's phase on the
trot's offsets and the first lift-off a quarter cycle away, as shipped. (It judged the support by the controller's
foot targets in the trunk frame, which at a hand-back are not where the feet stand: see the diagonal check.)

With ``AMCO_MEASURED_DIAGONAL=1``, the same choice judged on the measured feet: the world positions of the four feet
and of the trunk (the whole robot's COM lies 1.8 cm behind it) at the hand-back, the COM's ground projection against
the line through each diagonal's two feet.
"""

from __future__ import annotations

import math
import os

if os.environ.get("AMCO_FOOTED_INTEGRALS") == "1":
    from amco_pybullet import locomotion

    _torques = locomotion.GaitController.torques
    _stride = locomotion.GaitController._stride
    _GAINS = ("K_SPEED_I", "K_LAT_I", "K_YAW_I")

    def torques(self, t, state, v_cmd, omega_cmd, gait):
        self._footed = int(state.foot_contact.sum()) >= 2
        return _torques(self, t, state, v_cmd, omega_cmd, gait)

    def stride(self, v_cmd, omega_cmd):
        if getattr(self, "_footed", True):
            return _stride(self, v_cmd, omega_cmd)
        for gain in _GAINS:
            setattr(self, gain, 0.0)
        try:
            return _stride(self, v_cmd, omega_cmd)
        finally:
            for gain in _GAINS:
                delattr(self, gain)

    locomotion.GaitController.torques = torques
    locomotion.GaitController._stride = stride

def _line_distance(p, a, b) -> float:
    """Distance (m) of the point ``p`` from the line through ``a`` and ``b`` (x, y)."""
    ex, ey = b[0] - a[0], b[1] - a[1]
    return abs(ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / (math.hypot(ex, ey) or 1e-9)


def _start_trot_on_the_better_diagonal(supports) -> None:
    """Patch the hand-back: ``supports(ctrl)`` gives (the fl–hr line's distance, the fr–hl line's) from the COM, or
    None; when the fl–hr line is the nearer, the trot's clock starts at 0.5, so that fr + hl lift first (clock 0: fl +
    hr lift first and fr + hl stand, as shipped)."""
    from amco_pybullet import locomotion, static_walk

    deactivate_shipped = static_walk.StaticWalk.deactivate
    start_gait_shipped = locomotion.GaitController._start_gait

    def deactivate(self):
        self.ctrl._handing_back = True
        return deactivate_shipped(self)

    def start_gait(self, gait):
        start_gait_shipped(self, gait)
        if getattr(self, "_handing_back", False) and gait == "trot":
            d = supports(self)
            if d is not None and d[0] < d[1]:
                self.clock = 0.5
                offsets = locomotion._LIFTOFF[gait]
                self.phase = [max((self.clock - o) % 1.0, 1.0 - self.duty) for o in offsets.tolist()]
        self._handing_back = False

    static_walk.StaticWalk.deactivate = deactivate
    locomotion.GaitController._start_gait = start_gait


if os.environ.get("AMCO_BETTER_DIAGONAL") == "1":

    def _target_supports(ctrl) -> tuple[float, float]:
        """The diagonals judged on the controller's foot targets and its COM estimate (trunk frame)."""
        com = (ctrl.shift[0] + ctrl.COM_X + ctrl.COM_OFFSET[0], ctrl.shift[1] + ctrl.COM_OFFSET[1])
        feet = ctrl.feet
        return _line_distance(com, feet[0], feet[3]), _line_distance(com, feet[1], feet[2])

    _start_trot_on_the_better_diagonal(_target_supports)

if os.environ.get("AMCO_MEASURED_DIAGONAL") == "1":
    from amco_pybullet import locomotion

    _torques_m = locomotion.GaitController.torques

    def torques_m(self, t, state, v_cmd, omega_cmd, gait):
        self._state = state
        return _torques_m(self, t, state, v_cmd, omega_cmd, gait)

    def _measured_supports(ctrl) -> tuple[float, float] | None:
        """The diagonals judged on PyBullet's world positions of the feet and the trunk at the hand-back."""
        state = getattr(ctrl, "_state", None)
        if state is None:
            return None
        feet, com = state.foot_pos.tolist(), state.base_pos.tolist()
        return _line_distance(com, feet[0], feet[3]), _line_distance(com, feet[1], feet[2])

    locomotion.GaitController.torques = torques_m
    _start_trot_on_the_better_diagonal(_measured_supports)
