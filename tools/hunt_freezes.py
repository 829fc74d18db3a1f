"""The freeze hunt (issue 42 item 3): seeded random courses, the methods driven across them, and every episode that
froze, got stuck or ran out of time listed with its course, seed and the planner's view when it froze.

    python tools/hunt_freezes.py --courses 100 --seed 0 [--methods amco,amco-no-history,ganav] [--trials 1]
                                 [--time-limit 60] [--executor process] [--workers N] [--out DIR]

The courses and the episodes are an eval of generated courses, as ``amco eval scenarios --random COURSES --seed SEED
--set episode.time_limit_s=TIME_LIMIT`` runs it (evaluate.run_eval): course k of seed S is
``backends/amco_pybullet/random_courses.py``'s ``random_course(S, k)``, written by the eval to
``OUT/eval/scenarios/random-S-k.yaml`` (rerun one with ``amco navigate --scenario
OUT/eval/scenarios/random-S-k.yaml``); the episodes run in ``OUT/eval`` (episodes.jsonl, results.csv, report.md;
``freezes/`` holds each freeze's explanation, ``timeouts/`` each time-out's: the planner's view when the time ran
out and its last 10 s), resumable: a second call with the same arguments runs only what is missing and draws no
course again (another --courses, --seed or --time-limit is refused; --methods and --trials may change).
``OUT/hunt.md`` and ``OUT/hunt.csv`` list every frozen, stuck and timed-out episode, with the term of J that
dominates the DWA's best sample and, for a time-out, its last 10 s (metres gained on the goal, path, mean commanded
v and |ω|, gaits). The full hunt (≥ 100 courses × 3 methods) takes hours of CPU: run it on a machine of its own.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
from pathlib import Path
from typing import Any

from amco_cli.core.files import write_text
from amco_cli.evaluation.episode_log import latest_records
from amco_cli.evaluation.evaluate import EPISODES, PLAN, check_plan, make_plan, read_episodes, run_eval
from amco_cli.evaluation.plan import random_spec

#: The methods the hunt drives by default (issue 42): AMCO, AMCO without history, GA-Nav.
METHODS = ("amco", "amco-no-history", "ganav")
#: The outcomes the hunt lists.
HUNTED = ("frozen", "stuck", "timeout")
#: What an explanation file adds to a row: the dominant term of J, and a time-out's last 10 s (``progress``).
VIEW_COLUMNS = ("dominant_term", "window_10s_s", "gained_10s_m", "path_10s_m", "v_mean_10s", "omega_abs_mean_10s",
                "gaits_10s")
COLUMNS = ("course", "method", "seed", "failure", "duration_s", "final_distance_m", "explanation", *VIEW_COLUMNS)
#: The terms of J as Evaluation.best names their shares, and how the table names them.
TERMS = {"J_goal": "goal", "J_heading": "heading", "J_obs": "obs", "J_sur": "sur"}


def dominant_term(view: dict[str, Any]) -> str:
    """The term of J that weighs most in the DWA's best sample of an explanation (with its share of J, and "rotating"
    where the rotate rule turned the robot that step), so the table says what held the robot; "" without a DWA."""
    dwa = view.get("dwa") or {}
    best = (dwa.get("best") or [None])[0]
    if best is None:
        return ""
    key = max(TERMS, key=lambda k: best.get(k) or 0.0)
    J = best.get("J")
    share = f" {(best.get(key) or 0.0) / J:.0%}" if J and J > 0 else ""
    return ("rotating; " if dwa.get("evaluated") is False else "") + TERMS[key] + share


def view_columns(view: dict[str, Any] | None) -> dict[str, Any]:
    """The VIEW_COLUMNS of one explanation file (each empty where the file, or its progress, is missing)."""
    if view is None:
        return dict.fromkeys(VIEW_COLUMNS, "")
    p = {k: round(v, 3) if isinstance(v, float) else v for k, v in (view.get("progress") or {}).items()}
    gaits = " ".join(f"{g} {share:.0%}" if share < 1 else g for g, share in (p.get("gaits") or {}).items())
    return {"dominant_term": dominant_term(view), "window_10s_s": p.get("window_s", ""),
            "gained_10s_m": p.get("gained_m", ""),
            "path_10s_m": p.get("path_m", ""), "v_mean_10s": p.get("v_mean", ""),
            "omega_abs_mean_10s": p.get("omega_abs_mean", ""), "gaits_10s": gaits}


def _view(root: Path | None, name: str) -> dict[str, Any] | None:
    """The explanation file ``name`` (relative to the eval directory ``root``), None where there is none."""
    if root is None or not name or not (root / name).is_file():
        return None
    return json.loads((root / name).read_text())


def hunted(records: list[dict[str, Any]], root: str | Path | None = None) -> list[dict[str, Any]]:
    """One row per episode (its last record) that froze, got stuck or ran out of time, in course, method, seed order,
    with what its explanation file (under the eval directory ``root``: freezes/, timeouts/) says."""
    root = None if root is None else Path(root)
    rows = [{"course": Path(str(r["scenario"])).stem, "method": r["method"], "seed": r["seed"],
             "failure": r.get("failure"), "duration_s": r.get("duration_s"),
             "final_distance_m": r.get("final_distance_m"), "explanation": r.get("explanation") or "",
             **view_columns(_view(root, r.get("explanation") or ""))}
            for r in latest_records(records).values() if r.get("failure") in HUNTED]
    return sorted(rows, key=lambda r: (r["course"], r["method"], r["seed"]))


def _last_10s(r: dict[str, Any]) -> str:
    """hunt.md's cell of a row's last 10 s (or less, in a shorter episode): gain, path, mean v and |ω|, gaits."""
    if r.get("gained_10s_m") in (None, ""):
        return ""
    return (f"{r['gained_10s_m']:+.2f} m gained in {r['window_10s_s']:.0f} s, path {r['path_10s_m']:.2f} m, "
            f"v {r['v_mean_10s']:.2f} m/s, abs ω {r['omega_abs_mean_10s']:.2f} rad/s, {r['gaits_10s']}")


def tables(rows: list[dict[str, Any]], episodes: int) -> tuple[str, str]:
    """hunt.csv and hunt.md of the hunted rows (``episodes``: how many ran, for the counts' line)."""
    buf = io.StringIO()
    w = csv.DictWriter(buf, COLUMNS, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    counts = {f: sum(r["failure"] == f for r in rows) for f in HUNTED}
    md = [f"# Freeze hunt: {episodes} episodes; " + ", ".join(f"{v} {k}" for k, v in counts.items()), "",
          "| course | method | seed | failure | t (s) | to goal (m) | explanation | top term of J | last 10 s |",
          "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        t, d = r["duration_s"], r["final_distance_m"]
        md.append(f"| {r['course']} | {r['method']} | {r['seed']} | {r['failure']} | "
                  f"{'' if t is None else f'{t:.1f}'} | {'' if d is None else f'{d:.2f}'} | {r['explanation']} | "
                  f"{r.get('dominant_term', '')} | {_last_10s(r)} |")
    return buf.getvalue(), "\n".join(md) + "\n"


def hunt(out: str | Path, courses: int, seed: int, methods: list[str], trials: int = 1, time_limit_s: float = 60.0,
         executor: str = "process", workers: int | None = None, overrides: list[str] | None = None) -> list[dict]:
    """Run (or resume) the eval of ``courses`` generated courses of ``seed`` in ``out/eval`` (each episode limited
    to ``time_limit_s`` simulated seconds), then write hunt.csv and hunt.md into ``out``; the rows."""
    out = Path(out)
    where = out / "eval"
    limit = [f"episode.time_limit_s={time_limit_s:g}", *(overrides or [])]
    plan = make_plan(methods, None, trials, overrides=limit, random=random_spec(courses, seed))
    check_plan(plan)
    resume = (where / PLAN).is_file()  # the eval's own courses are read back, never drawn again
    run_eval(plan, **({"resume": where} if resume else {"out": where}), executor=executor, workers=workers,
             figures=False)
    records = read_episodes(where / EPISODES)
    rows = hunted(records, where)
    text_csv, text_md = tables(rows, len(latest_records(records)))
    write_text(out / "hunt.csv", text_csv)
    write_text(out / "hunt.md", text_md)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--courses", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("--trials", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--executor", default="process")
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--out", default="runs/freeze_hunt")
    ap.add_argument("--set", action="append", default=[], help="a config override, key=value (repeatable)")
    a = ap.parse_args()
    rows = hunt(a.out, a.courses, a.seed, a.methods.split(","), a.trials, a.time_limit, a.executor, a.workers, a.set)
    print(f"{len(rows)} frozen / stuck / timed-out episodes: {Path(a.out) / 'hunt.md'}")


if __name__ == "__main__":
    main()
