"""Errors a user can act on: each prints as one line and maps to an exit code, never a traceback."""

from __future__ import annotations

import reprlib
from typing import Any

_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxtuple, _REPR.maxlist, _REPR.maxdict, _REPR.maxset = 3, 4, 4, 4, 4
_REPR.maxstring = _REPR.maxother = _REPR.maxlong = 40


def short_repr(value: Any, limit: int = 60, quote: bool = True) -> str:
    """A user's value for a message, cut to ``limit`` characters: a string's repr (the string itself when not
    ``quote``), else a bounded ``reprlib`` repr (a few levels and items, so a nested or aliased value of any size
    costs microseconds; an int of more digits than Python prints is named by its type)."""
    if isinstance(value, str):
        text = repr(value) if quote else value
    else:
        try:
            text = _REPR.repr(value)
        except ValueError:
            text = f"<a {type(value).__name__}>"
    return text if len(text) <= limit else text[: limit - 3] + "..."


class AmcoError(Exception):
    """Base class of errors that the CLI reports as one line."""

    exit_code = 1


class UsageError(AmcoError):
    """The command line or the configuration is wrong (exit code 2)."""

    exit_code = 2


class DataError(AmcoError):
    """An input file is unreadable, truncated or inconsistent (exit code 1)."""

    exit_code = 1


class NotImplementedYet(UsageError):
    """A capability that the CLI names but that is not built yet (exit code 2)."""

    def __init__(self, what: str, issue: str | None = None) -> None:
        where = f" (tracked in {issue})" if issue else ""
        super().__init__(f"{what} is not implemented yet{where}")


class RobotError(AmcoError):
    """The robot or its link failed (lost connection, lease taken, E-stop, untrusted certificate); exit code 3."""

    exit_code = 3


class EndOfLog(Exception):
    """A backend whose data ends (a replayed log) raises this from ``step``; the episode ends there."""


class Terminated(KeyboardInterrupt):
    """SIGTERM or SIGHUP (systemd, docker, a cluster scheduler, a closed terminal), handled like Ctrl-C."""

    def __init__(self, signum: int) -> None:
        import signal

        super().__init__(signal.Signals(signum).name)
        self.signum = signum


def interrupt_exit_code(exc: BaseException | None) -> int:
    """128 + the signal that interrupted: 130 for Ctrl-C, 143 for SIGTERM, 129 for SIGHUP."""
    return 128 + exc.signum if isinstance(exc, Terminated) else 130
