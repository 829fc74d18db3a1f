"""What an eval says about the paper's expectations, scenario by scenario, written from the numbers."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from amco_cli.evaluation.results_table import (
    ALPHA,
    PROPRIO_ONLY,
    Row,
    _fmt,
    _pct,
    failures_text,
    fisher_p,
    short,
    welch_p,
)

DARK_LUX = 200.0  # a scenario whose light drops below this somewhere is "dark" (the camera is out of exposure)


@dataclass
class Traits:
    """What a scenario holds: darkness, look-alike terrain with other physics, its description."""

    name: str
    description: str = ""
    min_light: float = 10_000.0  # lux
    hidden: list[str] = field(default_factory=list)  # patches that look like one terrain and feel like another
    layout: Any = None
    time_limit_s: float | None = None  # the scenario's own episode limit
    colors: dict = field(default_factory=dict)  # material → the RGB it looks like (figures)

    @property
    def dark(self) -> bool:
        return self.min_light < DARK_LUX


def scenario_traits(name: str) -> Traits:
    """Traits of a scenario file (a name that does not load has none)."""
    from amco_cli.core.plugins import scenario_info
    from amco_cli.evaluation.plan import EVAL_BACKEND

    try:
        info = scenario_info(EVAL_BACKEND, name)
    except Exception:  # a name that does not load (a deleted file in an old eval) has no traits
        info = None
    sc = info.layout if info is not None else None
    if sc is None:
        return Traits(Path(name).stem)
    hidden = [p.name or p.material for p in sc.patches if p.physics or (p.look is not None and p.look != p.material)]
    return Traits(sc.name, sc.description, float(sc.lighting.min_lux), hidden, sc, float(sc.time_limit_s),
                  dict(info.colors))


@dataclass
class Finding:
    """One expectation of the paper checked against our numbers."""

    scenario: str
    expectation: str
    ours: str
    verdict: str  # agrees | disagrees | tie | not measurable, with "(not significant)" where p ≥ α


def plural(k: int, word: str, many: str | None = None) -> str:
    """``1 trial``, ``0 trials``, ``2 trials`` (``many``: the plural when it is not word + s)."""
    return f"{k} {word if k == 1 else (many or word + 's')}"


def _trials(r: Row) -> str:
    """``3/10 trials``, ``0/1 trial``: a row's successes over its valid trials."""
    return f"{r.successes}/{r.n} trial{'s' * (r.n != 1)}"


def _sig(p: float) -> str:
    if not math.isfinite(p):
        return ""
    return f" (p = {p:.2g})" if p < ALPHA else f" (not significant, p = {p:.2g})"


def _verdict(ok: bool | None, p: float) -> str:
    if ok is None:
        return "tie"
    base = "agrees" if ok else "disagrees"
    return base if not math.isfinite(p) or p < ALPHA else f"{base} (not significant)"


def _success_vs(a: Row, b: Row) -> tuple[bool | None, float]:
    """Is a's success rate higher than b's (None: equal), and the Fisher p."""
    p = fisher_p(a.successes, a.n, b.successes, b.n)
    if a.rate == b.rate:
        return None, p
    return a.rate > b.rate, p


def _timeout_note(r: Row, traits: Traits) -> str:
    """Say so when every failure of r is a timeout under a limit shorter than the scenario's."""
    fails = r.n - r.successes
    if not fails or r.failures["timeout"] != fails or r.time_limit_s is None or traits.time_limit_s is None:
        return ""
    if r.time_limit_s >= traits.time_limit_s:
        return ""
    return (f" (all timeouts under this eval's {r.time_limit_s:g} s limit; the scenario allows "
            f"{traits.time_limit_s:g} s)")


def _crawl_note(a: Row, b: Row) -> str:
    """The difference in crawling (slow, careful) between AMCO and b, when it is 10 points or more."""
    ca, cb = a.gaits.get("crawl", math.nan), b.gaits.get("crawl", math.nan)
    if math.isfinite(ca) and math.isfinite(cb) and abs(ca - cb) >= 0.1:
        return f"; AMCO crawled {100 * ca:.0f} % of its path, {short(b.method)} {100 * cb:.0f} %"
    return ""


def ground_note(a: Row, b: Row) -> str:
    """Where the ground treated AMCO and b most differently (the simulator's truth): the region with the largest
    difference in time × sinkage, and how each walked it; empty without truth."""
    common = [g for g in a.ground if g in b.ground]
    if not common:
        return ""

    def load(x: dict) -> float:
        return x["s"] * x["sinkage_m"]

    g = max(common, key=lambda k: abs(load(a.ground[k]) - load(b.ground[k])))
    if abs(load(a.ground[g]) - load(b.ground[g])) == 0.0:
        return ""

    def how(r: Row) -> str:
        x = r.ground[g]
        gait = max(x["gait_share"], key=x["gait_share"].get)
        return (f"{short(r.method)} {x['s']:.1f} s, {100 * x['gait_share'][gait]:.0f} % {gait}, sinkage "
                f"{100 * x['sinkage_m']:.1f} cm, slip {x['slip_mps']:.2f} m/s")

    return f"; on {g}: {how(a)} vs {how(b)}"


def _leads_success(s: str, by: dict[str, Row], traits: Traits) -> Finding | None:
    a = by.get("amco")
    others = [r for m, r in by.items() if m != "amco" and r.n]
    if a is None or not a.n or not others:
        return None
    expectation = "AMCO has the highest success rate"
    best = max(others, key=lambda r: r.rate)
    p = fisher_p(a.successes, a.n, best.successes, best.n)
    if a.rate > best.rate:
        ours = (f"AMCO reached the goal in {_trials(a)}, ahead of the next best, {short(best.method)} "
                f"at {best.successes}/{best.n}{_sig(p)}")
        return Finding(s, expectation, ours, _verdict(True, p))
    above = sorted((r for r in others if r.rate > a.rate), key=lambda r: -r.rate)
    if not above:
        if a.rate == 0:
            return Finding(s, expectation, f"no method reached the goal (AMCO 0/{a.n}); nothing to rank",
                           "not measurable")
        who = ", ".join(short(r.method) for r in others if r.rate == a.rate)
        return Finding(s, expectation, f"AMCO ({a.successes}/{a.n}) ties with {who} for the highest success rate",
                       "tie")
    who = ", ".join(f"{short(r.method)} ({r.successes}/{r.n})" for r in above)
    ours = (f"AMCO reached the goal in {_trials(a)}, below {who}{_sig(p)}; "
            f"AMCO's failures: {failures_text(a)}{_timeout_note(a, traits)}{_crawl_note(a, above[0])}"
            f"{ground_note(a, above[0])}")
    return Finding(s, expectation, ours, _verdict(False, p))


def _lowest_metric(s: str, by: dict[str, Row], attr: str, name: str) -> Finding | None:
    a = by.get("amco")
    if a is None:
        return None
    expectation = f"AMCO has the lowest {name}"
    if getattr(a, attr).n == 0:
        return Finding(s, expectation, f"AMCO never reached the goal, so its {name} (successful trials) is unknown",
                       "not measurable")
    others = [r for m, r in by.items() if m != "amco" and getattr(r, attr).n]
    if not others:
        return Finding(s, expectation, f"no other method reached the goal to compare {name} with", "not measurable")
    best = min(others, key=lambda r: getattr(r, attr).mean)
    sa, sb = getattr(a, attr), getattr(best, attr)
    p = welch_p(sa, sb)
    if sa.mean < sb.mean:
        ours = (f"AMCO's {name} {_fmt(sa.mean)} is below the next lowest, {short(best.method)}'s "
                f"{_fmt(sb.mean)}{_sig(p)}")
        return Finding(s, expectation, ours, _verdict(True, p))
    if sa.mean == sb.mean:
        who = ", ".join(short(r.method) for r in others if getattr(r, attr).mean == sa.mean)
        return Finding(s, expectation, f"AMCO's {name} {_fmt(sa.mean)} equals {who}'s", "tie")
    lower = sorted((r for r in others if getattr(r, attr).mean < sa.mean), key=lambda r: getattr(r, attr).mean)
    who = ", ".join(f"{short(r.method)} ({_fmt(getattr(r, attr).mean)})" for r in lower)
    why = _crawl_note(a, best) + ground_note(a, best)
    if a.duration.n and best.duration.n and abs(a.duration.mean - best.duration.mean) > 0.2 * best.duration.mean:
        why += (f"; AMCO took {a.duration.mean:.0f} s to the goal, {short(best.method)} "
                f"{best.duration.mean:.0f} s (the costs are sums over the walk)")
    ours = f"AMCO's {name} {_fmt(sa.mean)} is above {who}{_sig(p)}{why}"
    return Finding(s, expectation, ours, _verdict(False, p))


def _suffers(s: str, by: dict[str, Row], m: str, expectation: str, context: str, traits: Traits) -> Finding | None:
    """Does method m do worse than AMCO: lower success, or equal success with higher IMU energy and vibration?"""
    a, b = by.get("amco"), by.get(m)
    if a is None or b is None or not a.n or not b.n:
        return None
    if a.rate == 0 and b.rate == 0:
        return Finding(s, expectation, f"neither reached the goal ({short(m)} 0/{b.n}, AMCO 0/{a.n}): "
                       f"AMCO's failures: {failures_text(a)}{_timeout_note(a, traits)}{context}", "not measurable")
    better, p = _success_vs(a, b)
    if better is not None:
        ours = (f"{short(m)} reached the goal in {_trials(b)}, AMCO in {a.successes}/{a.n}{_sig(p)}; "
                f"{short(m)}'s failures: {failures_text(b)}{_timeout_note(b, traits)}{context}")
        if not better:
            ours += ground_note(a, b)
        return Finding(s, expectation, ours, _verdict(better, p))
    if a.imu.n and b.imu.n and a.vib.n and b.vib.n:
        worse_imu, worse_vib = b.imu.mean > a.imu.mean, b.vib.mean > a.vib.mean
        p2 = min(welch_p(a.imu, b.imu), welch_p(a.vib, b.vib))
        ours = (f"both reached the goal in {_pct(a.rate)} of trials; {short(m)}'s IMU energy density "
                f"{_fmt(b.imu.mean)} vs AMCO's {_fmt(a.imu.mean)}, vibration cost {_fmt(b.vib.mean)} vs "
                f"{_fmt(a.vib.mean)}{_sig(p2)}{context}")
        if not (worse_imu and worse_vib):
            ours += ground_note(a, b)
        if worse_imu == worse_vib:
            return Finding(s, expectation, ours, _verdict(worse_imu, p2))
        return Finding(s, expectation, ours + " (the two costs disagree)", "tie")
    return Finding(s, expectation, f"both reached the goal in {_pct(a.rate)} of trials{context}", "tie")


def _xi_context(by: dict[str, Row]) -> str:
    a = by.get("amco")
    if a is None or not math.isfinite(a.xi_mean):
        return ""
    return f"; AMCO's mean image reliability ξ here was {a.xi_mean:.2f}"


def findings(scenario: str, rows: list[Row], traits: Traits) -> list[Finding]:
    """The paper's expectations that apply to this scenario, each checked against the rows."""
    by = {r.method: r for r in rows}
    out: list[Finding | None] = [
        _leads_success(scenario, by, traits),
        _lowest_metric(scenario, by, "imu", "IMU energy density"),
        _lowest_metric(scenario, by, "vib", "vibration cost"),
    ]
    if traits.dark:
        ctx = _xi_context(by)
        out.append(_suffers(scenario, by, "amco-no-reliability",
                            "without reliability AMCO suffers in the dark", ctx, traits))
        out.append(_suffers(scenario, by, "ganav", "vision-only (GA-Nav) fails in the dark", ctx, traits))
    if traits.hidden:
        ctx = f"; look-alike patches here: {', '.join(traits.hidden)}"
        out.append(_suffers(scenario, by, "amco-no-history",
                            "without history AMCO suffers where look-alike terrain differs in softness", ctx,
                            traits))
    for m in PROPRIO_ONLY:
        out.append(_suffers(scenario, by, m, f"proprioception-only ({short(m)}) walks into what it cannot foresee",
                            "", traits))
    return [f for f in out if f is not None]


def _paragraph(traits: Traits, found: list[Finding]) -> str:
    if not found:
        return ("No expectation of the paper could be checked here (AMCO or the methods it is compared with "
                "did not run).")
    agree = [f for f in found if f.verdict.startswith("agrees")]
    disagree = [f for f in found if f.verdict.startswith("disagrees")]
    what = []
    if traits.dark:
        what.append(f"it is dark (light down to {traits.min_light:g} lux)")
    if traits.hidden:
        what.append(f"look-alike terrain hides other physics ({', '.join(traits.hidden)})")
    intro = (f"Here {' and '.join(what)}. " if what else "")
    body = " ".join(claim_sentence(f) for f in found)
    verb = "agrees" if len(agree) == 1 else "agree"
    tally = (f"Of {plural(len(found), 'expectation')} checked, {len(agree)} {verb} with the paper's shape and "
             f"{len(disagree)} {'does' if len(disagree) == 1 else 'do'} not")
    rest = len(found) - len(agree) - len(disagree)
    if rest:
        other = "the other is a tie or not measurable" if rest == 1 else f"the other {rest}: ties or not measurable"
        tally += f" ({other})"
    weak = sum("not significant" in f.verdict for f in found)
    if weak:
        tally += (f"; {weak} of these {'is' if weak == 1 else 'are'} within what chance gives at these trial "
                  "counts")
    return f"{intro}{body} {tally}."


def claim_sentence(f: Finding) -> str:
    """One expectation in words, in the order the paper's claim, our figure, the verdict: the claim is the
    paper's, never stated as ours (``The paper: AMCO has the highest success rate. Ours: … Verdict: …``)."""
    ours = (f.ours[0].upper() + f.ours[1:]).rstrip(".")
    return f"The paper: {f.expectation}. Ours: {ours}. Verdict: **{f.verdict}**."
