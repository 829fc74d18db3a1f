"""A stop request that cannot be lost: the stop-signal handlers note the exception they raise, and the episode loop
raises it again at its next step if it never arrived. A KeyboardInterrupt raised while Python runs a weakref or
``__del__`` callback (matplotlib's figure teardown, for one) is printed as "Exception ignored" and dropped, so a
Ctrl-C that lands there would leave a robot walking and the run going."""

from __future__ import annotations

_pending: KeyboardInterrupt | None = None


def request(exc: KeyboardInterrupt) -> KeyboardInterrupt:
    """Note ``exc`` (a KeyboardInterrupt, or core.errors.Terminated for SIGTERM/SIGHUP) and return it, to raise."""
    global _pending
    _pending = exc
    return exc


def pending() -> KeyboardInterrupt | None:
    """The stop request not yet handled, if any."""
    return _pending


def clear() -> None:
    """The request was handled (the episode ended on it)."""
    global _pending
    _pending = None
