"""The mechanism scenarios (docs/results/mechanisms/README.md): each prediction, written before any run, checked
against the episodes of an eval that ran them.

Each ``mech_*`` scenario isolates one mechanism of the paper; its prediction is a comparison of per-trial
numbers, and this module computes exactly those numbers from the episode records (the ``ground`` summary of
each record: per region seconds, sinkage, slip, IMU energy per metre, gait shares; and the recorded track) and
says whether they come out as predicted, with the test's p. Nothing here changes with the result: the
comparisons are fixed by the README's text.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from amco_cli.core.datatypes import GAIT_NAMES
from amco_cli.evaluation.episode_log import latest_records
from amco_cli.evaluation.results_table import ALPHA, Stat, _fmt, fisher_p, short, t_interval, welch_p

LOOKALIKE, DUSK, DUSK_CONTROL, GAIT = "mech_lookalike", "mech_dusk", "mech_dusk_control", "mech_gait"
ADAPTIVE, FIXED = ("amco", "pronav", "rfc"), ("ganav", "inbuilt")


def _by_method(records: list[dict[str, Any]], scenario: str) -> dict[str, list[dict[str, Any]]]:
    out: dict[str, list[dict[str, Any]]] = {}
    for r in sorted(latest_records(records).values(), key=lambda r: (r["method"], r["seed"])):
        if r.get("error") is None and _stem(r["scenario"]) == scenario:
            out.setdefault(r["method"], []).append(r)
    return out


def _stem(name: str) -> str:
    return name.rsplit("/", 1)[-1].removesuffix(".yaml").removesuffix(".yml")


def _region(r: dict[str, Any], region: str, key: str) -> float:
    g = (r.get("ground") or {}).get(region)
    v = None if not isinstance(g, dict) else g.get(key)
    return float(v) if isinstance(v, int | float) and not isinstance(v, bool) else math.nan


def _seconds(r: dict[str, Any], region: str) -> float:
    """Seconds a trial spent on a region (0 when it never entered it)."""
    v = _region(r, region, "s")
    return 0.0 if math.isnan(v) else v


def _stat(recs: list[dict[str, Any]], f: Callable[[dict[str, Any]], float]) -> Stat:
    return t_interval([f(r) for r in recs])


def _fs(s: Stat, scale: float = 1.0, unit: str = "") -> str:
    if s.n == 0:
        return "—"
    mean = _fmt(s.mean * scale)
    half = "" if s.n < 2 else f" ± {_fmt(s.half * scale)}"
    return f"{mean}{half}{unit} (n={s.n})"


def _verdict(ok: bool | None, p: float) -> str:
    if ok is None:
        return "not measurable"
    word = "as predicted" if ok else "not as predicted"
    if math.isfinite(p) and p >= ALPHA:
        word += f" (not significant, p = {p:.2g})"
    elif math.isfinite(p):
        word += f" (p = {p:.2g})"
    return word


def _lower(a: Stat, b: Stat) -> tuple[bool | None, float]:
    """Is a's mean below b's, and Welch's p (None when either side has no value)."""
    if a.n == 0 or b.n == 0:
        return None, math.nan
    return a.mean < b.mean, welch_p(a, b)


def _deviation(r: dict[str, Any], x0: float, x1: float) -> float:
    """Mean |y| of the recorded track while x is within [x0, x1] (how far the path stayed off the line there)."""
    tr = r.get("track") or {}
    x, y = np.asarray(tr.get("x") or [], dtype=float), np.asarray(tr.get("y") or [], dtype=float)
    sel = (x >= x0) & (x <= x1)
    return float(np.abs(y[sel]).mean()) if sel.any() else math.nan


def _patch_x(layout: Any, name: str) -> tuple[float, float] | None:
    for p in getattr(layout, "patches", None) or []:
        if getattr(p, "name", None) == name:
            return float(p.rect[0]), float(p.rect[1])
    return None


def lookalike(records: list[dict[str, Any]], layout: Any = None) -> list[str]:
    """Mechanism 1: on the second look-alike patch AMCO sinks, slips and shakes less than on the first, and less
    than AMCO w/o history there; its path deviates more at the second patch than at the first."""
    by = _by_method(records, LOOKALIKE)
    if not by:
        return []
    w1, w2 = _patch_x(layout, "wet-1") or (5.0, 8.0), _patch_x(layout, "wet-2") or (12.0, 15.0)
    out = ["| method | s on wet-1 / wet-2 | sinkage wet-1 / wet-2 (cm) | slip wet-1 / wet-2 (m/s) | "
           "IMU energy per metre wet-1 / wet-2 | mean abs y at wet-1 / wet-2 (m) | success |",
           "|---|---|---|---|---|---|---|"]
    for m, recs in by.items():
        cells = []
        for key, scale in (("s", 1.0), ("sinkage_m", 100.0), ("slip_mps", 1.0), ("imu_energy_per_metre", 1.0)):
            a = _stat(recs, lambda r, k=key: _seconds(r, "wet-1") if k == "s" else _region(r, "wet-1", k))
            b = _stat(recs, lambda r, k=key: _seconds(r, "wet-2") if k == "s" else _region(r, "wet-2", k))
            cells.append(f"{_fs(a, scale)} / {_fs(b, scale)}")
        d1, d2 = _stat(recs, lambda r: _deviation(r, *w1)), _stat(recs, lambda r: _deviation(r, *w2))
        ok = sum(bool(r.get("success")) for r in recs)
        out.append(f"| {short(m)} | " + " | ".join(cells) + f" | {_fs(d1)} / {_fs(d2)} | {ok}/{len(recs)} |")
    out.append("")
    a = by.get("amco", [])
    nh = by.get("amco-no-history", [])
    checks = []
    for key, name, scale, unit in (("sinkage_m", "sinkage", 100.0, " cm"), ("slip_mps", "slip", 1.0, " m/s"),
                                   ("imu_energy_per_metre", "IMU energy per metre", 1.0, "")):
        s1, s2 = _stat(a, lambda r, k=key: _region(r, "wet-1", k)), _stat(a, lambda r, k=key: _region(r, "wet-2", k))
        ok, p = _lower(s2, s1)
        checks.append(f"AMCO's {name} on wet-2 below its {name} on wet-1: {_fmt(s2.mean * scale)}{unit} vs "
                      f"{_fmt(s1.mean * scale)}{unit} — **{_verdict(ok, p)}**")
        sn = _stat(nh, lambda r, k=key: _region(r, "wet-2", k))
        ok, p = _lower(s2, sn)
        checks.append(f"AMCO's {name} on wet-2 below AMCO w/o history's there: {_fmt(s2.mean * scale)}{unit} vs "
                      f"{_fmt(sn.mean * scale)}{unit} — **{_verdict(ok, p)}**")
    d1, d2 = _stat(a, lambda r: _deviation(r, *w1)), _stat(a, lambda r: _deviation(r, *w2))
    ok, p = _lower(d1, d2)
    checks.append(f"AMCO's path deviates more at wet-2 than at wet-1 (mean |y|): {_fmt(d2.mean)} m vs "
                  f"{_fmt(d1.mean)} m — **{_verdict(ok, p)}**")
    return out + [f"- {c}" for c in checks]


def dusk(records: list[dict[str, Any]]) -> list[str]:
    """Mechanism 2: in the dusk stretch AMCO fails less often or walks a shorter normalized trajectory than AMCO
    w/o reliability; on the same ground in daylight the two are equal within their intervals."""
    out = ["| scenario | method | success | normalized trajectory length | s in deep mud | sinkage in deep mud (cm) | "
           "mean ξ |", "|---|---|---|---|---|---|---|"]
    rows: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for sc in (DUSK, DUSK_CONTROL):
        for m, recs in _by_method(records, sc).items():
            rows[(sc, m)] = recs
            ntl = _stat(recs, lambda r: float(r.get("normalized_trajectory_length") or math.nan))
            mud = _stat(recs, lambda r: _seconds(r, "deep-mud"))
            sink = _stat(recs, lambda r: _region(r, "deep-mud", "sinkage_m"))
            xi = _stat(recs, lambda r: float(r["xi_mean"]) if isinstance(r.get("xi_mean"), int | float) else math.nan)
            ok = sum(bool(r.get("success")) for r in recs)
            out.append(f"| {sc} | {short(m)} | {ok}/{len(recs)} | {_fs(ntl)} | {_fs(mud)} | {_fs(sink, 100.0)} | "
                       f"{_fs(xi)} |")
    if len(out) == 2:
        return []
    out.append("")
    checks = []
    for sc, want in ((DUSK, "better"), (DUSK_CONTROL, "equal")):
        a, b = rows.get((sc, "amco"), []), rows.get((sc, "amco-no-reliability"), [])
        if not a or not b:
            continue
        ka, kb = sum(bool(r.get("success")) for r in a), sum(bool(r.get("success")) for r in b)
        pf = fisher_p(ka, len(a), kb, len(b))
        na = _stat(a, lambda r: float(r.get("normalized_trajectory_length") or math.nan))
        nb = _stat(b, lambda r: float(r.get("normalized_trajectory_length") or math.nan))
        pw = welch_p(na, nb)
        text = (f"{sc}: AMCO {ka}/{len(a)} (NTL {_fmt(na.mean)}), AMCO w/o reliability {kb}/{len(b)} "
                f"(NTL {_fmt(nb.mean)})")
        if want == "better":
            ok = ka / len(a) > kb / len(b) or (ka / len(a) == kb / len(b) and na.n and nb.n and na.mean < nb.mean)
            p = pf if ka / len(a) != kb / len(b) else pw
            checks.append(f"{text}: AMCO fails less often or walks shorter — **{_verdict(bool(ok), p)}**")
        else:
            equal = (not math.isfinite(pf) or pf >= ALPHA) and (not math.isfinite(pw) or pw >= ALPHA)
            checks.append(f"{text}: equal within their intervals (Fisher p = {pf:.2g}, Welch p on NTL = "
                          f"{pw:.2g}) — **{'as predicted' if equal else 'not as predicted'}**")
    return out + [f"- {c}" for c in checks]


def gait(records: list[dict[str, Any]]) -> list[str]:
    """Mechanism 3: the gait-adaptive methods shake less per metre and have a lower vibration cost on the long
    sand and grass/bush stretches than the fixed-trot methods, with equal success (or all trot and tie)."""
    by = _by_method(records, GAIT)
    if not by:
        return []
    regions = ("sand", "grass", "bush")
    head = " | ".join(f"{g}: trot / crawl / amble % · IMU energy per metre" for g in regions)
    out = [f"| method | success | {head} | IMU energy per metre (episode) | vibration cost (own gait) |",
           "|---|---|" + "---|" * (len(regions) + 2)]
    for m, recs in by.items():
        cells = []
        for g in regions:
            share = [_nanmean([_region_share(r, g, k) for r in recs]) for k in GAIT_NAMES]
            epm = _stat(recs, lambda r, g=g: _region(r, g, "imu_energy_per_metre"))
            pct = " / ".join("—" if not math.isfinite(v) else f"{100 * v:.0f}" for v in share)
            cells.append(f"{pct} · {_fs(epm)}")
        ok = [r for r in recs if r.get("success")]
        e = _stat(ok, lambda r: float(r.get("imu_energy_per_metre") or math.nan))
        v = _stat(ok, lambda r: float(r.get("vibration_cost") or math.nan))
        out.append(f"| {short(m)} | {len(ok)}/{len(recs)} | " + " | ".join(cells) + f" | {_fs(e)} | {_fs(v)} |")
    out.append("")
    checks = []
    fixed = [r for m in FIXED for r in by.get(m, []) if r.get("success")]
    for m in ADAPTIVE:
        ok = [r for r in by.get(m, []) if r.get("success")]
        if not ok or not fixed:
            continue
        trot = _nanmean([_region_share(r, g, "trot") for r in by[m] for g in regions])
        for key, name in (("imu_energy_per_metre", "IMU energy per metre"), ("vibration_cost", "vibration cost")):
            a = _stat(ok, lambda r, k=key: float(r.get(k) or math.nan))
            b = _stat(fixed, lambda r, k=key: float(r.get(k) or math.nan))
            lower, p = _lower(a, b)
            tie = trot > 0.95
            verdict = ("tie expected (it trotted " f"{100 * trot:.0f} % of the stretches)" if tie
                       else _verdict(lower, p))
            checks.append(f"{short(m)}'s {name} below the fixed-trot methods' (GA-Nav, Inbuilt pooled): "
                          f"{_fmt(a.mean)} vs {_fmt(b.mean)} — **{verdict}**")
    return out + [f"- {c}" for c in checks]


def _nanmean(values: list[float]) -> float:
    v = [x for x in values if math.isfinite(x)]
    return sum(v) / len(v) if v else math.nan


def _region_share(r: dict[str, Any], region: str, gait_name: str) -> float:
    g = (r.get("ground") or {}).get(region)
    if not isinstance(g, dict):
        return math.nan
    v = (g.get("gait_share") or {}).get(gait_name)
    return float(v) if isinstance(v, int | float) else math.nan


def mechanism_sections(records: list[dict[str, Any]], layouts: dict[str, Any] | None = None) -> list[str]:
    """report.md's "Mechanisms" section for whichever mechanism scenarios the records hold (empty: none)."""
    layouts = layouts or {}
    parts: list[str] = []
    for title, lines in (
        ("Look-alike ground: the history map (mech_lookalike)", lookalike(records, layouts.get(LOOKALIKE))),
        ("Dusk: the reliability weight (mech_dusk, mech_dusk_control)", dusk(records)),
        ("Long granular and vegetated stretches: the gait (mech_gait)", gait(records)),
    ):
        if lines:
            parts += [f"### {title}", "", *lines, ""]
    if not parts:
        return []
    return ["## Mechanisms, against the predictions written before the runs", "",
            "The predictions are in docs/results/mechanisms/README.md; every number below is per trial (mean ± "
            "half-width of the 95 % Student-t interval, n = trials that reached that region), and each check "
            "is the comparison the prediction names, with Welch's or Fisher's p.", "", *parts]
