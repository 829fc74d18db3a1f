"""The Spot backend on the real bosdyn-client against the Spot emulator: real gRPC, TLS, loopback.

Every fault ends with a one-line RobotError and a robot that is not moving. The emulator's robot
clock runs 2.5 s ahead of this machine's, so anything that skips time-sync shows up.
"""

from __future__ import annotations

import csv
import json
import math
import os
import queue
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

pytest.importorskip("bosdyn.client")

from amco_spot.backend import ExternalCamera, decode_image
from amco_spot.certs import make_test_pki
from amco_spot.emulator import IMAGE_SOURCE, SpotEmulator

from amco_cli import load_backend
from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Command, Gait
from amco_cli.core.errors import DataError, RobotError, UsageError

from .conftest import ROOT
from .test_cli import one_line_error

USER, PASSWORD = "amco-test", "pw-Xq7-never-printed"
NO_CAMERA = ["backend.pybullet.camera_hz=0"]


@pytest.fixture()
def creds(monkeypatch):
    monkeypatch.setenv("BOSDYN_CLIENT_USERNAME", USER)
    monkeypatch.setenv("BOSDYN_CLIENT_PASSWORD", PASSWORD)


def start_emulator(*overrides: str) -> SpotEmulator:
    return SpotEmulator(load_config(overrides=list(overrides)), username=USER, password=PASSWORD).start()


@pytest.fixture()
def emulator():
    emu = start_emulator(*NO_CAMERA)
    yield emu
    emu.stop()


def spot_config(port: int, ca: Path | str, *extra: str):
    return load_config(
        overrides=[
            "backend.spot.hostname=127.0.0.1",
            f"backend.spot.port={port}",
            f"backend.spot.ca_cert={ca}",
            *extra,
        ]
    )


@pytest.fixture()
def make_backend(creds):
    made = []

    def make(emu_or_port, ca=None, *extra: str):
        if isinstance(emu_or_port, SpotEmulator):
            port, ca = emu_or_port.port, ca or emu_or_port.ca_cert
        else:
            port = emu_or_port
        be = load_backend("spot", spot_config(port, ca, *extra))
        made.append(be)
        return be

    yield make
    for be in made:
        be.close()


def other_client(emu: SpotEmulator, name: str = "tablet"):
    """A second real client (an operator's tablet, another script) logged in to the emulator."""
    from bosdyn.client import create_standard_sdk

    sdk = create_standard_sdk(name, cert_resource_glob=str(emu.ca_cert))
    robot = sdk.create_robot("127.0.0.1")
    robot.update_secure_channel_port(emu.port)
    robot.authenticate(USER, PASSWORD)
    return robot


def wait_until(predicate, timeout_s: float = 3.0) -> bool:
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.05)
    return predicate()


def still(emu: SpotEmulator) -> bool:
    st = emu.status()
    return st["executing"].v == 0.0 and st["executing"].omega == 0.0


# ---- the robot walks ----------------------------------------------------------------------------
def test_connects_stands_walks_and_closes(make_backend):
    emu = start_emulator("backend.pybullet.camera_hz=10")
    try:
        be = make_backend(emu, None, f"backend.spot.image_source={IMAGE_SOURCE}")
        assert be.period_s == pytest.approx(0.1)
        obs = be.reset("ignored-by-a-robot", 7)
        st = emu.status()
        assert st["motors"] == "on" and st["standing"] and st["lease_owner"][1] == USER
        # RobotState time comes back in this machine's clock although the robot's runs 2.5 s ahead
        assert abs(obs.t - time.time()) < 0.5
        assert obs.joint_position.shape == obs.joint_velocity.shape == obs.joint_torque.shape == (12,)
        assert obs.foot_contact.dtype == bool and obs.foot_contact.shape == (4,)
        assert obs.battery_voltage > 0 and np.isfinite(obs.battery_current)
        assert obs.imu_accel is None and obs.ranges is None
        assert obs.rgb is not None and obs.rgb.shape == (240, 320, 3) and obs.rgb.dtype == np.uint8
        x0 = obs.pose[0]
        t_start, n = time.monotonic(), 20
        frames = set()
        for i in range(n):
            obs = be.step(Command(0.5, 0.0, Gait.TROT if i < 15 else Gait.CRAWL))
            frames.add(obs.rgb_t)
            assert obs.rgb_t <= obs.t + 0.05 and obs.extra["stale"] is False
        wall = time.monotonic() - t_start
        assert 0.9 * n * be.period_s <= wall < 3.0 * n * be.period_s  # paced to the control period
        assert obs.pose[0] - x0 > 0.4 and abs(obs.pose[1]) < 0.3
        assert len(frames) >= 10  # a new camera frame most steps (10 Hz camera, 10 Hz control)
        vel = [c for c in emu.received() if c.kind == "velocity"]
        assert len(vel) == n
        assert [c.hint for c in vel] == ["HINT_TROT"] * 15 + ["HINT_CRAWL"] * 5
        # end time: command_timeout_s ahead in the robot's clock (time-sync applied)
        assert all(0.2 < c.end_time - c.t < 0.7 for c in vel)  # 0.6 s ahead, less the link latency
        be.step(Command(5.0, -3.0))  # beyond the configured limits: clipped before it leaves
        last = emu.received()[-1]
        assert (last.vx, last.vrot) == (pytest.approx(0.6), pytest.approx(-0.5))
        # no more commands: the robot stops on its own once the last one's end time passes
        assert wait_until(lambda: still(emu), 1.5)
        rtt = sorted(be.command_rtt_s)
        print(
            f"\ncommand round trip: median {1e3 * rtt[len(rtt) // 2]:.1f} ms, max {1e3 * rtt[-1]:.1f} ms; "
            f"emulator real-time factor {emu.real_time_factor:.2f}"
        )
        be.close()
        be.close()  # idempotent
        st = emu.status()
        assert st["motors"] == "off" and not st["standing"] and st["lease_owner"] is None
        kinds = [c.kind for c in emu.received()]
        assert kinds[-2:] == ["stop", "safe_power_off"]
    finally:
        emu.stop()


def test_unknown_image_source_is_a_usage_error(emulator, make_backend):
    be = make_backend(emulator, None, "backend.spot.image_source=hand_color_image")
    with pytest.raises(UsageError, match="no source 'hand_color_image'"):
        be.reset()
    assert emulator.status()["lease_owner"] is None  # what reset acquired was returned


# ---- faults: one line, robot stopped ------------------------------------------------------------
def test_wrong_password(emulator, make_backend, monkeypatch):
    monkeypatch.setenv("BOSDYN_CLIENT_PASSWORD", "not-the-password")
    with pytest.raises(RobotError) as err:
        make_backend(emulator).reset()
    msg = str(err.value)
    assert f"authentication failed for user {USER!r}" in msg and "not-the-password" not in msg
    assert "\n" not in msg and emulator.status()["lease_owner"] is None


def test_a_huge_user_name_is_not_echoed(emulator, make_backend, monkeypatch):
    """Issue 45: "authentication failed for user '…'" echoed a 10 kB user name; now the bounded repr."""
    monkeypatch.setenv("BOSDYN_CLIENT_USERNAME", "u" * 10_000)
    with pytest.raises(RobotError) as err:
        make_backend(emulator).reset()
    msg = str(err.value)
    assert "authentication failed for user" in msg and len(msg) < 200 and "\n" not in msg, msg


def test_missing_credentials_are_a_usage_error(emulator, make_backend, monkeypatch):
    monkeypatch.delenv("BOSDYN_CLIENT_PASSWORD")
    with pytest.raises(UsageError, match="BOSDYN_CLIENT_PASSWORD"):
        make_backend(emulator).reset()


def test_a_ca_file_that_is_not_pem_is_one_line_naming_it(emulator, make_backend, tmp_path):
    """Not "cannot reach Spot … check hostname / port" after gRPC's log noise: the file is named before connecting."""
    bad = tmp_path / "ca.der"
    bad.write_bytes(b"\x30\x82\x01\x0a" + bytes(64))
    with pytest.raises(DataError) as err:
        make_backend(emulator, bad).reset()
    msg = str(err.value)
    assert "\n" not in msg and str(bad) in msg and "DER" in msg, msg
    assert not emulator._tokens


def test_certificate_not_trusted(emulator, make_backend, tmp_path):
    stranger = make_test_pki(tmp_path / "other-ca", common_name="someone else's CA")
    with pytest.raises(RobotError, match=r"not trusted by .*other-ca.*connection refused"):
        make_backend(emulator, stranger.ca_cert).reset()
    assert not emulator._tokens  # the password never reached the robot


def test_lease_taken_by_another_client(emulator, make_backend):
    from bosdyn.client.lease import LeaseClient

    be = make_backend(emulator)
    be.reset()
    for _ in range(5):
        be.step(Command(0.5, 0.0))
    tablet = other_client(emulator, "tablet")
    tablet.ensure_client(LeaseClient.default_service_name).take()
    t0 = time.monotonic()
    with pytest.raises(RobotError, match=r"lease was taken by tablet.*AMCO stopped"):
        for _ in range(10):
            be.step(Command(0.5, 0.0))
    assert time.monotonic() - t0 < 0.5
    assert wait_until(lambda: still(emulator), 1.5)  # our last command ran out; nobody drives
    be.close()
    assert emulator.status()["lease_owner"][0].startswith("tablet")  # close did not touch the new owner's lease


def test_lease_held_by_another_client_at_start(emulator, make_backend):
    from bosdyn.client.lease import LeaseClient

    other_client(emulator, "tablet").ensure_client(LeaseClient.default_service_name).acquire()
    with pytest.raises(RobotError, match=r"lease is held by tablet.*user 'amco-test'"):
        make_backend(emulator).reset()
    assert emulator.status()["motors"] == "off"


def test_estop_engaged(emulator, make_backend):
    from bosdyn.api import estop_pb2
    from bosdyn.client.estop import EstopClient, EstopEndpoint, EstopKeepAlive

    operator = other_client(emulator, "estop-operator")
    estop = operator.ensure_client(EstopClient.default_service_name)
    endpoint = EstopEndpoint(estop, "operator-estop", 5.0)
    endpoint.force_simple_setup()  # registers, which stops the robot until the operator allows it
    keepalive = EstopKeepAlive(endpoint)
    try:
        assert wait_until(lambda: estop.get_status().stop_level == estop_pb2.ESTOP_LEVEL_NONE)
        be = make_backend(emulator)
        be.reset()
        for _ in range(5):
            be.step(Command(0.5, 0.0))
        keepalive.stop()  # the operator presses the E-stop
        t0 = time.monotonic()
        with pytest.raises(RobotError, match=r"E-stopped \(.*operator-estop.*\); motors are off"):
            for _ in range(10):
                be.step(Command(0.5, 0.0))
        assert time.monotonic() - t0 < 0.5
        assert emulator.status()["motors"] == "off" and wait_until(lambda: still(emulator), 0.5)
    finally:
        keepalive.shutdown()


def test_estopped_robot_does_not_start(emulator, make_backend):
    emulator.press_estop()
    with pytest.raises(RobotError, match=r"E-stopped .*hardware E-stop pressed.*release the E-stop"):
        make_backend(emulator).reset()
    assert emulator.status()["motors"] == "off"


def test_stale_state_sends_zero_velocity(emulator, make_backend):
    be = make_backend(emulator)
    be.reset()
    for _ in range(5):
        be.step(Command(0.5, 0.0))
    emulator.freeze_state()
    frozen_at = emulator.robot_now()
    seen_t, flags = set(), []
    for _ in range(12):
        obs = be.step(Command(0.5, 0.0))
        seen_t.add(obs.t)
        flags.append(obs.extra["stale"])
    assert len(seen_t) == 1  # the same RobotState again and again
    after = [c for c in emulator.received() if c.t > frozen_at]
    late = [c for c in after if c.t > frozen_at + be.sc.stale_s + 0.25]
    assert late and all(c.kind == "velocity" and c.vx == 0.0 and c.vrot == 0.0 for c in late)
    assert flags[-1] and be.stale_stops >= 5
    assert wait_until(lambda: still(emulator), 1.0)
    emulator.freeze_state(False)
    be.step(Command(0.5, 0.0))
    obs = be.step(Command(0.5, 0.0))
    assert obs.extra["stale"] is False and emulator.received()[-1].vx == pytest.approx(0.5)


def test_emulator_killed_mid_run(make_backend, tmp_path):
    env = dict(os.environ, BOSDYN_CLIENT_USERNAME=USER, BOSDYN_CLIENT_PASSWORD=PASSWORD)
    proc, info = spawn_emulator(tmp_path, env, *NO_CAMERA)
    try:
        be = make_backend(info["port"], info["ca_cert"])
        be.reset()
        for _ in range(5):
            be.step(Command(0.5, 0.0))
        proc.kill()
        proc.wait(5)
        t0 = time.monotonic()
        lost = r"lost the link to Spot at 127\.0\.0\.1:\d+ while sending a velocity command \(connection refused"
        with pytest.raises(RobotError, match=lost + r".*stops by itself within 0\.6 s"):
            for _ in range(50):
                be.step(Command(0.5, 0.0))
        assert time.monotonic() - t0 < 2.0
        t0 = time.monotonic()
        be.close()
        assert time.monotonic() - t0 < 5.0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(5)


def test_navigate_cli_exits_3_when_the_robot_cannot_be_reached(tmp_path):
    import socket

    with socket.socket() as sock:  # a port nobody listens on
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    env = dict(os.environ, BOSDYN_CLIENT_USERNAME=USER, BOSDYN_CLIENT_PASSWORD=PASSWORD)
    proc = subprocess.run(
        [
            sys.executable,
            "-c",
            "from amco_cli.app.cli import main; main()",
            "navigate",
            "--backend",
            "spot",
            "--goal",
            "1,0",
            "--out",
            str(tmp_path / "run"),
            "--set",
            "backend.spot.hostname=127.0.0.1",
            "--set",
            f"backend.spot.port={port}",
        ],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    one_line_error(proc, 3, f"cannot reach Spot at 127.0.0.1:{port}")
    assert PASSWORD not in proc.stderr + proc.stdout


# ---- the emulator as a robot ---------------------------------------------------------------------
def test_emulator_checks_the_token_and_the_lease(emulator):
    from bosdyn.client.exceptions import LeaseUseError, UnauthenticatedError
    from bosdyn.client.lease import LeaseClient
    from bosdyn.client.power import power_on_motors
    from bosdyn.client.robot_command import RobotCommandBuilder, RobotCommandClient
    from bosdyn.client.robot_state import RobotStateClient

    robot = other_client(emulator, "probe")
    state = robot.ensure_client(RobotStateClient.default_service_name)
    assert len(state.get_robot_state().kinematic_state.joint_states) == 12
    robot.user_token = "forged"
    with pytest.raises(UnauthenticatedError):
        state.get_robot_state()
    robot.authenticate(USER, PASSWORD)
    lease_client = robot.ensure_client(LeaseClient.default_service_name)
    lease = lease_client.acquire()
    power_on_motors(robot.ensure_client("power"), timeout_sec=5, update_frequency=20)
    robot.time_sync.wait_for_sync(3)
    commands = robot.ensure_client(RobotCommandClient.default_service_name)
    stale = lease.create_newer()  # a lease this robot never issued
    with pytest.raises(LeaseUseError):
        commands.robot_command(
            RobotCommandBuilder.synchro_velocity_command(0.3, 0, 0),
            lease=stale.lease_proto,
            end_time_secs=time.time() + 0.5,
        )
    assert not [c for c in emulator.received() if c.kind == "velocity"]


def test_cert_dir_is_reused_while_valid(tmp_path):
    from amco_spot.certs import load_or_make_test_pki

    first = load_or_make_test_pki(tmp_path / "certs")
    ca = first.ca_cert.read_bytes()
    assert load_or_make_test_pki(tmp_path / "certs").ca_cert.read_bytes() == ca
    first.cert.write_text("garbage")
    assert load_or_make_test_pki(tmp_path / "certs").ca_cert.read_bytes() != ca  # broken: made anew
    assert oct(first.key.stat().st_mode & 0o777) == "0o600"


def test_cert_dir_with_a_users_files_is_refused_and_left_as_it_was(tmp_path):
    """A --cert-dir that already holds a user's own CA and key is never overwritten (issue 45: their md5 changed)."""
    import hashlib

    from amco_spot.certs import load_or_make_test_pki

    from amco_cli.core.errors import UsageError

    d = tmp_path / "mine"
    d.mkdir()
    (d / "ca.pem").write_bytes(b"-----BEGIN CERTIFICATE-----\nmy lab's own CA\n-----END CERTIFICATE-----\n")
    (d / "lab.key").write_bytes(b"a key of mine")
    before = {p.name: hashlib.md5(p.read_bytes()).hexdigest() for p in d.iterdir()}
    with pytest.raises(UsageError, match=r"did not make .*ca\.pem"):
        load_or_make_test_pki(d)
    assert {p.name: hashlib.md5(p.read_bytes()).hexdigest() for p in d.iterdir()} == before
    with pytest.raises(UsageError, match="not a directory"):
        load_or_make_test_pki(d / "lab.key")


def test_serve_prints_address_and_ca_then_stops_on_sigterm(tmp_path):
    env = dict(os.environ, BOSDYN_CLIENT_USERNAME=USER, BOSDYN_CLIENT_PASSWORD=PASSWORD)
    proc, info = spawn_emulator(tmp_path, env, *NO_CAMERA)
    assert Path(info["ca_cert"]).is_file() and info["port"] > 0
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=10)
    assert proc.returncode == 0, err
    assert "stopped" in out and "Traceback" not in err


# ---- images --------------------------------------------------------------------------------------
def test_decode_image_formats():
    import cv2
    from bosdyn.api import image_pb2

    rgb = np.zeros((4, 6, 3), np.uint8)
    rgb[..., 0] = 200
    I = image_pb2.Image  # noqa: E741
    raw = I(rows=4, cols=6, format=I.FORMAT_RAW, pixel_format=I.PIXEL_FORMAT_RGB_U8, data=rgb.tobytes())
    assert np.array_equal(decode_image(raw, image_pb2), rgb)
    grey = I(rows=4, cols=6, format=I.FORMAT_RAW, pixel_format=I.PIXEL_FORMAT_GREYSCALE_U8, data=bytes(24))
    assert decode_image(grey, image_pb2).shape == (4, 6, 3)
    ok, jpg = cv2.imencode(".jpg", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    dec = decode_image(I(rows=4, cols=6, format=I.FORMAT_JPEG, data=jpg.tobytes()), image_pb2)
    assert dec.shape == (4, 6, 3) and abs(int(dec[..., 0].mean()) - 200) < 10 and dec[..., 2].mean() < 10
    depth = I(rows=4, cols=6, format=I.FORMAT_RAW, pixel_format=I.PIXEL_FORMAT_DEPTH_U16, data=bytes(48))
    assert decode_image(depth, image_pb2) is None


def test_external_camera_from_a_video_file(tmp_path):
    import cv2

    path = tmp_path / "cam.avi"
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 20.0, (64, 48))
    assert writer.isOpened()
    for i in range(10):
        frame = np.zeros((48, 64, 3), np.uint8)
        frame[..., 2] = 250  # red, in OpenCV's BGR order
        frame[0, 0] = i
        writer.write(frame)
    writer.release()
    cam = ExternalCamera(str(path))
    try:
        rgb, t = cam.latest(wait_s=2.0)
        assert rgb.shape == (48, 64, 3) and rgb[..., 0].mean() > 200 and rgb[..., 2].mean() < 30
        assert abs(t - time.time()) < 2.0
    finally:
        cam.close()
    with pytest.raises(UsageError, match="external_camera"):
        ExternalCamera(str(tmp_path / "nope.avi"))


# ---- end to end: amco navigate --backend spot ---------------------------------------------------
def spawn_emulator(tmp_path: Path, env: dict, *overrides: str):
    """``amco spot-emulator`` in a subprocess: (process, {"port", "ca_cert"}) once it prints its address."""
    sets = [a for o in overrides for a in ("--set", o)]
    proc = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "from amco_cli.app.cli import main; main()",
            "spot-emulator",
            "--port",
            "0",
            "--cert-dir",
            str(tmp_path / "emulator-certs"),
            *sets,
        ],
        cwd=ROOT,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    lines: queue.Queue[str] = queue.Queue()

    def pump():
        for line in proc.stdout:
            lines.put(line)
            if line.startswith("connect:"):
                return

    threading.Thread(target=pump, daemon=True).start()
    info: dict = {}
    deadline = time.monotonic() + 30
    while "connect" not in info:  # the pump thread has stopped reading: the rest of stdout is the caller's
        try:
            line = lines.get(timeout=max(0.1, deadline - time.monotonic()))
        except queue.Empty:
            proc.kill()
            raise AssertionError(f"the emulator printed no address: {proc.stderr.read()}") from None
        key, _, value = line.strip().partition(": ")
        if key == "address":
            info["port"] = int(value.rsplit(":", 1)[1])
        elif key == "ca_cert":
            info["ca_cert"] = value
        elif key == "connect":
            info["connect"] = value
    return proc, info


def test_navigate_with_the_spot_backend_against_the_emulator(tmp_path):
    from bosdyn.client.lease import LeaseClient

    env = dict(os.environ, BOSDYN_CLIENT_USERNAME=USER, BOSDYN_CLIENT_PASSWORD=PASSWORD)
    # one torch thread: two of them fight the emulator's body thread for the 2 cores and are ~50x slower
    env["OMP_NUM_THREADS"] = "1"
    proc, info = spawn_emulator(tmp_path, env)
    try:
        out = tmp_path / "run"
        nav = subprocess.run(
            [
                sys.executable,
                "-c",
                "from amco_cli.app.cli import main; main()",
                "navigate",
                "--backend",
                "spot",
                "--scenario",
                "flat",
                "--goal",
                "2,0",
                "--time-limit",
                "20",
                "--out",
                str(out),
                "--set",
                "backend.spot.hostname=127.0.0.1",
                "--set",
                f"backend.spot.port={info['port']}",
                "--set",
                f"backend.spot.ca_cert={info['ca_cert']}",
                "--set",
                f"backend.spot.image_source={IMAGE_SOURCE}",
            ],
            cwd=ROOT,
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert nav.returncode == 0, nav.stderr
        assert PASSWORD not in nav.stdout + nav.stderr
        # the same run directory as the simulator backend writes
        names = {p.name for p in out.iterdir()}
        assert {"metrics.json", "trajectory.csv", "trajectory.png", "perception.csv", "config.yaml"} <= names
        m = json.loads((out / "metrics.json").read_text())
        for key in (
            "success",
            "failure",
            "normalized_trajectory_length",
            "imu_energy_density",
            "vibration_cost",
            "duration_s",
        ):
            assert key in m
        assert m["backend"] == "spot" and m["failure"] in (None, "timeout"), m
        print(
            f"\nnavigate --backend spot: success={m['success']} in {m['duration_s']:.1f} s, "
            f"{m['frames']} frames, wall {m['wall_s']:.1f} s"
        )
        rows = list(csv.DictReader((out / "trajectory.csv").open()))
        assert list(rows[0]) == ["t", "x", "y", "yaw", "v", "omega", "gait", "xi"]
        assert float(rows[-1]["x"]) - float(rows[0]["x"]) > 0.2  # walked (the goal itself needs a quiet machine)
        assert len(list(csv.DictReader((out / "perception.csv").open()))) >= 3  # camera frames were mapped
        assert (out / "trajectory.png").stat().st_size > 10_000
        # the emulator is still up, and navigate gave the lease back
        probe = other_client(SimpleNamespace(ca_cert=info["ca_cert"], port=info["port"]), "probe")
        leases = probe.ensure_client(LeaseClient.default_service_name).list_leases()
        assert not leases[0].lease_owner.client_name
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.communicate(timeout=15)
    assert proc.returncode == 0


# ---- issue 16: limits that config cannot lift, refused input, stops on every signal ---------------
@pytest.mark.parametrize(
    ("key", "value", "bound"),
    [
        ("v_max", ".inf", "finite"),  # refused as not finite (the core config may say so first), or beyond 1.6
        ("v_max", ".nan", "finite"),
        ("v_max", "5", r"\(0, 1\.6\] m/s"),
        ("omega_max", "3", r"\(0, 1\] rad/s"),
        ("omega_max", "0", r"\(0, 1\] rad/s"),
        ("command_timeout_s", "25", r"\(0, 2\] s"),
        ("command_timeout_s", "0.05", r"at least period_s"),
        ("period_s", "0", r"\[0\.01, 1\] s"),
        ("stale_s", "-1", r"\(0, 2\] s"),
        ("rpc_timeout_s", ".inf", "finite"),
        ("rpc_timeout_s", "30", r"\(0, 5\] s"),
    ],
)
def test_hard_limits_cannot_be_configured_away(key, value, bound):
    with pytest.raises(UsageError, match=rf"^config key 'backend\.spot\.{key}': expected .*{bound}") as err:
        load_config(overrides=[f"backend.spot.{key}={value}"])
    assert "\n" not in str(err.value)


def test_hard_limits_at_the_cli_exit_2(tmp_path):
    env = dict(os.environ, BOSDYN_CLIENT_USERNAME=USER, BOSDYN_CLIENT_PASSWORD=PASSWORD)
    proc = subprocess.run(
        [sys.executable, "-c", "from amco_cli.app.cli import main; main()", "navigate", "--backend", "spot",
         "--goal", "1,0", "--out", str(tmp_path / "run"), "--set", "backend.spot.hostname=127.0.0.1",
         "--set", "backend.spot.v_max=5"],
        cwd=ROOT, env=env, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    one_line_error(proc, 2, "config key 'backend.spot.v_max': expected a finite value in (0, 1.6] m/s")
    assert not (tmp_path / "run").exists()


def test_every_command_is_clipped_to_the_hard_limits_and_nan_is_refused(emulator, make_backend):
    be = make_backend(emulator)
    be.reset()
    be.sc.v_max, be.sc.omega_max = 99.0, 5.0  # a program changed the section after validation
    be.step(Command(5.0, -3.0))
    last = emulator.received()[-1]
    assert (last.vx, last.vrot) == (pytest.approx(1.6), pytest.approx(-1.0))  # Spot's limits, not the config's
    be.sc.v_max, be.sc.omega_max = float("nan"), float("inf")
    be.step(Command(0.5, 0.2))
    last = emulator.received()[-1]
    assert (last.vx, last.vrot) == (0.0, 0.0)  # a limit that is not a finite number: no motion at all
    be.sc.v_max, be.sc.omega_max = 0.6, 0.5
    # Command itself refuses non-finite values; the backend checks again whatever reaches it
    nan_v, inf_w = (SimpleNamespace(v=v, omega=w, gait=Gait.TROT) for v, w in ((math.nan, 0.0), (0.3, math.inf)))
    for bad in (nan_v, inf_w):
        with pytest.raises(RobotError, match=r"refused a non-finite velocity command .*sent zero velocity"):
            be.step(bad)
        last = emulator.received()[-1]
        assert last.kind == "velocity" and (last.vx, last.vrot) == (0.0, 0.0)
    assert be.refused_commands == 2


def test_spot_clips_every_command_itself_loaded_or_made_directly(emulator, creds):
    """One clip for Spot, in the backend: ``load_backend`` returns it ungated (it enforces its limits), and a
    SpotBackend made directly clips the same, every velocity carrying its short end time (docs/safety.md)."""
    from amco_spot import PLUGIN
    from amco_spot.backend import SpotBackend
    from amco_spot.limits import LIMITS
    from amco_spot.services import BODY_OMEGA_MAX, BODY_V_MAX

    assert PLUGIN.limits is LIMITS and (BODY_V_MAX, BODY_OMEGA_MAX) == (LIMITS.v_max, LIMITS.omega_max)
    top = [f"backend.spot.v_max={LIMITS.v_max}", f"backend.spot.omega_max={LIMITS.omega_max}"]
    cfg = spot_config(emulator.port, emulator.ca_cert, *top)
    loaded = load_backend("spot", cfg)
    assert type(loaded) is SpotBackend and SpotBackend.enforces_limits  # the gate leaves it as it is
    for be in (loaded, SpotBackend(cfg)):  # through load_backend, then made directly
        try:
            be.reset()
            obs = be.step(Command(5.0, -3.0, Gait.CRAWL))
            assert (obs.extra["sent_v"], obs.extra["sent_omega"]) == (LIMITS.v_max, -LIMITS.omega_max)  # as sent
            last = emulator.received()[-1]
            assert last.kind == "velocity" and (last.vx, last.vrot) == (pytest.approx(1.6), pytest.approx(-1.0))
            # the SDK moves the end time onto the robot's clock through its time-sync estimate, whose error showed
            # as 0.7 ms past the 0.6 s on a loaded machine (2026-12-24): 10 ms of slack for it
            ahead = last.end_time - last.t if last.end_time is not None else math.nan
            assert 0.3 < ahead <= cfg.backend.spot.command_timeout_s + 0.01
        finally:
            be.close()


def _driving_client(emu: SpotEmulator, name: str):
    """A second real client that acquires the lease, powers on and time-syncs: (robot, command client, lease)."""
    from bosdyn.client.lease import LeaseClient
    from bosdyn.client.power import power_on_motors
    from bosdyn.client.robot_command import RobotCommandClient

    robot = other_client(emu, name)
    lease = robot.ensure_client(LeaseClient.default_service_name).acquire()
    power_on_motors(robot.ensure_client("power"), timeout_sec=5, update_frequency=20)
    robot.time_sync.wait_for_sync(3)
    return robot, robot.ensure_client(RobotCommandClient.default_service_name), lease


def test_emulator_refuses_a_nonfinite_velocity_and_keeps_serving(emulator):
    from bosdyn.client.exceptions import InvalidRequestError
    from bosdyn.client.robot_command import RobotCommandBuilder

    robot, commands, _ = _driving_client(emulator, "fuzzer")
    try:
        for v in ((float("nan"), 0.0, 0.0), (0.3, 0.0, float("inf")), (0.0, float("-inf"), 0.0)):
            with pytest.raises(InvalidRequestError) as err:  # STATUS_INVALID_REQUEST
                cmd = RobotCommandBuilder.synchro_velocity_command(*v)
                commands.robot_command(cmd, end_time_secs=time.time() + 0.5)
            assert "must be finite" in err.value.response.message
        assert not [c for c in emulator.received() if c.kind == "velocity"]
        steps = emulator.steps
        commands.robot_command(RobotCommandBuilder.synchro_velocity_command(0.3, 0, 0), end_time_secs=time.time() + 0.5)
        assert wait_until(lambda: emulator.status()["executing"].v == pytest.approx(0.3), 1.0)
        assert emulator.error is None and wait_until(lambda: emulator.steps > steps + 5, 1.0)  # still serving
    finally:
        robot.time_sync.stop()


def test_a_lease_read_through_list_leases_does_not_drive(emulator, make_backend):
    from bosdyn.client.exceptions import LeaseUseError
    from bosdyn.client.lease import Lease, LeaseClient, NotActiveLeaseError
    from bosdyn.client.robot_command import RobotCommandBuilder, RobotCommandClient

    be = make_backend(emulator)
    be.reset()
    be.step(Command(0.0, 0.0))
    intruder = other_client(emulator, "intruder")
    leases = intruder.ensure_client(LeaseClient.default_service_name)
    held = Lease(leases.list_leases()[0].lease)  # the holder's current lease, as ListLeases shows it
    intruder.time_sync.wait_for_sync(3)
    commands = intruder.ensure_client(RobotCommandClient.default_service_name)
    try:
        with pytest.raises(LeaseUseError):
            commands.robot_command(
                RobotCommandBuilder.synchro_velocity_command(0.5, 0, 0),
                lease=held.create_sublease("intruder").lease_proto,
                end_time_secs=time.time() + 0.5,
            )
        assert not [c for c in emulator.received() if c.client.startswith("intruder")]
        with pytest.raises(LeaseUseError):
            leases.retain_lease(held)  # nor keep it alive
        with pytest.raises(NotActiveLeaseError):
            leases.return_lease(held)  # nor return it
        assert emulator.status()["lease_owner"][0].startswith("amco")
        be.step(Command(0.3, 0.0))  # the holder still drives
        assert emulator.received()[-1].vx == pytest.approx(0.3)
    finally:
        intruder.time_sync.stop()


def test_estop_configuration_needs_its_rooted_endpoint(emulator, make_backend):
    from bosdyn.api import estop_pb2
    from bosdyn.client.estop import EstopClient, EstopEndpoint, EstopKeepAlive
    from bosdyn.client.exceptions import InvalidRequestError

    operator = other_client(emulator, "estop-operator").ensure_client(EstopClient.default_service_name)
    endpoint = EstopEndpoint(operator, "operator-estop", 5.0)
    endpoint.force_simple_setup()
    keepalive = EstopKeepAlive(endpoint)
    keepalive.stop()  # the operator holds STOP
    try:
        assert wait_until(lambda: operator.get_status().stop_level != estop_pb2.ESTOP_LEVEL_NONE)
        other = other_client(emulator, "other").ensure_client(EstopClient.default_service_name)
        active = other.get_config()
        with pytest.raises(InvalidRequestError, match="PDB_rooted"):  # an empty configuration: no E-stop at all
            other.set_config(estop_pb2.EstopConfig(), active.unique_id)
        # a configuration with its own endpoint is taken (as on a robot), but the robot stays stopped until
        # that endpoint registers and checks in: powering on in between is refused
        replacement = EstopEndpoint(other, "other-estop", 5.0)
        replacement.force_simple_setup()
        with pytest.raises(RobotError, match="E-stopped"):
            make_backend(emulator).reset()
        assert emulator.status()["motors"] == "off"
    finally:
        keepalive.shutdown()


def test_tokens_expire_and_a_refreshed_away_token_is_revoked(emulator):
    from bosdyn.client.auth import AuthClient
    from bosdyn.client.exceptions import UnauthenticatedError
    from bosdyn.client.robot_state import RobotStateClient

    emulator.token_refresh_grace_s, emulator.token_lifetime_s = 0.2, 0.6
    robot = other_client(emulator, "probe")
    state = robot.ensure_client(RobotStateClient.default_service_name)
    old = robot.user_token
    new = robot.ensure_client(AuthClient.default_service_name).auth_with_token(old)
    assert new != old
    state.get_robot_state()  # the old token still passes within the grace period
    time.sleep(0.3)
    with pytest.raises(UnauthenticatedError):
        state.get_robot_state()  # refreshed away
    robot.update_user_token(new)
    state.get_robot_state()
    time.sleep(0.7)
    with pytest.raises(UnauthenticatedError):
        state.get_robot_state()  # expired


def test_wrong_logins_are_locked_out(emulator, make_backend):
    from bosdyn.client.auth import AuthClient, InvalidLoginError, TemporarilyLockedOutError
    from bosdyn.client.exceptions import ResponseError

    emulator.login_lockout_s = emulator._lockout = 0.5
    auth = other_client(emulator, "guesser").ensure_client(AuthClient.default_service_name)
    seen = []
    t0 = time.monotonic()
    for i in range(100):
        try:
            auth.auth(USER, f"guess-{i}")
        except ResponseError as exc:
            seen.append(type(exc))
    wall = time.monotonic() - t0
    assert seen.count(InvalidLoginError) <= 10 and seen.count(TemporarilyLockedOutError) >= 90, (wall, seen[:8])
    # a fresh 3 s lockout for the checks below: the one the loop left may end within milliseconds, and on a loaded
    # machine making the backend took longer than that (the backend then logged in and nothing raised)
    emulator._locked_until = time.monotonic() + 3.0
    with pytest.raises(TemporarilyLockedOutError):
        auth.auth(USER, PASSWORD)  # locked out: the right password too
    with pytest.raises(RobotError, match=r"locked logins out after too many wrong passwords") as err:
        make_backend(emulator).reset()
    assert PASSWORD not in str(err.value)
    time.sleep(max(0.0, emulator._locked_until - time.monotonic()) + 0.1)  # the lockout has passed
    assert auth.auth(USER, PASSWORD)
    print(f"\n100 wrong logins in {wall:.2f} s: {seen.count(InvalidLoginError)} checked, the rest locked out")


def test_an_interrupt_mid_step_and_again_during_close_still_stops_and_returns_the_lease(emulator, make_backend):
    import _thread

    be = make_backend(emulator)
    be.reset()
    threading.Timer(0.35, _thread.interrupt_main).start()  # Ctrl-C, or SIGTERM turned into one, mid-run
    with pytest.raises(KeyboardInterrupt):
        for _ in range(50):
            be.step(Command(0.5, 0.0))
    before = len(emulator.received())
    t0 = time.monotonic()
    threading.Timer(0.1, _thread.interrupt_main).start()  # a second one while closing (the sit takes 0.3 s)
    be.close()
    took = time.monotonic() - t0
    st = emulator.status()
    assert st["motors"] == "off" and st["lease_owner"] is None and still(emulator)
    kinds = [c.kind for c in emulator.received()[before:]]
    assert kinds[0] == "stop" and set(kinds[1:]) == {"safe_power_off"}, kinds  # the interrupted one sent again
    assert took < 2.0 and be.close_s == pytest.approx(took, abs=0.05)
    be.close()  # idempotent
    print(f"\nclose() after an interrupt, interrupted again: {took:.2f} s")


def test_an_interrupt_while_standing_up_powers_off_and_returns_the_lease(emulator, make_backend):
    import _thread

    def interrupt_once_powered() -> None:
        if wait_until(lambda: emulator.status()["motors"] != "off", 10.0):
            _thread.interrupt_main()

    threading.Thread(target=interrupt_once_powered, daemon=True).start()
    be = make_backend(emulator)
    with pytest.raises(KeyboardInterrupt):
        be.reset()  # connect, lease, power on (0.3 s), stand (0.3 s): interrupted on the way
    st = emulator.status()
    assert st["lease_owner"] is None and wait_until(lambda: emulator.status()["motors"] == "off", 1.0)


def test_close_is_bounded_when_the_robot_stops_answering(emulator, make_backend):
    from amco_spot.backend import CLOSE_JOIN_S

    be = make_backend(emulator, None, "backend.spot.rpc_timeout_s=0.3")
    be.reset()
    be.step(Command(0.5, 0.0))
    with emulator._lock:  # the robot hangs: every call waits, none is answered (no reset either)
        t0 = time.monotonic()
        with pytest.raises(RobotError, match=r"no answer within 0\.3 s: TimedOutError.*stops by itself within 0\.6 s"):
            be.step(Command(0.5, 0.0))
        assert time.monotonic() - t0 < be.sc.rpc_timeout_s + 0.5
        t0 = time.monotonic()
        be.close()
        took = time.monotonic() - t0
    assert took < be.sc.rpc_timeout_s + CLOSE_JOIN_S + 0.5
    print(f"\nclose() on a robot that stopped answering: {took:.2f} s")


@pytest.mark.parametrize(("sig", "code"), [(signal.SIGTERM, 143)], ids=["SIGTERM"])
def test_a_signal_stops_navigate_on_the_spot_backend(tmp_path, sig, code):
    """SIGTERM to a real ``amco navigate --backend spot``: stop, power off, lease back, outputs, exit 143."""
    from bosdyn.client.lease import LeaseClient

    from amco_cli.core import errors

    if not hasattr(errors, "Terminated"):
        pytest.skip("the CLI's SIGTERM / SIGHUP handling (issue 16, amco_cli) is not in this tree")

    emu = start_emulator(*NO_CAMERA)
    env = dict(os.environ, BOSDYN_CLIENT_USERNAME=USER, BOSDYN_CLIENT_PASSWORD=PASSWORD, OMP_NUM_THREADS="1")
    out = tmp_path / "run"
    proc = subprocess.Popen(
        [sys.executable, "-c", "from amco_cli.app.cli import main; main()", "navigate", "--backend", "spot",
         "--method", "inbuilt", "--goal", "20,0", "--time-limit", "60", "--out", str(out),
         "--set", "backend.spot.hostname=127.0.0.1", "--set", f"backend.spot.port={emu.port}",
         "--set", f"backend.spot.ca_cert={emu.ca_cert}"],
        cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        assert wait_until(lambda: (emu.status()["speed"] or 0.0) > 0.2 or proc.poll() is not None, 60.0)
        assert proc.poll() is None, proc.stderr.read()
        t0 = time.monotonic()
        proc.send_signal(sig)
        marks: dict[str, float] = {}
        while len(marks) < 5 and time.monotonic() - t0 < 30.0:
            st, now = emu.status(), time.monotonic() - t0
            checks = {
                "zero velocity": still(emu),
                "body below 0.1 m/s": still(emu) and (st["speed"] or 0.0) < 0.1,
                "motors off": st["motors"] == "off",
                "lease returned": st["lease_owner"] is None,
                "exited": proc.poll() is not None,
            }
            for name, ok in checks.items():
                if ok and name not in marks:
                    marks[name] = now
            time.sleep(0.005)
        stdout, stderr = proc.communicate(timeout=30)
        assert proc.returncode == code, stderr
        assert "interrupted" in stderr and "the robot was stopped and the outputs written" in stderr
        assert marks["zero velocity"] < 0.3 and marks["motors off"] < 2.0 and marks["lease returned"] < 2.0, marks
        assert marks["exited"] < 30.0, marks  # writing the outputs (the figure): 1.3-12 s on the loaded test machine
        probe = other_client(emu, "probe")  # a second client sees no holder
        assert not probe.ensure_client(LeaseClient.default_service_name).list_leases()[0].lease_owner.client_name
        m = json.loads((out / "metrics.json").read_text())
        assert m["failure"] == "interrupted" and m["backend"] == "spot"
        assert PASSWORD not in stdout + stderr
        print("\n" + sig.name + " → " + ", ".join(f"{k} {v:.2f} s" for k, v in marks.items()))
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(5)
        emu.stop()

