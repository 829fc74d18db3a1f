"""The Spot backend: ``reset`` connects and stands the robot, ``step`` sends one velocity command and
reads RobotState, ``close`` stops, sits and returns the lease (docs/spot.md).

Safety rests on the robot, not on this process: every velocity command carries an end time
``backend.spot.command_timeout_s`` ahead (converted to robot time through time-sync), so a robot
that stops hearing from us stops by itself. On top of that ``step`` sends zero velocity whenever
RobotState has not advanced for ``backend.spot.stale_s``, and raises ``RobotError`` (exit code 3)
on a lost link, a lost lease, an E-stop or motors that went off.

Why one module of ~670 lines: connecting, commanding and releasing a real robot share one set of
clients, one lease and one interrupt-safe close; every path that can move the robot is in this file,
so a reviewer checks the safety of the whole backend in one place.
"""

from __future__ import annotations

import glob
import logging
import math
import os
import threading
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from amco_cli.core.backend import BackendBase
from amco_cli.core.config import Config
from amco_cli.core.datatypes import JOINT_NAMES, LEGS, Command, Gait, Observation
from amco_cli.core.errors import RobotError, UsageError, short_repr

from .limits import LIMITS

_LOG = logging.getLogger("amco.spot")

USERNAME_ENV = "BOSDYN_CLIENT_USERNAME"
PASSWORD_ENV = "BOSDYN_CLIENT_PASSWORD"
#: Locomotion hint of each gait (bosdyn.api.spot.LocomotionHint names).
HINTS: dict[Gait, str] = {Gait.TROT: "HINT_TROT", Gait.CRAWL: "HINT_CRAWL", Gait.AMBLE: "HINT_AMBLE"}
_TLS_MARKERS = ("certificate verify failed", "certificate_verify_failed", "handshake failed", "ssl_error_ssl")


def _bosdyn():
    """The bosdyn-client modules, or a one-line hint to install the ``spot`` extra."""
    try:
        import bosdyn.client as client
        from bosdyn.api import estop_pb2, image_pb2, robot_state_pb2
        from bosdyn.api.spot import robot_command_pb2 as spot_command_pb2
        from bosdyn.client import auth as auth_mod
        from bosdyn.client import exceptions, frame_helpers, lease, power, robot_command, time_sync
        from bosdyn.client.estop import EstopClient
        from bosdyn.client.image import ImageClient, build_image_request
        from bosdyn.client.robot_state import RobotStateClient
    except ImportError as exc:
        raise UsageError(f"the spot backend needs bosdyn-client: pip install 'amco[spot]' ({exc})") from None
    return {
        "client": client,
        "estop_pb2": estop_pb2,
        "image_pb2": image_pb2,
        "robot_state_pb2": robot_state_pb2,
        "spot_command_pb2": spot_command_pb2,
        "exceptions": exceptions,
        "frame_helpers": frame_helpers,
        "lease": lease,
        "power": power,
        "robot_command": robot_command,
        "time_sync": time_sync,
        "auth": auth_mod,
        "EstopClient": EstopClient,
        "ImageClient": ImageClient,
        "build_image_request": build_image_request,
        "RobotStateClient": RobotStateClient,
    }


def decode_image(image: Any, image_pb2: Any) -> np.ndarray | None:
    """An ``bosdyn.api.Image`` as H×W×3 uint8 RGB (JPEG, or raw RGB / RGBA / greyscale); None if not a picture."""
    import cv2

    fmt, pix = image.format, image.pixel_format
    data = np.frombuffer(image.data, dtype=np.uint8)
    if fmt == image_pb2.Image.FORMAT_JPEG:
        bgr = cv2.imdecode(data, cv2.IMREAD_COLOR)
        return None if bgr is None else cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
    if fmt != image_pb2.Image.FORMAT_RAW:
        return None
    rows, cols = int(image.rows), int(image.cols)
    channels = {
        image_pb2.Image.PIXEL_FORMAT_RGB_U8: 3,
        image_pb2.Image.PIXEL_FORMAT_RGBA_U8: 4,
        image_pb2.Image.PIXEL_FORMAT_GREYSCALE_U8: 1,
    }.get(pix)
    if channels is None or data.size != rows * cols * channels:
        return None
    arr = data.reshape(rows, cols, channels)
    if channels == 1:
        return np.repeat(arr, 3, axis=2)
    return np.ascontiguousarray(arr[:, :, :3])


class ExternalCamera:
    """An OpenCV camera (device index, URL or video file) read on a thread; the latest frame and its time."""

    def __init__(self, source: str | int) -> None:
        import cv2

        self.source = source
        src: str | int = int(source) if isinstance(source, str) and source.strip().isdigit() else source
        self._cap = cv2.VideoCapture(src)
        if not self._cap.isOpened():
            self._cap.release()
            raise UsageError(f"backend.spot.external_camera={source!r}: OpenCV cannot open this camera")
        self._is_file = isinstance(src, str) and Path(src).is_file()
        fps = float(self._cap.get(cv2.CAP_PROP_FPS) or 0.0)
        self._frame_period = 1.0 / fps if self._is_file and 0.0 < fps < 1000.0 else (0.1 if self._is_file else 0.0)
        self._lock = threading.Lock()
        self._latest: tuple[np.ndarray, float] | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="amco-spot-camera", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        import cv2

        failures = 0
        while not self._stop.is_set():
            ok, bgr = self._cap.read()
            if not ok or bgr is None:
                if self._is_file:
                    return  # the video ended: keep its last frame
                failures += 1
                if failures == 50:
                    _LOG.warning("external camera %r: no frames", self.source)
                self._stop.wait(0.1)
                continue
            failures = 0
            rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB) if bgr.ndim == 3 else np.repeat(bgr[:, :, None], 3, axis=2)
            with self._lock:
                self._latest = (rgb, time.time())
            if self._frame_period:
                self._stop.wait(self._frame_period)

    def latest(self, wait_s: float = 0.0) -> tuple[np.ndarray | None, float | None]:
        """The newest frame (RGB) and when it was read (local clock); waits up to ``wait_s`` for a first one."""
        deadline = time.monotonic() + wait_s
        while True:
            with self._lock:
                if self._latest is not None:
                    return self._latest
            if time.monotonic() >= deadline:
                return None, None
            time.sleep(0.01)

    def close(self) -> None:
        self._stop.set()
        self._thread.join(2.0)
        self._cap.release()


class SpotBackend(BackendBase):
    """Boston Dynamics Spot through bosdyn-client; one ``step`` is ``backend.spot.period_s`` of real time."""

    #: every velocity is clipped here (``_send_velocity``, to ``limits()``), also for a SpotBackend made directly
    #: rather than by ``load_backend``: the gate (amco_cli.core.motion_gate) leaves this backend as it is, so a
    #: command is clipped once, here (docs/safety.md)
    enforces_limits = True

    def __init__(self, config: Config) -> None:
        self.cfg = config
        sc = config.backend.spot
        self.sc = sc
        sc.validate()  # the hard limits (config.py), again: a program may have changed the section
        self.period_s = float(sc.period_s)
        self.where = f"{sc.hostname or '?'}:{sc.port or 443}"
        self._b: dict[str, Any] | None = None
        self._robot = None
        self._keepalive = None
        self._lease_client = None
        self._cmd = None
        self._state_client = None
        self._image_client = None
        self._image_request = None
        self._camera: ExternalCamera | None = None
        self._lease_error: BaseException | None = None
        self._keepalive_stop = threading.Event()
        self._closed = True
        self._connected = False  # authenticated at least once: later RPC failures are a lost link
        self._tick = 0.0
        self._last_acq: tuple[int, int] | None = None
        self._last_new_state = 0.0
        self._rgb: np.ndarray | None = None
        self._rgb_t: float | None = None
        self._image_failures = 0
        self._sent = (0.0, 0.0)
        self.command_rtt_s: list[float] = []  # round trip of every velocity command (s)
        self.state_rtt_s: list[float] = []  # round trip of every RobotState read (s)
        self.stale_stops = 0  # zero-velocity commands sent because RobotState went stale
        self.refused_commands = 0  # commands with a non-finite velocity, refused (zero velocity sent instead)
        self.close_s: float | None = None  # how long the last close() took

    # ---- errors ---------------------------------------------------------------------------------
    def _fault(self, exc: BaseException, doing: str) -> RobotError:
        """A one-line RobotError for a bosdyn exception raised while ``doing``."""
        b = self._b or _bosdyn()
        bx, lease, rc = b["exceptions"], b["lease"], b["robot_command"]
        where, timeout = self.where, self.sc.command_timeout_s
        if isinstance(exc, b["auth"].TemporarilyLockedOutError):
            return RobotError(
                f"Spot at {where} locked logins out after too many wrong passwords; wait, then check "
                f"{PASSWORD_ENV} for user {short_repr(os.environ.get(USERNAME_ENV, ''))}"
            )
        if isinstance(exc, b["auth"].InvalidLoginError):
            user = short_repr(os.environ.get(USERNAME_ENV, ""))  # bounded: a 10 kB name is not echoed (issue 45)
            return RobotError(f"authentication failed for user {user} on Spot at {where}")
        if isinstance(exc, bx.LeaseUseError):
            r = exc.lease_use_result
            owner = r.owner.client_name or "another client"
            status = type(r).Status.Name(r.status)
            if status in ("STATUS_OLDER", "STATUS_WRONG_EPOCH"):
                return RobotError(f"Spot at {where}: the body lease was taken by {owner} while {doing}; AMCO stopped")
            return RobotError(f"Spot at {where}: the body lease is not valid ({status}) while {doing}; AMCO stopped")
        if isinstance(exc, lease.LeaseNotOwnedByWallet | lease.NoSuchLease):
            owner = ""
            state = getattr(exc, "lease_state", None)
            if state is not None and state.lease_owner is not None and state.lease_owner.client_name:
                owner = f" by {state.lease_owner.client_name}"
            return RobotError(f"Spot at {where}: the body lease was taken{owner} while {doing}; AMCO stopped")
        if isinstance(exc, lease.ResourceAlreadyClaimedError):
            owner = exc.response.lease_owner.client_name or "another client"
            return RobotError(
                f"Spot at {where}: the body lease is held by {owner} (user {exc.response.lease_owner.user_name!r}); "
                "return it (or take it from that client) before driving"
            )
        if isinstance(exc, b["power"].EstoppedError) or isinstance(exc, rc.NotPoweredOnError):
            detail = self._estop_detail()
            if detail:
                return RobotError(f"Spot at {where} is E-stopped ({detail}); motors are off")
            return RobotError(f"Spot at {where}: motors are off while {doing}")
        if isinstance(exc, b["time_sync"].TimeSyncError):
            return RobotError(f"Spot at {where}: no time-sync while {doing} ({type(exc).__name__})")
        if isinstance(exc, bx.RpcError):
            text = f"{exc} {getattr(exc, 'error', '')}"
            err = getattr(exc, "error", None)
            if err is not None and hasattr(err, "debug_error_string"):
                try:
                    text += " " + str(err.debug_error_string())
                except Exception:  # a grpc error without a debug string
                    pass
            low = text.lower()
            if isinstance(exc, bx.InvalidClientCertificateError | bx.NonexistentAuthorityError) or any(
                m in low for m in _TLS_MARKERS
            ):
                ca = self.sc.ca_cert or "the Boston Dynamics robot CA shipped with bosdyn-client"
                return RobotError(
                    f"Spot at {where}: TLS handshake failed, the robot's certificate is not trusted by {ca} "
                    "(backend.spot.ca_cert); connection refused"
                )
            if isinstance(exc, bx.UnauthenticatedError):
                return RobotError(f"Spot at {where}: the robot rejected our user token while {doing}")
            if not self._connected:
                return RobotError(
                    f"cannot reach Spot at {where} while {doing} ({type(exc).__name__}): "
                    "check backend.spot.hostname / port and that the robot is on"
                )
            if isinstance(exc, bx.TimedOutError):
                how = f"no answer within {self.sc.rpc_timeout_s:g} s"
            else:
                how = "connection refused or closed"
            return RobotError(
                f"lost the link to Spot at {where} while {doing} ({how}: {type(exc).__name__}); "
                f"the robot stops by itself within {timeout:g} s"
            )
        if isinstance(exc, bx.ResponseError):
            return RobotError(f"Spot at {where} refused {doing}: {type(exc).__name__}: {exc.error_message}")
        return RobotError(f"Spot at {where}: {doing} failed ({type(exc).__name__}: {exc})")

    def _estop_detail(self) -> str:
        """What holds the E-stop, from RobotState (empty if not E-stopped or unknown)."""
        if self._state_client is None:
            return ""
        try:
            st = self._state_client.get_robot_state(timeout=self.sc.rpc_timeout_s)
        except Exception:  # the link may be gone too
            return ""
        return self._estopped(st)

    def _estopped(self, st: Any) -> str:
        rs = self._b["robot_state_pb2"]
        stopped = [
            f"{e.name}" + (f": {e.state_description}" if e.state_description else "")
            for e in st.estop_states
            if e.state == rs.EStopState.STATE_ESTOPPED
        ]
        return "; ".join(stopped)

    # ---- episode ----------------------------------------------------------------------------------
    def reset(
        self, scenario: str | None = None, seed: int = 0, options: Mapping[str, Any] | None = None
    ) -> Observation:
        """Connect, authenticate, time-sync, acquire the lease, power on and stand; the first observation.

        ``scenario`` and ``seed`` mean nothing to a real robot and are ignored.
        """
        del scenario, seed, options
        if not self._closed:
            self.close()
        self._closed = False
        self._keepalive_stop = threading.Event()
        self._lease_error = None
        try:
            self._connect()
            self._stand()
            self._tick = time.monotonic()
            self._last_new_state = self._tick
            self._last_acq = None
            if self._image_request is not None:
                rpc = self.sc.connect_timeout_s
                self._take_image(self._image_client.get_image_async([self._image_request], timeout=rpc))
            return self._observe(stale=False)
        except BaseException:
            self.close()
            raise

    def _connect(self) -> None:
        sc = self.sc
        if not sc.hostname:
            raise UsageError("config key 'backend.spot.hostname' is empty: set it to the robot's address")
        user, password = os.environ.get(USERNAME_ENV, ""), os.environ.get(PASSWORD_ENV, "")
        if not user or not password:
            raise UsageError(f"Spot credentials come from the environment: set {USERNAME_ENV} and {PASSWORD_ENV}")
        cert_glob = None
        if sc.ca_cert:
            ca = Path(sc.ca_cert).expanduser()
            if not ca.is_file():
                raise UsageError(f"config key 'backend.spot.ca_cert': {ca} is not a file")
            from .certs import check_ca_cert

            check_ca_cert(ca)  # not PEM: one line naming the file, not gRPC's "cannot reach Spot" after its log noise
            cert_glob = glob.escape(str(ca))
        b = self._b = _bosdyn()
        client = b["client"]
        sdk = client.create_standard_sdk("amco", cert_resource_glob=cert_glob)
        robot = sdk.create_robot(sc.hostname)
        if sc.port:
            robot.update_secure_channel_port(sc.port)
        self._robot = robot
        timeout = sc.connect_timeout_s
        try:
            robot.authenticate(user, password, timeout=timeout)
        except Exception as exc:
            raise self._fault(exc, "authenticating") from None
        del password
        self._connected = True
        try:
            robot.start_time_sync()
            robot.time_sync.wait_for_sync(timeout_sec=timeout)
        except Exception as exc:
            raise self._fault(exc, "time-syncing") from None
        self._state_client = robot.ensure_client(b["RobotStateClient"].default_service_name)
        try:
            status = robot.ensure_client(b["EstopClient"].default_service_name).get_status(timeout=timeout)
        except Exception as exc:
            raise self._fault(exc, "reading the E-stop") from None
        if status.stop_level != b["estop_pb2"].ESTOP_LEVEL_NONE:
            detail = status.stop_level_details or "stop level " + str(status.stop_level)
            raise RobotError(f"Spot at {self.where} is E-stopped ({detail}); release the E-stop before driving")
        lease_client = self._lease_client = robot.ensure_client(b["lease"].LeaseClient.default_service_name)
        try:
            self._keepalive = b["lease"].LeaseKeepAlive(
                lease_client,
                must_acquire=True,
                return_at_exit=False,  # close() returns it, quietly when the link is gone
                warnings=False,
                rpc_interval_seconds=1.0,
                keep_running_cb=lambda: not self._keepalive_stop.is_set(),
                on_failure_callback=self._on_lease_failure,
            )
        except Exception as exc:
            raise self._fault(exc, "acquiring the lease") from None
        self._cmd = robot.ensure_client(b["robot_command"].RobotCommandClient.default_service_name)
        if sc.image_source:
            try:
                self._image_client = robot.ensure_client(b["ImageClient"].default_service_name)
                sources = [s.name for s in self._image_client.list_image_sources(timeout=timeout)]
            except b["client"].robot.UnregisteredServiceError:
                sources = []  # the robot runs no image service
            except Exception as exc:
                raise self._fault(exc, "listing image sources") from None
            if sc.image_source not in sources:
                raise UsageError(
                    f"config key 'backend.spot.image_source': the robot has no source {sc.image_source!r} "
                    f"(it has: {', '.join(sources) or 'none'})"
                )
            self._image_request = b["build_image_request"](
                sc.image_source, quality_percent=90, image_format=b["image_pb2"].Image.FORMAT_JPEG
            )
        elif sc.external_camera is not None:
            self._camera = ExternalCamera(sc.external_camera)

    def _on_lease_failure(self, exc: BaseException) -> None:
        lease = self._b["lease"]
        if isinstance(exc, self._b["exceptions"].LeaseUseError | lease.LeaseNotOwnedByWallet | lease.NoSuchLease):
            self._lease_error = exc

    def _stand(self) -> None:
        b, timeout = self._b, self.sc.connect_timeout_s
        try:
            self._robot.power_on(timeout_sec=timeout, update_frequency=10.0, timeout=timeout)
        except Exception as exc:
            raise self._fault(exc, "powering on") from None
        try:
            b["robot_command"].blocking_stand(self._cmd, timeout_sec=timeout, update_frequency=10.0)
        except Exception as exc:
            raise self._fault(exc, "standing up") from None
        if self._camera is not None:
            self._camera.latest(wait_s=2.0)

    def step(self, command: Command) -> Observation:
        """Send ``command`` (zero velocity if RobotState is stale), wait out the period, read the robot."""
        if self._cmd is None or self._closed:
            raise UsageError("call reset() before step()")
        if self._lease_error is not None:
            raise self._fault(self._lease_error, "keeping the lease")
        v, w = float(command.v), float(command.omega)
        if not (math.isfinite(v) and math.isfinite(w)):
            self.refused_commands += 1
            self._send_velocity(0.0, 0.0, command.gait)
            raise RobotError(
                f"Spot at {self.where}: refused a non-finite velocity command (v={v}, omega={w}); "
                "sent zero velocity instead"
            )
        stale = time.monotonic() - self._last_new_state > self.sc.stale_s
        self._send_velocity(0.0 if stale else v, 0.0 if stale else w, command.gait)
        image_future = None
        if self._image_request is not None:
            image_future = self._image_client.get_image_async([self._image_request], timeout=self.sc.rpc_timeout_s)
        target = self._tick + self.period_s
        now = time.monotonic()
        if target > now:
            time.sleep(target - now)
        else:
            target = now
        self._tick = target
        if image_future is not None:
            self._take_image(image_future)
        obs = self._observe(stale=stale)
        obs.extra.update({"sent_v": self._sent[0], "sent_omega": self._sent[1]})
        return obs

    def limits(self) -> tuple[float, float]:
        """(v_max, omega_max) every command is held to: the configured limits, never beyond Spot's hard limits
        (limits.LIMITS, the plugin's declaration); a limit that is not a positive finite number (a section changed
        after validation) is 0."""

        def cap(value: float, hard: float) -> float:
            value = float(value)
            return min(value, hard) if math.isfinite(value) and value > 0.0 else 0.0

        return cap(self.sc.v_max, LIMITS.v_max), cap(self.sc.omega_max, LIMITS.omega_max)

    def _send_velocity(self, v: float, w: float, gait: Gait) -> None:
        """One velocity command, the only way a velocity leaves this backend: a non-finite value becomes 0,
        both are clipped to ``limits()``, which also go out as the mobility params' ``vel_limit``."""
        b = self._b
        rc, spot = b["robot_command"], b["spot_command_pb2"]
        params = rc.RobotCommandBuilder.mobility_params(locomotion_hint=spot.LocomotionHint.Value(HINTS[Gait(gait)]))
        v_max, omega_max = self.limits()
        v = float(np.clip(v, -v_max, v_max)) if math.isfinite(v) else 0.0
        w = float(np.clip(w, -omega_max, omega_max)) if math.isfinite(w) else 0.0
        lim = params.vel_limit
        lim.max_vel.linear.x, lim.max_vel.linear.y, lim.max_vel.angular = v_max, v_max, omega_max
        lim.min_vel.linear.x, lim.min_vel.linear.y, lim.min_vel.angular = -v_max, -v_max, -omega_max
        cmd = rc.RobotCommandBuilder.synchro_velocity_command(v_x=v, v_y=0.0, v_rot=w, params=params)
        t0 = time.monotonic()
        try:
            self._cmd.robot_command(
                cmd, end_time_secs=time.time() + self.sc.command_timeout_s, timeout=self.sc.rpc_timeout_s
            )
        except Exception as exc:
            raise self._fault(exc, "sending a velocity command") from None
        self.command_rtt_s.append(time.monotonic() - t0)
        self._sent = (v, w)

    def _take_image(self, future: Any) -> None:
        try:
            responses = future.result(timeout=self.sc.rpc_timeout_s)
            r = responses[0]
            rgb = decode_image(r.shot.image, self._b["image_pb2"])
            if rgb is None:
                raise ValueError(f"cannot decode image format {r.shot.image.format}/{r.shot.image.pixel_format}")
            self._rgb = rgb
            self._rgb_t = self._local(r.shot.acquisition_time)
            self._image_failures = 0
        except Exception as exc:  # a missed frame is not a lost robot; the state read decides that
            self._image_failures += 1
            if self._image_failures in (1, 50):
                _LOG.warning("Spot image %r: %s: %s", self.sc.image_source, type(exc).__name__, exc)

    def _local(self, robot_timestamp: Any) -> float:
        return self._robot.time_sync.get_robot_time_converter().local_seconds_from_robot_timestamp(robot_timestamp)

    def _observe(self, stale: bool) -> Observation:
        b = self._b
        t0 = time.monotonic()
        try:
            st = self._state_client.get_robot_state(timeout=self.sc.rpc_timeout_s)
        except Exception as exc:
            raise self._fault(exc, "reading RobotState") from None
        self.state_rtt_s.append(time.monotonic() - t0)
        estop = self._estopped(st)
        if estop:
            raise RobotError(f"Spot at {self.where} was E-stopped ({estop}); motors are off")
        rs = b["robot_state_pb2"]
        if st.power_state.motor_power_state != rs.PowerState.MOTOR_POWER_STATE_ON:
            name = rs.PowerState.MotorPowerState.Name(st.power_state.motor_power_state)
            raise RobotError(f"Spot at {self.where}: motors are no longer powered ({name})")
        try:
            lease_state = self._robot.lease_wallet.get_lease_state()
        except b["lease"].NoSuchLease:
            raise RobotError(f"Spot at {self.where}: AMCO no longer holds the body lease; AMCO stopped") from None
        if lease_state.lease_status != b["lease"].LeaseState.Status.SELF_OWNER:
            who = lease_state.lease_owner.client_name if lease_state.lease_owner is not None else "another client"
            raise RobotError(f"Spot at {self.where}: the body lease was taken by {who}; AMCO stopped")
        ks = st.kinematic_state
        acq = (ks.acquisition_timestamp.seconds, ks.acquisition_timestamp.nanos)
        now = time.monotonic()
        if acq != self._last_acq:
            self._last_acq = acq
            self._last_new_state = now
        elif now - self._last_new_state > self.sc.stale_s:
            if not stale:  # it just went stale: stop now rather than at the next step
                self._send_velocity(0.0, 0.0, Gait.TROT)
            stale = True
        if stale:
            self.stale_stops += 1
        return self._to_observation(st, stale)

    def _to_observation(self, st: Any, stale: bool) -> Observation:
        ks = st.kinematic_state
        joints = {j.name: j for j in ks.joint_states}
        missing = [n for n in JOINT_NAMES if n not in joints]
        if missing:
            raise RobotError(f"Spot at {self.where}: RobotState lacks joints {', '.join(missing)}")
        q = np.array([joints[n].position.value for n in JOINT_NAMES])
        dq = np.array([joints[n].velocity.value for n in JOINT_NAMES])
        load = np.array([joints[n].load.value for n in JOINT_NAMES])
        contact_made = self._b["robot_state_pb2"].FootState.CONTACT_MADE
        contact = np.array([f.contact == contact_made for f in st.foot_state][: len(LEGS)], dtype=bool)
        if contact.size < len(LEGS):
            contact = np.concatenate([contact, np.zeros(len(LEGS) - contact.size, dtype=bool)])
        if st.battery_states:
            current, voltage = st.battery_states[0].current.value, st.battery_states[0].voltage.value
        else:
            current, voltage = math.nan, math.nan
        try:
            odom_t_body = self._b["frame_helpers"].get_odom_tform_body(ks.transforms_snapshot)
        except Exception as exc:
            raise RobotError(f"Spot at {self.where}: no odom → body transform in RobotState ({exc})") from None
        pose = (float(odom_t_body.x), float(odom_t_body.y), float(odom_t_body.rot.to_yaw()))
        r = odom_t_body.rot  # roll and pitch of the body in the odometry frame (the route's camera projection)
        attitude = (float(math.atan2(2.0 * (r.w * r.x + r.y * r.z), 1.0 - 2.0 * (r.x * r.x + r.y * r.y))),
                    float(math.asin(max(-1.0, min(1.0, 2.0 * (r.w * r.y - r.z * r.x))))))
        if self._camera is not None:
            self._rgb, self._rgb_t = self._camera.latest()
        return Observation(
            t=self._local(ks.acquisition_timestamp),
            joint_position=q,
            joint_velocity=dq,
            joint_torque=load,
            foot_contact=contact,
            battery_current=float(current),
            battery_voltage=float(voltage),
            pose=pose,
            rgb=self._rgb,
            rgb_t=self._rgb_t,
            extra={"stale": stale},
            attitude=attitude,
        )

    def close(self) -> None:
        """Stop, sit (and power off the motors if ``power_off_on_close``), return the lease, disconnect.

        Idempotent, and bounded: every call has a timeout (``rpc_timeout_s``; the sit / power off
        ``CLOSE_POWER_OFF_S``; background threads ``CLOSE_JOIN_S``, after the channels are closed), so a dead
        or hung link cannot hold it up. The full-body stop goes out first. An interrupt (Ctrl-C, or SIGTERM /
        SIGHUP turned into one) that arrives while closing does not cut it short: the stop, power off and
        lease return are what the interrupt asked for, so the interrupted step is done again, the rest still
        run, and the interrupt is logged, not raised.
        """
        if self._closed:
            return
        self._closed = True
        self._connected = False
        t0 = time.monotonic()
        b, robot, rpc = self._b, self._robot, self.sc.rpc_timeout_s
        link = {"ok": self._cmd is not None}

        def stop() -> None:
            try:
                self._cmd.robot_command(b["robot_command"].RobotCommandBuilder.stop_command(), timeout=rpc)
            except Exception as exc:
                link["ok"] = isinstance(exc, b["exceptions"].ResponseError)  # refused, but the robot answered
                raise

        def sit_or_power_off() -> None:
            limit = CLOSE_POWER_OFF_S
            try:
                if self.sc.power_off_on_close:
                    robot.power_off(cut_immediately=False, timeout_sec=limit, update_frequency=10.0, timeout=rpc)
                else:
                    b["robot_command"].blocking_sit(self._cmd, timeout_sec=limit, update_frequency=10.0)
            except b["robot_command"].NotPoweredOnError:
                # not standing on powered motors (still powering on, say): nothing to sit down, so cutting
                # the motors is safe, and it keeps a half powered-on robot from finishing the job by itself
                robot.power_off(cut_immediately=True, timeout_sec=limit, update_frequency=10.0, timeout=rpc)

        def return_lease() -> None:
            self._keepalive_stop.set()  # the keep-alive thread ends at its next check-in
            self._lease_client.return_lease(robot.lease_wallet.get_lease(), timeout=rpc)

        if link["ok"]:
            self._close_step("stop", stop)
        if link["ok"] and self._lease_error is None:
            self._close_step("sit / power off", sit_or_power_off)
            if self._keepalive is not None:
                self._close_step("return the lease", return_lease)
        self._keepalive_stop.set()
        keepalive, self._keepalive = self._keepalive, None
        if self._camera is not None:
            camera, self._camera = self._camera, None
            self._close_step("camera", camera.close)
        # The lease keep-alive and time-sync threads may sit in an RPC to a robot that stopped answering: ask
        # them to end, close the channels (which cancels what is in flight), then wait for both together.
        waiting: list[threading.Event] = []
        if keepalive is not None:
            self._close_step("lease keep-alive", lambda: waiting.append(_in_thread(keepalive.shutdown, "keep-alive")))
        if robot is not None:

            def stop_time_sync() -> None:
                if getattr(robot, "_time_sync_thread", None) is not None:
                    robot.stop_time_sync()

            self._close_step("time-sync", lambda: waiting.append(_in_thread(stop_time_sync, "time-sync")))
            manager = getattr(robot, "_token_manager", None)
            if manager is not None:
                self._close_step("token refresh", manager.stop)
            # the channels too on a thread with the deadline: grpc's channel close blocked for good once, after an
            # interrupt while standing up (test_an_interrupt_while_standing_up_powers_off_and_returns_the_lease, in CI)
            self._close_step("channels", lambda: waiting.append(_in_thread(robot.shutdown, "channels")))
        deadline = time.monotonic() + CLOSE_JOIN_S
        for done in waiting:
            self._close_step("background threads", lambda d=done: d.wait(max(0.0, deadline - time.monotonic())))
        self._robot = self._cmd = self._state_client = self._image_client = self._image_request = None
        self._lease_client = None
        self.close_s = time.monotonic() - t0

    def _close_step(self, what: str, fn: Any, tries: int = 3) -> None:
        """One step of ``close``: its errors are logged (the robot may be gone); an interrupt is logged and the
        step is done again (every step may be repeated: stop, power off, return the lease), up to ``tries``."""
        for _ in range(tries):
            try:
                fn()
            except Exception as exc:
                _LOG.debug("close: %s: %s: %s", what, type(exc).__name__, exc)
            except KeyboardInterrupt:
                _LOG.warning("interrupted while closing (%s): still stopping the robot and returning the lease", what)
                continue
            return


#: close(): the safe power off (sit, then motors off) or the sit may take this long (a robot sits in a few
#: seconds, the emulator in 0.3 s).
CLOSE_POWER_OFF_S = 10.0
#: close(): the lease keep-alive and time-sync threads get this long, together, to finish (after the channels are
#: closed, which cancels their RPCs; they are daemon threads, left behind if they do not).
CLOSE_JOIN_S = 2.0


def _in_thread(fn: Any, name: str) -> threading.Event:
    """Run ``fn`` (a join that could hang) on a daemon thread; the event is set when it has returned."""
    done = threading.Event()

    def run() -> None:
        try:
            fn()
        except Exception as exc:
            _LOG.debug("close: %s: %s: %s", name, type(exc).__name__, exc)
        finally:
            done.set()

    threading.Thread(target=run, name=f"amco-spot-close-{name}", daemon=True).start()
    return done
