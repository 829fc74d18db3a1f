"""A Spot on 127.0.0.1: the real Spot gRPC API over TLS, with the PyBullet simulator as its body.

``SpotEmulator`` serves the services a Spot client uses (auth, directory, robot-id, time-sync,
lease, power, estop, robot-state, robot-command, image; ``services.py``) with a generated test CA
and a certificate for the ``*.spot.robot`` authorities. Its robot is ``load_backend("pybullet")``
stepped in real time on a thread (20 ms of physics per step): velocity commands with a locomotion
hint drive the simulated gaits until their end time; RobotState and images come from the simulated
joints, feet, battery, pose and camera. ``serve`` is what ``amco spot-emulator`` runs.

The robot's state and the rules every service obeys (lease, power, E-stop, end times, tokens, lockout) are
:class:`~amco_spot.emulated_robot.EmulatedRobot`, one state machine under one lock; ``SpotEmulator`` is that
robot with its body's real-time loop and its gRPC server. The services depend on the robot alone, and this
module, which starts them, on the services: the imports go one way.
"""

from __future__ import annotations

import math
import numbers
import shutil
import signal
import sys
import tempfile
import threading
import time
from concurrent import futures
from pathlib import Path

import numpy as np

from amco_cli.core.config import Config
from amco_cli.core.errors import RobotError, UsageError
from amco_cli.core.plugins import load_backend

from .certs import TestPki, load_or_make_test_pki, make_test_pki
from .emulated_robot import (
    IMAGE_SOURCE,
    LOGIN_FAILURES_ALLOWED,
    LOGIN_LOCKOUT_S,
    TOKEN_LIFETIME_S,
    TOKEN_REFRESH_GRACE_S,
    BodySnapshot,
    EmulatedRobot,
    Frame,
)

#: The TCP ports: 0 asks the system for a free one (what ``--port`` defaults to), 1..65535 names one.
PORT_MAX = 65535


def check_port(port: object) -> None:
    """``--port``: an integer 0..65535 (0: a free port); gRPC took 99999 and listened on some other port."""
    if isinstance(port, bool) or not isinstance(port, numbers.Integral) or not 0 <= int(port) <= PORT_MAX:
        shown = repr(port) if len(repr(port)) <= 40 else repr(port)[:37] + "..."
        raise UsageError(f"spot-emulator --port {shown}: expected a port 0..{PORT_MAX} (0: a free one)")


class SpotEmulator(EmulatedRobot):
    """A Spot robot on ``host:port`` whose body is the PyBullet simulator; ``start()``, then ``stop()``."""

    def __init__(
        self,
        cfg: Config,
        *,
        username: str,
        password: str,
        port: int = 0,
        cert_dir: str | Path | None = None,
        scenario: str = "flat",
        seed: int = 0,
        host: str = "127.0.0.1",
        clock_skew_s: float = 2.5,
        max_workers: int = 8,
        token_lifetime_s: float = TOKEN_LIFETIME_S,
        token_refresh_grace_s: float = TOKEN_REFRESH_GRACE_S,
        login_failures_allowed: int = LOGIN_FAILURES_ALLOWED,
        login_lockout_s: float = LOGIN_LOCKOUT_S,
    ) -> None:
        super().__init__(
            cfg,
            username=username,
            password=password,
            clock_skew_s=clock_skew_s,
            token_lifetime_s=token_lifetime_s,
            token_refresh_grace_s=token_refresh_grace_s,
            login_failures_allowed=login_failures_allowed,
            login_lockout_s=login_lockout_s,
        )
        check_port(port)
        self.host = host
        self.requested_port = int(port)
        self.port: int | None = None
        self._cert_dir_arg = Path(cert_dir) if cert_dir is not None else None
        self._tmp_dir: Path | None = None
        self.pki: TestPki | None = None
        self.scenario = scenario
        self.seed = seed
        self.max_workers = max_workers
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._server = None
        self.sim = None
        self.error: BaseException | None = None
        self.steps = 0
        self.overruns = 0
        self._t_started = 0.0

    # ---- lifecycle ---------------------------------------------------------------------------
    @property
    def address(self) -> str:
        """``host:port`` the emulator listens on."""
        return f"{self.host}:{self.port}"

    @property
    def ca_cert(self) -> Path:
        """The CA certificate a client must trust (``backend.spot.ca_cert``)."""
        assert self.pki is not None, "start() first"
        return self.pki.ca_cert

    def start(self) -> SpotEmulator:
        """Build the simulated body, make the certificates, start the body thread and the gRPC server."""
        import grpc  # grpc and the servicers of bosdyn-api load only when a server starts

        from .services import AuthInterceptor, add_services

        try:
            if self._cert_dir_arg is not None:
                self.pki = load_or_make_test_pki(self._cert_dir_arg)
            else:
                self._tmp_dir = Path(tempfile.mkdtemp(prefix="amco-spot-emulator-"))
                self.pki = make_test_pki(self._tmp_dir)
            self._server = grpc.server(
                futures.ThreadPoolExecutor(max_workers=self.max_workers, thread_name_prefix="spot-emu-rpc"),
                interceptors=[AuthInterceptor(self)],
                options=[("grpc.so_reuseport", 0)],
            )
            add_services(self, self._server)
            creds = grpc.ssl_server_credentials([self.pki.server_credentials()])
            try:
                self.port = self._server.add_secure_port(f"{self.host}:{self.requested_port}", creds)
            except RuntimeError:
                self.port = 0
            if not self.port:
                raise UsageError(f"spot-emulator: cannot listen on {self.host}:{self.requested_port} (port in use?)")
            self.sim = load_backend("pybullet", self.cfg)
            obs = self.sim.reset(self.scenario, self.seed)
            self._store(obs)
        except BaseException:
            self.stop()
            raise
        self.lease_last_use = self.robot_now()
        self._thread = threading.Thread(target=self._run, name="spot-emu-body", daemon=True)
        self._t_started = time.monotonic()
        self._thread.start()
        self._server.start()
        return self

    def stop(self) -> None:
        """Stop serving, stop the body thread, close the simulator and remove temporary certificates."""
        self._stop.set()
        if self._server is not None:
            self._server.stop(grace=0.5).wait(2.0)
            self._server = None
        if self._thread is not None:
            self._thread.join(5.0)
            self._thread = None
        if self.sim is not None:
            self.sim.close()
            self.sim = None
        self._cleanup_files()

    def _cleanup_files(self) -> None:
        if self._tmp_dir is not None:
            shutil.rmtree(self._tmp_dir, ignore_errors=True)
            self._tmp_dir = None

    def __enter__(self) -> SpotEmulator:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall second since start (1.0 when the body keeps real time)."""
        wall = time.monotonic() - self._t_started
        period = self.sim.period_s if self.sim is not None else 0.02
        return self.steps * period / wall if wall > 0 else 0.0

    # ---- body thread -------------------------------------------------------------------------
    def _run(self) -> None:
        period = self.sim.period_s
        next_t = time.monotonic()
        try:
            while not self._stop.is_set():
                now = self.robot_now()
                with self._lock:
                    self._apply_safety(now)
                    cmd = self._body_command(now)
                    self.executing = cmd
                obs = self.sim.step(cmd)
                self._store(obs)
                self.steps += 1
                next_t += period
                delay = next_t - time.monotonic()
                if delay > 0:
                    self._stop.wait(delay)
                elif delay < -0.25:  # too far behind: drop the debt rather than run fast
                    self.overruns += 1
                    next_t = time.monotonic()
        except BaseException as exc:  # the body died: the robot stops answering
            self.error = exc
            print(f"spot-emulator: simulated body failed: {type(exc).__name__}: {exc}", file=sys.stderr, flush=True)

    def _store(self, obs) -> None:
        now = self.robot_now()
        sim = self.sim
        pos = quat = lin = ang = None
        robot = getattr(sim, "robot", None)
        if robot is not None:
            try:
                import pybullet as p

                pos, quat = p.getBasePositionAndOrientation(robot.body_id, physicsClientId=sim.client)
                lin, ang = p.getBaseVelocity(robot.body_id, physicsClientId=sim.client)
            except Exception:  # a body without pybullet internals: planar pose only
                pos = None
        if pos is None:
            x, y, yaw = obs.pose
            pos, quat = (x, y, 0.3), (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
            lin, ang = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
        snap = BodySnapshot(
            t=now,
            q=np.asarray(obs.joint_position, float),
            dq=np.asarray(obs.joint_velocity, float),
            tau=np.asarray(obs.joint_torque, float),
            contact=np.asarray(obs.foot_contact, bool),
            current=float(obs.battery_current),
            voltage=float(obs.battery_voltage),
            pos=np.asarray(pos, float),
            quat=np.asarray(quat, float),
            lin_vel=np.asarray(lin, float),
            ang_vel=np.asarray(ang, float),
        )
        with self._lock:
            if self.snapshot is not None:
                self.energy_j += max(snap.current * snap.voltage, 0.0) * (snap.t - self.snapshot.t)
            self.snapshot = snap
            if obs.rgb is not None and (self.frame is None or obs.rgb_t != self._frame_sim_t):
                self._frame_sim_t = obs.rgb_t
                self.frame = Frame(now, obs.rgb)


def serve(
    cfg: Config,
    *,
    port: int = 0,
    cert_dir: Path | None = None,
    username: str,
    password: str,
    scenario: str = "flat",
    seed: int = 0,
) -> None:
    """Run the emulator until Ctrl-C, SIGTERM or SIGHUP: print its address and CA path first, then serve."""
    check_port(port)  # before anything starts
    stop = threading.Event()

    def _on_signal(signum, frame):
        stop.set()

    emu = SpotEmulator(
        cfg, username=username, password=password, port=port, cert_dir=cert_dir, scenario=scenario, seed=seed
    )
    emu.start()
    previous = {}
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        try:
            previous[sig] = signal.signal(sig, _on_signal)
        except ValueError:  # not the main thread: the caller stops us
            pass
    try:
        print(f"address: {emu.address}", flush=True)
        print(f"ca_cert: {emu.ca_cert}", flush=True)
        source = IMAGE_SOURCE if emu.camera_enabled else "null"
        print(
            "connect: amco navigate --backend spot "
            f"--set backend.spot.hostname={emu.host} --set backend.spot.port={emu.port} "
            f"--set backend.spot.ca_cert={emu.ca_cert} --set backend.spot.image_source={source}",
            flush=True,
        )
        while not stop.wait(0.25):
            if emu.error is not None:
                break
    finally:
        rtf = emu.real_time_factor
        emu.stop()
        for sig, handler in previous.items():
            signal.signal(sig, handler)
        print(f"spot-emulator: stopped ({emu.steps} body steps, real-time factor {rtf:.2f})", flush=True)
    if emu.error is not None:
        raise RobotError(f"spot-emulator: the simulated body failed ({type(emu.error).__name__}: {emu.error})")
