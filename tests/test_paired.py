"""The paired-by-seed comparisons of the claims page against values computed by hand (amco_cli/evaluation/paired.py)."""

from __future__ import annotations

import math

import pytest

from amco_cli.evaluation.paired import mcnemar_exact_p, paired_ratio, paired_success, seeds_needed


def test_newcombe_interval_where_one_margin_is_empty_uses_no_correlation() -> None:
    # a reaches the goal on 10 of 10 seeds, b on 8 (both on 8): phi = 0 (a never fails).
    # Wilson 10/10 = (0.72245, 1), 8/10 = (0.49016, 0.94332); L = 0.2 - sqrt(0.27755^2 + 0.14332^2),
    # U = 0.2 + sqrt(0 + 0.30984^2).
    a = {s: True for s in range(10)}
    b = {s: s < 8 for s in range(10)}
    r = paired_success(a, b)
    assert (r.both, r.only_a, r.only_b, r.neither) == (8, 2, 0, 0)
    assert r.difference == pytest.approx(0.2)
    assert r.low == pytest.approx(-0.11237, abs=2e-5)
    assert r.high == pytest.approx(0.50984, abs=2e-5)
    assert r.p == pytest.approx(0.5)  # 2 * (1/2)^2
    # d = [1, 1, 0 x 8]: mean 0.2, sd sqrt(1.6 / 9) = 0.421637; ((1.95996 + 0.84162) * 0.421637 / 0.2)^2 = 34.88
    assert r.seeds_needed == 35


def test_newcombe_interval_with_correlated_seeds() -> None:
    # both 5, only a 3, only b 1, neither 1: phi = (5*1 - 3*1) / sqrt(8*2*6*4) = 0.102062;
    # Wilson 8/10 = (0.49016, 0.94332), 6/10 = (0.31267, 0.83183).
    a = {0: 1, 1: 1, 2: 1, 3: 1, 4: 1, 5: 1, 6: 1, 7: 1, 8: 0, 9: 0}
    b = {0: 1, 1: 1, 2: 1, 3: 1, 4: 1, 5: 0, 6: 0, 7: 0, 8: 1, 9: 0}
    r = paired_success({k: bool(v) for k, v in a.items()}, {k: bool(v) for k, v in b.items()})
    assert (r.both, r.only_a, r.only_b, r.neither) == (5, 3, 1, 1)
    assert r.low == pytest.approx(0.2 - 0.367538, abs=2e-5)
    assert r.high == pytest.approx(0.2 + 0.307724, abs=2e-5)
    assert r.p == pytest.approx(0.625)  # 2 * (1 + 4) / 16


def test_mcnemar_exact_p_by_hand() -> None:
    assert mcnemar_exact_p(0, 0) == 1.0
    assert mcnemar_exact_p(5, 0) == pytest.approx(2 / 32)
    assert mcnemar_exact_p(1, 6) == pytest.approx(2 * (1 + 7) / 128)
    assert mcnemar_exact_p(3, 3) == 1.0


def test_paired_success_only_uses_the_seeds_both_ran() -> None:
    r = paired_success({0: True, 1: True, 2: False}, {1: False, 2: False, 3: True})
    assert r.n == 2 and (r.only_a, r.neither) == (1, 1)


def test_paired_ratio_is_the_geometric_mean_with_a_t_interval() -> None:
    # log ratios ln 2 and ln 4: mean 1.039721 (ratio sqrt 8), sd 0.490129, t(0.975, 1) = 12.7062,
    # half 12.7062 * 0.490129 / sqrt 2 = 4.40367; t = 3 on 1 df: p = 1 - 2 atan(3) / pi = 0.204833.
    r = paired_ratio({0: 2.0, 1: 4.0, 2: None}, {0: 1.0, 1: 1.0, 2: 5.0})
    assert r.n == 2
    assert r.ratio == pytest.approx(math.sqrt(8))
    assert r.low == pytest.approx(math.exp(1.039721 - 4.40367), rel=1e-4)
    assert r.high == pytest.approx(math.exp(1.039721 + 4.40367), rel=1e-4)
    assert r.p == pytest.approx(0.204833, abs=1e-5)
    assert r.change_percent == pytest.approx(100 * (math.sqrt(8) - 1))


def test_paired_ratio_skips_missing_and_non_positive_values() -> None:
    r = paired_ratio({0: 1.0, 1: float("nan"), 2: 0.0}, {0: 2.0, 1: 1.0, 2: 1.0})
    assert r.n == 1 and r.ratio == pytest.approx(0.5) and math.isnan(r.low)


def test_seeds_needed_for_no_difference_is_none() -> None:
    assert seeds_needed([0.0, 0.0, 0.0]) is None
    assert seeds_needed([1.0, -1.0]) is None
    assert seeds_needed([0.1, 0.1, 0.1]) == 2


def _record(method: str, seed: int, success: bool, imu: float) -> dict:
    return {"method": method, "scenario": "s", "seed": seed, "success": success, "error": None,
            "imu_energy_per_metre": imu, "imu_energy_density": 10 * imu, "vibration_cost": 1.0}


def test_claims_numbers_pairs_amco_with_each_method_by_seed() -> None:
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
    from claims_numbers import scenario_tables

    records = [_record("amco", s, True, 100.0) for s in range(4)]
    records += [_record("ganav", s, s < 2, 200.0) for s in range(4)]
    text = scenario_tables("s", records, "amco")
    ganav = next(line for line in text.splitlines() if line.startswith("| GA-Nav") and "pp" in line)
    # success 4/4 against 2/4: +50 pp, McNemar p = 2 * (1/2)^2 = 0.5; IMU per metre half on both shared successes
    assert "+50 pp" in ganav and "p 0.5" in ganav
    assert ganav.count("-50.0 %") == 3  # per metre and both density readings: AMCO half of GA-Nav on every seed
    assert "2/4 [0.15, 0.85]" in text  # Wilson 95 % of 2/4
