"""A stop request that cannot be lost. A KeyboardInterrupt (Ctrl-C, or core.errors.Terminated for SIGTERM/SIGHUP)
raised while Python runs a weakref or ``__del__`` callback — matplotlib's figure teardown, for one — is reported as
"Exception ignored" and dropped, which would leave a robot walking and the run going. ``install()`` notes every such
dropped stop (Python hands them to ``sys.unraisablehook``), and the episode loop raises the noted one at its next
step."""

from __future__ import annotations

import sys
from typing import Any

_pending: KeyboardInterrupt | None = None


def request(exc: KeyboardInterrupt) -> KeyboardInterrupt:
    """Note ``exc`` as a stop still to be handled, and return it."""
    global _pending
    _pending = exc
    return exc


def pending() -> KeyboardInterrupt | None:
    """The stop that was dropped and not yet handled, if any."""
    return _pending


def clear() -> None:
    """The stop was handled (the episode ended on it)."""
    global _pending
    _pending = None


def install() -> None:
    """Note every KeyboardInterrupt that Python drops as unraisable, then report it as before (once per hook chain)."""
    previous = sys.unraisablehook
    if getattr(previous, "amco_notes_stops", False):
        return

    def hook(unraisable: Any) -> None:
        if isinstance(unraisable.exc_value, KeyboardInterrupt):
            request(unraisable.exc_value)
        previous(unraisable)

    hook.amco_notes_stops = True  # type: ignore[attr-defined]
    sys.unraisablehook = hook
