"""Spot's hard motion limits: the one place they are written. The plugin declares them (``PLUGIN.limits``); the
config refuses a ``backend.spot.v_max`` / ``omega_max`` above them (config.SpotConfig.validate); the backend
clips every velocity command to them itself (SpotBackend.limits, ``enforces_limits``); the emulator's body holds
the same (services.BODY_V_MAX)."""

from __future__ import annotations

from amco_cli.core.backend import MotionLimits

#: Spot's top speed, 1.6 m/s: Boston Dynamics' Spot spec sheet, "Max speed 1.6 m/s". The yaw rate, 1.0 rad/s:
#: Boston Dynamics publishes no yaw-rate limit; 1.0 rad/s sits above the 0.8 rad/s the SDK's own teleoperation
#: example commands (spot-sdk python/examples/wasd/wasd.py, VELOCITY_BASE_ANGULAR) and is the limit the Spot
#: emulator's body applies. No acceleration limit: Spot's own controller ramps the velocity.
LIMITS = MotionLimits(v_max=1.6, omega_max=1.0, source="Spot's spec sheet; yaw rate ours (docs/safety.md)")
