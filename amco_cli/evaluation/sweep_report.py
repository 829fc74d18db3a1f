"""What a sweep writes from its episodes.jsonl: sweep.csv (one row per value × method), report.md (the sweep's
table) and figures/sweep.png (success rate and IMU energy per metre against the value), beside the eval's own
results.csv, scenarios.md and figures/<scenario>.png. Statistics as the eval's (amco_cli.evaluation.results_table): the
success rate over every valid trial with its Wilson interval, the costs over the successful trials with a
Student-t interval; an episode that raised is no trial.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from amco_cli.core.files import write_text
from amco_cli.evaluation import report
from amco_cli.evaluation.episode_log import latest_records
from amco_cli.evaluation.plan import EvalPlan
from amco_cli.evaluation.results_table import FAILURES, Row, _g, failures_text, fmt_stat, fmt_success, label
from amco_cli.evaluation.sweep_axis import axis_label
from amco_cli.evaluation.sweep_spec import Sweep, SweepPoint, kind

SWEEP_CSV = "sweep.csv"
SWEEP_FIGURE = "figures/sweep.png"
#: The eval's own report (per derived scenario: Table II, the paths, the comparison with the paper).
SCENARIOS_REPORT = "scenarios.md"
#: The metrics sweep.csv carries per value × method: mean, interval and n, over the successful trials (as results.csv)
SWEEP_METRICS = ("imu_energy_per_metre", "duration_s")


@dataclass
class SweepRow:
    """One value × method: the value and the eval's row of its derived scenario."""

    point: SweepPoint
    row: Row

    @property
    def method(self) -> str:
        return self.row.method


def sweep_rows(rows: list[Row], plan: EvalPlan, sweep: Sweep) -> list[SweepRow]:
    """The eval's rows by value (the sweep's order), then method (the plan's)."""
    index = {s: k for k, s in enumerate(plan.scenarios)}
    found = [SweepRow(sweep.points[index[r.scenario]], r) for r in rows if r.scenario in index]
    order = {m: k for k, m in enumerate(plan.methods)}
    return sorted(found, key=lambda x: (index[x.row.scenario], order.get(x.method, len(order)), x.method))


def sweep_csv(rows: list[SweepRow], sweep: Sweep) -> str:
    """sweep.csv: the path(s) (joined by ';'), the value, the derived scenario, the method, n, errors, successes, the
    success rate with its interval, the failures by kind, and IMU energy per metre and time to goal as mean,
    interval and n."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    header = ["param", "value", "scenario", "method", "n", "errors", "successes", "success_rate", "success_ci_low",
              "success_ci_high", *(f"failures_{f}" for f in (*FAILURES, "other"))]
    for m in SWEEP_METRICS:
        header += [f"{m}_{x}" for x in ("mean", "ci_low", "ci_high", "n")]
    w.writerow(header)
    for x in rows:
        r = x.row
        line: list[Any] = [";".join(sweep.params), x.point.text, x.point.name, r.method, r.n, r.errors, r.successes,
                           _g(r.rate), _g(r.success_low), _g(r.success_high)]
        line += [r.failures[f] for f in (*FAILURES, "other")]
        for m in SWEEP_METRICS:
            st = r.stat(m)
            line += [_g(st.mean), _g(st.low), _g(st.high), st.n]
        w.writerow(line)
    return buf.getvalue()


def _nan0(values: list[float]) -> list[float]:
    return [v if math.isfinite(v) else 0.0 for v in values]


def write_sweep_figure(out: Path, rows: list[SweepRow], sweep: Sweep, confidence: float) -> str | None:
    """figures/sweep.png: success rate and IMU energy per metre against the value, one line per method; None when
    there is nothing to draw."""
    from amco_cli.evaluation.figures import SweepLine, plot_sweep

    if not rows:
        return None
    numeric = all(kind(p.value) == "a number" for p in sweep.points)
    position = {p.text: (float(p.value) if numeric else float(k)) for k, p in enumerate(sweep.points)}
    lines = []
    for m in dict.fromkeys(x.method for x in rows):
        mine = [x for x in rows if x.method == m]
        epm = [x.row.stat("imu_energy_per_metre") for x in mine]
        lines.append(SweepLine(
            label=label(m), x=[position[x.point.text] for x in mine],
            rate=[x.row.rate for x in mine],
            rate_err=(_nan0([x.row.rate - x.row.success_low for x in mine]),
                      _nan0([x.row.success_high - x.row.rate for x in mine])),
            epm=[s.mean for s in epm],
            epm_err=(_nan0([s.mean - s.low for s in epm]), _nan0([s.high - s.mean for s in epm]))))
    ticks = None if numeric else [(float(k), p.text) for k, p in enumerate(sweep.points)]
    conf = f"{100 * confidence:.0f} %"
    axis = axis_label(sweep.params)
    plot_sweep(lines, out / SWEEP_FIGURE, xlabel=axis, title=f"{sweep.stem}: {axis} swept", ticks=ticks,
               confidence=conf)
    return SWEEP_FIGURE


def sweep_table(rows: list[SweepRow]) -> str:
    """The sweep's table in markdown: value, method, success, IMU energy per metre, time to goal, failures."""
    lines = ["| value | method | success | IMU energy per metre | time to goal (s) | failures |",
             "|---|---|---|---|---|---|"]
    for x in rows:
        r = x.row
        fails = failures_text(r) + (f"; {r.errors} raised" if r.errors else "")
        lines.append(f"| {x.point.text} | {label(r.method)} | {fmt_success(r)} | "
                     f"{fmt_stat(r.stat('imu_energy_per_metre'))} | {fmt_stat(r.duration)} | {fails} |")
    return "\n".join(lines)


def _errors_section(records: list[dict[str, Any]], names: dict[str, str]) -> list[str]:
    errors = sorted((r for r in latest_records(records).values() if r.get("error") is not None),
                    key=report.record_sort)
    if not errors:
        return []
    out = ["## Episodes that raised", "", "Recorded with their error and left out of the statistics; "
           "`amco eval sweep --resume DIR` runs them again.", "", "| method | scenario | seed | error |",
           "|---|---|---|---|"]
    for e in errors:
        msg = str(e.get("error") or "").splitlines()[0][:200].replace("|", "\\|")
        out.append(f"| {e['method']} | {names.get(e['scenario'], e['scenario'])} | {e['seed']} | {msg} |")
    return [*out, ""]


def render_sweep_report(rows: list[SweepRow], sweep: Sweep, plan: EvalPlan, runs: list[dict[str, Any]],
                        records: list[dict[str, Any]], cov: report.Coverage, figure: str | None) -> str:
    """report.md of a sweep: what was swept and how it ran, the table, the figure."""
    conf = f"{100 * plan.confidence:.0f} %"
    paths = ", ".join(f"`{p}`" for p in sweep.params)
    several = " (every path set to the same value)" if len(sweep.params) > 1 else ""
    n_eps = sum(x.row.n + x.row.errors for x in rows)
    wall = sum(float(x.get("wall_s") or 0.0) for x in runs)
    coverage = cov.line(len(plan.seeds))
    out = [f"# AMCO sweep: {', '.join(sweep.params)} on {sweep.stem}", "",
           f"- base scenario: `{sweep.file}` (given as `{sweep.scenario}`; content digest {sweep.digest})",
           f"- swept: {paths}{several}",
           f"- values: {', '.join(p.text for p in sweep.points)} (scenarios "
           f"{', '.join(f'`{p.file}`' for p in sweep.points)})",
           f"- methods: {', '.join(plan.methods)}",
           f"- trials: {len(plan.seeds)} per value and method (trial i on seed i, the same seeds for every value and "
           f"method: {', '.join(map(str, plan.seeds[:12]))}{', …' if len(plan.seeds) > 12 else ''})",
           *([coverage.replace("amco eval scenarios", "amco eval sweep")] if coverage else []),
           f"- episode time limit: {report.time_limit_text(records)}",
           f"- overrides: {' '.join(plan.overrides) if plan.overrides else 'none'}"
           + (f"; config files: {', '.join(plan.config_files)}" if plan.config_files else ""),
           f"- episodes recorded: {n_eps} ({sum(x.row.errors for x in rows)} raised); runs: "
           + "; ".join(report._run_text(x) for x in runs) + f"; {wall:.0f} s wall in all", "",
           f"Success rate over every valid trial with its {conf} Wilson interval; IMU energy per metre and time to "
           f"goal over the successful trials only, as mean ± half-width of the {conf} Student-t interval (no "
           "interval for n < 2).", ""]
    out += [sweep_table(rows) if rows else "No episode recorded yet.", ""]
    if figure:
        out += [f"![success rate and IMU energy per metre against {', '.join(sweep.params)}]({figure})", ""]
    out += [f"Per value: Table II, every trial's path and the paper's expectations in [{SCENARIOS_REPORT}]"
            f"({SCENARIOS_REPORT}); the numbers in [{SWEEP_CSV}]({SWEEP_CSV}) and [results.csv](results.csv).", ""]
    names = {s: p.name for s, p in zip(plan.scenarios, sweep.points, strict=False)}
    return "\n".join(out + _errors_section(records, names))


def write_sweep_outputs(out: Path, plan: EvalPlan, runs: list[dict[str, Any]], figures: bool, *,
                        sweep: Sweep) -> list[Row]:
    """Every output of a sweep directory from its episodes.jsonl: the eval's (results.csv, scenarios.md, the
    per-scenario figures when ``figures``), then sweep.csv, figures/sweep.png and report.md. Returns the eval's rows."""
    rows = report.write_all(out, plan, runs, figures, report_name=SCENARIOS_REPORT)
    text = (out / SCENARIOS_REPORT).read_text(encoding="utf-8")  # a sweep goes on with its own command
    write_text(out / SCENARIOS_REPORT, text.replace("amco eval scenarios --resume", "amco eval sweep --resume"))
    records, cov = report.reported_records(out, plan)
    srows = sweep_rows(rows, plan, sweep)
    write_text(out / SWEEP_CSV, sweep_csv(srows, sweep))
    figure = write_sweep_figure(out, srows, sweep, plan.confidence)
    write_text(out / "report.md", render_sweep_report(srows, sweep, plan, runs, records, cov, figure))
    return rows
