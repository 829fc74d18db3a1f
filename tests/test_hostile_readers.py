"""Hostile input to the readers and options (issue 33): one short line naming the file, field or option, and
what was expected; never a traceback, a silent accept or half-written output."""

from __future__ import annotations

import errno
import shutil
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from amco_cli.app.cli import app
from amco_cli.core.errors import AmcoError, DataError, UsageError

from .conftest import SAMPLE_PROPRIO, SAMPLE_SCENES, write_log

SIGNAL = "joint_position.fl.hx"


def one_line(exc: BaseException | pytest.ExceptionInfo, *needles: str) -> str:
    """The error is short, one line, and says each of ``needles``."""
    msg = str(exc.value if isinstance(exc, pytest.ExceptionInfo) else exc)
    assert "\n" not in msg and len(msg) < 300, msg
    for needle in needles:
        assert needle in msg, msg
    return msg


def cli_error(*args: str, kind: type[AmcoError] = DataError) -> str:
    """Run ``amco ARGS`` in-process; it must end in ``kind`` (printed by main() as one line, never a traceback)."""
    r = CliRunner().invoke(app, list(args))
    assert isinstance(r.exception, kind), (r.exit_code, r.output, repr(r.exception))
    return one_line(r.exception)


def _log(path: Path, n: int = 5, **extra: list) -> Path:
    cols: dict[str, list] = {"t": [0.1 * i for i in range(n)], SIGNAL: [0.2] * n, "gait": ["trot"] * n}
    cols.update(extra)
    return write_log(path, cols)


# ---- 1. timestamps.csv -------------------------------------------------------------------------------------------
def test_timestamps_that_are_not_utf8_name_the_file_and_line(tmp_path):
    from amco_cli.app.jobs import image_times

    (tmp_path / "timestamps.csv").write_bytes(b"image,t\n1.png,1.0\n2.png,2.0 caf\xe9\n")
    with pytest.raises(DataError) as e:
        image_times(tmp_path, [tmp_path / "1.png", tmp_path / "2.png"])
    one_line(e, "timestamps.csv: line 3: not UTF-8 text")


@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "NaN", "1e999"])
def test_timestamps_that_are_not_finite_are_refused(tmp_path, value):
    from amco_cli.app.jobs import image_times

    (tmp_path / "timestamps.csv").write_text(f"image,t\n1.png,1.0\n2.png,{value}\n")
    with pytest.raises(DataError) as e:
        image_times(tmp_path, [tmp_path / "1.png", tmp_path / "2.png"])
    one_line(e, "timestamps.csv: row 3: t=", "expected a finite number")


def test_timestamps_with_a_huge_field_a_duplicate_or_a_bom(tmp_path):
    from amco_cli.app.jobs import image_times

    images = [tmp_path / "1.png", tmp_path / "2.png"]
    table = tmp_path / "timestamps.csv"
    table.write_text("image,t\n1.png,1.0\n2.png," + "9" * 200_000 + "\n")
    with pytest.raises(DataError) as e:
        image_times(tmp_path, images)
    one_line(e, "timestamps.csv: line 3: not a CSV row (field larger than field limit")
    table.write_text("image,t\n1.png," + "x" * 100_000 + "\n")  # under the csv limit: the line still stays short
    with pytest.raises(DataError) as e:
        image_times(tmp_path, images)
    one_line(e, "row 2: t='xxx", "is not a number")
    table.write_text("image,t\n1.png,1.0\n2.png,2.0\n1.png,3.0\n")
    with pytest.raises(DataError) as e:
        image_times(tmp_path, images)
    one_line(e, "row 4: image '1.png' is listed twice")
    table.write_text("image,t,t\n1.png,1.0,5\n2.png,2.0,6\n")
    with pytest.raises(DataError) as e:
        image_times(tmp_path, images)
    one_line(e, "column 't' appears twice in the header (columns 2 and 3)")
    table.write_bytes("\ufeffimage,t\n1.png,1.0\n2.png,2.0\n".encode())  # a spreadsheet's BOM is fine
    assert image_times(tmp_path, images) == {"1": 1.0, "2": 2.0}


# ---- 2. proprio CSV ----------------------------------------------------------------------------------------------
def test_proprio_field_over_the_csv_limit(tmp_path):
    from amco_cli.app.jobs import log_gaits
    from amco_cli.perception.features import read_log

    log = _log(tmp_path / "big.csv")
    lines = log.read_text().splitlines()
    lines[3] = lines[3].replace("0.2", "0." + "2" * 200_000, 1)
    log.write_text("\n".join(lines) + "\n")
    with pytest.raises(DataError) as e:
        read_log(log, [SIGNAL], labelled=False)
    one_line(e, "big.csv: line 4: not a CSV row (field larger than field limit")
    with pytest.raises(DataError) as e:
        log_gaits(log, 5)
    one_line(e, "big.csv: line 4")


def test_proprio_duplicate_column_is_refused(tmp_path):
    from amco_cli.app.jobs import log_gaits
    from amco_cli.perception.features import read_log

    log = tmp_path / "dup.csv"
    log.write_text(f"t,{SIGNAL},gait,{SIGNAL},gait\n" + "".join(f"{i},0.1,trot,9.9,crawl\n" for i in range(5)))
    with pytest.raises(DataError) as e:
        read_log(log, [SIGNAL], labelled=False)
    one_line(e, f"dup.csv: column '{SIGNAL}' appears twice in the header (columns 2 and 4)")
    with pytest.raises(DataError) as e:
        log_gaits(log, 5)
    one_line(e, "dup.csv: column", "appears twice")


def test_proprio_hostile_cells_stay_short(tmp_path):
    from amco_cli.app.jobs import log_gaits
    from amco_cli.perception.features import read_log

    long = "z" * 100_000  # under the csv module's limit
    log = _log(tmp_path / "cells.csv", **{SIGNAL: [0.2, long, 0.2, 0.2, 0.2]})
    with pytest.raises(DataError) as e:
        read_log(log, [SIGNAL], labelled=False)
    one_line(e, f"row 3, column {SIGNAL}: 'zzz", "is not a number")
    log = _log(tmp_path / "gait.csv", gait=["trot", "trot", long, "trot", "trot"])
    with pytest.raises(DataError) as e:
        log_gaits(log, 5)
    one_line(e, "gait.csv: row 4, column gait: unknown gait 'zzz")
    log = _log(tmp_path / "lab.csv", terrain=["sand", long, "sand", "sand", "sand"])
    with pytest.raises(DataError) as e:
        read_log(log, [SIGNAL], labelled=True)
    one_line(e, "lab.csv: row 3: unknown terrain 'zzz", "expected one of")
    (tmp_path / "latin1.csv").write_bytes(b"t,x\n0,caf\xe9\n")
    with pytest.raises(DataError) as e:
        read_log(tmp_path / "latin1.csv", ["x"], labelled=False)
    one_line(e, "latin1.csv: line 2: not UTF-8 text (byte 9)")


def test_fit_ellipses_cli_refuses_a_duplicate_column(tmp_path):
    data = tmp_path / "logs"
    data.mkdir()
    src = SAMPLE_PROPRIO / "concrete_trot_s0.csv"
    lines = src.read_text().splitlines()
    lines = [f"{line},{line.split(',')[1]}" for line in lines]  # the 2nd column once more, at the end
    (data / "dup.csv").write_text("\n".join(lines) + "\n")
    out = tmp_path / "e.yaml"
    assert "appears twice in the header" in cli_error("fit-ellipses", "--data", str(data), "--out", str(out))
    assert not out.exists() and not out.with_suffix(".png").exists()


def test_costmaps_cli_refuses_a_duplicate_column_in_proprio(tmp_path):
    rgb = SAMPLE_SCENES / "rgb"
    lines = (SAMPLE_SCENES / "proprio.csv").read_text().splitlines()
    bad = tmp_path / "proprio.csv"
    bad.write_text("\n".join(f"{line},{line.split(',')[0]}" for line in lines) + "\n")  # "t" twice
    out = tmp_path / "run"
    msg = cli_error("costmaps", "--images", str(rgb), "--labels", str(SAMPLE_SCENES / "labels"), "--proprio", str(bad),
                    "--out", str(out), "--no-panels")
    assert "proprio.csv: column 't' appears twice" in msg
    assert not out.exists()


# ---- 3. images of one stem ---------------------------------------------------------------------------------------
def test_costmaps_refuses_two_images_of_one_stem(tmp_path):
    rgb, labels = tmp_path / "rgb", tmp_path / "labels"
    rgb.mkdir()
    labels.mkdir()
    frame = sorted((SAMPLE_SCENES / "rgb").glob("*.png"))[0]
    shutil.copy(frame, rgb / "x.png")
    shutil.copy(frame, rgb / "x.jpg")  # content does not matter: refused before any is read
    out = tmp_path / "run"
    msg = cli_error("costmaps", "--images", str(rgb), "--labels", str(labels), "--out", str(out))
    assert "x.jpg and x.png have the same name stem" in msg
    assert not out.exists() and not list(tmp_path.glob(".*partial"))


# ---- 4. fit-ellipses on a full disk -----------------------------------------------------------------------------
def test_fit_ellipses_on_a_full_disk_leaves_nothing_and_a_rerun_succeeds(tmp_path, monkeypatch):
    import matplotlib.figure

    out_dir = tmp_path / "models"
    out_dir.mkdir()
    out = out_dir / "e.yaml"

    def full(self, fname, *args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device", str(fname))

    with monkeypatch.context() as m:
        m.setattr(matplotlib.figure.Figure, "savefig", full)
        msg = cli_error("fit-ellipses", "--data", str(SAMPLE_PROPRIO), "--out", str(out))
    assert msg == f"{out.with_suffix('.png')}: cannot write (No space left on device)"
    assert list(out_dir.iterdir()) == []  # no model without its figure, no stage, no temporary file
    r = CliRunner().invoke(app, ["fit-ellipses", "--data", str(SAMPLE_PROPRIO), "--out", str(out)])
    assert r.exit_code == 0, (r.output, r.exception)
    assert sorted(p.name for p in out_dir.iterdir()) == ["e.png", "e.stability.md", "e.yaml"]


def test_fit_ellipses_model_write_failure_leaves_nothing(tmp_path, monkeypatch):
    from amco_cli.perception.proprio import EllipseModel

    out = tmp_path / "e.yaml"

    def full(self, path):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(EllipseModel, "save", full)
    msg = cli_error("fit-ellipses", "--data", str(SAMPLE_PROPRIO), "--out", str(out))
    assert msg == f"{out}: cannot write (No space left on device)"
    assert list(tmp_path.iterdir()) == []


# ---- 5. blur checkpoint metadata ---------------------------------------------------------------------------------
@pytest.mark.parametrize("key, value", [("l_max", float("inf")), ("l_max", float("nan")), ("width", float("inf")),
                                        ("l_max", True)])
def test_blur_checkpoint_with_non_finite_metadata(tmp_path, key, value):
    torch = pytest.importorskip("torch")
    from amco_cli.perception.blurnet import load_checkpoint

    ckpt = torch.load(Path(__file__).resolve().parent.parent / "models" / "blur" / "default.pt", map_location="cpu",
                      weights_only=True)
    bad = tmp_path / "bad.pt"
    torch.save({**ckpt, "meta": {**ckpt["meta"], key: value}}, bad)
    with pytest.raises(DataError) as e:
        load_checkpoint(bad)
    one_line(e, f"bad.pt: blur checkpoint metadata '{key}'")


def test_blur_checkpoint_long_values_stay_short(tmp_path):
    torch = pytest.importorskip("torch")
    from amco_cli.perception.blurnet import load_checkpoint

    ckpt = torch.load(Path(__file__).resolve().parent.parent / "models" / "blur" / "default.pt", map_location="cpu",
                      weights_only=True)
    bad = tmp_path / "arch.pt"
    torch.save({**ckpt, "meta": {**ckpt["meta"], "arch": "r" * 10_000}}, bad)
    with pytest.raises(DataError) as e:
        load_checkpoint(bad)
    one_line(e, "unknown blur architecture 'rrr")


# ---- 6. spot-emulator --port -------------------------------------------------------------------------------------
@pytest.mark.parametrize("port", ["99999", "-1", "65536"])
def test_spot_emulator_port_out_of_range(port, monkeypatch):
    emulator = pytest.importorskip("amco_spot.emulator")

    def never(self):
        raise AssertionError("the emulator must not start")

    monkeypatch.setattr(emulator.SpotEmulator, "start", never)
    monkeypatch.setenv("BOSDYN_CLIENT_USERNAME", "user")
    monkeypatch.setenv("BOSDYN_CLIENT_PASSWORD", "secret")
    msg = cli_error("spot-emulator", "--port", port, kind=UsageError)
    assert msg == f"spot-emulator --port {port}: expected a port 0..65535 (0: a free one)"


def test_spot_emulator_port_zero_and_the_top_port_are_accepted():
    emulator = pytest.importorskip("amco_spot.emulator")
    from amco_cli.core.config import load_config

    for port in (0, 1, 65535):
        emulator.check_port(port)
    emu = emulator.SpotEmulator(load_config(), username="u", password="p", port=0)  # 0: a free port, at start()
    assert emu.requested_port == 0
    with pytest.raises(UsageError, match="--port 70000"):
        emulator.SpotEmulator(load_config(), username="u", password="p", port=70000)


# ---- 7. collect --seconds, collect-images --every ---------------------------------------------------------------
@pytest.fixture()
def no_backend(monkeypatch):
    """The option is refused before any backend starts: starting one fails the test."""
    import amco_cli.app.cli as cli

    def refuse(*args, **kwargs):
        raise AssertionError("no backend may be started")

    monkeypatch.setattr(cli, "_backend", refuse)


@pytest.mark.parametrize("seconds", ["nan", "inf", "0", "-1"])
def test_collect_seconds_must_be_finite_and_positive(tmp_path, no_backend, seconds):
    msg = cli_error("collect", "--terrain", "sand", "--gait", "trot", "--seconds", seconds, "--out",
                    str(tmp_path / "logs"), kind=UsageError)
    assert msg.startswith(f"--seconds {float(seconds)}: expected a finite number of seconds > 0")
    msg = cli_error("collect-images", "--scenario", "flat", "--seconds", seconds, "--out", str(tmp_path / "imgs"),
                    kind=UsageError)
    assert msg.startswith("--seconds")
    assert not (tmp_path / "logs").exists() and not (tmp_path / "imgs").exists()


@pytest.mark.parametrize("speed", ["nan", "inf", "0", "-0.3", "5"])
def test_collect_speed_must_be_finite_positive_and_within_the_limit(tmp_path, no_backend, speed):
    msg = cli_error("collect", "--terrain", "sand", "--gait", "trot", "--speed", speed, "--out",
                    str(tmp_path / "logs"), kind=UsageError)
    assert msg.startswith("--speed") and ("expected a finite speed" in msg or "hard limit" in msg), msg
    assert not (tmp_path / "logs").exists()


@pytest.mark.parametrize("every", ["-1", "-0.5", "nan", "inf"])
def test_collect_images_every_must_be_finite_and_not_negative(tmp_path, no_backend, every):
    msg = cli_error("collect-images", "--scenario", "flat", "--seconds", "1", "--every", every, "--out",
                    str(tmp_path / "imgs"), kind=UsageError)
    assert msg == f"--every {float(every)}: expected seconds >= 0 (0: keep every frame)"
    assert not (tmp_path / "imgs").exists()


def test_collect_images_every_zero_keeps_every_frame():
    from amco_cli.app.collect import check_every

    check_every(0.0)  # the default: every frame
    check_every(0.5)


# ---- 8. Spot CA certificate --------------------------------------------------------------------------------------
def test_ca_certificate_that_is_not_pem(tmp_path):
    certs = pytest.importorskip("amco_spot.certs")
    pki = certs.make_test_pki(tmp_path / "pki")
    assert len(certs.check_ca_cert(pki.ca_cert)) == 1
    bad = tmp_path / "ca.pem"
    cases = {
        b"just some text\n": "no -----BEGIN CERTIFICATE----- line",
        pki.key.read_bytes(): "holds a private key, not a certificate",
        b"\x30\x82\x01\x0a" + bytes(64): "looks like DER",
        b"-----BEGIN CERTIFICATE-----\nAAAA\n-----END CERTIFICATE-----\n": "does not decode as an X.509 certificate",
        b"x" * (2 * 1024 * 1024): "larger than 1 MiB",
    }
    for data, needle in cases.items():
        bad.write_bytes(data)
        with pytest.raises(DataError) as e:
            certs.check_ca_cert(bad)
        one_line(e, str(bad), "backend.spot.ca_cert", needle)
    with pytest.raises(DataError) as e:
        certs.check_ca_cert(tmp_path / "missing.pem")
    one_line(e, "missing.pem: CA certificate not found")


def test_sample_arrays_still_read(tmp_path):
    """The hardened readers still read an ordinary log (BOM included) and its gait column."""
    from amco_cli.app.jobs import log_gaits
    from amco_cli.perception.features import read_log

    log = _log(tmp_path / "ok.csv")
    log.write_bytes(b"\xef\xbb\xbf" + log.read_bytes())
    got = read_log(log, [SIGNAL], labelled=False)
    assert np.allclose(got.t, [0.0, 0.1, 0.2, 0.3, 0.4])
    assert list(log_gaits(log, 5)) == ["trot"] * 5
