"""Property-based fuzz of the scenario schema (issue 33): any numeric field of a scenario file, set to anything —
in range, out of range, NaN, ±inf, huge, a string, a list, null — parses or is one line naming the file and the
field, quickly and in bounded memory. The shipped courses are the seeds of every draw."""

from __future__ import annotations

import copy
import math
import resource
import time

from amco_pybullet.scenario import load_library, parse_scenario
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from amco_cli.core.errors import DataError

LIB = load_library()
DOC = {
    "name": "fuzz", "bounds": [-3, 20, -5, 5], "base": "concrete", "start": [0, 0, 0], "goal": [16, 0],
    "time_limit_s": 60, "stuck_s": 10, "cell_m": 0.5,
    "patches": [{"material": "mud", "rect": [8, 11, -2, 2], "name": "p", "physics": {"soil_depth": 0.09,
                                                                                       "friction": 0.4}}],
    "obstacles": [{"kind": "pole", "at": [5, 3], "radius": 0.3, "height": 1.0}],
    "lighting": {"lux": 500},
}
#: (path into DOC, field name as the message says it): every number a scenario file holds
FIELDS = [
    (("bounds", 0), "bounds"), (("bounds", 1), "bounds"), (("bounds", 3), "bounds"),
    (("start", 0), "start"), (("start", 2), "start"), (("goal", 0), "goal"), (("goal", 1), "goal"),
    (("time_limit_s",), "time_limit_s"), (("stuck_s",), "stuck_s"), (("cell_m",), "cell_m"),
    (("patches", 0, "rect", 1), "rect"), (("patches", 0, "rect", 2), "rect"),
    (("patches", 0, "physics", "soil_depth"), "soil_depth"), (("patches", 0, "physics", "friction"), "friction"),
    (("obstacles", 0, "at", 0), "at"), (("obstacles", 0, "radius"), "radius"), (("obstacles", 0, "height"), "height"),
    (("lighting", "lux"), "lux"),
]


def _hostile() -> st.SearchStrategy:
    return (st.floats(allow_nan=True, allow_infinity=True) | st.integers(-(10**30), 10**30)
            | st.floats(-50, 50) | st.text(max_size=20) | st.none() | st.booleans()
            | st.lists(st.floats(-5, 5), max_size=3))


def _set(doc: dict, path: tuple, value: object) -> None:
    node = doc
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


@settings(max_examples=400, deadline=2000, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(FIELDS), _hostile())
def test_any_value_of_any_scenario_field_parses_or_is_one_line_naming_it(field, value):
    path, name = field
    doc = copy.deepcopy(DOC)
    _set(doc, path, value)
    t0 = time.perf_counter()
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    try:
        sc = parse_scenario(doc, "fuzz.yaml", LIB)
    except DataError as exc:
        msg = str(exc)
        assert "\n" not in msg and len(msg) < 400 and msg.startswith("fuzz.yaml"), msg
        assert name in msg or path[0] in msg, (path, msg)
    else:  # accepted: then the value was a finite number (or a null where a field may be left out)
        assert value is None or (isinstance(value, int | float) and not isinstance(value, bool)
                                 and math.isfinite(value)), (path, value)
        for v in (*sc.bounds, *sc.start, *(sc.goal or ())):
            assert math.isfinite(v)
    assert time.perf_counter() - t0 < 2.0
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss0 < 200 * 1024
