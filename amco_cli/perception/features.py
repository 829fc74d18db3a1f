"""Proprioceptive logs and the windowed feature vectors that ProNav's PCA works on (§III-C)."""

from __future__ import annotations

import csv
import functools
import itertools
from collections import Counter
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


def read_log(path: str | Path, signals: list[str], labelled: bool) -> ProprioLog:
    """Read a CSV proprio log (format: datasets/README.md), checking every value."""
    path = Path(path)
    if not path.exists():
        raise DataError(f"{path}: proprio log not found")
    rows = read_csv_rows(path)
    if not rows:
        raise DataError(f"{path}: empty proprio log (expected a CSV header)")
    header = [h.strip() for h in rows[0]]
    body = [r for r in rows[1:] if r]
    needed = ["t", *signals] + (["terrain", "gait"] if labelled else [])
    missing = [c for c in needed if c not in header]
    if missing:
        raise DataError(f"{path}: missing column(s) {', '.join(missing)}")
    check_header(path, header)  # the column dict below would silently keep the later of two
    if len(body) < 2:
        raise DataError(f"{path}: expected at least 2 rows of samples, found {len(body)}")
    for i, r in enumerate(body):
        if len(r) != len(header):
            raise DataError(f"{path}: row {i + 2} has {len(r)} fields, expected {len(header)} (truncated?)")
    col = {name: j for j, name in enumerate(header)}

    def numeric(name: str) -> np.ndarray:
        j = col[name]
        try:
            arr = np.array([r[j] for r in body], dtype=float)
        except ValueError:
            bad = next(i for i, r in enumerate(body) if not _is_float(r[j]))
            raise DataError(f"{path}: row {bad + 2}, column {name}: {_short(body[bad][j])} is not a number") \
                from None
        nonfinite = ~np.isfinite(arr)
        if nonfinite.any():
            bad = int(np.argmax(nonfinite))
            raise DataError(f"{path}: row {bad + 2}, column {name}: {_short(body[bad][j].strip(), quote=False)} "
                            "(expected a finite number)")
        return arr

    t = numeric("t")
    if np.any(np.diff(t) < 0):
        bad = int(np.argmax(np.diff(t) < 0)) + 1
        raise DataError(f"{path}: row {bad + 2}: time goes backwards (column t must not decrease)")
    values = np.stack([numeric(s) for s in signals], axis=1)
    terrain = gait = None
    if labelled:
        terrain = np.empty(len(body), dtype=np.int64)
        gait = np.empty(len(body), dtype=object)
        cache: dict[tuple[str, str], tuple[int, str]] = {}
        jt, jg = col["terrain"], col["gait"]
        for i, r in enumerate(body):
            key = (r[jt], r[jg])
            if key not in cache:
                try:
                    cache[key] = (int(parse_terrain(r[jt])), Gait.parse(r[jg]).value)
                except ValueError as exc:  # the message quotes the cell: cut a hostile one short
                    msg = str(exc)
                    for cell in key:
                        msg = msg.replace(repr(cell), _short(cell))
                    raise DataError(f"{path}: row {i + 2}: {msg}") from None
            terrain[i], gait[i] = cache[key]
    return ProprioLog(str(path), t, values, list(signals), terrain, gait)


def read_csv_rows(path: str | Path) -> list[list[str]]:
    """The rows of a CSV file (UTF-8, a spreadsheet's BOM dropped), for AMCO's CSV inputs (proprio logs,
    ``timestamps.csv``); unreadable, non-UTF-8 or malformed (a field over the csv module's 128 kB limit, a NUL
    byte) is a one-line DataError naming the file and line."""
    path = Path(path)
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            reader = csv.reader(fh)
            return list(reader)
    except FileNotFoundError:
        raise DataError(f"{path}: file not found") from None
    except IsADirectoryError:
        raise DataError(f"{path}: is a directory, expected a CSV file") from None
    except UnicodeDecodeError:
        raise _not_utf8(path) from None
    except csv.Error as exc:
        raise DataError(f"{path}: line {reader.line_num}: not a CSV row ({str(exc)[:80]})") from None
    except OSError as exc:
        raise DataError(f"{path}: cannot read ({exc.strerror or exc})") from None


def _not_utf8(path: Path) -> DataError:
    """The DataError of a file that is not UTF-8, naming the line and byte (the decoder's own offset is within
    one buffered block, so the file is read again as bytes to find them)."""
    try:
        data = path.read_bytes()
        data.decode("utf-8")  # not -sig: a BOM is valid UTF-8, and offsets stay offsets in the file
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        return DataError(f"{path}: line {line}: not UTF-8 text (byte {exc.start})")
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
        feats.append(window_stats(win, stats))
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
