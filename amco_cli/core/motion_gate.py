"""The one place a loaded backend's commands are held to its plugin's hard :class:`MotionLimits`.

``load_backend`` wraps every backend it creates with :func:`limit_motion` (the Gymnasium-wrapper idea): the
wrapper clips each command's ``v`` and ``omega`` to the plugin's declared ``limits`` once, before the backend
sees it, and passes everything else through, so a caller holds the wrapper as it would the backend. A backend
that must hold its limits even when it is made directly, without ``load_backend`` (a real robot: Spot), declares
``enforces_limits = True``, clips every command itself, and is returned unwrapped: the gate never clips twice.
A backend without declared limits (a log replay, which applies no command) is returned unwrapped too.
"""

from __future__ import annotations

from typing import Any

from amco_cli.core.backend import Backend, GroundTruth, MotionLimits, ScenarioInfo
from amco_cli.core.datatypes import Command, Observation


class MotionGate:
    """A backend whose every command is clipped to ``limits`` before it reaches the backend (``unwrapped``)."""

    def __init__(self, backend: Backend, limits: MotionLimits) -> None:
        """Wrap ``backend``; ``limits`` are its plugin's declared hard limits (``motion_limits``)."""
        object.__setattr__(self, "_inner", backend)
        object.__setattr__(self, "motion_limits", limits)

    @property
    def unwrapped(self) -> Backend:
        """The backend itself, which clips nothing (for tests and tools that read its internals)."""
        return self._inner

    @property
    def period_s(self) -> float:
        """The wrapped backend's control period (s)."""
        return self._inner.period_s

    def reset(self, *args: Any, **kwargs: Any) -> Observation:
        """The backend's ``reset``, unchanged (a reset carries no command)."""
        return self._inner.reset(*args, **kwargs)

    def step(self, command: Command) -> Observation:
        """The backend's ``step`` with ``command`` clipped to the limits (the gait is kept)."""
        return self._inner.step(self.motion_limits.clip(command))

    def termination(self) -> str | None:
        """The backend's ``termination()``."""
        return self._inner.termination()

    def scenario_info(self) -> ScenarioInfo | None:
        """The backend's ``scenario_info()``."""
        return self._inner.scenario_info()

    def close(self) -> None:
        """The backend's ``close()``."""
        self._inner.close()

    def __enter__(self) -> MotionGate:
        """The gate itself, so ``with load_backend(...) as b`` drives the clipped backend."""
        return self

    def __exit__(self, *exc: object) -> None:
        """Close the backend."""
        self.close()

    def __getattr__(self, name: str) -> Any:
        """Any other attribute is the backend's (a simulator's ``command``, ``world``, ``robot``, ...)."""
        if name == "_inner":  # not yet set (a copy being built): no recursion
            raise AttributeError(name)
        return getattr(self._inner, name)

    def __setattr__(self, name: str, value: Any) -> None:
        """Setting an attribute sets the backend's."""
        setattr(self._inner, name, value)

    def __repr__(self) -> str:
        """``MotionGate(<backend>, v_max=…, omega_max=…)``."""
        lim = self.motion_limits
        return f"MotionGate({self._inner!r}, v_max={lim.v_max:g}, omega_max={lim.omega_max:g})"


class GroundTruthGate(MotionGate):
    """A :class:`MotionGate` around a simulator: it also passes ``truth()`` through (a :class:`GroundTruth`)."""

    def truth(self) -> Any:
        """The simulator's ground truth."""
        return self._inner.truth()


def limit_motion(backend: Backend, limits: MotionLimits | None) -> Backend:
    """``backend`` behind the gate of ``limits``; itself when there are none, it enforces them or is gated."""
    if limits is None or isinstance(backend, MotionGate) or getattr(backend, "enforces_limits", False):
        return backend
    gate = GroundTruthGate if isinstance(backend, GroundTruth) else MotionGate
    return gate(backend, limits)


def unwrapped(backend: Any) -> Any:
    """The backend behind a gate (or the object itself)."""
    return backend.unwrapped if isinstance(backend, MotionGate) else backend


__all__ = ["GroundTruthGate", "MotionGate", "limit_motion", "unwrapped"]
