"""Fuzzed files for AMCO's readers (issue 45's second fuzz pass): image bytes (PNG, JPEG, TIFF), ROS bags (the
replay backend's reader), checkpoints (segmenter and blur network, ``torch.load(weights_only=True)`` on damaged
files, random bytes and pickles) and ellipse models (YAML mappings). Whatever a file holds, the answer is the
reader's value or one of the project's one-line errors (an AmcoError): never a traceback, a hang (each example
runs under an alarm), or a file written beside the input."""

from __future__ import annotations

import contextlib
import os
import pickle
import signal
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from amco_cli.core.errors import AmcoError

from .conftest import DEFAULT_ELLIPSES, ROOT

#: examples per test (AMCO_FUZZ_EXAMPLES=300 for a longer, randomized hunt; the default run is derandomized)
EXAMPLES = int(os.environ.get("AMCO_FUZZ_EXAMPLES", "40"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, derandomize="AMCO_FUZZ_EXAMPLES" not in os.environ,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
#: seconds an example may take before it counts as a hang
HANG_S = 10

#: damage to a file's bytes: where (a fraction of its length) and what byte goes there, then where it is cut
FLIPS = st.lists(st.tuples(st.floats(0, 1), st.integers(0, 255)), max_size=6)
CUT = st.one_of(st.none(), st.floats(0, 1))


class Hang(Exception):
    pass


@contextlib.contextmanager
def in_time(seconds: int = HANG_S):
    """Fail an example that runs past ``seconds`` (a read that waits without end)."""
    def on_alarm(signum, frame):
        raise Hang(f"still running after {seconds} s")

    previous = signal.signal(signal.SIGALRM, on_alarm)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def damaged(data: bytes, flips: list[tuple[float, int]], cut: float | None) -> bytes:
    out = bytearray(data)
    for where, byte in flips:
        if out:
            out[min(int(where * len(out)), len(out) - 1)] = byte
    if cut is not None:
        out = out[: int(cut * len(out))]
    return bytes(out)


def one_line_error(exc: AmcoError) -> None:
    msg = str(exc)
    assert "\n" not in msg and 0 < len(msg) < 600, msg


def only(folder: Path, *names: str) -> None:
    """No partial output: the folder holds the input and nothing else."""
    assert sorted(p.name for p in folder.iterdir()) == sorted(names)


# ---- images ------------------------------------------------------------------------------------------------
def _images() -> dict[str, bytes]:
    import cv2

    rng = np.random.default_rng(0)
    rgb = (rng.random((12, 16, 3)) * 255).astype(np.uint8)
    out = {}
    for name, ext, img in (("rgb.png", ".png", rgb), ("gray.png", ".png", rgb[..., 0]),
                           ("deep.png", ".png", rgb.astype(np.uint16) * 257), ("rgb.jpg", ".jpg", rgb),
                           ("rgb.tif", ".tif", rgb), ("labels.tif", ".tif", rgb[..., 0] % 4),
                           ("float.tif", ".tif", rgb[..., 0].astype(np.float32))):
        ok, buf = cv2.imencode(ext, img)
        assert ok
        out[name] = buf.tobytes()
    return out


IMAGES = _images()


@FUZZ
@given(st.sampled_from(sorted(IMAGES)), FLIPS, CUT, st.sampled_from(["rgb", "raw", "labels"]))
@example("rgb.png", [], 0.5, "rgb")
@example("rgb.tif", [(0.3, 0xFF), (0.31, 0xFF)], None, "raw")
@example("rgb.jpg", [(0.0, 0)], None, "labels")
def test_image_files(tmp_path_factory, name, flips, cut, reader):
    from amco_cli.core.files import read_raw, read_rgb
    from amco_cli.perception.label_files import read_labels

    folder = tmp_path_factory.mktemp("img")
    path = folder / name
    path.write_bytes(damaged(IMAGES[name], flips, cut))
    read = {"rgb": read_rgb, "raw": read_raw, "labels": read_labels}[reader]
    try:
        with in_time():
            img = read(path)
    except AmcoError as exc:
        one_line_error(exc)
    else:
        assert isinstance(img, np.ndarray) and img.size > 0
        if reader == "rgb":
            assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
        if reader == "labels":
            assert img.dtype == np.uint8 and img.ndim == 2
    only(folder, name)


@FUZZ
@given(st.sampled_from(["rgb.png", "gray.png", "rgb.jpg", "deep.png"]), FLIPS, CUT,
       st.sampled_from(["png", "jpeg", "", "tiff"]))
def test_compressed_images_in_a_bag_message(name, flips, cut, fmt):
    """The replay backend's decoder of a CompressedImage: an image, or a ValueError (reported by the backend as one
    line naming the bag, topic and time)."""
    from types import SimpleNamespace

    from amco_replay.decode import decode_image

    msg = SimpleNamespace(format=fmt, data=np.frombuffer(damaged(IMAGES[name], flips, cut), dtype=np.uint8))
    try:
        with in_time():
            rgb = decode_image(msg, "sensor_msgs/msg/CompressedImage")
    except ValueError as exc:
        assert "\n" not in str(exc), exc
    else:
        assert rgb.dtype == np.uint8 and rgb.ndim == 3 and rgb.shape[2] == 3


# ---- bags ---------------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def bags(tmp_path_factory) -> dict[str, bytes]:
    from .test_replay import write_bag

    out = {}
    for flavour, name in (("mcap-file", "walk.mcap"), ("ros1", "walk.bag")):
        path = write_bag(tmp_path_factory.mktemp(flavour), flavour, duration=0.2)
        out[name] = path.read_bytes()
    return out


@FUZZ
@given(st.sampled_from(["walk.mcap", "walk.bag"]), FLIPS, CUT)
@example("walk.mcap", [], 0.9)
@example("walk.bag", [], 0.6)
@example("walk.mcap", [(0.5, 0xFF), (0.51, 0xFF), (0.52, 0xFF), (0.53, 0x7F)], None)
def test_bag_files(tmp_path_factory, bags, name, flips, cut):
    from amco_cli.core.datatypes import Command
    from amco_cli.core.errors import EndOfLog

    from .test_replay import replay

    folder = tmp_path_factory.mktemp("bag")
    path = folder / name
    path.write_bytes(damaged(bags[name], flips, cut))
    backend = replay(path)
    try:
        with in_time():
            obs = backend.reset(None, 0)
            assert np.isfinite(obs.pose).all() and np.isfinite(obs.battery_current)
            for _ in range(50):
                obs = backend.step(Command.stop())
    except EndOfLog:
        pass
    except AmcoError as exc:
        one_line_error(exc)
    finally:
        backend.close()
    only(folder, name)


# ---- checkpoints --------------------------------------------------------------------------------------------
CHECKPOINTS = {"seg": ROOT / "models" / "seg" / "default.pt", "blur": ROOT / "models" / "blur" / "default.pt"}
#: hostile values put in place of a checkpoint's entry
ODD = st.one_of(st.none(), st.booleans(), st.integers(-2**70, 2**70), st.floats(allow_nan=True),
                st.text(max_size=8), st.lists(st.integers(-3, 3), max_size=3),
                st.dictionaries(st.text(max_size=4), st.integers(), max_size=2),
                st.sampled_from(["tensor", "tensors", "nested"]))


def _odd_value(value):
    import torch

    if value == "tensor":
        return torch.tensor(1)
    if value == "tensors":
        return torch.zeros(3)
    if value == "nested":
        return {"a": [torch.ones(2), {"b": None}]}
    return value


def _load(which: str, path: Path):
    from amco_cli.perception.blurnet import load_blur_model
    from amco_cli.perception.segnet import load_segmenter

    return (load_segmenter if which == "seg" else load_blur_model)(path)


@pytest.fixture(scope="module")
def checkpoints() -> dict[str, dict]:
    import torch

    return {k: torch.load(p, map_location="cpu", weights_only=True) for k, p in CHECKPOINTS.items()}


def _entries(ckpt: dict) -> list[tuple[str, ...]]:
    """Every key path of a checkpoint's metadata (top level, and one level into its small dicts)."""
    out = []
    for k, v in ckpt.items():
        out.append((k,))
        if isinstance(v, dict) and k not in ("state_dict", "model"):
            out += [(k, kk) for kk in v]
    return out


#: (which checkpoint, the key path of one of its entries)
ENTRIES = [(which, where) for which in ("seg", "blur")
           for where in _entries(__import__("torch").load(CHECKPOINTS[which], map_location="cpu", weights_only=True))]


@FUZZ
@given(st.sampled_from(ENTRIES), ODD)
@example(("seg", ("version",)), "tensors")  # a RuntimeError traceback: `if tensor != 1`
@example(("blur", ("version",)), "tensors")
@example(("seg", ("classes",)), 5)  # list(5): a TypeError traceback
@example(("seg", ("classes",)), "tensors")
@example(("seg", ("arch",)), [1, 2])
@example(("blur", ("meta", "arch")), "nested")
def test_checkpoint_entries(tmp_path_factory, checkpoints, entry, odd):
    """A real checkpoint with one entry (or one of its metadata's) replaced by a hostile value."""
    import copy

    import torch

    which, where = entry
    ckpt = copy.copy(checkpoints[which])
    target = ckpt
    for k in where[:-1]:
        target[k] = dict(target[k])
        target = target[k]
    target[where[-1]] = _odd_value(odd)
    folder = tmp_path_factory.mktemp("ckpt")
    path = folder / "m.pt"
    torch.save(ckpt, path)
    try:
        with in_time():
            _load(which, path)
    except AmcoError as exc:
        one_line_error(exc)
    only(folder, "m.pt")


@FUZZ
@given(st.sampled_from(["seg", "blur"]), st.one_of(
    st.binary(max_size=256),
    st.builds(lambda v: pickle.dumps(v, protocol=2), st.recursive(
        st.one_of(st.none(), st.integers(), st.floats(), st.text(max_size=6), st.binary(max_size=6)),
        lambda inner: st.one_of(st.lists(inner, max_size=3), st.dictionaries(st.text(max_size=5), inner, max_size=3)),
        max_leaves=8)),
    st.sampled_from([pickle.dumps(Path("x")), b"cos\nsystem\n(S'true'\ntR.", b"\x80\x02c__builtin__\neval\n."])))
def test_checkpoint_bytes_and_pickles(tmp_path_factory, which, blob):
    """Random bytes, plain pickles of random values, and pickles that would run code (weights_only refuses them)."""
    folder = tmp_path_factory.mktemp("ckpt")
    path = folder / "m.pt"
    path.write_bytes(blob)
    try:
        with in_time():
            _load(which, path)
    except AmcoError as exc:
        one_line_error(exc)
    only(folder, "m.pt")


@settings(max_examples=15, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(st.sampled_from(["seg", "blur"]), FLIPS, CUT)
def test_damaged_checkpoint_files(tmp_path_factory, which, flips, cut):
    folder = tmp_path_factory.mktemp("ckpt")
    path = folder / "m.pt"
    path.write_bytes(damaged(CHECKPOINTS[which].read_bytes(), flips, cut))
    try:
        with in_time():
            _load(which, path)
    except AmcoError as exc:
        one_line_error(exc)
    only(folder, "m.pt")


# ---- ellipse models -------------------------------------------------------------------------------------------
MODEL = yaml.safe_load(DEFAULT_ELLIPSES.read_text())
SCALARS = st.one_of(st.none(), st.booleans(), st.integers(-10**30, 10**30), st.floats(allow_nan=True),
                    st.text(max_size=8), st.sampled_from(["sand", "trot", "concrete", "1e400", "mean"]))
VALUES = st.recursive(SCALARS, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                      st.dictionaries(st.sampled_from(["terrain", "gait", "min",
                                                                                       "max", "x"]), inner,
                                                                      max_size=3)), max_leaves=10)


def _paths(doc, prefix=()):
    """Every key path of a YAML document (mappings and lists), to pick one to replace."""
    out = [prefix] if prefix else []
    if isinstance(doc, dict):
        for k, v in doc.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc[:3]):
            out += _paths(v, (*prefix, i))
    return out


PATHS = _paths(MODEL)


@FUZZ
@given(st.lists(st.tuples(st.sampled_from(PATHS), st.one_of(VALUES, st.just("<delete>"))), min_size=1, max_size=3))
@example([(("ellipses", 0, "terrain"), ["sand"])])
@example([(("hip_reference", "per_gait", "trot"), [1, 2])])
@example([(("reference",), ["stable", "trot"])])
def test_ellipse_models(tmp_path_factory, changes):
    import copy

    from amco_cli.perception.proprio import EllipseModel

    doc = copy.deepcopy(MODEL)
    for where, value in changes:
        target = doc
        try:
            for k in where[:-1]:
                target = target[k]
            if value == "<delete>":
                del target[where[-1]]
            else:
                target[where[-1]] = value
        except (KeyError, IndexError, TypeError):  # an earlier change removed the path
            continue
    folder = tmp_path_factory.mktemp("model")
    path = folder / "m.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    try:
        with in_time():
            EllipseModel.load(path)
    except AmcoError as exc:
        one_line_error(exc)
    only(folder, "m.yaml")
