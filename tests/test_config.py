"""Configuration: paper values, overrides, and one-line errors for wrong keys and types."""

from __future__ import annotations

import pytest

from amco_cli.core.config import default_config_path, load_config, parse_override
from amco_cli.core.errors import UsageError


def test_default_holds_the_paper_values():
    c = load_config()
    p, pl = c.perception, c.planner
    assert p.grid_n == 40 and p.gamma == 1.0 and p.history.alpha == 4.5
    assert p.reliability.rho == [0.299, 0.587, 0.114]
    assert p.reliability.lambdas == [0.0008, 0.001, 0.0025, 0.003]
    assert p.proprio_map.delta == 31.875 and p.proprio_map.U == 127.0
    assert pl.v_max == 0.6 and pl.omega_max == 0.2
    assert (pl.beta_goal, pl.beta_obs, pl.beta_sur) == (2.4, 3.2, 0.05)


def test_default_yaml_names_the_equation_of_each_paper_parameter():
    lines = default_config_path().read_text().splitlines()
    for key, eq in [
        ("grid_n:", "eq. 1"),
        ("gamma:", "eq. 1"),
        ("alpha:", "α"),
        ("U:", "U"),
        ("delta:", "δ"),
        ("rho:", "ρ"),
        ("lambdas:", "λ"),
        ("v_max:", "v_max"),
        ("beta_sur:", "β3"),
    ]:
        line = next(ln for ln in lines if ln.strip().startswith(key))
        assert "#" in line and eq in line, line


def test_set_overrides_parse_yaml_values():
    c = load_config(overrides=["perception.grid_n=20", "perception.reliability.rho=[0.3,0.6,0.1]", "run.name=x"])
    assert c.perception.grid_n == 20
    assert c.perception.reliability.rho == [0.3, 0.6, 0.1]
    assert c.run.name == "x"
    assert parse_override("a.b=true") == (["a", "b"], True)


def test_unknown_key_names_it_and_suggests(tmp_path):
    with pytest.raises(UsageError, match=r"unknown config key 'perception.gama' \(did you mean 'perception.gamma'\?\)"):
        load_config(overrides=["perception.gama=2"])
    f = tmp_path / "c.yaml"
    f.write_text("planner:\n  vmax: 1.0\n")
    with pytest.raises(UsageError, match=r"c.yaml: unknown config key 'planner.vmax'"):
        load_config(f)


def test_wrong_type_names_key_and_expected_type():
    with pytest.raises(UsageError, match=r"config key 'perception.grid_n': expected int, got 'abc'"):
        load_config(overrides=["perception.grid_n=abc"])
    with pytest.raises(UsageError, match=r"'perception.rescale_units': expected bool"):
        load_config(overrides=["perception.rescale_units=3"])
    with pytest.raises(UsageError, match=r"'perception.grid_n': expected a value in \[1, 512\] px, got 0"):
        load_config(overrides=["perception.grid_n=0"])


def test_config_file_merges_and_bad_files_fail_clearly(tmp_path):
    f = tmp_path / "mine.yaml"
    f.write_text("perception:\n  history:\n    alpha: 2.0\n")
    c = load_config(f)
    assert c.perception.history.alpha == 2.0 and c.perception.grid_n == 40
    bad = tmp_path / "bad.yaml"
    bad.write_text("perception: [\n")
    with pytest.raises(UsageError, match=r"bad\.yaml: line \d+: not valid YAML"):
        load_config(bad)
    with pytest.raises(UsageError, match="config file not found"):
        load_config(tmp_path / "missing.yaml")
    with pytest.raises(UsageError, match="is a section, not a value"):
        load_config(overrides=["perception=3"])


def test_resolved_config_round_trips(tmp_path):
    c = load_config(overrides=["perception.grid_n=16"])
    f = tmp_path / "resolved.yaml"
    f.write_text(c.to_yaml())
    assert load_config(f) == c


def test_bad_signal_name_is_a_config_error():
    with pytest.raises(UsageError, match=r"signals\[0\]': unknown signal 'joint_position.xx.hx'"):
        load_config(overrides=["perception.features.signals=[joint_position.xx.hx, battery_current]"])


@pytest.mark.parametrize("name", ["amco", "amco-no-reliability", "amco-no-history"])
def test_method_presets_load(name):
    from amco_cli.core.resources import project_root

    c = load_config(project_root() / "configs" / "methods" / f"{name}.yaml")
    assert c.method.name == name
