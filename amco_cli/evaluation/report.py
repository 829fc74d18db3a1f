"""What an eval writes from its episodes.jsonl: results.csv, report.md and one figure per scenario.

Statistics (per scenario × method, at ``plan.confidence``, 95 % by default):

- success rate: successes / valid trials, with the Wilson score interval (a proportion near 0 or 1
  on 10 trials needs it: the normal interval would leave [0, 1]);
- normalized trajectory length over every valid trial, IMU energy density and vibration cost over
  the successful trials only (as the paper's Table II): mean and Student-t interval
  mean ± t(1-α/2, n-1)·s/√n (s with n-1 degrees of freedom; no interval for n < 2);
- comparisons in the report's words: Fisher's exact test on success counts, Welch's t-test on
  the metrics; "not significant" when p ≥ 0.05.

An episode that raised (its record has an ``error``) is no trial of the method: it is counted in
``errors`` and left out of every statistic.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from amco_cli.core.datatypes import GAIT_NAMES
from amco_cli.core.files import write_text
from amco_cli.evaluation.episode_log import EPISODES, latest_records, read_episodes
from amco_cli.evaluation.findings import (
    Finding,
    Traits,
    _paragraph,
    findings,
    plural,
    scenario_traits,
)
from amco_cli.evaluation.mechanisms import mechanism_sections
from amco_cli.evaluation.paper import paper_row
from amco_cli.evaluation.plan import EvalPlan
from amco_cli.evaluation.results_table import (
    ABLATIONS,
    METHOD_ORDER,
    Row,
    Stat,
    _fmt,
    _gaits_text,
    _ordered,
    _pct,
    aggregate,
    failures_text,
    fmt_stat,
    fmt_success,
    label,
    results_csv,
)


def scenario_table(rows: list[Row]) -> str:
    """Table II for one scenario, both readings of each cost metric and the paper's numbers beside ours.

    Best success (highest) and best IMU / vibration (lowest) in bold, on the literal readings."""
    best_rate = max((r.rate for r in rows if r.n), default=math.nan)
    imus = [r.imu.mean for r in rows if r.imu.n]
    vibs = [r.vib.mean for r in rows if r.vib.n]
    lines = [
        "| method | success [95 % CI] | norm. traj. length | IMU energy density | IMU energy per metre | "
        "vibration cost (own gait) | vibration cost (trot ref.) | time to goal (s) | failures | "
        "trot / crawl / amble (%) | paper: success · NTL · IMU · vibration |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        succ = fmt_success(r)
        if r.n and r.rate == best_rate and best_rate > 0:
            succ = f"**{succ}**"
        imu, vib = fmt_stat(r.imu), fmt_stat(r.vib)
        if imus and r.imu.n and r.imu.mean == min(imus):
            imu = f"**{imu}**"
        if vibs and r.vib.n and r.vib.mean == min(vibs):
            vib = f"**{vib}**"
        fails = failures_text(r) + (f"; {r.errors} raised" if r.errors else "")
        paper = paper_row(r.method, r.scenario)
        ptext = "—" if paper is None else " · ".join("—" if v is None else f"{v:g}" for v in paper)
        lines.append(f"| {label(r.method)} | {succ} | {fmt_stat(r.ntl)} | {imu} | "
                     f"{fmt_stat(r.stat('imu_energy_per_metre'))} | {vib} | "
                     f"{fmt_stat(r.stat('vibration_cost_trot_reference'))} | {fmt_stat(r.duration)} | "
                     f"{fails} | {_gaits_text(r)} | {ptext} |")
    return "\n".join(lines)


def ground_table(rows: list[Row]) -> str | None:
    """Where each method walked and what the ground did to it: per region (the simulator's truth), seconds per
    trial, gait shares, the deepest foot's mean sinkage and the stance feet's mean slip; None without truth."""
    regions = _ordered({g for r in rows for g in r.ground}, [g for r in rows for g in r.ground])
    if not regions:
        return None
    lines = ["| region | " + " | ".join(label(r.method) for r in rows) + " |", "|---|" + "---|" * len(rows)]
    for g in regions:
        cells = []
        for r in rows:
            x = r.ground.get(g)
            if x is None:
                cells.append("—")
                continue
            share = " / ".join(f"{100 * x['gait_share'].get(k, 0.0):.0f}" for k in GAIT_NAMES)
            cell = f"{x['s']:.1f} s · {share} · {100 * x['sinkage_m']:.1f} cm · {x['slip_mps']:.2f} m/s"
            epm = x.get("imu_energy_per_metre", math.nan)
            cells.append(cell + (f" · IMU {_fmt(epm)}/m" if math.isfinite(epm) else ""))
        lines.append(f"| {g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def ablation_table(rows: list[Row]) -> str | None:
    """AMCO against its ablations: the differences in success, IMU energy density and vibration cost."""
    by = {r.method: r for r in rows}
    if "amco" not in by or not any(a in by for a in ABLATIONS):
        return None
    a = by["amco"]
    lines = ["| method | success | Δ success vs AMCO | IMU energy density | Δ vs AMCO | vibration cost | Δ vs AMCO |",
             "|---|---|---|---|---|---|---|"]

    def rel(x: Stat, ref: Stat) -> str:
        if x.n == 0 or ref.n == 0 or ref.mean == 0:
            return "—"
        return f"{100 * (x.mean - ref.mean) / abs(ref.mean):+.0f} %"

    for m in ("amco", *ABLATIONS):
        if m not in by:
            continue
        r = by[m]
        d = "" if m == "amco" else (f"{100 * (r.rate - a.rate):+.0f} points" if r.n and a.n else "—")
        lines.append(f"| {label(m)} | {_pct(r.rate)} | {d} | {fmt_stat(r.imu)} | "
                     f"{'' if m == 'amco' else rel(r.imu, a.imu)} | {fmt_stat(r.vib)} | "
                     f"{'' if m == 'amco' else rel(r.vib, a.vib)} |")
    return "\n".join(lines)


def _run_text(x: dict[str, Any]) -> str:
    text = f"{x.get('executor')} × {x.get('workers')} ran {x.get('ran', 0)} in {float(x.get('wall_s') or 0):.0f} s"
    sw = x.get("software") or {}
    if sw.get("commit"):
        mod = sw.get("modified")
        n_mod = len(mod) if isinstance(mod, list) else int(bool(mod))
        text += f" on {sw['commit']}" + (f" ({n_mod} tracked files modified)" if n_mod else "")
    return text + (" (interrupted)" if x.get("interrupted") else "")


def _cpu_line(rows: list[Row]) -> str | None:
    """The episodes' wall time against their workers' CPU time (None for records from before issue 31)."""
    pairs = [(r.wall_s * (r.n + r.errors), r.cpu_s * (r.n + r.errors)) for r in rows
             if math.isfinite(r.wall_s) and math.isfinite(r.cpu_s)]
    wall, cpu = sum(w for w, _ in pairs), sum(c for _, c in pairs)
    if not pairs or cpu <= 0:
        return None
    return (f"- episode time: {wall:.0f} s wall, {cpu:.0f} s CPU in the workers (wall / CPU {wall / cpu:.2f}: above 1 "
            "an episode waited for a core, as on a shared or oversubscribed host)")


def _courses_line(plan: EvalPlan) -> list[str]:
    """report.md's line on an eval's generated courses (none for named scenarios)."""
    if plan.random is None:
        return []
    return [f"- generated courses (`--random {plan.random['n']} --seed {plan.random['seed']}`): "
            "`scenarios/<name>.yaml`, each rerunnable with `amco navigate --scenario scenarios/<name>.yaml`"]


def render_report(rows: list[Row], plan: EvalPlan, runs: list[dict[str, Any]], figures: dict[str, str],
                  traits: dict[str, Traits], errors: list[dict[str, Any]], time_limit: str,
                  mechanisms: list[str] | None = None, coverage_line: str | None = None) -> str:
    """report.md: how the eval ran, Table II per scenario, the ablations, and the comparison in words."""
    conf = f"{100 * plan.confidence:.0f} %"
    scenarios = _ordered({r.scenario for r in rows}, plan.scenarios)
    n_eps = sum(r.n + r.errors for r in rows)
    wall = sum(float(x.get("wall_s") or 0.0) for x in runs)
    out = ["# AMCO evaluation: the methods compared in simulation (paper Table II, Fig. 6)", ""]
    if plan.quick:
        out += ["> **Quick run** (`--quick`): one trial of a few methods, with each scenario's own time limit — "
                "a smoke test of the pipeline, not the paper's comparison.", ""]
    out += [
        f"- methods: {', '.join(plan.methods)}",
        f"- scenarios: {', '.join(Path(s).stem if s.endswith(('.yaml', '.yml')) else s for s in plan.scenarios)}",
        *_courses_line(plan),
        f"- trials: {len(plan.seeds)} (trial i on seed i, the same seeds for every method: "
        f"{', '.join(map(str, plan.seeds[:12]))}{', …' if len(plan.seeds) > 12 else ''})",
        *([coverage_line] if coverage_line else []),
        f"- episode time limit: {time_limit}",
        f"- overrides: {' '.join(plan.overrides) if plan.overrides else 'none'}"
        + (f"; config files: {', '.join(plan.config_files)}" if plan.config_files else ""),
        f"- episodes recorded: {n_eps} ({sum(r.errors for r in rows)} raised); runs: "
        + "; ".join(_run_text(x) for x in runs)
        + f"; {wall:.0f} s wall in all",
        *([_cpu_line(rows)] if _cpu_line(rows) else []),
        "",
        f"Success rate with its {conf} Wilson interval; normalized trajectory length over every trial; IMU energy "
        f"density, vibration cost and time to goal over the successful trials only, as mean ± half-width of the "
        f"{conf} Student-t interval. Best success (highest) and IMU energy density / vibration cost (lowest) in "
        "bold. Comparisons in words: Fisher's exact test (success), Welch's t-test (costs).",
        "",
    ]
    all_found: list[Finding] = []
    for sc in scenarios:
        srows = [r for r in rows if r.scenario == sc]
        tr = traits.get(sc) or Traits(sc)
        title = Path(sc).stem if sc.endswith((".yaml", ".yml")) else sc
        out += [f"## {title}", ""]
        if tr.description:
            out += [f"*{tr.description}*", ""]
        out += [scenario_table(srows), ""]
        if sc in figures:
            out += [f"![{title}: every trial's path, coloured by gait]({figures[sc]})", ""]
        if (gt := ground_table(srows)) is not None:
            out += ["What the ground did (simulator truth, all trials; per region: seconds per trial · trot / crawl "
                    "/ amble % · mean sinkage of the deepest foot · mean slip of the stance feet · IMU energy per "
                    "metre walked there):", "", gt, ""]
        found = findings(sc, srows, tr)
        all_found += found
        out += ["**Against the paper.** " + _paragraph(tr, found), ""]
    ab = [(sc, ablation_table([r for r in rows if r.scenario == sc])) for sc in scenarios]
    ab = [(sc, t) for sc, t in ab if t]
    if ab:
        out += ["## Ablations", "",
                "AMCO against itself without image reliability (ξ ≡ 1) and without the history map (C_h ≡ 0); "
                "Δ of the costs relative to AMCO's (successful trials).", ""]
        for sc, t in ab:
            out += [f"### {Path(sc).stem if sc.endswith(('.yaml', '.yml')) else sc}", "", t, ""]
    out += mechanisms or []
    if all_found:
        out += ["## Agreement with the paper's shape", "",
                "| scenario | the paper's claim | our figure | verdict |", "|---|---|---|---|"]
        for f in all_found:
            sc = Path(f.scenario).stem if f.scenario.endswith((".yaml", ".yml")) else f.scenario
            out.append(f"| {sc} | {f.expectation} | {f.ours} | {f.verdict} |")
        agree = sum(f.verdict.startswith("agrees") for f in all_found)
        significant = sum(f.verdict == "agrees" for f in all_found)
        against = sum(f.verdict.startswith("disagrees") for f in all_found)
        out += ["", tally_line(len(all_found), agree, significant, against), ""]
    if errors:
        out += ["## Episodes that raised", "",
                "Recorded with their error and left out of the statistics; `amco eval scenarios --resume DIR` "
                "runs them again.", "", "| method | scenario | seed | error |", "|---|---|---|---|"]
        for e in errors:
            msg = str(e.get("error") or "").splitlines()[0][:200].replace("|", "\\|")
            out.append(f"| {e['method']} | {e['scenario']} | {e['seed']} | {msg} |")
        out.append("")
    return "\n".join(out)


def tally_line(n: int, agree: int, significant: int, against: int) -> str:
    """The closing count of the agreement table, singular and plural right, naming only what there is."""
    rest = n - agree - against
    text = (f"In all: {agree} of {plural(n, 'expectation')} {'agrees' if agree == 1 else 'agree'} "
            f"({significant} significantly), {against} {'disagrees' if against == 1 else 'disagree'}")
    if rest:
        text += (", the other is a tie or not measurable" if rest == 1
                 else f", the other {rest} are ties or not measurable")
    return text + "."


def _slug(text: str) -> str:
    stem = Path(text).stem if text.endswith((".yaml", ".yml")) else text
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", stem).strip("-") or "scenario"


def write_figures(out: Path, records: list[dict[str, Any]], plan: EvalPlan,
                  traits: dict[str, Traits]) -> dict[str, str]:
    """figures/<scenario>.png: every method's paths over the terrain map, coloured by gait (Fig. 6)."""
    from amco_cli.evaluation.figures import Track, plot_method_tracks

    latest = [r for r in latest_records(records).values() if r.get("error") is None and r.get("track")]
    done: dict[str, str] = {}
    scenarios = _ordered({r["scenario"] for r in latest}, plan.scenarios)
    for sc in scenarios:
        tracks: dict[str, list[Track]] = {}
        for m in _ordered({r["method"] for r in latest if r["scenario"] == sc}, [*plan.methods, *METHOD_ORDER]):
            rs = sorted((r for r in latest if r["scenario"] == sc and r["method"] == m), key=lambda r: r["seed"])
            tracks[label(m)] = [
                Track(xy=np.column_stack([r["track"]["x"], r["track"]["y"]]) if r["track"]["x"] else np.zeros((0, 2)),
                      gaits=list(r["track"]["gait"]), label=f"seed {r['seed']}",
                      failed=not r.get("success") and r.get("outcome") != "stopped",
                      stopped=r.get("outcome") == "stopped")
                for r in rs
            ]
        if not tracks:
            continue
        rel = f"figures/{_slug(sc)}.png"
        tr = traits.get(sc)
        title = f"{tr.name if tr else sc}: every trial's path, coloured by gait (× where a trial failed)"
        plot_method_tracks(tr.layout if tr else None, tracks, out / rel, title, tr.colors if tr else None)
        done[sc] = rel
    return done


@dataclass
class Coverage:
    """Which of the plan's seeds the tables are over: a stopped eval is reported on the seeds every method ran."""

    complete: list[int]  # every method × scenario recorded (an episode that raised counts: it has its record)
    partial: list[int]  # some recorded, left out of the tables
    not_run: list[int]
    left_out: int  # records of the partial seeds

    def line(self, n_planned: int) -> str | None:
        """The report's line on what a stopped eval's tables leave out; None when nothing is left out."""
        if not self.partial or not self.complete:
            return None
        text = (f"- **stopped part-way**: the tables are over the {len(self.complete)} of {n_planned} seeds on which "
                f"every method ran every scenario ({_seeds(self.complete)}), so every method is compared on the "
                f"same seeds; left out of them: {self.left_out} record{'s' * (self.left_out != 1)} of "
                f"{_seeds(self.partial)} (kept in episodes.jsonl)")
        if self.not_run:
            text += f"; {_seeds(self.not_run)} not run"
        return text + " (`amco eval scenarios --resume DIR` runs the rest)"


def _seed_list(seeds: list[int]) -> str:
    """"0–5, 7" for [0, 1, 2, 3, 4, 5, 7]: runs of consecutive seeds joined by a dash."""
    runs: list[list[int]] = []
    for s in sorted(seeds):
        if runs and s == runs[-1][-1] + 1:
            runs[-1].append(s)
        else:
            runs.append([s])
    return ", ".join(str(r[0]) if len(r) == 1 else f"{r[0]}–{r[-1]}" for r in runs)


def _seeds(seeds: list[int]) -> str:
    return ("seed " if len(seeds) == 1 else "seeds ") + _seed_list(seeds)


def coverage(records: list[dict[str, Any]], plan: EvalPlan) -> Coverage:
    """The plan's seeds split into complete (every method × scenario recorded), partial and not run."""
    have = set(latest_records(records))
    complete, partial, not_run = [], [], []
    for seed in plan.seeds:
        n = sum((m, sc, seed) in have for m in plan.methods for sc in plan.scenarios)
        (complete if n == len(plan.methods) * len(plan.scenarios) else partial if n else not_run).append(seed)
    dropped = set(partial) if complete else set()
    return Coverage(complete, partial, not_run, sum(1 for k in have if k[2] in dropped))


def reported_records(out: Path, plan: EvalPlan) -> tuple[list[dict[str, Any]], Coverage]:
    """The records of episodes.jsonl the tables are over (a stopped eval's: the seeds every method ran every
    scenario on), and that coverage."""
    records = read_episodes(out / EPISODES)
    cov = coverage(records, plan)
    if cov.left_out:
        dropped = set(cov.partial)
        records = [r for r in records if int(r["seed"]) not in dropped]
    return records, cov


def time_limit_text(records: list[dict[str, Any]]) -> str:
    """The episodes' time limit(s) in words, from their records."""
    limits = sorted({r.get("time_limit_s") for r in records if r.get("error") is None}, key=lambda v: (v is None, v))
    if not limits or limits == [None]:
        return "the scenario's own (`time_limit_s` of its file)"
    return ", ".join("the scenario's own" if v is None else f"{v:g} s" for v in limits)


def write_all(out: str | Path, plan: EvalPlan, runs: list[dict[str, Any]], figures: bool = True,
              report_name: str = "report.md") -> list[Row]:
    """results.csv, report.md (or ``report_name``) and figures/ of an eval directory, from its episodes.jsonl. A
    stopped eval is reported over the seeds on which every method ran every scenario (its other records stay in
    episodes.jsonl): the paper's comparison holds the seeds fixed across methods."""
    out = Path(out)
    records, cov = reported_records(out, plan)
    rows = aggregate(records, plan)
    write_text(out / "results.csv", results_csv(rows))
    traits = {sc: scenario_traits(sc) for sc in {r.scenario for r in rows}}
    figs = write_figures(out, records, plan, traits) if figures else {}
    errors = sorted((r for r in latest_records(records).values() if r.get("error") is not None), key=record_sort)
    time_limit = time_limit_text(records)
    layouts = {Path(sc).stem: tr.layout for sc, tr in traits.items()}
    mech = mechanism_sections(records, layouts)
    write_text(out / report_name,
               render_report(rows, plan, runs, figs, traits, errors, time_limit, mech, cov.line(len(plan.seeds))))
    return rows


def record_sort(r: dict[str, Any]) -> tuple[str, str, int]:
    return (str(r["scenario"]), str(r["method"]), int(r["seed"]))

