"""The stop signals while the ``amco`` command is still loading (standard library only: it runs first).

Importing the CLI takes ~0.2-0.3 s (numpy, typer, rich, the config schema) before ``main()`` installs its handlers;
a SIGTERM or SIGHUP then ended the process by the default action without a word (status -15), and a Ctrl-C was a
KeyboardInterrupt traceback (issue 45). :func:`install` is called first thing by the package's ``__init__``, only
when the process is the ``amco`` console script (a program that imports the library keeps its own handlers): a
stop before ``main()`` is one line and 128 + the signal, at once — nothing has been done yet, so there is nothing to
clean up. ``main()`` then replaces these handlers with its own (:mod:`amco_cli.app.console`).
"""

from __future__ import annotations

import os
import signal
import sys

#: names the console script may run under (pip's launchers: ``amco``, ``amco.exe``, ``amco-script.py``)
SCRIPT_NAMES = ("amco", "amco.exe", "amco-script.py", "amco-script.pyw")


def _on_early_signal(signum: int, frame: object) -> None:
    name = signal.Signals(signum).name
    try:
        os.write(2, ("amco: interrupted\n" if signum == signal.SIGINT else f"amco: interrupted ({name})\n").encode())
    except OSError:
        pass
    os._exit(128 + signum)


def is_console_script() -> bool:
    """Whether this process runs the ``amco`` console script (its ``__main__`` is the launcher file)."""
    main = sys.modules.get("__main__")
    argv0 = sys.argv[0] if sys.argv else ""
    path = getattr(main, "__file__", None)
    return bool(argv0) and os.path.basename(argv0) in SCRIPT_NAMES and path is not None \
        and os.path.abspath(path) == os.path.abspath(argv0)


def install() -> None:
    """The early handlers, in the console script only, and only for signals left at their defaults (a SIGHUP that
    ``nohup`` ignores stays ignored)."""
    if not is_console_script():
        return
    for sig, default in ((signal.SIGTERM, signal.SIG_DFL), (signal.SIGHUP, signal.SIG_DFL),
                         (signal.SIGINT, signal.default_int_handler)):
        try:
            if signal.getsignal(sig) is default:
                signal.signal(sig, _on_early_signal)
        except (ValueError, OSError):  # not the main thread, or a platform without the signal
            pass


def release() -> None:
    """Ctrl-C back to Python's KeyboardInterrupt (``main()`` takes it the Ctrl-C way); SIGTERM/SIGHUP are replaced
    by ``main()``'s own handlers."""
    if signal.getsignal(signal.SIGINT) is _on_early_signal:
        signal.signal(signal.SIGINT, signal.default_int_handler)
