"""One serializer for how an episode went: metrics.json of ``amco navigate`` and each line of episodes.jsonl."""

from __future__ import annotations

import json
import math
import traceback
from typing import Any

from amco_cli.runtime.episode import EpisodeResult


def clean_json(value: Any) -> Any:
    """JSON-ready data: NaN and infinities become null, numpy scalars Python numbers, tuples lists."""
    if isinstance(value, dict):
        return {str(k): clean_json(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [clean_json(v) for v in value]
    if hasattr(value, "item") and not isinstance(value, str | bytes):  # numpy scalar
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def dumps(record: dict[str, Any], indent: int | None = None) -> str:
    """Strict JSON text of a record (never a bare NaN, which JSON does not have)."""
    return json.dumps(clean_json(record), indent=indent, allow_nan=False)


#: The key of a record that holds a freeze's explanation on its way to its file (``take_freeze``), and the key
#: that names that file, relative to the record's folder, once written.
FREEZE_KEY = "freeze"
EXPLANATION_KEY = "explanation"
#: The file beside a navigate run's metrics.json that explains a freeze.
FREEZE_FILE = "freeze.json"
#: The key of a record that holds a time-out's explanation (failure ``timeout``: the planner's view and the last
#: seconds' progress) on its way to its file, named under "explanation" like a freeze's; never "freeze".
TIMEOUT_KEY = "timeout_view"
#: The file beside a navigate run's metrics.json that explains a time-out.
TIMEOUT_FILE = "timeout.json"


def take_freeze(rec: dict[str, Any], name: str, key: str = FREEZE_KEY) -> dict[str, Any] | None:
    """Move a freeze's explanation (or, with ``key`` TIMEOUT_KEY, a time-out's) out of ``rec`` into a file of its
    own, named ``name`` under "explanation"; None (and ``rec`` unchanged) without one."""
    view = rec.pop(key, None)
    if view is not None:
        rec[EXPLANATION_KEY] = name
    return view


def result_record(result: EpisodeResult, *, track_every: int | None = None,
                  time_limit_s: float | None = None) -> dict[str, Any]:
    """Outcome, the §V-C metrics, mean ξ, timing and (with ``track_every``) the path, thinned to every Nth step.

    ``outcome`` is ``reached``, ``stopped`` (an end the user asked for, ``stop_reason``: ``time_limit`` or
    ``log_end``; then ``failure`` is null) or ``failed`` (``failure`` names how)."""
    steps = result.steps
    xis = [s.xi for s in steps if isinstance(s.xi, float) and math.isfinite(s.xi)]
    rec: dict[str, Any] = {
        "outcome": result.outcome,
        "stop_reason": result.stopped,
        "success": bool(result.success),
        "failure": result.failure,
        "error": result.error,
        "traceback": None,
        **{k: v for k, v in result.metrics.items() if k not in ("success", "failure")},
        "xi_mean": sum(xis) / len(xis) if xis else None,
        "wall_s": result.wall_s,
        "cpu_s": result.cpu_s,
        "time_limit_s": time_limit_s,
        "steps": len(steps),
        "frames": len(result.frames),
        "start": list(result.start),
        "goal": list(result.goal),
    }
    if result.ground is not None:
        rec["ground"] = result.ground
    if result.freeze is not None:  # the planner's view when it froze: the writer moves it into a file of its own
        rec[FREEZE_KEY] = result.freeze
    if result.timeout_view is not None:  # the same, where the scenario's time ran out
        rec[TIMEOUT_KEY] = result.timeout_view
    if track_every is not None:
        idx = list(range(0, len(steps), max(1, track_every)))
        if steps and idx[-1] != len(steps) - 1:
            idx.append(len(steps) - 1)  # the path always ends where the robot stopped
        rec["track"] = {
            "every": track_every,
            "t": [round(steps[i].t, 2) for i in idx],
            "x": [round(steps[i].x, 3) for i in idx],
            "y": [round(steps[i].y, 3) for i in idx],
            "gait": [steps[i].gait for i in idx],
        }
    if result.exception is not None:
        rec["traceback"] = "".join(traceback.format_exception(result.exception))[-4000:]
    return rec


#: ``amco navigate`` exit codes (README, docs/navigation.md): 0 reached the goal, or stopped as asked (the log
#: ended, --time-limit reached); 4 the episode failed (fell, stuck, sank, collided, froze, the scenario's own time
#: limit); 1/2 bad data/usage; 3 the robot or its link failed; 130/143/129 interrupted by SIGINT/TERM/HUP.
EPISODE_FAILED = 4

#: How the printed line and the figure's title name each reason of a stop the user asked for.
STOP_WORDS = {"time_limit": "the time limit asked for (--time-limit) reached", "log_end": "the log ended"}


def outcome_of(success: bool, failure: str | None, stopped: str | None = None) -> tuple[str, int]:
    """What to tell the user about an episode's end, and the exit code it earns: a stop the user asked for
    (``stopped``) is no failure of the robot (exit 0), the scenario's own time limit is (``timeout``, exit 4)."""
    if success:
        return "reached the goal", 0
    if stopped is not None:
        return f"stopped: {STOP_WORDS.get(stopped, stopped)}", 0
    if failure == "timeout":
        return "failed: the scenario's time limit ran out", EPISODE_FAILED
    return f"failed: {failure}", EPISODE_FAILED
