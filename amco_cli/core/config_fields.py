"""The helpers every config section is declared with: a key's :class:`Range` (and unit), ``ranged`` and ``positive``.

They sit below every section (the core's in ``core/config_schema.py``, the layers' in ``<layer>/config.py``, the
backends' in their plugins) so that a section can be declared beside the code that reads it without importing the
loader; the loader (``amco_cli.core.config``) checks the ranges when a configuration loads.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Range:
    """A numeric key's declared range (and unit), checked when the configuration loads: the schema of docs/safety.md.

    ``lo``/``hi`` None: unbounded on that side; ``open_lo``/``open_hi``: the bound itself is excluded. Resource-shaped
    keys (samples, beams, cells, pixels, threads) carry an upper bound of what a machine can hold, stated here rather
    than met as a MemoryError."""

    lo: float | None = None
    hi: float | None = None
    unit: str = ""
    open_lo: bool = False
    open_hi: bool = False

    def holds(self, v: float) -> bool:
        if self.lo is not None and (v < self.lo or (self.open_lo and v == self.lo)):
            return False
        return not (self.hi is not None and (v > self.hi or (self.open_hi and v == self.hi)))

    def text(self) -> str:
        def num(v: float) -> str:
            return str(int(v)) if float(v).is_integer() and abs(v) < 1e15 else f"{v:g}"

        lo = "-∞" if self.lo is None else num(self.lo)
        hi = "∞" if self.hi is None else num(self.hi)
        left = "(" if self.open_lo or self.lo is None else "["
        right = ")" if self.open_hi or self.hi is None else "]"
        return f"{left}{lo}, {hi}{right}" + (f" {self.unit}" if self.unit else "")


def ranged(lo: float | None = None, hi: float | None = None, unit: str = "", *, open_lo: bool = False,
           open_hi: bool = False, **kw: Any) -> Any:
    """A dataclass field with a declared :class:`Range` (``kw``: ``default=`` and the other ``field`` options)."""
    return field(metadata={"range": Range(lo, hi, unit, open_lo, open_hi)}, **kw)


def positive(unit: str = "", hi: float | None = None, **kw: Any) -> Any:
    """A field whose value must be > 0 (and at most ``hi``)."""
    return ranged(0.0, hi, unit, open_lo=True, **kw)
