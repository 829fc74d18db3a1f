"""Issue 41, the proprioceptive reference's recipe: δ continuous where two gaits tie, the pooled fit, the
leave-one-log-out stability table and its tie report, the navigation-like collection and ``--seeds``."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from amco_cli.app.console import seed_list
from amco_cli.core.config import load_config
from amco_cli.core.datatypes import GAITS, Gait
from amco_cli.core.errors import UsageError
from amco_cli.core.terrain import TERRAIN_TYPES, Label
from amco_cli.mapping.costmaps import CostScales
from amco_cli.perception.features import Windows
from amco_cli.perception.fit_stability import FitReading, Stability, declared_ties, fit_stability, fold_keys
from amco_cli.perception.proprio import Ellipse, EllipseModel

K2 = -2.0 * math.log(0.05)


def _model(areas: dict[tuple[Label, Gait], float], s_mean: dict[tuple[Label, Gait], float]) -> EllipseModel:
    """A model whose ellipses have exactly these areas (isotropic Σ) and mean s."""
    m = EllipseModel(["a"], ["mean"], 4.0, 0.5, (Label.STABLE, Gait.TROT), np.zeros(1), np.ones(1),
                     np.ones((2, 1)), np.array([0.6, 0.4]), 0.95)
    for key, a in areas.items():
        sd2 = a / (math.pi * K2)  # √det(σ²·I) = σ²
        m.ellipses[key] = Ellipse(np.zeros(2), np.eye(2) * sd2, 10, s_mean[key])
    return m


def _tie_model(granular_trot: float, granular_amble: float) -> EllipseModel:
    areas, s = {}, {}
    for t, base in zip(TERRAIN_TYPES, (0.1, 1.0, 5.0, 0.5), strict=True):
        for g, f, sm in ((Gait.TROT, 1.0, 0.2), (Gait.CRAWL, 3.0, 0.3), (Gait.AMBLE, 2.0, 0.5)):
            areas[(t, g)] = base * f
            s[(t, g)] = sm * (1 + int(t))
    areas[(Label.GRANULAR, Gait.TROT)] = granular_trot
    areas[(Label.GRANULAR, Gait.AMBLE)] = granular_amble
    s[(Label.POOR_FOOTHOLD, Gait.TROT)] = 0.5
    s[(Label.GRANULAR, Gait.TROT)] = 1.8   # the two tied gaits feel very differently (the pooled fit's 1.8 / 7.4)
    s[(Label.GRANULAR, Gait.AMBLE)] = 7.4
    return _model(areas, s)


def test_typical_feel_is_the_inverse_area_weighted_mean_by_hand():
    m = _tie_model(1.0, 3.0)
    # granular: trot area 1.0 (s 1.8), crawl 3.0 (s 0.6), amble 3.0 (s 7.4): weights 1, 1/3, 1/3
    by_hand = (1.8 * 1.0 + 0.6 / 3.0 + 7.4 / 3.0) / (1.0 + 2.0 / 3.0)
    assert m.typical_feel(Label.GRANULAR) == pytest.approx(by_hand, rel=1e-9)


def test_delta_is_continuous_where_two_gaits_swap_in_a_near_tie():
    cfg = load_config()
    a = CostScales.derive(_tie_model(1.00, 1.01), cfg.perception)  # trot g* on granular
    b = CostScales.derive(_tie_model(1.01, 1.00), cfg.perception)  # amble g*
    assert a.delta == pytest.approx(b.delta, rel=0.05)
    # the derivation before issue 41 (the best gait's s̄) jumps: 1.8 against 7.4 as the least stable type's s̄
    old = [max(m.typical_s(t) for t in TERRAIN_TYPES) for m in (_tie_model(1.00, 1.01), _tie_model(1.01, 1.00))]
    assert old[1] / old[0] > 3


def _windows(seeds: int, jitter: float, rng: np.random.Generator) -> Windows:
    """Synthetic windows: every (terrain, gait) pair a Gaussian blob per seed (logs named ``…_s<seed>.csv``)."""
    feats, terr, gait, src = [], [], [], []
    for t in TERRAIN_TYPES:
        for gi, g in enumerate(GAITS):
            spread = 0.2 + 0.3 * int(t) + 0.1 * gi
            centre = np.array([int(t), gi, 0.5 * int(t), -0.3 * gi])
            for seed in range(seeds):
                n = 30
                scale = spread * (1.0 + jitter * rng.standard_normal())
                feats.append(centre + scale * rng.standard_normal((n, 4)))
                terr += [int(t)] * n
                gait += [g.value] * n
                src += [f"logs/{t.name.lower()}_{g.value}_s{seed}.csv"] * n
    f = np.concatenate(feats)
    return Windows(f, np.array(terr), np.array(gait), np.zeros(len(f)), np.array(src))


def _refit(w: Windows):
    cfg = load_config()
    m = EllipseModel.fit(w, ["battery_current", "battery_voltage"], ["mean", "std"], 4.0, 0.5)
    sc = CostScales.derive(m, cfg.perception)
    return m, sc.gamma, sc.delta


def test_folds_are_the_seeds_when_the_logs_are_named_by_seed():
    w = _windows(3, 0.0, np.random.default_rng(0))
    fold, names = fold_keys(w)
    assert names == ["seed 0", "seed 1", "seed 2"]
    assert set(np.unique(fold)) == {0, 1, 2}
    src = w.source.astype(str)
    assert all(s.endswith(f"_s{f}.csv") for f, s in zip(fold, src, strict=True))  # seed k is fold k here


def test_no_stability_table_with_one_log_per_pair():
    w = _windows(1, 0.0, np.random.default_rng(0))
    out = fit_stability(w, _refit)
    assert isinstance(out, str) and "one log only" in out


def test_a_pool_of_alike_seeds_passes_and_an_odd_seed_fails_with_its_numbers():
    w = _windows(5, 0.0, np.random.default_rng(1))
    st = fit_stability(w, _refit)
    assert isinstance(st, Stability)
    assert len(st.folds) == 5 and st.passed, st.verdict()
    assert "passes" in st.verdict()
    # one seed whose granular walks spread 4× wider: the pooled variance is (4·1 + 16)/5 = 4× the others', so leaving
    # it out shrinks granular's areas about 4× (the price by ~75 %)
    feats = w.features.copy()
    for g in GAITS:
        odd = np.flatnonzero(np.char.endswith(w.source.astype(str), f"granular_{g.value}_s4.csv"))
        mu = feats[odd].mean(axis=0)
        feats[odd] = mu + 4.0 * (feats[odd] - mu)
    w2 = Windows(feats, w.terrain, w.gait, w.t_end, w.source)
    st2 = fit_stability(w2, _refit)
    assert not st2.passed
    assert any(f.startswith("the price of granular moves") for f in st2.failures()), st2.failures()
    assert "fails" in st2.verdict()


def _reading(name: str, gamma: float, delta: float, granular: dict[Gait, float]) -> FitReading:
    areas = {(t, g): (1.0 + int(t)) * (1.0 + 0.5 * i) for t in TERRAIN_TYPES for i, g in enumerate(GAITS)}
    areas.update({(Label.GRANULAR, g): a for g, a in granular.items()})
    best = {t: min((g for g in GAITS), key=lambda g, t=t: areas[(t, g)]) for t in TERRAIN_TYPES}
    price = {t: gamma * min(areas[(t, g)] for g in GAITS) for t in TERRAIN_TYPES}
    return FitReading(name, gamma, delta, best, areas, price)


def test_a_declared_tie_is_reported_and_not_a_failure_but_a_third_gait_is():
    pool = _reading("pool", 10.0, 30.0, {Gait.TROT: 1.00, Gait.AMBLE: 1.10, Gait.CRAWL: 3.0})
    ties = declared_ties(pool)
    assert set(ties) == {Label.GRANULAR} and set(ties[Label.GRANULAR].gaits) == {Gait.TROT, Gait.AMBLE}
    assert ties[Label.GRANULAR].ratio == pytest.approx(1.10)
    folds = [_reading("a", 10.0, 30.0, {Gait.TROT: 1.05, Gait.AMBLE: 1.0, Gait.CRAWL: 3.0}),
             _reading("b", 10.0, 30.0, {Gait.TROT: 1.0, Gait.AMBLE: 1.1, Gait.CRAWL: 3.0})]
    st = Stability(pool, folds, ties)
    assert st.passed and "tie on granular" in st.verdict()
    assert st.rows()[1][1] == "tie trot/amble" and st.rows()[1][2] == "amble 1, trot 1"
    third = [*copy.deepcopy(folds), _reading("c", 10.0, 30.0, {Gait.TROT: 1.0, Gait.AMBLE: 1.1, Gait.CRAWL: 0.9})]
    st3 = Stability(pool, third, ties)
    assert not st3.passed and any("g* on granular" in f for f in st3.failures())
    # no tie at 20 % apart: the same swap is a failure
    pool20 = _reading("pool", 10.0, 30.0, {Gait.TROT: 1.00, Gait.AMBLE: 1.20, Gait.CRAWL: 3.0})
    assert not declared_ties(pool20)
    swap = [_reading("a", 10.0, 30.0, {Gait.TROT: 1.25, Gait.AMBLE: 1.2, Gait.CRAWL: 3.0})]
    assert not Stability(pool20, swap, {}).gait_ok(Label.GRANULAR)


def test_spreads_by_hand():
    pool = _reading("pool", 10.0, 30.0, {Gait.TROT: 1.0, Gait.AMBLE: 2.0, Gait.CRAWL: 3.0})
    folds = [_reading("a", 11.0, 27.0, {Gait.TROT: 1.0, Gait.AMBLE: 2.0, Gait.CRAWL: 3.0}),
             _reading("b", 9.5, 33.0, {Gait.TROT: 1.0, Gait.AMBLE: 2.0, Gait.CRAWL: 3.0})]
    st = Stability(pool, folds, {})
    assert st.spread(lambda r: r.gamma) == pytest.approx(0.10)
    assert st.spread(lambda r: r.delta) == pytest.approx(0.10)
    assert st.passed
    folds.append(_reading("c", 10.0, 36.0, {Gait.TROT: 1.0, Gait.AMBLE: 2.0, Gait.CRAWL: 3.0}))
    assert Stability(pool, folds, {}).failures() == ["δ moves 20%"]


@pytest.mark.parametrize("text, seeds", [("0-4", [0, 1, 2, 3, 4]), ("3", [3]), ("0,2,7-9", [0, 2, 7, 8, 9]),
                                         ("1,1,0-1", [1, 0])])
def test_seed_list(text, seeds):
    assert seed_list(text, "--seeds") == seeds


@pytest.mark.parametrize("text", ["", "-1", "4-2", "a", "0-", "1,,2", "0-99999"])
def test_seed_list_refuses_in_one_line(text):
    with pytest.raises(UsageError, match="--seeds"):
        seed_list(text, "--seeds")


def _obs(pose, t=0.0):
    from amco_cli.core.datatypes import Observation

    z = np.zeros(12)
    return Observation(t=t, pose=pose, joint_position=z, joint_velocity=z, joint_torque=z,
                       foot_contact=np.ones(4, bool), battery_current=0.0, battery_voltage=0.0)


def test_nav_steer_drives_toward_the_goal_ahead_at_the_gaits_cap():
    from amco_cli.app.collect import NavSteer
    from amco_cli.planning.planner import DwaPlanner

    cfg = load_config()
    nav = NavSteer(DwaPlanner(cfg.planner), 0.02, (50.0, 0.0))
    c = None
    for k in range(200):  # 4 s: the dynamic window reaches the crawl's cap and stays there
        c = nav(_obs((0.0, 0.0, 0.0), 0.02 * k), Gait.CRAWL)
    assert c.gait == Gait.CRAWL and c.v == pytest.approx(cfg.planner.v_max_crawl) and abs(c.omega) < 1e-9
    # heading 0.3 rad left of the goal's bearing: the DWA turns right (ω < 0)
    nav = NavSteer(DwaPlanner(cfg.planner), 0.02, (50.0, 0.0))
    for k in range(50):
        c = nav(_obs((0.0, 0.0, 0.3), 0.02 * k), Gait.TROT)
    assert c.omega < 0


def test_collect_steer_and_seeds_options(tmp_path):
    from .conftest import run_amco

    proc = run_amco("collect", "--terrain", "concrete", "--gait", "trot", "--seconds", "1", "--steer", "zigzag",
                    "--out", str(tmp_path))
    assert proc.returncode == 2 and "--steer 'zigzag'" in proc.stderr and "Traceback" not in proc.stderr
    proc = run_amco("collect", "--terrain", "concrete", "--gait", "trot", "--seconds", "1", "--seeds", "3-1",
                    "--out", str(tmp_path))
    assert proc.returncode == 2 and "--seeds" in proc.stderr
    proc = run_amco("collect", "--terrain", "concrete", "--gait", "trot", "--seconds", "0.5", "--seeds", "0-1",
                    "--features-only", "--out", str(tmp_path / "logs"))
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in (tmp_path / "logs").iterdir()) == ["concrete_trot_s0.csv", "concrete_trot_s1.csv"]


def test_a_walk_that_falls_loses_its_log_only(tmp_path, monkeypatch):
    from typer.testing import CliRunner

    from amco_cli.app import collect as collect_mod
    from amco_cli.app.cli import app

    real = collect_mod.collect_proprio

    def flaky(sim, terrain, gait, *a, **k):
        if gait == Gait.AMBLE:
            raise collect_mod.WalkEnded(f"collection on {terrain} with amble (seed 0) ended: the robot fallen")
        return real(sim, terrain, gait, *a, **k)

    monkeypatch.setattr(collect_mod, "collect_proprio", flaky)
    res = CliRunner().invoke(app, ["collect", "--terrain", "concrete", "--gait", "amble,trot", "--seconds", "0.5",
                                   "--features-only", "--out", str(tmp_path)])
    assert res.exit_code != 0 and "no log: collection on concrete with amble" in res.output
    assert "1 of 2 walks ended early and wrote no log" in str(res.exception)  # main() prints it as one line
    assert [p.name for p in tmp_path.iterdir()] == ["concrete_trot_s0.csv"]


def test_the_fit_pools_every_log_it_is_given(tmp_path):
    """Two logs of one pair give that pair's ellipse the windows of both (n adds up), and the fit equals one fitted
    on the concatenated windows."""
    from amco_cli.perception.proprio import collect_windows, log_files

    from .conftest import SAMPLE_PROPRIO

    cfg = load_config()
    f = cfg.perception.features
    one = sorted(SAMPLE_PROPRIO.glob("*_s0.csv"))
    two = sorted(SAMPLE_PROPRIO.glob("*_s[01].csv"))
    w1 = collect_windows(one, f.signals, f.stats, f.window_s, f.hop_s)
    w2 = collect_windows(log_files(two), f.signals, f.stats, f.window_s, f.hop_s)
    m1 = EllipseModel.fit(w1, f.signals, f.stats, f.window_s, f.hop_s)
    m2 = EllipseModel.fit(w2, f.signals, f.stats, f.window_s, f.hop_s)
    for key, e in m1.ellipses.items():
        assert m2.ellipses[key].n == int(((w2.terrain == int(key[0])) & (w2.gait == key[1].value)).sum())
        assert m2.ellipses[key].n > e.n
    st = fit_stability(w2, _refit_sim)
    assert isinstance(st, Stability) and [r.name for r in st.folds] == ["without seed 0", "without seed 1"]


def _refit_sim(w: Windows):
    cfg = load_config()
    f = cfg.perception.features
    m = EllipseModel.fit(w, f.signals, f.stats, f.window_s, f.hop_s)
    sc = CostScales.derive(m, cfg.perception)
    return m, sc.gamma, sc.delta
