"""Hostile input, third sweep (issue 45): what a fit writes its own loader reads, one line for every hostile value
(never a traceback), and nothing silently accepted. Each case failed on the code before it was fixed."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
import yaml

from amco_cli.core.config import load_config
from amco_cli.core.errors import DataError, UsageError

from .conftest import DEFAULT_ELLIPSES, SAMPLE_PROPRIO
from .test_hostile_readers import cli_error, one_line

SIGNALS = load_config().perception.features.signals


def _logs(tmp_path: Path, how: str) -> Path:
    """The sample proprio logs with every feature signal rewritten by ``how``."""
    out = tmp_path / how
    out.mkdir()
    for f in sorted(SAMPLE_PROPRIO.glob("*.csv")):
        rows = list(csv.reader(f.open()))
        idx = [rows[0].index(s) for s in SIGNALS]
        for r in rows[1:]:
            for i in idx:
                v = float(r[i])
                r[i] = {"constant": "1.5", "tiny": repr(v * 1e-300), "denormal": repr(v * 1e-320),
                        "huge": repr(v * 1e300),
                        "group": "1.5" if f.name.startswith("sand_trot") else r[i]}[how]
        with (out / f.name).open("w", newline="") as fh:
            csv.writer(fh).writerows(rows)
    return out


# ---- fit-ellipses writes only what its loader reads ------------------------------------------------------------
@pytest.mark.parametrize(("how", "needle"), [
    ("constant", "no feature varies over the windows"),
    ("tiny", "no feature varies over the windows (constant, or differences below float64's resolution"),
    ("denormal", "no feature varies over the windows"),
    ("group", "windows of (granular, trot) do not spread over the 2-D PCA plane"),
    ("huge", "feature joint_position.fl.hx:std"),
])
def test_fit_ellipses_refuses_a_model_its_loader_would_refuse(tmp_path, how, needle):
    """Issue 45: constant features (all, or within one pair), 1e-300 or denormal differences wrote model.yaml that
    `costmaps --ellipses` then refused; 1e300 values were a scikit-learn traceback. Now one line naming the feature,
    and nothing written."""
    out = tmp_path / "m.yaml"
    msg = cli_error("fit-ellipses", "--data", str(_logs(tmp_path, how)), "--out", str(out))
    assert needle in msg and "joint_position.fl.hx:" in msg, msg
    assert not out.exists() and not out.with_suffix(".png").exists() and not list(tmp_path.glob(".*partial"))


@pytest.mark.parametrize("override", ["perception.features.signals=[battery_current,battery_current]",
                                      "perception.features.stats=[mean,mean]"])
def test_a_feature_named_twice_is_refused(override):
    """Issue 45: fitted twice, silently."""
    with pytest.raises(UsageError) as e:
        load_config(None, [override])
    key = override.split("=")[0]
    one_line(e, f"config key '{key}'", "is given twice")


# ---- the ellipse model's loader names the key ------------------------------------------------------------------
def _model(tmp_path: Path, change) -> Path:
    data = yaml.safe_load(DEFAULT_ELLIPSES.read_text())
    change(data)
    path = tmp_path / "m.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.mark.parametrize(("change", "needle"), [
    (lambda d: d["stats"].__setitem__(0, "median"), "stats: unknown statistic 'median'"),
    (lambda d: d["signals"].__setitem__(0, "no_such.signal"), "no_such"),
    (lambda d: d["stats"].append(d["stats"][0]), "stats: 'mean' is given twice"),
    (lambda d: d["ellipses"][0].pop("s_mean"), "missing field 'ellipses[0].s_mean'"),
    (lambda d: d["ellipses"][0].__setitem__("n", float("inf")), "malformed ellipse model"),
    (lambda d: d["ellipses"].append(dict(d["ellipses"][0])), "a second entry for"),
])
def test_a_malformed_ellipse_model_names_the_key(tmp_path, change, needle):
    """Issue 45: a model with an unknown statistic was `KeyError: 'median'` in costmaps; a duplicate entry for one
    pair was kept silently (the later one); an infinite count was an OverflowError."""
    from amco_cli.perception.proprio import EllipseModel

    with pytest.raises(DataError) as e:
        EllipseModel.load(_model(tmp_path, change))
    one_line(e, "m.yaml: ", needle)


# ---- YAML: nesting depth and integer literals are bounded where YAML is read -----------------------------------
DEEP = "[" * 5000 + "]" * 5000
HUGE_INT = "9" * 5000


@pytest.mark.parametrize(("value", "needle"), [(DEEP, "nested deeper than 64 levels"),
                                               ("{a: " * 3000 + "1" + "}" * 3000, "nested deeper than 64 levels"),
                                               (HUGE_INT, "an integer of 5,000 characters (at most 100)")],
                         ids=["deep-list", "deep-mapping", "huge-int"])
def test_deep_yaml_and_huge_integers_are_one_line_in_a_config_a_scenario_and_a_set_value(tmp_path, value, needle):
    """Issue 45: a RecursionError traceback, and "Exceeds the limit (4300 digits)"."""
    from amco_pybullet.scenario import load_scenario

    cfg = tmp_path / "c.yaml"
    cfg.write_text(f"run:\n  seed: {value}\n")
    with pytest.raises(UsageError) as e:
        load_config(cfg)
    one_line(e, "c.yaml: line 2: ", needle)
    scen = tmp_path / "s.yaml"
    scen.write_text(f"name: s\ngoal: {value}\n")
    with pytest.raises(DataError) as e:
        load_scenario(str(scen))
    one_line(e, "s.yaml: line 2: ", needle)
    with pytest.raises(UsageError) as e:
        load_config(None, [f"run.seed={value}"])
    one_line(e, "--set run.seed: line 1: ", needle)
    assert needle in cli_error("navigate", "--set", f"run.seed={value}", kind=UsageError)


# ---- --seed: one check everywhere -----------------------------------------------------------------------------
@pytest.mark.parametrize("args", [
    ["collect", "--terrain", "concrete", "--gait", "trot"],
    ["collect-images", "--scenario", "flat"],
    ["train-blur", "--images", "x", "--out", "o"],
    ["train-seg", "--data", "x", "--out", "o"],
    ["spot-emulator", "--username", "u"],
], ids=lambda a: a[0])
@pytest.mark.parametrize("seed", ["-1", str(2**32)])
def test_a_seed_out_of_range_is_navigates_one_line(tmp_path, monkeypatch, args, seed):
    """Issue 45: `ValueError: expected non-negative integer` from numpy, after the run directory was made."""
    monkeypatch.chdir(tmp_path)
    msg = cli_error(*args, "--seed", seed, kind=UsageError)
    assert msg == f"--seed: expected a value in [0, 4294967295] (the range of run.seed), got {seed}"
    assert list(tmp_path.iterdir()) == []


def test_collect_images_refuses_a_last_seed_past_the_range(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    msg = cli_error("collect-images", "--scenario", "flat,stairs", "--seed", str(2**32 - 1), kind=UsageError)
    assert msg.startswith("--seed + 1 (the last scenario's seed): expected a value in [0, 4294967295]")
    assert list(tmp_path.iterdir()) == []


# ---- images: names, sizes, pixel types ------------------------------------------------------------------------
def test_costmaps_on_a_file_name_that_is_not_utf8(tmp_path):
    """Issue 45: a UnicodeEncodeError (surrogates) writing summary.csv once every frame was mapped."""
    import os
    import shutil

    from .conftest import SAMPLE_SCENES

    rgb, labels = tmp_path / "rgb", tmp_path / "labels"
    rgb.mkdir()
    labels.mkdir()
    name = os.fsdecode(b"caf\xe9.png")
    frame = sorted((SAMPLE_SCENES / "rgb").glob("*.png"))[0]
    shutil.copy(frame, rgb / name)
    shutil.copy(SAMPLE_SCENES / "labels" / frame.name, labels / name)
    from typer.testing import CliRunner

    from amco_cli.app.cli import app

    out = tmp_path / "run"
    r = CliRunner().invoke(app, ["costmaps", "--images", str(rgb), "--labels", str(labels), "--out", str(out),
                                 "--no-panels"])
    assert r.exit_code == 0, (r.output, repr(r.exception))
    rows = list(csv.DictReader((out / "summary.csv").open(encoding="utf-8")))
    assert [(row["image"], row["status"]) for row in rows] == [("caf\\udce9.png", "ok")]


def test_a_sparse_image_file_is_refused_from_its_header_unread(tmp_path):
    """Issue 45: a sparse file behind a header claiming huge dimensions was read whole (4 GiB) before its header
    was checked; now the header is read from the file, and a file past 513 MiB is refused unread."""
    import tracemalloc

    from amco_cli.core.files import read_raw, read_rgb

    from .test_hostile_input import _png_header

    huge = tmp_path / "huge.png"
    huge.write_bytes(_png_header(100_000, 100_000))
    with huge.open("r+b") as fh:
        fh.truncate(256 * 1024 * 1024)  # sparse: no disk used
    small = tmp_path / "small.png"
    small.write_bytes(_png_header(10, 10))
    with small.open("r+b") as fh:
        fh.truncate(600 * 1024 * 1024)
    for read in (read_rgb, read_raw):
        tracemalloc.start()
        try:
            with pytest.raises(DataError) as e:
                read(huge)
            one_line(e, "huge.png: image of 10000000000 pixels is larger than AMCO decodes")
            with pytest.raises(DataError) as e:
                read(small)
            one_line(e, "small.png: larger than 513 MiB: not an image AMCO reads")
            assert tracemalloc.get_traced_memory()[1] < 16 * 1024 * 1024
        finally:
            tracemalloc.stop()


@pytest.mark.parametrize("dtype", ["uint16", "float32"])
def test_a_label_tiff_of_16_bit_or_float_pixels_is_refused(tmp_path, dtype):
    """Issue 45: read as labels (a float 2.7 became label 2)."""
    import cv2
    import numpy as np

    from amco_cli.perception.label_files import read_labels

    f = tmp_path / "l.tif"
    assert cv2.imwrite(str(f), np.full((8, 8), 2.7 if dtype == "float32" else 2, dtype=dtype))
    for fmt in ("auto", "amco", "rugd-index"):
        with pytest.raises(DataError) as e:
            read_labels(f, fmt)
        one_line(e, f"l.tif: label image of {dtype} pixels, expected 8-bit label ids")


# ---- reads refuse a file that is not a regular one, before opening it ------------------------------------------
def _in_time(call, unblock, seconds: float = 20.0):
    """``call()`` in a thread; if it still runs after ``seconds`` (blocked on a FIFO), ``unblock()`` and fail."""
    import threading

    box: dict = {}

    def run() -> None:
        try:
            box["value"] = call()
        except BaseException as exc:  # handed to the test
            box["exc"] = exc

    t = threading.Thread(target=run, daemon=True)
    t.start()
    t.join(seconds)
    if t.is_alive():
        unblock()
        t.join(10)
        pytest.fail(f"still running after {seconds} s (blocked)")
    return box


@pytest.mark.parametrize("kind", ["fifo", "dev-zero"])
def test_eval_resume_on_an_episodes_file_that_is_not_regular(tmp_path, monkeypatch, kind):
    """Issue 45: a FIFO hung the resume; /dev/zero said only "Invalid argument" and lost the episode's record."""
    import os

    from amco_cli.evaluation import executors
    from amco_cli.evaluation.evaluate import EvalPlan, run_eval

    from .test_eval import fake_run

    monkeypatch.setattr(executors.EpisodeRunner, "run", fake_run())
    plan = EvalPlan(["amco"], ["flat"], [0])
    out = tmp_path / "e"
    run_eval(plan, out=out, executor="inline", figures=False)
    episodes = out / "episodes.jsonl"
    episodes.unlink()
    if kind == "fifo":
        os.mkfifo(episodes)
    else:
        episodes.symlink_to("/dev/zero")

    def unblock() -> None:
        fd = os.open(episodes, os.O_RDONLY | os.O_NONBLOCK)
        os.close(fd)

    box = _in_time(lambda: run_eval(EvalPlan(["amco"], ["flat"], [0, 1]), resume=out, executor="inline",
                                    figures=False), unblock)
    assert isinstance(box.get("exc"), DataError), box
    one_line(box["exc"], "episodes.jsonl: not a regular file, expected the eval's episode records")


def test_replay_on_a_bag_path_that_is_a_fifo(tmp_path):
    """Issue 45: `navigate --backend replay` with backend.replay.path a FIFO hung."""
    import os

    from amco_replay.bag import BagLog

    fifo = tmp_path / "x.mcap"
    os.mkfifo(fifo)
    box = _in_time(lambda: BagLog(fifo, {}, ()).open(), lambda: os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK)))
    assert isinstance(box.get("exc"), DataError), box
    one_line(box["exc"], "x.mcap: not a regular file (expected a ROS bag)")


# ---- replay: a message's numbers must be finite ---------------------------------------------------------------
@pytest.mark.parametrize(("bad", "needle"), [
    ("odometry-x-nan", "/odometry"),
    ("odometry-x-inf", "/odometry"),
    ("quaternion-nan", "/odometry"),
    ("battery-inf", "/status/battery_states"),
    ("effort-nan", "/joint_states"),
], ids=lambda v: v if isinstance(v, str) and not v.startswith("/") else "")
def test_replay_refuses_a_message_that_is_not_finite_naming_the_field(tmp_path, bad, needle):
    """Issue 45: NaN or inf odometry was `ValueError: cannot convert float NaN to integer` / OverflowError; a NaN
    yaw made the planner command v = ω = 0 for the whole log (exit 0); NaN efforts and inf battery were recorded
    as if valid."""
    import math

    from amco_replay.spot import SPOT_JOINT_NAMES
    from rosbags.rosbag2 import StoragePlugin
    from rosbags.rosbag2 import Writer as Writer2

    from .test_replay import BASE_NS, Msgs, pattern, replay

    m = Msgs(False)
    path = tmp_path / "bag"
    odo = m.odometry(BASE_NS, 0, 0, 0, 0, 0)
    js = m.joint_states(BASE_NS, 0.0, list(SPOT_JOINT_NAMES))
    battery = m.battery(BASE_NS, 1.0, 2.0)
    if bad.startswith("odometry-x"):
        odo.pose.pose.position.x = math.nan if bad.endswith("nan") else math.inf
    elif bad == "quaternion-nan":
        odo.pose.pose.orientation.z = math.nan
    elif bad == "battery-inf":
        battery.battery_states[0].current = math.inf
    else:
        js.effort[3] = math.nan
    with Writer2(path, version=9, storage_plugin=StoragePlugin.MCAP) as w:
        for topic, msgtype, msg in (("/joint_states", "sensor_msgs/msg/JointState", js),
                                    ("/status/battery_states", "spot_msgs/msg/BatteryStateArray", battery),
                                    ("/odometry", "nav_msgs/msg/Odometry", odo),
                                    ("/camera/frontleft/image", "sensor_msgs/msg/Image",
                                     m.image(BASE_NS, pattern(0), "rgb8")[1])):
            conn = w.add_connection(topic, msgtype, typestore=m.store)
            w.write(conn, BASE_NS, m.serialize(msg, msgtype))
    with pytest.raises(DataError) as e:
        replay(path).reset(None, 0)
    field = {"odometry-x-nan": "odometry position is nan", "odometry-x-inf": "odometry position is inf",
             "quaternion-nan": "orientation (quaternion) is nan", "battery-inf": "battery current is inf",
             "effort-nan": "effort of joint"}[bad]
    one_line(e, str(path), needle, field, "(expected a finite number)")


# ---- options that lie ------------------------------------------------------------------------------------------
def _two_images(tmp_path: Path) -> list[Path]:
    import cv2
    import numpy as np

    from amco_cli.core.files import write_png

    paths = []
    for k in range(2):
        rng = np.random.default_rng(k)
        write_png(tmp_path / "src" / f"img{k}.png",
                  cv2.GaussianBlur((rng.random((60, 72, 3)) * 255).astype(np.uint8), (0, 0), 0.8))
        paths.append(tmp_path / "src" / f"img{k}.png")
    return paths


def test_train_blur_passes_samples_per_epoch_on(tmp_path):
    """Issue 45: --samples-per-epoch 4 was ignored (the checkpoint recorded 2048)."""
    import torch
    from typer.testing import CliRunner

    from amco_cli.app.cli import app

    _two_images(tmp_path)
    torch.set_num_threads(1)
    out = tmp_path / "run"
    r = CliRunner().invoke(app, ["train-blur", "--images", str(tmp_path / "src"), "--out", str(out), "--arch",
                                 "resnet18", "--width", "0.25", "--input-size", "32", "--epochs", "1",
                                 "--samples-per-epoch", "4"])
    assert r.exit_code == 0, (r.output, repr(r.exception))
    assert torch.load(out / "last.pt", weights_only=True)["meta"]["samples_per_epoch"] == 4


@pytest.mark.parametrize(("change", "kind", "needle"), [
    (lambda meta: meta.__setitem__("epoch", 10**12), UsageError, "has already trained 1000000000000 epochs of "
                                                                 "--epochs 2"),
    (lambda meta: meta.pop("epoch"), DataError, "cannot resume: no 'epoch' in its meta"),
    (lambda meta: meta.__setitem__("epoch", -3), DataError, "are not epoch counts"),
], ids=["epoch-1e12", "no-epoch", "negative"])
def test_train_blur_resume_from_a_checkpoint_that_lies_about_its_epoch(tmp_path, change, kind, needle):
    """Issue 45: a checkpoint claiming epoch 10¹² trained nothing and printed "wrote … best.pt" (none existed);
    one without `epoch` was a KeyError."""
    import torch

    from amco_cli.perception.blurnet import train_blur

    tiny = {"input_size": 32, "batch_size": 8, "samples_per_epoch": 8, "val_per_image": 4, "l_max": 9.0}
    images = _two_images(tmp_path)
    torch.set_num_threads(1)
    out = tmp_path / "run"
    train_blur(images, out, epochs=1, seed=1, **tiny)
    ckpt = torch.load(out / "last.pt", weights_only=True)
    change(ckpt["meta"])
    torch.save(ckpt, out / "last.pt")
    with pytest.raises(kind) as e:
        train_blur(images, out, epochs=2, resume=True, seed=1, **tiny)
    one_line(e, "last.pt: cannot resume", needle)


# ---- silent accepts --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("args", [
    ["eval", "scenarios", "--methods", "", "--quick"],
    ["eval", "scenarios", "--methods", ",", "--quick"],
    ["eval", "scenarios", "--scenarios", " , ", "--quick"],
    ["eval", "sweep", "--scenario", "flat", "--param", "time_limit_s", "--values", "5", "--methods", ""],
    ["collect", "--terrain", "", "--gait", "trot"],
    ["collect", "--terrain", "concrete", "--gait", ","],
], ids=["methods-empty", "methods-comma", "scenarios-blank", "sweep-methods-empty", "terrain-empty", "gait-comma"])
def test_an_option_given_with_no_name_is_refused(tmp_path, monkeypatch, args):
    """Issue 45: `eval --methods ''` or `','` ran the default set; `collect --terrain ''` collected nothing, exit 0."""
    monkeypatch.chdir(tmp_path)
    msg = cli_error(*args, kind=UsageError)
    assert "expected at least one name" in msg
    assert list(tmp_path.iterdir()) == []


def test_train_seg_refuses_one_folder_given_twice(tmp_path, monkeypatch):
    """Issue 45: `train-seg --data X --data X` trained on X's images twice, silently."""
    from .conftest import SAMPLE_SCENES

    monkeypatch.chdir(tmp_path)
    msg = cli_error("train-seg", "--data", str(SAMPLE_SCENES), "--data", str(SAMPLE_SCENES) + "/", "--out", "o",
                    kind=UsageError)
    assert msg.startswith(f"--data {SAMPLE_SCENES}: given twice") and list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(("doc", "needle"), [
    ({"name": ["a", "b"]}, "hostile.yaml: name: expected a non-empty string, got ['a', 'b']"),
    ({"name": ""}, "hostile.yaml: name: expected a non-empty string"),
    ({"description": {"a": 1}}, "hostile.yaml: description: expected a string"),
    ({"patches": [{"material": "mud", "rect": [1, 3, -2, 2], "name": [1]}]}, "patches[0]: name: expected a non-empty"),
], ids=["name-list", "name-empty", "description-mapping", "patch-name-list"])
def test_a_scenario_name_that_is_not_a_string(doc, needle):
    """Issue 45: a scenario whose name is a list was accepted, named by the list's repr."""
    from amco_pybullet.scenario import load_library, parse_scenario

    data = {"name": "hostile", "bounds": [-3, 20, -5, 5], "base": "concrete", "start": [0, 0, 0], "goal": [16, 0]}
    data.update(doc)
    with pytest.raises(DataError) as e:
        parse_scenario(data, "hostile.yaml", load_library())
    one_line(e, needle)


# ---- partial outputs after a signal: each command commits its outputs together --------------------------------
def _terminate() -> None:
    import signal

    from amco_cli.core.errors import Terminated

    raise Terminated(signal.SIGTERM)


def _amco(*args: str) -> int:
    from amco_cli.app.cli import command

    return command().main(list(args), prog_name="amco", standalone_mode=False)


def _left(root: Path) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*"))


@pytest.mark.parametrize("at", ["backend", "second-scenario", "config"])
def test_collect_images_stopped_leaves_nothing(tmp_path, monkeypatch, capsys, at):
    """Issue 45: a SIGTERM left --out holding only .amco.lock, or the first scenario's folder and no config.yaml."""
    from amco_cli.app import cli, collect

    class Sim:
        def close(self) -> None:
            pass

    def backend(name, cfg):
        if at == "backend":
            _terminate()
        return Sim()

    def walk(sim, name, seconds, out, *args):
        if at == "second-scenario" and name == "two_patch":
            _terminate()
        (Path(out) / "rgb").mkdir(parents=True)
        (Path(out) / "proprio.csv").write_text("t\n")
        return 0

    from amco_cli.core import files

    real = files.write_text

    def write_text(path, text):
        if at == "config" and Path(path).name == "config.yaml":
            _terminate()
        real(path, text)

    monkeypatch.setattr(cli, "_backend", backend)
    monkeypatch.setattr(collect, "collect_images", walk)
    monkeypatch.setattr(files, "write_text", write_text)
    monkeypatch.chdir(tmp_path)
    code = _amco("collect-images", "--scenario", "flat,two_patch", "--seconds", "1", "--out", "imgs")
    assert code == 143, capsys.readouterr()
    assert _left(tmp_path) == [] and not files._LOCKS


@pytest.mark.parametrize("how", ["raised", "signal"])
def test_fit_ellipses_stopped_between_its_moves_leaves_all_or_none(tmp_path, monkeypatch, how):
    """Issue 45: the figure and the stability table were moved in before the model; a signal between the moves
    left a figure without its model (or, with --force, a new figure beside the old model)."""
    import os
    import signal

    from amco_cli.app.console import _on_signal
    from amco_cli.app.jobs import fit_ellipses, stability_path
    from amco_cli.core.errors import Terminated

    cfg = load_config()
    out = tmp_path / "m.yaml"
    fit_ellipses([SAMPLE_PROPRIO], out, cfg)
    companions = [out, out.with_suffix(".png"), stability_path(out)]
    before = {p: p.read_bytes() for p in companions}
    real = os.replace
    moved: list[str] = []

    def replace(src, dst):
        real(src, dst)
        moved.append(Path(dst).name)
        if Path(dst) == out.with_suffix(".png"):  # the figure is in, the model not yet
            if how == "raised":
                _terminate()
            signal.raise_signal(signal.SIGTERM)

    previous = signal.signal(signal.SIGTERM, _on_signal)
    try:
        monkeypatch.setattr(os, "replace", replace)
        with pytest.raises(Terminated):
            fit_ellipses([SAMPLE_PROPRIO], out, cfg, force=True)
    finally:
        monkeypatch.undo()
        signal.signal(signal.SIGTERM, previous)
        signal.signal(signal.SIGHUP, signal.SIG_DFL)
    after = {p: p.read_bytes() for p in companions}
    assert after == before  # a fit of the same logs: the same bytes, all three there
    if how == "raised":  # undone: the earlier fit's files put back
        assert moved[-3:] == [".replaced.0", "m.png", "m.png"], moved  # set aside, moved in, put back
    else:  # held until the set was whole, then delivered
        assert moved[-1] == "m.yaml", moved
    assert not list(tmp_path.glob(".*partial"))


@pytest.mark.parametrize("at", ["best.pt", "commit"])
def test_train_seg_stopped_leaves_no_best_without_its_companions(tmp_path, monkeypatch, at):
    """Issue 45: a SIGTERM 3 s into train-seg left best.pt (or last.pt) without its companion."""
    import os

    import torch

    from amco_cli.core.errors import Terminated
    from amco_cli.perception import segnet

    from .conftest import SAMPLE_SCENES

    torch.set_num_threads(1)
    real_save, real_replace = segnet._save, os.replace

    def save(ckpt, path):
        if at == "best.pt" and Path(path).name == "best.pt":
            _terminate()
        real_save(ckpt, path)

    def replace(src, dst):
        real_replace(src, dst)
        if at == "commit" and Path(dst).name == "last.pt":
            _terminate()

    monkeypatch.setattr(segnet, "_save", save)
    monkeypatch.setattr(os, "replace", replace)
    out = tmp_path / "seg"
    with pytest.raises(Terminated):
        segnet.train_segmenter([SAMPLE_SCENES], out, 1, input_hw=(32, 32), batch_size=4)
    monkeypatch.undo()
    assert _left(tmp_path) in ([], ["seg"]), _left(tmp_path)


# ---- a signal at any moment: one line and 128 + the signal ------------------------------------------------------
def test_a_sigterm_inside_an_import_waits_for_the_import(tmp_path, monkeypatch):
    """Issue 45: SIGTERM while torch was imported raised Terminated inside torch's native start-up (pybind11):
    `terminate called after throwing … error_already_set`, SIGABRT. Now the stop waits until the import is done."""
    import importlib
    import signal
    import sys
    import time

    from amco_cli.app.console import _on_signal
    from amco_cli.core.errors import Terminated

    (tmp_path / "amco_slow_start.py").write_text(
        "import os, signal, time\nos.kill(os.getpid(), signal.SIGTERM)\nfor _ in range(20):\n    time.sleep(0.01)\n"
        "done = True\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    previous = signal.signal(signal.SIGTERM, _on_signal)
    try:
        with pytest.raises(Terminated):
            importlib.import_module("amco_slow_start")
            time.sleep(2)  # the deferred stop lands here, once the import is done
        assert sys.modules["amco_slow_start"].done
    finally:
        sys.modules.pop("amco_slow_start", None)
        signal.signal(signal.SIGTERM, previous)
        signal.signal(signal.SIGHUP, signal.SIG_DFL)


#: the CLI with a SIGTERM sent to itself at a chosen moment: 'torch' (as torch's import begins) or 'exit' (from an
#: atexit callback, once the command is over)
SIGNAL_DRIVER = r"""
import atexit, os, signal, sys, time
at = sys.argv[1]
def hook(event, args):
    if at == "torch" and event == "import" and args[0] == "torch._C":
        os.kill(os.getpid(), signal.SIGTERM)
def late():
    os.kill(os.getpid(), signal.SIGTERM)
    time.sleep(0.5)
if at == "exit":
    atexit.register(late)
sys.addaudithook(hook)
from amco_cli.app.cli import main
sys.argv = ["amco", *sys.argv[2:]]
main()
"""


@pytest.mark.parametrize("at", ["torch", "exit"])
def test_a_sigterm_at_start_up_or_at_exit_is_one_line_and_143(tmp_path, at):
    """Issue 45: SIGTERM while torch was imported aborted (rc 134, a 40-line C++ stack dump); one at interpreter
    exit printed `Exception ignored in atexit callback … Terminated: SIGTERM` and exited 0."""
    import os
    import signal
    import subprocess
    import sys

    from .conftest import ROOT

    args = ["navigate", "--scenario", "flat", "--time-limit", "3", "--out", str(tmp_path / "run")]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(ROOT / "backends")])}
    proc = subprocess.run([sys.executable, "-c", SIGNAL_DRIVER, at, *(args if at == "torch" else ["--help"])],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path, env=env)
    err = proc.stderr.strip()
    assert "Traceback" not in err and "terminate called" not in err and "Exception ignored" not in err, err
    if at == "torch":
        assert proc.returncode == 143 and err == "amco: interrupted (SIGTERM)", (proc.returncode, err)
        assert not (tmp_path / "run").exists()
    else:  # ended by the signal itself, as its default would (a shell says 143)
        assert proc.returncode in (143, -signal.SIGTERM) and err == "amco: interrupted (SIGTERM) while exiting", \
            (proc.returncode, err)


# ---- silent accepts, continued ---------------------------------------------------------------------------------
@pytest.mark.parametrize(("goal", "needle"), [
    ("500,0", "--goal (scenario.goal) 500,0: outside the bounds of scenario flat [-3, 30, -5, 5]"),
    ("5.5,3.8", "--goal (scenario.goal) 5.5,3.8: inside an obstacle of scenario scenario1 (the tree at 5.5,3.8"),
], ids=["outside", "in-a-tree"])
def test_a_goal_on_the_command_line_outside_the_scenario_or_in_an_obstacle(tmp_path, monkeypatch, goal, needle):
    """Issue 45: `navigate --goal 500,0` on flat was accepted (the scenario file's goal is checked); a goal inside
    a tree too."""
    monkeypatch.chdir(tmp_path)
    scenario = "flat" if goal == "500,0" else "scenario1"
    msg = cli_error("navigate", "--scenario", scenario, "--goal", goal, kind=UsageError)
    assert msg.startswith(needle), msg
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("key", ["start", "goal"])
def test_a_scenario_start_or_goal_inside_an_obstacle(key):
    """Issue 45: a start or goal inside an obstacle was accepted."""
    from amco_pybullet.scenario import load_library, parse_scenario

    data = {"name": "hostile", "bounds": [-3, 20, -5, 5], "base": "concrete", "start": [0, 0, 0], "goal": [16, 0],
            "obstacles": [{"kind": "boulder", "at": [0.2, 0.1] if key == "start" else [16, 0.3]}]}
    with pytest.raises(DataError) as e:
        parse_scenario(data, "hostile.yaml", load_library())
    one_line(e, f"hostile.yaml: {key}: ", "lies inside hostile.yaml: obstacles[0] (a boulder of radius 0.4 m")


@pytest.mark.parametrize("which", ["seg", "blur"])
def test_a_checkpoint_with_nan_weights_is_refused_at_load(tmp_path, which):
    """Issue 45: a segmenter with NaN weights loaded (every pixel one class); a blur network's said ξ = 0."""
    import torch

    from amco_cli.perception.blurnet import load_blur_model
    from amco_cli.perception.segnet import load_segmenter

    from .conftest import ROOT

    ckpt = torch.load(ROOT / "models" / which / "default.pt", map_location="cpu", weights_only=True)
    state = ckpt["state_dict" if which == "seg" else "model"]
    name = next(k for k, v in state.items() if v.is_floating_point() and v.numel() > 1)
    state[name].view(-1)[1] = float("nan")
    bad = tmp_path / "nan.pt"
    torch.save(ckpt, bad)
    with pytest.raises(DataError) as e:
        (load_segmenter if which == "seg" else load_blur_model)(bad)
    one_line(e, f"nan.pt: {'segmenter' if which == 'seg' else 'blur network'} weight '{name}' holds 1 NaN or "
                "infinite value(s)")


@pytest.mark.parametrize("stem", ["nan", "inf", "-inf"])
def test_images_named_nan_or_inf_are_refused(tmp_path, stem):
    """Issue 45: `nan.png` gave t = NaN, which matched no row of the proprio log, silently."""
    from amco_cli.app.jobs import image_times

    images = [tmp_path / "1.0.png", tmp_path / f"{stem}.png"]
    with pytest.raises(DataError) as e:
        image_times(tmp_path, images)
    one_line(e, f"{stem}.png: its name reads as t = ", "expected a finite number of seconds")


# ---- ranges the code can run -----------------------------------------------------------------------------------
@pytest.mark.parametrize(("override", "needle"), [
    ("perception.camera.fx=1.0e+300", "config key 'perception.camera.fx'"),
    ("perception.camera.fy=1.0e+300", "config key 'perception.camera.fy'"),
    ("perception.camera.width=4096", "perception.camera.width"),
    ("perception.camera.height=4096", "perception.camera.height"),
])
def test_camera_values_past_what_the_simulator_renders_are_refused(override, needle):
    """Issue 45: fx = fy = 1e300 (inside the declared (0, inf)) was cv2's "Can't parse ksize"; a 4096×4096 camera
    (the declared maximum) a 448 MiB allocation traceback."""
    with pytest.raises(UsageError) as e:
        load_config(None, [override])
    one_line(e, needle)


def test_train_blur_refuses_a_huge_input_size(tmp_path, monkeypatch):
    """Issue 45: a huge --input-size was OpenCV's "Insufficient memory" traceback."""
    monkeypatch.chdir(tmp_path)
    _two_images(tmp_path)
    msg = cli_error("train-blur", "--images", str(tmp_path / "src"), "--out", "o", "--input-size", "100000",
                    kind=UsageError)
    assert msg == "--input-size 100000: expected 16 to 1024 px"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["src"]


# ---- replay: rate and start_s at extreme values run promptly or are one line ------------------------------------
@pytest.mark.parametrize(("sets", "needle"), [
    (["backend.replay.rate=1.0e-9"], "'backend.replay.rate': expected 0 (as fast as possible) or a pace of at least "
                                     "0.01 (100× slower than real time), got 1e-09"),
    (["backend.replay.rate=1.0e-300"], "'backend.replay.rate': expected 0 (as fast as possible) or a pace of at "
                                       "least 0.01"),
    (["backend.replay.start_s=1.0e+300", "backend.replay.rate=1.0e+300"],
     "'backend.replay.start_s': expected a value in [0, 1000000000] s, got 1e+300"),
    (["backend.replay.end_s=1.0e+300"], "'backend.replay.end_s': expected a value in (0, 1000000000] s"),
    (["backend.replay.step_hz=1.0e+12"], "'backend.replay.step_hz': expected a value in [1, 10000] Hz"),
    (["backend.replay.step_hz=1.0e-300"], "'backend.replay.step_hz': expected a value in [1, 10000] Hz"),
    (["backend.replay.tolerance_s=1.0e+300"], "'backend.replay.tolerance_s': expected a value in (0, 86400] s"),
    (["backend.replay.image_tolerance_s=1.0e+300"], "'backend.replay.image_tolerance_s': expected a value in (0, "
                                                    "86400] s"),
], ids=["rate-1e-9", "rate-1e-300", "start-1e300", "end-1e300", "step-hz-1e12", "step-hz-1e-300", "tol-1e300",
        "image-tol-1e300"])
def test_replay_options_that_would_wait_for_ever_or_overflow_are_one_line(tmp_path, sets, needle):
    """Issue 45: a pace of 1e-9 slept for ever in the first step (1e-300: "timestamp out of range for platform
    time_t"); start_s, end_s or a tolerance of 1e300 were `OverflowError: cannot convert float infinity to integer`;
    step_hz 1e12 made a control period of 0 ns, so log time never advanced and the episode never ended."""
    from .test_replay import replay, write_bag

    path = write_bag(tmp_path, "mcap-file", duration=0.2)
    with pytest.raises(UsageError) as e:
        replay(path, *sets).reset(None, 0)
    one_line(e, "config key ", needle)


@pytest.mark.parametrize("flavour", ["ros1", "sqlite3", "mcap-file"])
def test_replay_at_the_bounds_of_rate_and_start_s_ends_in_seconds(tmp_path, flavour):
    """Issue 45's other corners, at the declared bounds: a start past the log's end (with any pace) is one line at
    reset, before anything is read (with a day's tolerance it began a run of stale samples at t = 5 s of a 0.2 s
    log); the slowest pace with a start near the end ends at once."""
    import time

    from amco_cli.core.datatypes import Command
    from amco_cli.core.errors import EndOfLog

    from .test_replay import replay, write_bag

    path = write_bag(tmp_path, flavour, duration=0.2)
    t0 = time.monotonic()
    for sets, start in ((["backend.replay.start_s=1.0e+9", "backend.replay.rate=1.0e+300"], "1e+09"),
                        (["backend.replay.start_s=5", "backend.replay.rate=0.01", "backend.replay.tolerance_s=86400"],
                         "5")):
        with pytest.raises(DataError) as e:
            replay(path, *sets).reset(None, 0)
        one_line(e, str(path), f"start_s {start} is past the end of the log (its last message at 0.200 s)")
    backend = replay(path, "backend.replay.start_s=0.19", "backend.replay.rate=0.01")
    backend.reset(None, 0)
    with pytest.raises(EndOfLog):
        for _ in range(3):
            backend.step(Command.stop())
    backend.close()
    assert time.monotonic() - t0 < 10


# ---- fit-ellipses streams its logs ------------------------------------------------------------------------------
def _big_log(path: Path, rows: int, cell=lambda i, k, v: v) -> Path:
    """A labelled proprio log of ``rows`` samples (~100 bytes each), two terrains; ``cell`` may rewrite a value."""
    import numpy as np

    rng = np.random.default_rng(0)
    vals = rng.normal(size=(rows, len(SIGNALS)))
    with path.open("w") as fh:
        fh.write(",".join(["t", *SIGNALS, "terrain", "gait"]) + "\n")
        for i in range(rows):
            cells = [cell(i, k, f"{v:.6g}") for k, v in enumerate(vals[i])]
            fh.write(f"{i * 0.02:.4f}," + ",".join(cells) + (",sand,trot\n" if i < rows // 2 else ",concrete,trot\n"))
    return path


def test_fit_ellipses_reads_a_large_log_in_bounded_memory(tmp_path):
    """Issue 45: a 245 MB log was a MemoryError: it was read whole into lists of strings (~10-15× its size), and
    every window's samples were copied at once to take their std. Now the rows are streamed into arrays and the
    windows taken a batch at a time: reading and cutting a 4 MB log peaks at about twice its size (a fixed chunk
    of rows, then the numbers), and the features are those of the whole-file read."""
    import tracemalloc

    from amco_cli.perception.proprio import collect_windows

    path = _big_log(tmp_path / "big.csv", 40_000)
    size = path.stat().st_size
    tracemalloc.start()
    try:
        w = collect_windows([path], SIGNALS, ["mean", "std"], 4.0, 0.5)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert size > 3_500_000 and peak < 3 * size, (size, peak)
    assert len(w.features) > 1000 and len(set(w.terrain.tolist())) == 2


@pytest.mark.parametrize(("cell", "needle"), [
    (lambda i, k, v: "x" if (i, k) == (30_000, 2) else v, f"row 30002, column {SIGNALS[2]}: 'x' is not a number"),
    (lambda i, k, v: "nan" if (i, k) in ((25_000, 0), (9_000, 3)) else v,
     f"row 25002, column {SIGNALS[0]}: nan (expected a finite number)"),
], ids=["not-a-number", "not-finite"])
def test_a_bad_cell_past_the_first_chunk_is_named_by_its_row(tmp_path, cell, needle):
    """The streamed read reports what the whole-file read did: the row of the first bad cell, column by column."""
    from amco_cli.perception.features import read_log

    with pytest.raises(DataError) as e:
        read_log(_big_log(tmp_path / "big.csv", 32_000, cell), SIGNALS, labelled=True)
    one_line(e, "big.csv: ", needle)


#: pip's console-script launcher for `amco` (the file is named amco), with a stop sent to itself as the named module
#: starts to import — before main() has installed its handlers
EARLY_LAUNCHER = r"""
import os, signal, sys
sig, at = getattr(signal, os.environ["AMCO_TEST_SIGNAL"]), os.environ["AMCO_TEST_AT"]
def hook(event, args):
    if event == "import" and args[0] == at:
        os.kill(os.getpid(), sig)
sys.addaudithook(hook)
import re
from amco_cli.app.cli import main
if __name__ == '__main__':
    sys.argv[0] = re.sub(r'(-script\.pyw|\.exe)?$', '', sys.argv[0])
    sys.exit(main())
"""


@pytest.mark.parametrize(("sig", "at", "rc", "line"), [
    ("SIGTERM", "numpy", 143, "amco: interrupted (SIGTERM)"),
    ("SIGTERM", "typer", 143, "amco: interrupted (SIGTERM)"),
    ("SIGHUP", "rich", 129, "amco: interrupted (SIGHUP)"),
    ("SIGINT", "numpy", 130, "amco: interrupted"),
])
def test_a_stop_while_the_console_script_loads_is_one_line(tmp_path, sig, at, rc, line):
    """Issue 45: a SIGTERM in the ~0.3 s before main() installed its handlers (numpy, typer, rich and the config
    schema being imported) ended the process by the default action without a word (status -15); a Ctrl-C then was
    a KeyboardInterrupt traceback. Now the package's first statement installs a one-line handler, in the console
    script only; a library import keeps the caller's handlers."""
    import os
    import subprocess
    import sys

    from .conftest import ROOT

    launcher = tmp_path / "amco"
    launcher.write_text(EARLY_LAUNCHER)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(ROOT / "backends")]),
           "AMCO_TEST_SIGNAL": sig, "AMCO_TEST_AT": at}
    proc = subprocess.run([sys.executable, str(launcher), "--help"], capture_output=True, text=True, timeout=60,
                          cwd=tmp_path, env=env)
    assert (proc.returncode, proc.stderr.strip(), proc.stdout) == (rc, line, ""), (proc.returncode, proc.stderr)


def test_importing_the_library_leaves_the_callers_signal_handlers():
    """The early handlers are the console script's: a program importing amco_cli keeps its own (and its defaults)."""
    import os
    import subprocess
    import sys

    from .conftest import ROOT

    code = ("import signal\nimport amco_cli.app.cli\nprint(signal.getsignal(signal.SIGTERM) is signal.SIG_DFL, "
            "signal.getsignal(signal.SIGINT) is signal.default_int_handler)")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(ROOT / "backends")])}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, env=env)
    assert out.stdout.split() == ["True", "True"], out


# ---- the second fuzz pass (tests/test_fuzz_readers.py): what it found, as cases --------------------------------
def test_a_bag_whose_embedded_definition_does_not_parse_is_a_bounded_line(tmp_path):
    """Issue 45 fuzz: rosbags' parse error quotes the whole embedded definition (every nested type of
    nav_msgs/Odometry): a message of ~3,200 characters. Now a library's message is quoted to 100 characters."""
    from .test_replay import replay, write_bag

    path = write_bag(tmp_path, "mcap-file", duration=0.2)
    path.write_bytes(path.read_bytes().replace(b"string child_frame_id", b"%tring child_frame_id"))
    with pytest.raises(DataError) as e:
        replay(path).reset(None, 0)
    msg = one_line(e, "topic '/odometry': its embedded definition of nav_msgs/msg/Odometry cannot be parsed (")
    assert len(msg) < 400 and msg.endswith("…)"), len(msg)


@pytest.mark.parametrize(("which", "key", "value", "needle"), [
    ("seg", "version", "tensors", "segmenter checkpoint version tensor("),
    ("blur", "version", "tensors", "blur checkpoint version tensor("),
    ("seg", "classes", 5, "checkpoint classes 5 do not match the AMCO labels"),
    ("seg", "format", "tensors", "not an AMCO segmenter checkpoint"),
])
def test_a_checkpoint_entry_of_another_type_is_one_line(tmp_path, which, key, value, needle):
    """Issue 45 fuzz: a tensor `version` was `RuntimeError: Boolean value of Tensor with more than one value is
    ambiguous` (segmenter and blur network); `classes: 5` was list(5)'s TypeError."""
    import torch

    from amco_cli.perception.blurnet import load_blur_model
    from amco_cli.perception.segnet import load_segmenter

    from .conftest import ROOT

    ckpt = torch.load(ROOT / "models" / which / "default.pt", map_location="cpu", weights_only=True)
    ckpt[key] = torch.zeros(3) if value == "tensors" else value
    bad = tmp_path / "m.pt"
    torch.save(ckpt, bad)
    with pytest.raises(DataError) as e:
        (load_segmenter if which == "seg" else load_blur_model)(bad)
    one_line(e, "m.pt: ", needle)
