"""Proprioceptive logs and the windowed feature vectors that ProNav's PCA works on (§III-C)."""

from __future__ import annotations

import csv
import functools
import itertools
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from amco_cli.core.datatypes import Gait, Observation, parse_signal
from amco_cli.core.errors import DataError, short_repr
from amco_cli.core.terrain import parse_terrain

#: a user's value for an error line, cut to 40 characters
_short = functools.partial(short_repr, limit=40)


def observation_signals(obs: Observation, signals: list[str]) -> np.ndarray:
    """The configured signals read from one observation, as a vector."""
    out = np.empty(len(signals))
    for i, name in enumerate(signals):
        kind, index = parse_signal(name)
        value = getattr(obs, kind)
        out[i] = float(value) if index is None else float(np.asarray(value)[index])
    return out


@dataclass
class ProprioLog:
    """One proprio log: timestamps, signal columns and (for fitting) terrain and gait labels."""

    path: str
    t: np.ndarray  # (N,) seconds, non-decreasing
    values: np.ndarray  # (N, C) in the order of ``signals``
    signals: list[str]
    terrain: np.ndarray | None  # (N,) terrain label ids, or None when unlabelled
    gait: np.ndarray | None  # (N,) gait names, or None


#: rows parsed at a time: the log is streamed, so what a read holds is its numbers (8 bytes each), never its text
#: as Python strings (issue 45: a 245 MB log read whole into lists was a MemoryError, ~15× its size)
CHUNK_ROWS = 4096
#: windows whose statistics are taken at once (cut_windows)
WINDOW_BATCH = 512


def read_log(path: str | Path, signals: list[str], labelled: bool) -> ProprioLog:
    """Read a CSV proprio log (format: datasets/README.md), checking every value.

    The rows are streamed in chunks of :data:`CHUNK_ROWS` and each chunk's needed columns converted at once, so the
    memory a read takes is about that of its numbers; the errors (and which of several is reported) are those of
    reading every row first and then checking column by column: a short row, then column t (a cell that is not a
    number before one that is not finite, then time going backwards), then each signal in order, then the labels."""
    path = Path(path)
    if not path.exists():
        raise DataError(f"{path}: proprio log not found")
    rows = iter_csv_rows(path)
    header_row = next(rows, None)
    if header_row is None:
        raise DataError(f"{path}: empty proprio log (expected a CSV header)")
    header = [h.strip() for h in header_row]
    needed = ["t", *signals] + (["terrain", "gait"] if labelled else [])
    missing = [c for c in needed if c not in header]
    if missing:
        _drain(rows)  # a file that cannot be read says so first, wherever it fails
        raise DataError(f"{path}: missing column(s) {', '.join(missing)}")
    try:
        check_header(path, header)  # the column dict below would silently keep the later of two
    except DataError:
        _drain(rows)
        raise
    col = {name: j for j, name in enumerate(header)}
    body = _LogBody(path, header, [col[name] for name in ["t", *signals]],
                    (col["terrain"], col["gait"]) if labelled else None)
    while chunk := [r for r in itertools.islice(rows, CHUNK_ROWS) if r]:
        for i, r in enumerate(chunk):
            if len(r) != len(header):
                if (total := body.n + len(chunk) + _drain(rows)) < 2:
                    raise DataError(f"{path}: expected at least 2 rows of samples, found {total}")
                raise DataError(f"{path}: row {body.n + i + 2} has {len(r)} fields, expected {len(header)} "
                                "(truncated?)")
        body.add(chunk)
    n = body.n
    if n < 2:
        raise DataError(f"{path}: expected at least 2 rows of samples, found {n}")
    for k, name in enumerate(["t", *signals]):
        if k in body.not_number:
            bad, cell = body.not_number[k]
            raise DataError(f"{path}: row {bad + 2}, column {name}: {_short(cell)} is not a number")
        if k in body.not_finite:
            bad, cell = body.not_finite[k]
            raise DataError(f"{path}: row {bad + 2}, column {name}: {_short(cell.strip(), quote=False)} "
                            "(expected a finite number)")
        if k == 0 and np.any(np.diff(body.t[:n]) < 0):
            bad = int(np.argmax(np.diff(body.t[:n]) < 0)) + 1
            raise DataError(f"{path}: row {bad + 2}: time goes backwards (column t must not decrease)")
    if body.label_error is not None:
        raise DataError(f"{path}: row {body.label_error[0] + 2}: {body.label_error[1]}")
    return ProprioLog(str(path), body.t[:n], body.values[:n], list(signals),
                      body.terrain[:n] if labelled else None, body.gait[:n] if labelled else None)


class _LogBody:
    """A proprio log's rows, added a chunk at a time into arrays allocated once (the file's line count bounds the
    rows), noting per numeric column the first cell (body row, text) that is not a number and that is not finite,
    and the first row whose labels do not parse; read_log raises them in the order of a whole-file read."""

    def __init__(self, path: Path, header: list[str], idx: list[int], labels: tuple[int, int] | None) -> None:
        cap = _line_count(path)
        self.idx, self.labels, self.n = idx, labels, 0
        self.t = np.empty(cap)
        self.values = np.empty((cap, len(idx) - 1))
        self.terrain = np.empty(cap if labels else 0, dtype=np.int64)
        self.gait = np.empty(cap if labels else 0, dtype=object)
        self.not_number: dict[int, tuple[int, str]] = {}
        self.not_finite: dict[int, tuple[int, str]] = {}
        self.label_error: tuple[int, str] | None = None
        self._cache: dict[tuple[str, str], tuple[int, str]] = {}

    def add(self, chunk: list[list[str]]) -> None:
        n, m = self.n, len(chunk)
        if n + m > len(self.t):  # the file grew while read
            cap = 2 * (n + m)
            self.t, self.values = np.resize(self.t, cap), np.resize(self.values, (cap, self.values.shape[1]))
            if self.labels:
                self.terrain, self.gait = np.resize(self.terrain, cap), np.resize(self.gait, cap)
        for k, j in enumerate(self.idx):
            cells = [r[j] for r in chunk]
            column = self.t[n:n + m] if k == 0 else self.values[n:n + m, k - 1]
            try:
                column[:] = np.array(cells, dtype=float)
            except ValueError:
                if k not in self.not_number:
                    bad = next(i for i, c in enumerate(cells) if not _is_float(c))
                    self.not_number[k] = (n + bad, cells[bad])
                continue
            if k not in self.not_finite and not (finite := np.isfinite(column)).all():
                bad = int(np.argmin(finite))
                self.not_finite[k] = (n + bad, cells[bad])
        if self.labels:
            self._add_labels(chunk)
        self.n += m

    def _add_labels(self, chunk: list[list[str]]) -> None:
        jt, jg = self.labels  # type: ignore[misc]
        for i, r in enumerate(chunk):
            key = (r[jt], r[jg])
            if key not in self._cache:
                if self.label_error is not None:
                    return
                try:
                    self._cache[key] = (int(parse_terrain(r[jt])), Gait.parse(r[jg]).value)
                except ValueError as exc:  # the message quotes the cell: cut a hostile one short
                    msg = str(exc)
                    for cell in key:
                        msg = msg.replace(repr(cell), _short(cell))
                    self.label_error = (self.n + i, msg)
                    return
            self.terrain[self.n + i], self.gait[self.n + i] = self._cache[key]


def _drain(rows: Iterator[list[str]]) -> int:
    """Read the rest of a CSV stream (raising its read errors), counting the rows that are not blank."""
    return sum(1 for r in rows if r)


def _line_count(path: Path) -> int:
    """Lines of a file (a last one without its newline counted): an upper bound of its CSV rows."""
    count, last = 0, b"\n"
    try:
        with path.open("rb") as fh:
            while block := fh.read(1 << 20):
                count += block.count(b"\n")
                last = block[-1:]
    except OSError as exc:
        raise DataError(f"{path}: cannot read ({exc.strerror or exc})") from None
    return count + (last != b"\n")


def read_csv_rows(path: str | Path) -> list[list[str]]:
    """The rows of a CSV file (UTF-8, a spreadsheet's BOM dropped), for AMCO's CSV inputs (proprio logs,
    ``timestamps.csv``); unreadable, non-UTF-8 or malformed (a field over the csv module's 128 kB limit, a NUL
    byte) is a one-line DataError naming the file and line."""
    return list(iter_csv_rows(path))


def iter_csv_rows(path: str | Path) -> Iterator[list[str]]:
    """:func:`read_csv_rows` one row at a time (the same one-line errors, raised where the row is read)."""
    path = Path(path)
    reader = None
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            reader = csv.reader(fh)
            yield from reader
    except FileNotFoundError:
        raise DataError(f"{path}: file not found") from None
    except IsADirectoryError:
        raise DataError(f"{path}: is a directory, expected a CSV file") from None
    except UnicodeDecodeError:
        raise _not_utf8(path) from None
    except csv.Error as exc:
        raise DataError(f"{path}: line {reader.line_num if reader else 0}: not a CSV row ({str(exc)[:80]})") from None
    except OSError as exc:
        raise DataError(f"{path}: cannot read ({exc.strerror or exc})") from None


def _not_utf8(path: Path) -> DataError:
    """The DataError of a file that is not UTF-8, naming the line and byte (the decoder's own offset is within
    one buffered block, so the file is read again as bytes, a block at a time, to find them)."""
    import codecs

    decoder = codecs.getincrementaldecoder("utf-8")()  # not -sig: a BOM is valid UTF-8, and offsets stay offsets
    offset = lines = 0
    try:
        with path.open("rb") as fh:
            while True:
                block = fh.read(1 << 20)
                try:
                    decoder.decode(block, final=not block)
                except UnicodeDecodeError as exc:
                    # exc.object: the bytes of an unfinished character held from the block before (no newline
                    # among them), then this block
                    start = offset - (len(exc.object) - len(block)) + exc.start
                    line = lines + exc.object[: exc.start].count(b"\n") + 1
                    return DataError(f"{path}: line {line}: not UTF-8 text (byte {start})")
                if not block:
                    break
                lines += block.count(b"\n")
                offset += len(block)
    except OSError:
        pass
    return DataError(f"{path}: not UTF-8 text")


def check_header(path: str | Path, header: list[str]) -> None:
    """A column named twice is a DataError naming it: a reader would silently take one of the two."""
    twice = [name for name, n in Counter(header).items() if n > 1 and name]
    if twice:
        cols = [j + 1 for j, h in enumerate(header) if h == twice[0]]
        raise DataError(f"{path}: column {_short(twice[0])} appears twice in the header "
                        f"(columns {cols[0]} and {cols[1]})")


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def feature_names(signals: list[str], stats: list[str]) -> list[str]:
    """Names of the feature vector's entries: ``signal:stat``, statistic-major."""
    return [f"{s}:{st}" for st in stats for s in signals]


#: the statistics a window's feature vector may take of each signal
STATS = ("mean", "std", "min", "max", "ptp")


def window_stats(windows: np.ndarray, stats: list[str]) -> np.ndarray:
    """(..., C, L) windows → (..., len(stats)·C) features."""
    funcs = {
        "mean": lambda w: w.mean(axis=-1),
        "std": lambda w: w.std(axis=-1),
        "min": lambda w: w.min(axis=-1),
        "max": lambda w: w.max(axis=-1),
        "ptp": lambda w: np.ptp(w, axis=-1),
    }
    with np.errstate(over="ignore", invalid="ignore"):  # a statistic past float64 is inf: its callers say so
        return np.concatenate([funcs[s](windows) for s in stats], axis=-1)


@dataclass
class Windows:
    """Feature vectors of windows cut from logs, with their labels and end times."""

    features: np.ndarray  # (M, F)
    terrain: np.ndarray  # (M,) label ids (-1 when unlabelled)
    gait: np.ndarray  # (M,) gait names ("" when unlabelled)
    t_end: np.ndarray  # (M,)
    source: np.ndarray  # (M,) log path


def cut_windows(log: ProprioLog, window_s: float, hop_s: float, stats: list[str]) -> Windows:
    """Windows of ``window_s`` every ``hop_s`` inside runs of constant (terrain, gait) and no gaps."""
    dt = float(np.median(np.diff(log.t))) if len(log.t) > 1 else 0.0
    if dt <= 0:
        raise DataError(f"{log.path}: timestamps do not advance (column t)")
    length = max(2, round(window_s / dt))
    hop = max(1, round(hop_s / dt))
    breaks = np.flatnonzero(np.diff(log.t) > 3.0 * dt) + 1
    if log.terrain is not None and log.gait is not None:
        change = (log.terrain[1:] != log.terrain[:-1]) | (log.gait[1:] != log.gait[:-1])
        breaks = np.union1d(breaks, np.flatnonzero(change) + 1)
    bounds = np.concatenate([[0], breaks, [len(log.t)]]).astype(int)
    feats, terr, gaits, tend = [], [], [], []
    for a, b in itertools.pairwise(bounds):
        if b - a < length:
            continue
        seg = log.values[a:b].T  # (C, n)
        win = np.lib.stride_tricks.sliding_window_view(seg, length, axis=1)[:, ::hop]  # (C, M, L)
        win = np.moveaxis(win, 1, 0)  # (M, C, L)
        # a batch of windows at a time: a statistic such as std makes a temporary of every sample of every window
        # it is given (issue 45: all of a 245 MB log's windows at once would be ~1.4 GB); per window the same digits
        feats.append(np.concatenate([window_stats(win[i:i + WINDOW_BATCH], stats)
                                     for i in range(0, len(win), WINDOW_BATCH)]))
        ends = a + np.arange(win.shape[0]) * hop + length - 1
        tend.append(log.t[ends])
        terr.append(log.terrain[ends] if log.terrain is not None else np.full(len(ends), -1))
        gaits.append(log.gait[ends] if log.gait is not None else np.full(len(ends), "", dtype=object))
    if not feats:
        return Windows(
            np.empty((0, len(stats) * len(log.signals))),
            np.empty(0, dtype=np.int64),
            np.empty(0, dtype=object),
            np.empty(0),
            np.empty(0, dtype=object),
        )
    m = sum(len(f) for f in feats)
    return Windows(
        np.concatenate(feats),
        np.concatenate(terr).astype(np.int64),
        np.concatenate(gaits).astype(object),
        np.concatenate(tend),
        np.full(m, log.path, dtype=object),
    )


def window_at(log: ProprioLog, t: float, window_s: float, stats: list[str]) -> np.ndarray | None:
    """Features of the window of ``window_s`` that ends at time ``t``, or None without 2 samples."""
    hi = int(np.searchsorted(log.t, t, side="right"))
    lo = int(np.searchsorted(log.t, t - window_s, side="right"))
    if hi - lo < 2:
        return None
    return window_stats(log.values[lo:hi].T, stats)
