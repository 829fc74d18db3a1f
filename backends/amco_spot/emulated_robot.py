"""The emulated Spot robot: its state and the rules every service obeys, without the server or the body's loop.

It behaves like a robot where a client can tell: the token is checked on every call (logins lock out after
repeated failures), commands need the current lease, time-sync and powered motors, an E-stop cuts the motors, a
command past its end time stops the body, a lease holder that goes quiet loses it. The gRPC services
(``services.py``) read and change this state under its one lock; ``SpotEmulator`` (``emulator.py``) adds the
simulated body stepped in real time and the gRPC server, and starts the services on itself. The state and its
rules sit in one class because they are one state machine: one lock and one set of invariants (lease holder,
token, E-stop, power).

Fault hooks for tests: ``freeze_state`` (RobotState stops advancing), ``press_estop`` (a hardware E-stop),
``received`` (every mobility command the robot accepted, in robot time). A second real client can take the lease
or register an E-stop endpoint, as on a robot.
"""

from __future__ import annotations

import copy
import math
import secrets
import threading
import time
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from amco_cli.core.config import Config
from amco_cli.core.datatypes import Command, Gait

#: Name of the emulator's camera in the image service (the simulator's forward RGB camera).
IMAGE_SOURCE = "front_rgb"
ROBOT_SERIAL = "AMCO-EMU-0001"
#: Transitions a robot does not do instantly (seconds).
POWER_ON_S = 0.3
STAND_S = 0.3
SIT_S = 0.3
#: A lease holder that neither retains nor uses its lease this long has lost its link: the robot stops.
LEASE_STALE_S = 5.0
#: Velocity commands must end within this much of now (robot time), as on a robot.
MAX_COMMAND_DURATION_S = 30.0
#: A user token is valid this long after it was issued (the SDK refreshes its token every hour).
TOKEN_LIFETIME_S = 12 * 3600.0
#: A token refreshed away stays valid this much longer (calls already in flight with it), then it is revoked.
TOKEN_REFRESH_GRACE_S = 2.0
#: Wrong logins in a row before logins are locked out; the first lockout, doubled at each further one, up to the cap.
LOGIN_FAILURES_ALLOWED = 5
LOGIN_LOCKOUT_S = 1.0
LOGIN_LOCKOUT_MAX_S = 60.0
BATTERY_WH = 564.0  # Spot's battery capacity
#: Where the vision frame sits in odom (a robot's vision and odom frames drift apart; here a fixed offset).
VISION_T_ODOM = (1.5, -0.75, 0.3)  # x, y, yaw

_HINT_GAITS: dict[str, Gait] = {
    "HINT_AUTO": Gait.TROT,
    "HINT_TROT": Gait.TROT,
    "HINT_SPEED_SELECT_TROT": Gait.TROT,
    "HINT_AUTO_TROT": Gait.TROT,
    "HINT_JOG": Gait.TROT,
    "HINT_CRAWL": Gait.CRAWL,
    "HINT_SPEED_SELECT_CRAWL": Gait.CRAWL,
    "HINT_AMBLE": Gait.AMBLE,
    "HINT_SPEED_SELECT_AMBLE": Gait.AMBLE,
    "HINT_AUTO_AMBLE": Gait.AMBLE,
}


def gait_of_hint(hint_name: str) -> Gait | None:
    """The simulated gait a locomotion hint asks for (None: a hint the body cannot do, e.g. HINT_HOP)."""
    if hint_name in ("HINT_UNKNOWN", ""):
        return Gait.TROT
    return _HINT_GAITS.get(hint_name)


@dataclass(frozen=True)
class ReceivedCommand:
    """A mobility command the robot accepted (robot clock; velocities already limited)."""

    t: float
    kind: str  # velocity | stand | sit | stop | freeze | safe_power_off
    vx: float = 0.0
    vy: float = 0.0
    vrot: float = 0.0
    hint: str = ""
    end_time: float | None = None
    client: str = ""


@dataclass
class ActiveCommand:
    """The robot command being executed (a newer one overrides it)."""

    id: int
    kind: str
    issued: float
    end_time: float | None = None
    vx: float = 0.0
    vy: float = 0.0
    vrot: float = 0.0
    gait: Gait = Gait.TROT
    body: str = "synchro"  # synchro | full_body


@dataclass
class BodySnapshot:
    """One reading of the simulated body, stamped in robot time."""

    t: float
    q: np.ndarray
    dq: np.ndarray
    tau: np.ndarray
    contact: np.ndarray
    current: float
    voltage: float
    pos: np.ndarray  # (3,) odom
    quat: np.ndarray  # (4,) x, y, z, w
    lin_vel: np.ndarray  # (3,) odom
    ang_vel: np.ndarray  # (3,) odom


@dataclass
class Frame:
    """The latest camera frame, with encodings made on request and kept."""

    t: float  # robot time it was taken
    rgb: np.ndarray
    encoded: dict[tuple, bytes] = field(default_factory=dict)


@dataclass
class Token:
    """A user token this robot issued: whose, from which login (refreshes keep it), and until when it is valid."""

    user: str
    session: int
    expires: float  # time.monotonic()


@dataclass
class EstopSlot:
    """One endpoint of the E-stop configuration and what it last asserted."""

    role: str
    name: str = ""
    unique_id: str = ""
    timeout_s: float = 10.0
    cut_power_timeout_s: float | None = None
    level: int = 1  # ESTOP_LEVEL_CUT until it checks in
    last_ok: float | None = None
    challenge: int | None = None


class EmulatedRobot:
    """The robot's state and rules (auth, time-sync, lease, E-stop, power, mobility, the body's last reading)."""

    def __init__(
        self,
        cfg: Config,
        *,
        username: str,
        password: str,
        clock_skew_s: float = 2.5,
        token_lifetime_s: float = TOKEN_LIFETIME_S,
        token_refresh_grace_s: float = TOKEN_REFRESH_GRACE_S,
        login_failures_allowed: int = LOGIN_FAILURES_ALLOWED,
        login_lockout_s: float = LOGIN_LOCKOUT_S,
    ) -> None:
        if not username or not password:
            raise ValueError("the emulator needs a username and a password to accept")
        self.cfg = copy.deepcopy(cfg)
        # Spot has no lidar: one beam keeps the simulator's ray casts out of the emulator's CPU budget.
        self.cfg.backend.pybullet.lidar_beams = 1
        self.username = username
        self._password = password
        self.clock_skew_s = float(clock_skew_s)
        self.camera_enabled = self.cfg.backend.pybullet.camera_hz > 0
        self._lock = threading.RLock()
        self._init_auth(token_lifetime_s, token_refresh_grace_s, login_failures_allowed, login_lockout_s)
        self._init_controls()
        self._init_body()

    def _init_auth(
        self, token_lifetime_s: float, token_refresh_grace_s: float, login_failures_allowed: int, login_lockout_s: float
    ) -> None:
        """No token issued and no login failed yet, with the token lifetimes and the lockout rules the robot keeps."""
        self._tokens: dict[str, Token] = {}
        self._sessions = 0
        self.token_lifetime_s = float(token_lifetime_s)
        self.token_refresh_grace_s = float(token_refresh_grace_s)
        self.login_failures_allowed = int(login_failures_allowed)
        self.login_lockout_s = float(login_lockout_s)
        self._login_failures = 0
        self._lockout = self.login_lockout_s  # the next lockout's length
        self._locked_until = 0.0
        self.login_attempts = {"ok": 0, "invalid": 0, "locked": 0}

    def _init_controls(self) -> None:
        """A robot as it boots: no clock synced, no lease taken, no E-stop endpoint, motors off, no command."""
        # time-sync: clock identifier → (rtt ns, skew ns) samples
        self._clocks: dict[str, deque] = {}
        # lease (resource "body")
        self.lease_epoch = secrets.token_hex(8)
        self.lease_seq = 0
        self.lease_owner: tuple[str, str] | None = None  # (client_name, user_name)
        self.lease_session: int | None = None  # the login whose client holds the lease
        self.lease_last_use = 0.0
        self.lease_stale = False
        # estop
        self.estop_config_id = 1
        self.estop_slots: list[EstopSlot] = []
        self.hardware_estop = False
        # power and mobility
        self.motors = "off"  # off | powering_on | on
        self._motors_on_at = 0.0
        self._motors_off_at: float | None = None
        self._power_commands: dict[int, str] = {}
        self.standing = False
        self._transition_until = 0.0
        self._next_id = 1
        self.active: ActiveCommand | None = None
        self._received: list[ReceivedCommand] = []
        self.executing = Command.stop()

    def _init_body(self) -> None:
        """No reading of the body yet: no snapshot, no frame, nothing served or spent."""
        self.snapshot: BodySnapshot | None = None
        self.frame: Frame | None = None
        self._frame_sim_t: float | None = None
        self.rpc_counts: dict[str, int] = {}
        self._frozen: BodySnapshot | None = None
        self._frozen_state = None  # the RobotState proto served while frozen
        self.energy_j = 0.0

    def robot_now(self) -> float:
        """The robot's clock (seconds since the epoch); it runs ``clock_skew_s`` ahead of this machine's."""
        return time.time() + self.clock_skew_s


    # ---- fault hooks (tests) -----------------------------------------------------------------
    def freeze_state(self, frozen: bool = True) -> None:
        """Serve the same RobotState (same acquisition time) until unfrozen, as a stalled state service would."""
        with self._lock:
            self._frozen = self.snapshot if frozen else None
            self._frozen_state = None

    def press_estop(self, pressed: bool = True) -> None:
        """Press (or release) the robot's hardware E-stop: motors are cut at once."""
        with self._lock:
            self.hardware_estop = pressed
            self._apply_safety(self.robot_now())

    def received(self) -> list[ReceivedCommand]:
        """Every mobility command accepted so far, oldest first."""
        with self._lock:
            return list(self._received)

    def status(self) -> dict[str, object]:
        """What the robot is doing now (for tests and the emulator's own log)."""
        with self._lock:
            snap = self.snapshot
            return {
                "motors": self.motors,
                "standing": self.standing,
                "lease_owner": self.lease_owner,
                "estop_level": self.estop_level(),
                "executing": self.executing,
                "pose": None if snap is None else (float(snap.pos[0]), float(snap.pos[1])),
                "speed": None if snap is None else float(np.hypot(snap.lin_vel[0], snap.lin_vel[1])),
            }

    # ---- auth ----------------------------------------------------------------------------------
    def login(self, username: str, password: str) -> tuple[str, str | None]:
        """("ok", a new token) for valid credentials, ("invalid", None) for wrong ones, ("locked", None) while
        logins are locked out: after ``login_failures_allowed`` wrong logins in a row every login (the right one
        too) is refused for ``login_lockout_s``, doubled at each further lockout up to ``LOGIN_LOCKOUT_MAX_S``."""
        with self._lock:
            now = time.monotonic()
            if now < self._locked_until:
                self.login_attempts["locked"] += 1
                return "locked", None
            ok = secrets.compare_digest(username.encode(), self.username.encode()) and secrets.compare_digest(
                password.encode(), self._password.encode()
            )
            if not ok:
                self.login_attempts["invalid"] += 1
                self._login_failures += 1
                if self._login_failures >= self.login_failures_allowed:
                    self._locked_until = now + self._lockout
                    self._lockout = min(2.0 * self._lockout, LOGIN_LOCKOUT_MAX_S)
                    self._login_failures = 0
                return "invalid", None
            self.login_attempts["ok"] += 1
            self._login_failures = 0
            self._lockout = self.login_lockout_s
            self._sessions += 1
            return "ok", self._issue(username, self._sessions, now)

    def _issue(self, user: str, session: int, now: float) -> str:
        for old in [t for t, info in self._tokens.items() if info.expires <= now]:
            del self._tokens[old]
        token = secrets.token_urlsafe(32)
        self._tokens[token] = Token(user, session, now + self.token_lifetime_s)
        return token

    def refresh(self, token: str) -> str | None:
        """A new token (same user, same login) for a valid one; the old one is revoked after
        ``token_refresh_grace_s`` (calls already on their way with it still pass)."""
        with self._lock:
            now = time.monotonic()
            info = self._valid(token, now)
            if info is None:
                return None
            info.expires = min(info.expires, now + self.token_refresh_grace_s)
            return self._issue(info.user, info.session, now)

    def _valid(self, token: str, now: float) -> Token | None:
        info = self._tokens.get(token)
        return info if info is not None and now < info.expires else None

    def user_of(self, token: str) -> str | None:
        """The user a valid token was issued to; None for a token this robot never issued, or expired or revoked."""
        with self._lock:
            info = self._valid(token, time.monotonic())
            return None if info is None else info.user

    def session_of(self, token: str) -> int | None:
        """The login a valid token belongs to (a refreshed token keeps its login's)."""
        with self._lock:
            info = self._valid(token, time.monotonic())
            return None if info is None else info.session

    # ---- time-sync -----------------------------------------------------------------------------
    def new_clock(self) -> str:
        cid = f"{ROBOT_SERIAL}-{secrets.token_hex(6)}"
        with self._lock:
            while len(self._clocks) > 64:
                self._clocks.pop(next(iter(self._clocks)))
            self._clocks[cid] = deque(maxlen=25)
        return cid

    def clock_samples(self, cid: str) -> deque | None:
        with self._lock:
            return self._clocks.get(cid)

    # ---- lease -----------------------------------------------------------------------------------
    def lease_proto(self):
        from bosdyn.api import lease_pb2

        if self.lease_seq == 0:
            return None
        return lease_pb2.Lease(resource="body", epoch=self.lease_epoch, sequence=[self.lease_seq])

    def new_lease(self, client_name: str, user: str, session: int | None = None) -> None:
        """Issue a newer lease of the body to ``client_name`` of login ``session`` (acquire or take)."""
        self.lease_seq += 1
        self.lease_owner = (client_name, user)
        self.lease_session = session
        self.lease_last_use = self.robot_now()
        self.lease_stale = False

    def lease_available(self) -> bool:
        return self.lease_owner is None or self.lease_stale

    def use_lease(self, lease, now: float, session: int | None = None):
        """LeaseUseResult of a request that carries ``lease`` (and keeps a valid holder's lease alive).

        ``session``: the login the request's token belongs to. The current lease is only valid from the
        login it was issued to (``STATUS_INVALID_LEASE`` otherwise): a client that read it through
        ListLeases cannot drive with it; it must take the lease.
        """
        from bosdyn.api import lease_pb2

        result = lease_pb2.LeaseUseResult()
        result.attempted_lease.CopyFrom(lease)
        active = self.lease_proto()
        if active is not None:
            result.previous_lease.CopyFrom(active)
            result.latest_known_lease.CopyFrom(active)
        if self.lease_owner is not None:
            result.owner.client_name, result.owner.user_name = self.lease_owner
        if not lease.resource or not lease.sequence:
            result.status = result.STATUS_INVALID_LEASE
            return result
        if lease.resource != "body":
            result.status = result.STATUS_UNMANAGED
            return result
        if active is None or lease.epoch != self.lease_epoch:
            result.status = result.STATUS_WRONG_EPOCH
            return result
        if lease.sequence[0] < self.lease_seq:
            result.status = result.STATUS_OLDER
            return result
        if lease.sequence[0] > self.lease_seq:  # a lease this robot never issued
            result.status = result.STATUS_INVALID_LEASE
            return result
        if self.lease_owner is None or self.lease_stale:
            result.status = result.STATUS_REVOKED
            return result
        if session is not None and session != self.lease_session:
            result.status = result.STATUS_INVALID_LEASE
            return result
        self.lease_last_use = now
        result.status = result.STATUS_OK
        return result

    def return_lease(self, lease, session: int | None = None) -> bool:
        """Take the lease back from its holder (False: not the active lease, or not the holder's login)."""
        if self.lease_owner is None or lease.epoch != self.lease_epoch or not lease.sequence:
            return False
        if lease.sequence[0] != self.lease_seq:
            return False
        if session is not None and session != self.lease_session:
            return False
        self.lease_owner = None
        self.lease_session = None
        self._stop_motion()
        return True

    # ---- estop -----------------------------------------------------------------------------------
    def estop_level(self) -> int:
        """The system stop level: the most severe of the hardware E-stop and every configured endpoint."""
        from bosdyn.api import estop_pb2

        now = self.robot_now()
        levels = [estop_pb2.ESTOP_LEVEL_CUT] if self.hardware_estop else []
        for s in self.estop_slots:
            levels.append(self.slot_level(s, now))
        return min(levels) if levels else estop_pb2.ESTOP_LEVEL_NONE

    @staticmethod
    def slot_level(slot: EstopSlot, now: float) -> int:
        from bosdyn.api import estop_pb2

        if not slot.unique_id or slot.last_ok is None:
            return estop_pb2.ESTOP_LEVEL_CUT
        if now - slot.last_ok > slot.timeout_s:
            return estop_pb2.ESTOP_LEVEL_CUT
        return slot.level

    def estop_details(self) -> str:
        from bosdyn.api import estop_pb2

        now = self.robot_now()
        parts = []
        if self.hardware_estop:
            parts.append("hardware E-stop pressed")
        for s in self.estop_slots:
            lvl = self.slot_level(s, now)
            if lvl != estop_pb2.ESTOP_LEVEL_NONE:
                why = (
                    "not registered"
                    if not s.unique_id
                    else ("timed out" if s.last_ok is None or now - s.last_ok > s.timeout_s else "stopped")
                )
                parts.append(f"endpoint {s.name or s.role!r} {why}")
        return "; ".join(parts)

    # ---- power and mobility (called with the lock held) ---------------------------------------
    def issue_id(self) -> int:
        i = self._next_id
        self._next_id += 1
        return i

    def power_on(self, now: float) -> tuple[str, int]:
        from bosdyn.api import estop_pb2

        pid = self.issue_id()
        if self.estop_level() != estop_pb2.ESTOP_LEVEL_NONE:
            self._power_commands[pid] = "estopped"
            return "estopped", pid
        if self.motors == "on":
            self._power_commands[pid] = "on"
            return "success", pid
        if self.motors == "off":
            self.motors = "powering_on"
            self._motors_on_at = now + POWER_ON_S
        self._power_commands[pid] = "on"
        return "in_progress", pid

    def power_feedback(self, pid: int) -> str:
        from bosdyn.api import estop_pb2

        want = self._power_commands.get(pid)
        if want is None:
            return "unknown"
        if want == "estopped" or (want == "on" and self.estop_level() != estop_pb2.ESTOP_LEVEL_NONE):
            return "estopped"
        if want == "on":
            return "success" if self.motors == "on" else "in_progress"
        return "success" if self.motors == "off" else "in_progress"

    def power_off(self) -> int:
        pid = self.issue_id()
        self._cut_motors()
        self._power_commands[pid] = "off"
        return pid

    def _cut_motors(self) -> None:
        self.motors = "off"
        self.standing = False
        self._motors_off_at = None
        self._stop_motion()

    def _stop_motion(self) -> None:
        if self.active is not None and self.active.kind == "velocity":
            self.active.end_time = min(self.active.end_time or 0.0, self.robot_now())

    def record(self, cmd: ActiveCommand, client: str, hint: str = "") -> None:
        self.active = cmd
        self._received.append(
            ReceivedCommand(cmd.issued, cmd.kind, cmd.vx, cmd.vy, cmd.vrot, hint, cmd.end_time, client)
        )
        if len(self._received) > 100_000:
            del self._received[:50_000]
        if cmd.kind in ("stand", "velocity"):
            if not self.standing:
                self._transition_until = cmd.issued + STAND_S
            self.standing = True
        elif cmd.kind == "sit":
            if self.standing:
                self._transition_until = cmd.issued + SIT_S
            self.standing = False
        elif cmd.kind == "safe_power_off":
            self.standing = False
            self._transition_until = cmd.issued + SIT_S
            self._motors_off_at = cmd.issued + SIT_S

    def transition_done(self, now: float) -> bool:
        return now >= self._transition_until

    def _apply_safety(self, now: float) -> None:
        """Motors follow the E-stop and power transitions; a lost lease holder stops the body."""
        from bosdyn.api import estop_pb2

        level = self.estop_level()
        if level != estop_pb2.ESTOP_LEVEL_NONE and self.motors != "off":
            self._cut_motors()
        if self.motors == "powering_on" and now >= self._motors_on_at:
            self.motors = "on"
        if self._motors_off_at is not None and now >= self._motors_off_at:
            self._cut_motors()
        if self.lease_owner is not None and not self.lease_stale and now - self.lease_last_use > LEASE_STALE_S:
            self.lease_stale = True  # comms loss: the robot stops and the lease may be acquired by others
            self._stop_motion()

    def _body_command(self, now: float) -> Command:
        a = self.active
        gait = a.gait if a is not None else Gait.TROT
        if a is not None and not (math.isfinite(a.vx) and math.isfinite(a.vrot)):  # never reaches the body
            return Command.stop(gait)
        if (
            self.motors == "on"
            and self.standing
            and a is not None
            and a.kind == "velocity"
            and a.end_time is not None
            and now <= a.end_time
        ):
            return Command(a.vx, a.vrot, gait)
        return Command.stop(gait)

    # ---- the body's last reading ---------------------------------------------------------------
    def battery_percent(self) -> float:
        return max(0.0, 100.0 * (1.0 - self.energy_j / (BATTERY_WH * 3600.0)))

    def state_snapshot(self) -> BodySnapshot | None:
        with self._lock:
            return self._frozen if self._frozen is not None else self.snapshot
