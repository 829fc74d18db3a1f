"""The replay backend: a recorded bag stepped through at a fixed control period of log time.

``reset`` opens the bag and returns the first observation at which every required stream (joint
states, odometry, battery) has a sample; each ``step`` advances log time by ``period_s`` (the
command is ignored: the log is what happened) and aligns the streams by taking the latest sample
of each that had arrived by then. A sample older than the tolerance is stale: a stale image is no
image (``rgb`` None, so ξ falls to 0 and proprioception carries the map); a stale proprioceptive
stream keeps its last value and is listed in ``obs.extra["stale"]``. The log's end raises
:class:`~amco_cli.core.errors.EndOfLog`.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from amco_cli.core.backend import BackendBase
from amco_cli.core.config import Config, load_config
from amco_cli.core.datatypes import JOINT_NAMES, LEGS, Command, Observation
from amco_cli.core.errors import DataError, EndOfLog, UsageError

from . import decode
from .bag import BagLog, Stream, one_line
from .config import MIN_RATE
from .spot import SPOT_JOINT_NAMES

#: Streams without which there is no observation (a configured one that is null is not read).
REQUIRED = ("joint_states", "odometry", "battery")
#: Slack for a sample "at" a step time: timestamps written from floating-point seconds round to the ns.
SLACK_NS = 1_000
#: A header stamp this far from the bag's receive time is of another clock, and the receive time is used instead.
CLOCK_MISMATCH_NS = 10 * 1_000_000_000


@dataclass
class Sample:
    """The latest message of a stream: when it arrived, its raw bytes and (once needed) what it says."""

    seq: int
    log_ns: int
    conn: object
    raw: bytes
    stamp_ns: int | None = None
    value: object = None
    decoded: bool = False


class ReplayBackend(BackendBase):
    """A ROS 1 / ROS 2 bag as an AMCO backend (no ``truth()``: a log knows only what the robot sensed)."""

    def __init__(self, config: Config | None = None) -> None:
        self.cfg = config or load_config()
        rc = self.cfg.backend.replay
        if rc.step_hz <= 0:
            raise UsageError("config key 'backend.replay.step_hz': expected a rate > 0")
        if rc.rate < 0 or 0 < rc.rate < MIN_RATE:  # a pace of 1e-9 slept for ever (issue 45)
            raise UsageError(f"config key 'backend.replay.rate': expected 0 (as fast as possible) or a pace of at "
                             f"least {MIN_RATE:g} (100× slower than real time), got {rc.rate:g}")
        if rc.tolerance_s <= 0 or (rc.image_tolerance_s is not None and rc.image_tolerance_s <= 0):
            raise UsageError("config key 'backend.replay.tolerance_s': expected seconds > 0")
        if rc.start_s < 0 or (rc.end_s is not None and rc.end_s <= rc.start_s):
            raise UsageError("config keys 'backend.replay.start_s', 'end_s': expected 0 <= start_s < end_s")
        self.period_ns = round(1e9 / rc.step_hz)
        self.tol_ns = round(rc.tolerance_s * 1e9)
        self.image_tol_ns = round((rc.image_tolerance_s or rc.tolerance_s) * 1e9)
        self.log: BagLog | None = None

    @property
    def period_s(self) -> float:
        """Log time one ``step`` covers (the navigator's control period)."""
        return self.period_ns / 1e9

    # ---- episode -----------------------------------------------------------------------------
    def reset(
        self, scenario: str | None = None, seed: int = 0, options: Mapping[str, Any] | None = None
    ) -> Observation:
        """Open ``backend.replay.path`` and return its first aligned observation (scenario and seed: unused)."""
        rc = self.cfg.backend.replay
        if not rc.path:
            raise UsageError("the replay backend needs a bag: --set backend.replay.path=FILE (docs/replay.md)")
        self.close()
        topics = {k: getattr(rc.topics, k) for k in ("image", "joint_states", "battery", "odometry", "feet",
                                                      "imu", "cmd_vel")}
        required = tuple(k for k in REQUIRED if topics[k])
        # a configured camera must be in the bag (a typo must not make a blind run); it may start late
        self.log = BagLog(rc.path, topics, (*required, "image")).open()
        self.t0_ns = self.log.start_ns
        self.latest: dict[str, Sample] = {}
        self.joint_pos = np.full(len(JOINT_NAMES), np.nan)
        self.joint_vel = np.zeros(len(JOINT_NAMES))
        self.joint_eff = np.full(len(JOINT_NAMES), np.nan)
        self.joint_ns: int | None = None
        self.last_ns: int | None = None
        self._pending: tuple[Stream, int, object, bytes] | None = None
        self._exhausted = False
        self._image_cache: tuple[int, np.ndarray] | None = None
        self._seq = 0
        start_ns = self.t0_ns + round(rc.start_s * 1e9)
        if rc.start_s > 0 and self.log.end_ns is not None and start_ns > self.log.end_ns + SLACK_NS:
            # no message is usable (issue 45: a start past the end with a long tolerance began a run of stale data)
            raise DataError(f"{self.log.path}: start_s {rc.start_s:g} is past the end of the log (its last message "
                            f"at {(self.log.end_ns - 1 - self.t0_ns) / 1e9:.3f} s)")
        self.end_ns = None if rc.end_s is None else self.t0_ns + round(rc.end_s * 1e9)
        # (within the bag clock's int64 ns: a start past its end reads nothing, and says so below)
        read_from = min(max(start_ns - max(self.tol_ns, self.image_tol_ns), 0), 2**63 - 1) if rc.start_s > 0 else None
        self._iter = self.log.messages(read_from)
        # the first observation: every required stream has a sample, and the start time is reached
        first = start_ns
        while not all(self._has(k) for k in required):
            item = self._next()
            if item is None:
                key = next(k for k in required if not self._has(k))
                topic = self.log.streams[key].topic
                if key == "joint_states" and self.joint_ns is not None:
                    lacking = ", ".join(n for n, v in zip(SPOT_JOINT_NAMES, self.joint_pos, strict=True) if np.isnan(v))
                    raise DataError(f"{self.log.path}: topic '{topic}' never names the leg joints {lacking}")
                raise DataError(f"{self.log.path}: topic '{topic}' has no usable messages"
                                + (f" after start_s {rc.start_s:g}" if rc.start_s else ""))
            self._pending = None
            self._accept(*item)
            first = max(first, item[1])
        self.T0 = first
        self.k = 0
        self._advance(self.T0)
        self.wall0 = time.monotonic()
        return self._observe(self.T0)

    def step(self, command: Command | None = None) -> Observation:
        """Advance log time by ``period_s`` and return what the robot sensed then; EndOfLog at the end."""
        if self.log is None:
            raise UsageError("call reset() before step()")
        self.k += 1
        T = self.T0 + self.k * self.period_ns
        if self.end_ns is not None and T > self.end_ns + SLACK_NS:
            raise EndOfLog(f"{self.log.path}: end_s reached")
        self._advance(T)
        if self._exhausted and (self.last_ns is None or T > self.last_ns + SLACK_NS):
            raise EndOfLog(f"{self.log.path}: end of the log")
        rate = self.cfg.backend.replay.rate
        if rate > 0:
            wait = self.wall0 + (T - self.T0) / 1e9 / rate - time.monotonic()
            if wait > 0:
                time.sleep(wait)
        return self._observe(T)

    def close(self) -> None:
        """Release the bag."""
        if self.log is not None:
            self.log.close()
            self.log = None

    # ---- reading -----------------------------------------------------------------------------
    def _has(self, key: str) -> bool:
        if key == "joint_states":
            return self.joint_ns is not None and not np.isnan(self.joint_pos).any()
        return key in self.latest and (key != "battery" or self._value("battery") is not None)

    def _next(self) -> tuple[Stream, int, object, bytes] | None:
        if self._pending is None and not self._exhausted:
            try:
                self._pending = next(self._iter)
            except StopIteration:
                self._exhausted = True
        return self._pending

    def _advance(self, until_ns: int) -> None:
        while (item := self._next()) is not None and item[1] <= until_ns + SLACK_NS:
            self._pending = None
            self._accept(*item)

    def _accept(self, stream: Stream, log_ns: int, conn: object, raw: bytes) -> None:
        self.last_ns = log_ns if self.last_ns is None else max(self.last_ns, log_ns)
        if stream.key == "joint_states":  # merged joint by joint: a driver may split arm and legs
            msg = self.log.decode(conn, raw, log_ns)  # type: ignore[union-attr]
            try:
                idx, pos, vel, eff = decode.joint_values(msg)
            except ValueError as exc:
                raise self._bad(stream, log_ns, exc) from None
            if idx.size:
                self.joint_pos[idx], self.joint_vel[idx], self.joint_eff[idx] = pos, vel, eff
                self.joint_ns = self._stamp(msg, log_ns)
            return
        self._seq += 1
        self.latest[stream.key] = Sample(self._seq, log_ns, conn, raw)

    def _stamp(self, msg: object, log_ns: int) -> int:
        """When a sample was taken: its header stamp (stamps: header), else when the bag received it."""
        if self.cfg.backend.replay.stamps == "header":
            st = decode.stamp_ns(msg)
            # a stamp far from the receive time is of another clock (simulation time, an unsynced robot)
            if st is not None and abs(st - log_ns) <= CLOCK_MISMATCH_NS:
                return st
        return log_ns

    def _bad(self, stream: Stream, log_ns: int, exc: BaseException) -> DataError:
        t = (log_ns - self.t0_ns) / 1e9
        return DataError(f"{self.log.path}: topic '{stream.topic}': message at t={t:.3f} s: {one_line(exc)}")  # type: ignore[union-attr]

    def _value(self, key: str) -> object:
        """The decoded value of a stream's latest sample (decoded once, when first needed)."""
        s = self.latest.get(key)
        if s is None:
            return None
        if not s.decoded:
            stream = self.log.streams[key]  # type: ignore[union-attr]
            msg = self.log.decode(s.conn, s.raw, s.log_ns)  # type: ignore[union-attr]
            s.stamp_ns = self._stamp(msg, s.log_ns)
            try:
                if key == "battery":
                    s.value = decode.battery_values(msg, stream.msgtype)
                elif key == "odometry":
                    s.value = decode.odometry_values(msg)
                elif key == "imu":
                    s.value = decode.imu_values(msg)
                elif key == "feet":
                    s.value = decode.feet_values(msg)
                elif key == "cmd_vel":
                    s.value = decode.twist_values(msg, stream.msgtype)
                else:
                    s.value = msg  # the image: decoded to pixels only when it is fresh
            except (ValueError, AttributeError) as exc:
                raise self._bad(stream, s.log_ns, exc) from None
            s.raw = b""
            s.decoded = True
        return s.value

    def _fresh(self, key: str, T: int, tol_ns: int) -> bool:
        s = self.latest.get(key)
        return s is not None and s.stamp_ns is not None and T - s.stamp_ns <= tol_ns

    def _image(self, T: int) -> tuple[np.ndarray | None, int | None]:
        if "image" not in self.latest:
            return None, None
        msg = self._value("image")
        s = self.latest["image"]
        if T - s.stamp_ns > self.image_tol_ns:  # type: ignore[operator]
            return None, None
        if self._image_cache is None or self._image_cache[0] != s.seq:
            try:
                rgb = decode.decode_image(msg, self.log.streams["image"].msgtype)  # type: ignore[union-attr]
            except ValueError as exc:
                raise self._bad(self.log.streams["image"], s.log_ns, exc) from None  # type: ignore[union-attr]
            self._image_cache = (s.seq, rgb)
        return self._image_cache[1], s.stamp_ns

    def _observe(self, T: int) -> Observation:
        rc = self.cfg.backend.replay
        stale = []
        if T - self.joint_ns > self.tol_ns:  # type: ignore[operator]
            stale.append("joint_states")
        battery = self._value("battery") if rc.topics.battery else None
        if battery is None:
            battery = (0.0, 0.0)
        elif not self._fresh("battery", T, self.tol_ns):
            stale.append("battery")
        pose, odo_v, odo_w = self._value("odometry")  # type: ignore[misc]
        if not self._fresh("odometry", T, self.tol_ns):
            stale.append("odometry")
        imu = self._value("imu")
        if imu is not None and not self._fresh("imu", T, self.tol_ns):
            stale.append("imu")
        feet = self._value("feet")
        if feet is not None and not self._fresh("feet", T, self.tol_ns):
            stale.append("feet")
        if "cmd_vel" in self.log.streams:  # type: ignore[union-attr]
            twist = self._value("cmd_vel")
            # no command within the tolerance: the driver's command has expired and the robot stands
            rec_v, rec_w = twist if (twist is not None and self._fresh("cmd_vel", T, self.tol_ns)) else (0.0, 0.0)
            source = "cmd_vel"
        else:
            rec_v, rec_w, source = odo_v, odo_w, "odometry"
        rgb, rgb_ns = self._image(T)
        return Observation(
            t=(T - self.t0_ns) / 1e9,
            joint_position=self.joint_pos.copy(),
            joint_velocity=self.joint_vel.copy(),
            joint_torque=self.joint_eff.copy(),
            foot_contact=np.ones(len(LEGS), dtype=bool) if feet is None else np.asarray(feet).copy(),
            battery_current=float(battery[0]) * rc.battery_current_scale,  # type: ignore[index]
            battery_voltage=float(battery[1]),  # type: ignore[index]
            pose=pose,
            rgb=rgb,
            rgb_t=None if rgb_ns is None else (rgb_ns - self.t0_ns) / 1e9,
            imu_accel=None if imu is None else imu[0].copy(),  # type: ignore[index]
            imu_gyro=None if imu is None else imu[1].copy(),  # type: ignore[index]
            extra={
                "recorded_v": float(rec_v),
                "recorded_omega": float(rec_w),
                "recorded_source": source,
                "foot_contact_source": "assumed" if feet is None else "feet",
                "stale": tuple(stale),
                "log_time_ns": int(T),
            },
        )
