"""A stop request that cannot be lost. A KeyboardInterrupt (Ctrl-C, or core.errors.Terminated for SIGTERM/SIGHUP)
raised while Python runs a weakref or ``__del__`` callback — matplotlib's figure teardown, for one — is reported as
"Exception ignored" and dropped, which would leave a robot walking and the run going. ``install()`` notes every such
dropped stop (Python hands them to ``sys.unraisablehook``), and the episode loop raises the noted one at its next
step; the stop is then reported the CLI's way (one "amco: interrupted" line), not as Python's "Exception ignored …
Traceback" (which a Ctrl-C landing in matplotlib's teardown printed, CI stop 53)."""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
from collections.abc import Callable, Iterator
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
    """Note every KeyboardInterrupt that Python drops as unraisable instead of printing it (the episode loop takes
    it as the stop, and the CLI reports it in one line); any other unraisable exception is reported as before (once
    per hook chain)."""
    previous = sys.unraisablehook
    if getattr(previous, "amco_notes_stops", False):
        return

    def hook(unraisable: Any) -> None:
        if isinstance(unraisable.exc_value, KeyboardInterrupt):
            request(unraisable.exc_value)
            return
        previous(unraisable)

    hook.amco_notes_stops = True  # type: ignore[attr-defined]
    sys.unraisablehook = hook


STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


class SignalGate:
    """Holds the stop signals while a run directory is reserved, written, committed or removed.

    ``hold()`` replaces the Python handler of each stop signal (those left to the OS, SIG_DFL or SIG_IGN,
    are not touched) by one that only notes the signal; ``release()`` puts the handlers back and delivers
    the first signal noted meanwhile, as if it had arrived then; ``restore()`` puts them back and returns
    it instead. Handlers are per process and always run in the main thread, so a signal that lands on any
    thread waits (a per-thread mask, pthread_sigmask, would not hold one delivered to a torch thread).
    Outside the main thread (where handlers cannot be set) the gate does nothing.
    """

    def __init__(self) -> None:
        self._saved: dict[int, Callable[..., object]] = {}
        self.noted: list[int] = []

    def _note(self, signum: int, frame: object) -> None:
        self.noted.append(signum)

    def hold(self) -> None:
        if threading.current_thread() is not threading.main_thread():
            return
        for sig in STOP_SIGNALS:
            current = signal.getsignal(sig)
            if callable(current) and current != self._note:
                self._saved[sig] = current
                signal.signal(sig, self._note)

    def restore(self) -> int | None:
        saved, self._saved = self._saved, {}
        for sig, handler in saved.items():
            signal.signal(sig, handler)
        noted, self.noted = self.noted, []
        return noted[0] if noted else None

    def release(self) -> None:
        noted = self.restore()
        if noted is not None:
            signal.raise_signal(noted)  # its handler runs now, here (KeyboardInterrupt, Terminated)


@contextlib.contextmanager
def held_stops() -> Iterator[None]:
    """The block runs whole with the stop signals held (:class:`SignalGate`); one that came meanwhile is delivered
    when it ends (raised here: KeyboardInterrupt, Terminated), as if it had arrived then."""
    gate = SignalGate()
    gate.hold()
    try:
        yield
    finally:
        gate.release()
