"""What the CLI shows and how it stops: progress that also works off a terminal, tidy --help placeholders,
SIGTERM/SIGHUP taken the Ctrl-C way, and small option helpers."""

from __future__ import annotations

import contextlib
import signal
import time

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from amco_cli.core import interrupts
from amco_cli.core.errors import Terminated, UsageError, short_repr

#: The command and parameter types of typer's own command-line parser (typer ships its own copy of click, so
#: the ``click`` package is not a dependency and its classes are not these).
Command = typer.core.TyperCommand | typer.core.TyperGroup
Parameter = typer.core.TyperOption | typer.core.TyperArgument


class LineProgress(Progress):
    """A rich progress bar on a terminal; elsewhere (a log file, CI, a pipe) one plain line every few seconds."""

    LOG_EVERY_S = 5.0

    def __init__(self, *args, **kwargs) -> None:
        console = kwargs.get("console")
        super().__init__(*args, disable=console is not None and not console.is_terminal, **kwargs)
        self._last_line = 0.0

    def update(self, task_id, **kwargs) -> None:  # type: ignore[override]
        super().update(task_id, **kwargs)
        if self.console.is_terminal:
            return
        now = time.monotonic()
        if now - self._last_line < self.LOG_EVERY_S:
            return
        self._last_line = now
        t = self._tasks[task_id]
        done = f"{t.completed:g}" + (f"/{t.total:g} ({100 * t.completed / t.total:.0f} %)" if t.total else "")
        eta = f", eta {t.time_remaining:.0f} s" if t.time_remaining is not None else ""
        item = t.fields.get("item") or ""
        self.console.print(f"{t.description}: {done}{eta} {item}".rstrip(), highlight=False, soft_wrap=True)


def progress_bar(console: Console) -> Progress:
    """The progress display every long command shows (rich bar on a terminal, plain lines elsewhere)."""
    return LineProgress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("eta"),
        TimeRemainingColumn(),
        TextColumn("{task.fields[item]}"),
        console=console,
        transient=True,
    )


def shipped(folder: str) -> str:
    """The names of the YAML presets shipped in configs/FOLDER, for --help (empty if none are found)."""
    from amco_cli.core.resources import project_root

    try:
        return ", ".join(sorted(p.stem for p in (project_root() / "configs" / folder).glob("*.yaml")))
    except Exception:  # --help must work even without resources
        return ""


def names(values: list[str]) -> list[str]:
    """Repeated options and comma-separated lists alike: ["a,b", "c"] → ["a", "b", "c"]."""
    return [v.strip() for x in values for v in x.split(",") if v.strip()]


#: at most this many seeds in one --seeds (a typo like 0-40000 is refused before any walk)
MAX_SEEDS = 1000


def seed_list(text: str, option: str) -> list[int]:
    """``--seeds``: a comma-separated list of non-negative seeds and inclusive ranges, "0-4" or "0,2,7-9", in the
    order given, each once; a one-line UsageError naming ``option`` otherwise."""
    out: list[int] = []
    for part in (p.strip() for p in text.split(",")):
        lo, sep, hi = part.partition("-")
        try:
            a = int(lo, 10)
            b = int(hi, 10) if sep else a
        except ValueError:
            a = b = -1
        if not part or a < 0 or b < a or len(lo) > 9 or len(hi) > 9:
            raise UsageError(
                f"{option} {short_repr(text, limit=40)}: expected seeds >= 0 as a list or ranges, e.g. 0-4 or 0,2,7-9"
            )
        out.extend(range(a, b + 1))
        if len(out) > MAX_SEEDS:
            raise UsageError(f"{option} {short_repr(text, limit=40)}: more than {MAX_SEEDS} seeds")
    return list(dict.fromkeys(out))


#: how long a stop waits for the import it landed in to finish before it is raised anyway (an import that runs a
#: whole program would otherwise never stop)
DEFER_MAX_S = 30.0
_deferred_since: float | None = None


def _in_import(frame: object) -> bool:
    """Whether ``frame`` runs inside an import (a frame of importlib's bootstrap below it). An import may have been
    started by native code — torch's C++ start-up imports modules through pybind11 — and an exception raised there
    is a C++ exception that nothing catches: ``terminate called after throwing … pybind11::error_already_set``."""
    while frame is not None:
        if frame.f_code.co_filename.startswith("<frozen importlib._bootstrap"):  # type: ignore[attr-defined]
            return True
        frame = frame.f_back  # type: ignore[attr-defined]
    return False


def _poll_deferred(signum: int) -> None:
    """Deliver the deferred stop again in 50 ms (its handler then runs in the main thread, as a signal's would)."""
    import _thread
    import threading

    timer = threading.Timer(0.05, _thread.interrupt_main, (signum,))
    timer.daemon = True
    timer.start()


def _on_signal(signum: int, frame: object) -> None:
    """The first SIGTERM/SIGHUP unwinds like Ctrl-C (robot stopped, outputs written); repeats are ignored so
    that the clean-up itself cannot be cut short (SIGKILL remains the last resort). One that lands inside an import
    is deferred until the import is done (issue 45: raised inside torch's native start-up, it aborted the process
    with a C++ stack dump, rc 134)."""
    global _deferred_since
    now = time.monotonic()
    if _in_import(frame) and (_deferred_since is None or now - _deferred_since < DEFER_MAX_S):
        if _deferred_since is None:
            _deferred_since = now
        _poll_deferred(signum)
        return
    _deferred_since = None
    for sig in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, signal.SIG_IGN)
    raise Terminated(signum)


def _on_late_signal(signum: int, frame: object) -> None:
    """A stop once the command is over (at interpreter exit, while atexit callbacks run): raised there it was
    "Exception ignored in atexit callback … Terminated" and exit status 0 (issue 45). Now one line, then the process
    ends by the signal itself, as its default would: the conventional status (128 + the signal, 143 in a shell)."""
    import os
    import sys

    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()
    with contextlib.suppress(OSError):
        os.write(2, f"amco: interrupted ({signal.Signals(signum).name}) while exiting\n".encode())
    signal.signal(signum, signal.SIG_DFL)
    os.kill(os.getpid(), signum)


def install_signal_handlers() -> None:
    """SIGTERM and SIGHUP take the Ctrl-C path in the main thread; a stop that Python drops on its way (raised
    inside a weakref or ``__del__`` callback) is noted and raised again by the episode loop (core.interrupts)."""
    from amco_cli import _startup

    _startup.release()  # the early handlers of the console script's loading (amco_cli/_startup.py)
    for sig in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, _on_signal)
    interrupts.install()


def install_exit_handlers() -> None:
    """The command is over (its result printed): a SIGTERM or SIGHUP from here on is :func:`_on_late_signal`."""
    for sig in (signal.SIGTERM, signal.SIGHUP):
        if signal.getsignal(sig) is not signal.SIG_IGN:
            signal.signal(sig, _on_late_signal)


#: One placeholder style in --help: what a value is, in capitals; flags show none.
_METAVARS = {"int": "N", "float": "NUM", "str": "TEXT", "path": "PATH", "bool": ""}


def _tidy_option(param: Parameter) -> Parameter:
    if param.param_type_name == "option":  # typer's options are not click.Option subclasses
        if getattr(param, "is_flag", False) or getattr(param, "count", False):
            label = ""
        elif param.name == "set_":
            label = "KEY=VALUE"
        else:
            shown = str(param.display_type(None)).strip("<>").lower()  # e.g. <int>, <list[Path]>, <path>
            bare = shown.removeprefix("list[").removesuffix("]")
            label = param.metavar or _METAVARS.get(bare, bare.upper())
        param.metavar = label or None
        param.display_type_rich = lambda ctx, label=label: label  # type: ignore[method-assign]
    return param


def tidy_help(command: Command) -> Command:
    """Flags without a ``<bool>`` placeholder and one placeholder style for values, in every subcommand."""
    for param in command.params:
        _tidy_option(param)
    make_help = command.get_help_option

    def get_help_option(ctx: typer.Context, make_help=make_help) -> typer.core.TyperOption | None:
        opt = make_help(ctx)
        return _tidy_option(opt) if opt is not None else None  # type: ignore[return-value]

    command.get_help_option = get_help_option  # type: ignore[method-assign]
    for sub in getattr(command, "commands", {}).values():
        tidy_help(sub)
    return command


