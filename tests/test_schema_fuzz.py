"""Property-based fuzz drawn from the declared schema itself (issue 33): any key, any value — in range, out of range,
non-finite, the wrong type, huge, nested — loads or is refused in one line naming the key, quickly and in bounded
memory, and leaves nothing behind."""

from __future__ import annotations

import math
import resource
import time
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from amco_cli.core.config import declared_ranges, load_config
from amco_cli.core.errors import AmcoError

RANGES = declared_ranges()


def _inside(rng, is_int: bool) -> st.SearchStrategy:
    lo = -1e6 if rng.lo is None else rng.lo
    hi = 1e6 if rng.hi is None else rng.hi
    if is_int:
        return st.integers(math.ceil(lo), math.floor(hi))
    return st.floats(lo, hi, exclude_min=rng.open_lo, exclude_max=rng.open_hi, allow_nan=False)


def _hostile() -> st.SearchStrategy:
    big = st.integers(-(10**30), 10**30) | st.floats(allow_nan=True, allow_infinity=True)
    nested = st.recursive(st.integers() | st.text(max_size=5), lambda c: st.lists(c, max_size=4), max_leaves=20)
    return big | st.text(max_size=30) | st.booleans() | st.none() | nested


def _yaml(value) -> str:
    if isinstance(value, float):
        return ".nan" if math.isnan(value) else (".inf" if value > 0 else "-.inf") if math.isinf(value) else repr(value)
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return "'" + value.replace("'", "''") + "'"
    if isinstance(value, list):
        return "[" + ", ".join(_yaml(v) for v in value) + "]"
    return str(value)


@st.composite
def key_and_value(draw):
    key, tp, rng = draw(st.sampled_from(RANGES))
    is_list = getattr(tp, "__origin__", None) is list
    value = draw(_inside(rng, tp is int) | _hostile())
    return key, f"[{_yaml(value)}]" if is_list and not isinstance(value, list) else _yaml(value)


@settings(max_examples=300, deadline=2000, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(key_and_value())
def test_any_value_of_any_declared_key_loads_or_is_one_line_naming_it(tmp_path_factory, kv):
    key, text = kv
    out = tmp_path_factory.getbasetemp()
    before = set(Path(out).iterdir())
    t0 = time.perf_counter()
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    try:
        load_config(overrides=[f"{key}={text}"])
    except AmcoError as exc:
        msg = str(exc)
        assert "\n" not in msg and len(msg) < 400, msg
        assert key.split(".")[-1] in msg or key in msg, (key, msg)
    assert time.perf_counter() - t0 < 2.0
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss0 < 200 * 1024  # kB: no large allocation
    assert set(Path(out).iterdir()) == before  # loading a config writes nothing


@settings(max_examples=60, deadline=2000, derandomize=True)
@given(st.lists(key_and_value(), min_size=2, max_size=6))
def test_several_hostile_keys_together_are_refused_or_load(kvs):
    try:
        load_config(overrides=[f"{k}={t}" for k, t in kvs])
    except AmcoError as exc:
        assert "\n" not in str(exc)
