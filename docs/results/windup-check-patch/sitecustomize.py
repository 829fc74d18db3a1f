"""A disclosed experiment, not shipped code (its results: docs/results/windup-check-2026-12-25/README.md).

With ``AMCO_FOOTED_INTEGRALS=1`` and this folder on ``PYTHONPATH``, every Python process (the eval's spawned workers
too) runs the trot's and the amble's speed, lateral and yaw integrals only while two or more feet touch the ground
(conditional integration, the textbook anti-windup: a stride cannot change the trunk's speed while it is in the air).
Every other line of ``GaitController._stride`` runs as shipped; the gains are set to zero on the instance for the
steps without footing and put back after them.
"""

from __future__ import annotations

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
