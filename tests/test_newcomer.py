"""What a newcomer reads: install hints with the extra's name, no partial run directories (issue 17)."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from amco_cli.app.cli import main
from amco_cli.core.backend import BackendPlugin
from amco_cli.core.plugins import register_plugin, unregister_plugin

from .plugins.toy_backend import ToyBackend, ToyConfig


def _run_main(monkeypatch, capsys, *args: str) -> tuple[int, str, str]:
    monkeypatch.setattr(sys, "argv", ["amco", *args])
    with pytest.raises(SystemExit) as exit_:
        main()
    out, err = capsys.readouterr()
    return int(exit_.value.code or 0), out, err


@pytest.fixture()
def needy():
    """A backend whose dependency is missing, with a recorder for .needy files."""
    p = BackendPlugin(name="needy", create=ToyBackend, config_class=ToyConfig,
                      defaults={"step_hz": 50.0, "speed_gain": 1.0}, requires=("amco_no_such_module",),
                      extra="amco[needy]", recorders={".needy": lambda path, cfg: None})  # type: ignore[dict-item]
    register_plugin(p)
    yield p
    unregister_plugin("needy")


def test_install_hint_keeps_the_extra(monkeypatch, capsys, needy, tmp_path):
    code, _, err = _run_main(monkeypatch, capsys, "navigate", "--backend", "needy", "--goal", "1,0",
                             "--out", str(tmp_path / "r"))
    assert code == 2 and err.count("\n") == 1, err
    assert "pip install 'amco[needy]'" in err  # the rendered text, not the source
    assert not (tmp_path / "r").exists()


def test_record_without_its_extra_is_one_line(monkeypatch, capsys, needy, tmp_path):
    code, _, err = _run_main(monkeypatch, capsys, "navigate", "--scenario", "flat", "--record",
                             str(tmp_path / "x.needy"), "--out", str(tmp_path / "r"))
    assert code == 2 and "Traceback" not in err and err.count("\n") == 1, err
    assert "needs amco_no_such_module (not installed): pip install 'amco[needy]'" in err
    assert not (tmp_path / "r").exists()


def test_backends_lists_what_is_missing(monkeypatch, capsys, needy):
    monkeypatch.setenv("COLUMNS", "200")
    code, out, _ = _run_main(monkeypatch, capsys, "backends")
    assert code == 0
    row = next(line for line in out.splitlines() if "needy" in line)
    assert "needs pip install 'amco[needy]'" in row
    assert "available" in next(line for line in out.splitlines() if "pybullet" in line)


@pytest.fixture()
def broken_rosbags(monkeypatch, tmp_path):
    """rosbags present but failing to import, as a mismatched install does (issue 30: a 40-line traceback)."""
    import importlib

    fake = tmp_path / "site" / "rosbags"
    fake.mkdir(parents=True)
    (fake / "__init__.py").write_text("raise ImportError('libzstd.so.1: cannot open shared object file')\n")
    for name in [m for m in sys.modules if m == "rosbags" or m.startswith("rosbags.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.syspath_prepend(str(tmp_path / "site"))
    importlib.invalidate_caches()


def test_a_broken_extra_is_one_line_with_the_install_hint(monkeypatch, capsys, broken_rosbags, tmp_path):
    code, _, err = _run_main(monkeypatch, capsys, "navigate", "--scenario", "flat", "--record",
                             str(tmp_path / "x.mcap"), "--out", str(tmp_path / "r"))
    assert code == 2 and "Traceback" not in err and err.count("\n") == 1, err
    assert "rosbags (fails to import (ImportError: libzstd.so.1" in err and "pip install 'amco[replay]'" in err, err
    assert not (tmp_path / "r").exists()
    code, _, err = _run_main(monkeypatch, capsys, "navigate", "--backend", "replay", "--set",
                             f"backend.replay.path={tmp_path / 'x.mcap'}", "--out", str(tmp_path / "r"))
    assert code == 2 and err.count("\n") == 1 and "pip install 'amco[replay]'" in err, err


def test_eval_with_a_missing_executor_creates_nothing(monkeypatch, capsys, tmp_path):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "ray" else real(name, *a))
    code, _, err = _run_main(monkeypatch, capsys, "eval", "scenarios", "--executor", "ray", "--methods", "inbuilt",
                             "--scenarios", "flat", "--trials", "1", "--out", str(tmp_path / "e"))
    assert code == 2 and "pip install 'amco[ray]'" in err, err
    assert not (tmp_path / "e").exists()


def test_disk_full_is_one_line_and_leaves_nothing_half_written(monkeypatch, capsys, tmp_path):
    import errno

    import numpy as np

    from amco_cli.app import jobs

    from .conftest import SAMPLE_SCENES

    calls = []

    def full(path, array):
        calls.append(path)
        if len(calls) > 2:  # the disk fills up at the third map
            raise OSError(errno.ENOSPC, "No space left on device", str(path))
        np.save(str(path), array)

    monkeypatch.setattr(jobs, "write_npy", full)
    out = tmp_path / "maps"
    code, _, err = _run_main(monkeypatch, capsys, "costmaps", "--images", str(SAMPLE_SCENES / "rgb"), "--labels",
                             str(SAMPLE_SCENES / "labels"), "--no-panels", "--out", str(out))
    lines = [line for line in err.splitlines() if line.strip()]
    assert code == 1 and lines[-1].startswith("amco: error:") and "No space left on device" in lines[-1], err
    assert sum("amco: error" in line for line in lines) == 1
    assert not out.exists() and not list(tmp_path.glob(".*partial"))


@pytest.mark.parametrize("limit", ["-1", "nan", "0"])
def test_time_limit_must_be_positive(monkeypatch, capsys, tmp_path, limit):
    code, _, err = _run_main(monkeypatch, capsys, "navigate", "--scenario", "flat", "--time-limit", limit,
                             "--out", str(tmp_path / "r"))
    assert code == 2 and "--time-limit" in err and not (tmp_path / "r").exists()


def test_nan_goal_is_refused(monkeypatch, capsys, tmp_path):
    code, _, err = _run_main(monkeypatch, capsys, "navigate", "--scenario", "flat", "--goal", "nan,0",
                             "--out", str(tmp_path / "r"))
    assert code == 2 and "--goal 'nan,0': expected finite X,Y" in err


def test_episode_records_must_say_how_it_went(tmp_path):
    import json

    from amco_cli.core.errors import DataError
    from amco_cli.evaluation.episode_log import read_episodes

    good = {"method": "amco", "scenario": "flat", "seed": 0, "success": True, "duration_s": 10.0}
    for bad, field in (({"success": "yes"}, "success"), ({"success": None}, "success"),
                       ({"duration_s": "10"}, "duration_s")):
        f = tmp_path / "episodes.jsonl"
        f.write_text(json.dumps(good) + "\n" + json.dumps({**good, "seed": 1, **bad}) + "\n")
        with pytest.raises(DataError, match=f"episodes.jsonl:2: '{field}'"):
            read_episodes(f)
    only_key = {"method": "amco", "scenario": "flat", "seed": 2}
    f.write_text(json.dumps(good) + "\n" + json.dumps(only_key) + "\n")
    with pytest.raises(DataError, match="'success' must be true or false"):
        read_episodes(f)


def test_proprio_log_with_a_byte_order_mark(tmp_path):
    from amco_cli.perception.features import read_log

    from .conftest import SAMPLE_SCENES

    text = (SAMPLE_SCENES / "proprio.csv").read_text()
    f = tmp_path / "excel.csv"
    f.write_text("\ufeff" + text, encoding="utf-8")
    log = read_log(f, ["joint_position.fl.hx", "battery_current"], labelled=False)
    assert len(log.t) > 10


def test_missing_input_paths_are_usage_errors(monkeypatch, capsys, tmp_path):
    from .conftest import SAMPLE_SCENES

    base = ["costmaps", "--images", str(SAMPLE_SCENES / "rgb"), "--labels", str(SAMPLE_SCENES / "labels")]
    for extra in (["--proprio", str(tmp_path / "nope.csv")], ["--labels", str(tmp_path / "nope")]):
        args = base + extra if extra[0] == "--proprio" else ["costmaps", "--images", str(SAMPLE_SCENES / "rgb"), *extra]
        code, _, err = _run_main(monkeypatch, capsys, *args, "--out", str(tmp_path / "o"))
        assert code == 2 and "nope" in err, err


def test_shipped_sample_paths_resolve_from_any_folder(monkeypatch, tmp_path):
    from amco_cli.core.resources import project_root, shipped_input

    monkeypatch.chdir(tmp_path)
    assert shipped_input("datasets/sample_scenes/rgb") == project_root() / "datasets" / "sample_scenes" / "rgb"
    assert shipped_input("datasets/no_such_folder") == Path("datasets/no_such_folder")  # the error names it
    assert shipped_input("elsewhere/rgb") == Path("elsewhere/rgb")
    (tmp_path / "datasets" / "sample_scenes" / "rgb").mkdir(parents=True)  # the user's own folder wins
    assert shipped_input("datasets/sample_scenes/rgb") == Path("datasets/sample_scenes/rgb")


def test_a_table_into_a_pipe_is_not_wrapped(capsys):
    from rich.table import Table

    from amco_cli.app.cli import _print_table

    table = Table(title="wide")
    for c in range(8):
        table.add_column(f"column {c} with a long name")
    table.add_row(*[f"value {c} also long" for c in range(8)])
    _print_table(table)
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 6 and "column 7 with a long name" in lines[2], lines  # title, 3 rules, header, row
