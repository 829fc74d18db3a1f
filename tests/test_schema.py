"""Every numeric config key has a declared range, checked at load with one line naming the key (issue 33)."""

from __future__ import annotations

import os

import pytest

from amco_cli.core.config import declared_ranges, load_config, schema
from amco_cli.core.errors import DataError, UsageError

RANGES = declared_ranges()


def _outside(rng, is_int: bool) -> list[float]:
    """A value just below the lowest and just above the highest allowed."""
    out = []
    for bound, sign, open_ in ((rng.lo, -1, rng.open_lo), (rng.hi, 1, rng.open_hi)):
        if bound is None:
            continue
        if open_:
            out.append(bound)
        else:
            step = 1 if is_int else max(abs(bound) * 0.01, 1e-3)
            out.append(bound + sign * step)
    return out


def test_the_schema_covers_the_keys_the_hostile_sweep_broke():
    keys = {k for k, _, _ in RANGES}
    for key in ("run.seed", "run.threads", "planner.dt", "planner.grid_size_m", "planner.v_samples",
                "perception.camera.fx", "perception.camera.width", "backend.pybullet.step_hz",
                "backend.pybullet.camera_hz", "backend.pybullet.lidar_beams"):
        assert key in keys, key
    assert len(schema()) == len(RANGES) > 60


@pytest.mark.parametrize(("key", "tp", "rng"), RANGES, ids=[k for k, _, _ in RANGES])
def test_a_value_outside_its_declared_range_is_one_line_naming_the_key(key, tp, rng):
    is_list = getattr(tp, "__origin__", None) is list
    is_int = tp is int
    for value in _outside(rng, is_int):
        text = str(int(value)) if is_int else repr(float(value))
        with pytest.raises(UsageError) as err:
            load_config(overrides=[f"{key}={f'[{text}]' if is_list else text}"])
        msg = str(err.value)
        named = f"'{key}[0]'" if is_list else f"'{key}'"
        assert "\n" not in msg and named in msg and rng.text() in msg, msg


def test_defaults_lie_inside_every_range():
    load_config()  # (it would raise, naming the key)


def test_resource_shaped_keys_are_bounded_together(tmp_path):
    with pytest.raises(UsageError, match=r"planner\.grid_size_m"):
        load_config(overrides=["planner.grid_size_m=100", "planner.grid_cell_m=0.05"])  # 2000 × 2000 cells


def test_a_duplicate_yaml_key_is_an_error_naming_the_line(tmp_path):
    f = tmp_path / "dup.yaml"
    f.write_text("run:\n  seed: 1\n  seed: 2\n")
    with pytest.raises(UsageError, match=r"dup.yaml: line 3: .*'seed' given twice"):  # a config: usage (exit 2)
        load_config(f)
    merged = tmp_path / "merge.yaml"  # a << merge may still be overridden, as YAML allows
    merged.write_text("base: &b {seed: 1, name: x}\nrun:\n  <<: *b\n  seed: 2\n")
    from amco_cli.core.files import read_yaml

    assert read_yaml(merged)["run"] == {"seed": 2, "name": "x"}


@pytest.mark.parametrize("special", ["/dev/zero", "fifo"])
def test_a_config_that_is_not_a_regular_file_is_refused_before_reading(tmp_path, special):
    path = special
    if special == "fifo":
        path = str(tmp_path / "c.yaml")
        os.mkfifo(path)  # reading it would block forever
    with pytest.raises(UsageError, match="not a regular file"):
        load_config(path)
    from amco_cli.core.files import read_yaml

    with pytest.raises(DataError, match="not a regular file"):  # every YAML AMCO reads (scenarios, models)
        read_yaml(path)
