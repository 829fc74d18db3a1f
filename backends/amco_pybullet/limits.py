"""The simulated A1's hard motion limits: the one place they are written. The plugin declares them
(``PLUGIN.limits``); ``load_backend``'s gate clips every command to them (amco_cli.core.motion_gate); the gait
controller reads its fastest gait speed and its command ramps from them (locomotion.GaitController)."""

from __future__ import annotations

from amco_cli.core.backend import MotionLimits

#: The simulated A1's hard limits: 0.8 m/s is the fastest gait speed the controller held on every probe ground
#: (the trot's, GaitController.V_MAX["trot"], tools/probe_locomotion.py); 1.0 rad/s is a safety cap 5× the paper's
#: ω_max that the probe does not validate beyond 0.2 rad/s; the accelerations are the controller's own command
#: ramps (GaitController.ACCEL, ALPHA_ACCEL).
LIMITS = MotionLimits(v_max=0.8, omega_max=1.0, accel_v=1.0, accel_omega=2.0,
                      source="the simulated A1's validated controller, amco_pybullet.LIMITS")
