"""The mechanism checks (evaluation/mechanisms.py) read the numbers the README's predictions name."""

from __future__ import annotations

from amco_cli.evaluation.mechanisms import dusk, gait, lookalike, mechanism_sections


def g(s, sink=0.0, slip=0.0, epm=10.0, share=("trot",)):
    return {"s": s, "sinkage_m": sink, "slip_mps": slip, "imu_energy_per_metre": epm, "m": s * 0.5,
            "gait_share": {k: (1.0 / len(share) if k in share else 0.0) for k in ("trot", "crawl", "amble")}}


def rec(method, scenario, seed, ground, success=True, ntl=1.1, y=0.0, **extra):
    xs = [float(x) for x in range(0, 22)]
    return {"method": method, "scenario": scenario, "seed": seed, "success": success, "error": None,
            "failure": None if success else "sunk", "normalized_trajectory_length": ntl, "ground": ground,
            "track": {"x": xs, "y": [y if 12 <= x <= 15 else 0.0 for x in xs], "gait": ["trot"] * len(xs)}, **extra}


def test_lookalike_checks_come_out_of_the_per_patch_numbers():
    recs = []
    for seed in range(4):
        # AMCO: sinks 6 cm on the first patch, 2-3 cm on the second, and steps 1 m aside there
        recs.append(rec("amco", "mech_lookalike", seed, {"wet-1": g(5, 0.06 + 0.001 * seed, 0.3, 40.0),
                                                          "wet-2": g(3, 0.02 + 0.003 * seed, 0.1, 20.0)}, y=1.0))
        recs.append(rec("amco-no-history", "mech_lookalike", seed, {"wet-1": g(5, 0.06, 0.3, 40.0 + seed),
                                                                     "wet-2": g(5, 0.06 + 0.001 * seed, 0.3, 40.0)}))
    text = "\n".join(lookalike(recs))
    assert "AMCO's sinkage on wet-2 below its sinkage on wet-1: 2.45 cm vs 6.15 cm — **as predicted (p = " in text
    assert "AMCO's sinkage on wet-2 below AMCO w/o history's there" in text
    assert "deviates more at wet-2 than at wet-1 (mean |y|): 1.00 m vs 0.00 m — **as predicted" in text
    assert "| AMCO | 5.00 ± 0.00 (n=4) / 3.00 ± 0.00 (n=4) |" in text


def test_dusk_and_gait_checks():
    recs = []
    for seed in range(5):
        recs.append(rec("amco", "mech_dusk", seed, {"deep-mud": g(2)}, success=True, xi_mean=0.3))
        recs.append(rec("amco-no-reliability", "mech_dusk", seed, {"deep-mud": g(9)}, success=seed < 1))
        recs.append(rec("amco", "mech_dusk_control", seed, {}, ntl=1.1 + 0.01 * seed))
        recs.append(rec("amco-no-reliability", "mech_dusk_control", seed, {}, ntl=1.1 + 0.01 * (4 - seed)))
    text = "\n".join(dusk(recs))
    assert "mech_dusk: AMCO 5/5 (NTL 1.10), AMCO w/o reliability 1/5" in text
    assert "fails less often or walks shorter — **as predicted (p = 0.048)**" in text  # Fisher 5/5 vs 1/5
    assert "mech_dusk_control: AMCO 5/5" in text and "equal within their intervals" in text
    assert "— **as predicted**" in text  # the control: equal
    recs = [rec(m, "mech_gait", s, {"sand": g(20, share=(gait_,))}, imu_energy_per_metre=e + s, vibration_cost=5.0)
            for m, gait_, e in (("amco", "amble", 10.0), ("ganav", "trot", 20.0), ("pronav", "trot", 30.0))
            for s in range(3)]
    text = "\n".join(gait(recs))
    assert "AMCO's IMU energy per metre below the fixed-trot methods' (GA-Nav, Inbuilt pooled): 11.0 vs 21.0" in text
    assert "ProNav's IMU energy per metre below" in text and "tie expected (it trotted 100 %" in text
    assert mechanism_sections([rec("amco", "scenario1", 0, {})]) == []
