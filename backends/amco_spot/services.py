"""The gRPC services of the Spot emulator, on the servicer classes generated in ``bosdyn-api``.

Every response echoes the request header, is stamped in robot time (``request_received_timestamp``,
``response_timestamp``: what time-sync measures) and carries ``CODE_OK`` unless the request itself
was bad. ``AuthInterceptor`` checks the user token of every call except auth and robot-id.

Why one module of ~880 lines: it is the emulator's whole API surface, one servicer per Spot service
(auth, directory, robot-id, time-sync, lease, power, E-stop, robot-state, robot-command, image), and the
servicers share one robot state and one set of rules (lease holder, token, E-stop, power), which read
best side by side.
"""

from __future__ import annotations

import functools
import math
import sys
import traceback
from typing import Any

import cv2
import grpc
import numpy as np
from bosdyn.api import (
    auth_pb2,
    auth_service_pb2_grpc,
    basic_command_pb2,
    directory_pb2,
    directory_service_pb2_grpc,
    estop_pb2,
    estop_service_pb2_grpc,
    geometry_pb2,
    header_pb2,
    image_pb2,
    image_service_pb2_grpc,
    lease_pb2,
    lease_service_pb2_grpc,
    power_pb2,
    power_service_pb2_grpc,
    robot_command_pb2,
    robot_command_service_pb2_grpc,
    robot_id_pb2,
    robot_id_service_pb2_grpc,
    robot_state_pb2,
    robot_state_service_pb2_grpc,
    time_sync_pb2,
    time_sync_service_pb2_grpc,
)
from bosdyn.api.spot import robot_command_pb2 as spot_command_pb2
from bosdyn.client import math_helpers
from google.protobuf import duration_pb2, timestamp_pb2, wrappers_pb2

from amco_cli.core.datatypes import JOINT_NAMES

from .emulated_robot import (
    IMAGE_SOURCE,
    MAX_COMMAND_DURATION_S,
    ROBOT_SERIAL,
    VISION_T_ODOM,
    ActiveCommand,
    EmulatedRobot,
    EstopSlot,
    gait_of_hint,
)
from .limits import LIMITS

#: (directory name, service type, authority) of every emulated service.
SERVICES: tuple[tuple[str, str, str], ...] = (
    ("auth", "bosdyn.api.AuthService", "auth.spot.robot"),
    ("directory", "bosdyn.api.DirectoryService", "api.spot.robot"),
    ("robot-id", "bosdyn.api.RobotIdService", "id.spot.robot"),
    ("time-sync", "bosdyn.api.TimeSyncService", "api.spot.robot"),
    ("lease", "bosdyn.api.LeaseService", "api.spot.robot"),
    ("power", "bosdyn.api.PowerService", "power.spot.robot"),
    ("estop", "bosdyn.api.EstopService", "estop.spot.robot"),
    ("robot-state", "bosdyn.api.RobotStateService", "state.spot.robot"),
    ("robot-command", "bosdyn.api.RobotCommandService", "command.spot.robot"),
    ("image", "bosdyn.api.ImageService", "api.spot.robot"),
)
#: Calls that need no user token (a client authenticates and reads the robot's id first).
OPEN_METHODS = ("/bosdyn.api.AuthService/", "/bosdyn.api.RobotIdService/")
#: Hard limits of the emulated body: a Spot's own (limits.LIMITS).
BODY_V_MAX = LIMITS.v_max
BODY_OMEGA_MAX = LIMITS.omega_max
TIME_SYNC_SAMPLES = 3
#: The E-stop endpoint every configuration must have exactly one of, and its longest timeout (s).
ESTOP_ROOTED_ROLE = "PDB_rooted"
ESTOP_ROOTED_MAX_TIMEOUT_S = 60.0

RESP_OK = robot_command_pb2.RobotCommandResponse
FB = basic_command_pb2.RobotCommandFeedbackStatus


def ts(sec: float) -> timestamp_pb2.Timestamp:
    """A Timestamp proto of seconds since the epoch."""
    whole = math.floor(sec)
    return timestamp_pb2.Timestamp(seconds=int(whole), nanos=int(round((sec - whole) * 1e9)) % 1_000_000_000)


def sec(t: timestamp_pb2.Timestamp) -> float:
    return t.seconds + t.nanos * 1e-9


def duration(seconds: float) -> duration_pb2.Duration:
    d = duration_pb2.Duration()
    d.FromNanoseconds(int(round(seconds * 1e9)))
    return d


def token_of(metadata: Any) -> str:
    for key, value in metadata or ():
        if key == "authorization" and isinstance(value, str):
            return value.removeprefix("Bearer ").strip()
    return ""


class AuthInterceptor(grpc.ServerInterceptor):
    """Refuses every call without a token this robot issued (UNAUTHENTICATED, as a robot's gateway does)."""

    def __init__(self, emu: EmulatedRobot) -> None:
        self.emu = emu
        self.counts: dict[str, int] = {}
        emu.rpc_counts = self.counts

        def deny(request: bytes, context: grpc.ServicerContext) -> None:
            context.abort(grpc.StatusCode.UNAUTHENTICATED, "401: invalid or missing user token")

        self._deny = grpc.unary_unary_rpc_method_handler(deny)

    def intercept_service(self, continuation, handler_call_details):
        method = handler_call_details.method
        self.counts[method] = self.counts.get(method, 0) + 1
        if not method.startswith(OPEN_METHODS):
            if self.emu.user_of(token_of(handler_call_details.invocation_metadata)) is None:
                return self._deny
        return continuation(handler_call_details)


def rpc(response_type: type):
    """Wrap a handler ``fn(self, request, context, response, rx)``: header echo, robot-time stamps, errors."""

    def deco(fn):
        @functools.wraps(fn)
        def handler(self: _Service, request, context):
            rx = self.emu.robot_now()
            response = response_type()
            try:
                fn(self, request, context, response, rx)
            except Exception as exc:  # a bug in the emulator: a robot answers INTERNAL_SERVER_ERROR
                traceback.print_exc(file=sys.stderr)
                response.header.error.code = header_pb2.CommonError.CODE_INTERNAL_SERVER_ERROR
                response.header.error.message = f"[{type(exc).__name__}] {exc}"
            h = response.header
            h.request_header.CopyFrom(request.header)
            h.request_received_timestamp.CopyFrom(ts(rx))
            if h.error.code == header_pb2.CommonError.CODE_UNSPECIFIED:
                h.error.code = header_pb2.CommonError.CODE_OK
            h.response_timestamp.CopyFrom(ts(self.emu.robot_now()))
            return response

        return handler

    return deco


def bad_request(response, message: str) -> None:
    response.header.error.code = header_pb2.CommonError.CODE_INVALID_REQUEST
    response.header.error.message = message


class _Service:
    def __init__(self, emu: EmulatedRobot) -> None:
        self.emu = emu

    def user(self, context: grpc.ServicerContext) -> str:
        return self.emu.user_of(token_of(context.invocation_metadata())) or ""

    def session(self, context: grpc.ServicerContext) -> int | None:
        """The login the call's token belongs to (None: no valid token; the interceptor refused those)."""
        return self.emu.session_of(token_of(context.invocation_metadata()))

    def leased(self, request, context, response, rx) -> bool:
        """What every commanding call does first (under the lock): apply the safety rules, then check the
        lease; False (the refusal already in ``response``) when the lease is not valid."""
        self.emu._apply_safety(rx)
        response.lease_use_result.CopyFrom(self.emu.use_lease(request.lease, rx, self.session(context)))
        return response.lease_use_result.status == lease_pb2.LeaseUseResult.STATUS_OK


# ---- auth, directory, robot-id, time-sync ------------------------------------------------------
class AuthService(_Service, auth_service_pb2_grpc.AuthServiceServicer):
    @rpc(auth_pb2.GetAuthTokenResponse)
    def GetAuthToken(self, request, context, response, rx):
        if request.token:
            token = self.emu.refresh(request.token)
            response.status = response.STATUS_OK if token else response.STATUS_INVALID_TOKEN
        else:
            outcome, token = self.emu.login(request.username, request.password)
            response.status = {
                "ok": response.STATUS_OK,
                "invalid": response.STATUS_INVALID_LOGIN,
                "locked": response.STATUS_TEMPORARILY_LOCKED_OUT,
            }[outcome]
        if token:
            response.token = token


class DirectoryService(_Service, directory_service_pb2_grpc.DirectoryServiceServicer):
    def _entry(self, name: str, type_: str, authority: str, rx: float) -> directory_pb2.ServiceEntry:
        return directory_pb2.ServiceEntry(
            name=name,
            type=type_,
            authority=authority,
            last_update=ts(rx),
            user_token_required=name not in ("auth", "robot-id"),
        )

    @rpc(directory_pb2.ListServiceEntriesResponse)
    def ListServiceEntries(self, request, context, response, rx):
        for name, type_, authority in SERVICES:
            if name == "image" and not self.emu.camera_enabled:
                continue
            response.service_entries.append(self._entry(name, type_, authority, rx))

    @rpc(directory_pb2.GetServiceEntryResponse)
    def GetServiceEntry(self, request, context, response, rx):
        for name, type_, authority in SERVICES:
            if name == request.service_name and (name != "image" or self.emu.camera_enabled):
                response.service_entry.CopyFrom(self._entry(name, type_, authority, rx))
                response.status = response.STATUS_OK
                return
        response.status = response.STATUS_NONEXISTENT_SERVICE


class RobotIdService(_Service, robot_id_service_pb2_grpc.RobotIdServiceServicer):
    @rpc(robot_id_pb2.RobotIdResponse)
    def GetRobotId(self, request, context, response, rx):
        rid = response.robot_id
        rid.serial_number = ROBOT_SERIAL
        rid.species = "spot"
        rid.version = "V3"
        rid.nickname = "amco-emulator"
        rid.computer_serial_number = ROBOT_SERIAL + "-CORE"
        rid.software_release.name = "AMCO Spot emulator (PyBullet body)"
        v = rid.software_release.version
        v.major_version, v.minor_version, v.patch_level = 5, 2, 0


class TimeSyncService(_Service, time_sync_service_pb2_grpc.TimeSyncServiceServicer):
    """NTP-style estimate of the robot clock minus the client clock from the client's round trips."""

    @rpc(time_sync_pb2.TimeSyncUpdateResponse)
    def TimeSyncUpdate(self, request, context, response, rx):
        cid = request.clock_identifier
        samples = self.emu.clock_samples(cid) if cid else None
        if samples is None:
            cid = self.emu.new_clock()
            response.state.status = time_sync_pb2.TimeSyncState.STATUS_MORE_SAMPLES_NEEDED
            response.clock_identifier = cid
            return
        rt = request.previous_round_trip
        if rt.HasField("client_tx") and rt.HasField("client_rx"):
            c_tx, s_rx, s_tx, c_rx = (
                rt.client_tx.ToNanoseconds(),
                rt.server_rx.ToNanoseconds(),
                rt.server_tx.ToNanoseconds(),
                rt.client_rx.ToNanoseconds(),
            )
            rtt = (c_rx - c_tx) - (s_tx - s_rx)
            skew = ((s_rx - c_tx) + (s_tx - c_rx)) // 2
            samples.append((rtt, skew))
            response.previous_estimate.round_trip_time.FromNanoseconds(rtt)
            response.previous_estimate.clock_skew.FromNanoseconds(skew)
        response.clock_identifier = cid
        if len(samples) >= TIME_SYNC_SAMPLES:
            rtt, skew = min(samples)
            response.state.best_estimate.round_trip_time.FromNanoseconds(rtt)
            response.state.best_estimate.clock_skew.FromNanoseconds(skew)
            response.state.status = time_sync_pb2.TimeSyncState.STATUS_OK
            response.state.measurement_time.CopyFrom(ts(rx))
        else:
            response.state.status = time_sync_pb2.TimeSyncState.STATUS_MORE_SAMPLES_NEEDED


# ---- lease --------------------------------------------------------------------------------------
class LeaseService(_Service, lease_service_pb2_grpc.LeaseServiceServicer):
    def _grant(self, request, context, response, take: bool) -> None:
        if request.resource != "body":
            response.status = response.STATUS_INVALID_RESOURCE
            return
        emu = self.emu
        with emu._lock:
            if not take and not emu.lease_available():
                response.status = response.STATUS_RESOURCE_ALREADY_CLAIMED
                response.lease_owner.client_name, response.lease_owner.user_name = emu.lease_owner
                return
            emu.new_lease(request.header.client_name, self.user(context), self.session(context))
            response.lease.CopyFrom(emu.lease_proto())
            response.lease_owner.client_name, response.lease_owner.user_name = emu.lease_owner
            response.status = response.STATUS_OK

    @rpc(lease_pb2.AcquireLeaseResponse)
    def AcquireLease(self, request, context, response, rx):
        self._grant(request, context, response, take=False)

    @rpc(lease_pb2.TakeLeaseResponse)
    def TakeLease(self, request, context, response, rx):
        self._grant(request, context, response, take=True)

    @rpc(lease_pb2.ReturnLeaseResponse)
    def ReturnLease(self, request, context, response, rx):
        if request.lease.resource != "body":
            response.status = response.STATUS_INVALID_RESOURCE
            return
        with self.emu._lock:
            ok = self.emu.return_lease(request.lease, self.session(context))
        response.status = response.STATUS_OK if ok else response.STATUS_NOT_ACTIVE_LEASE

    @rpc(lease_pb2.RetainLeaseResponse)
    def RetainLease(self, request, context, response, rx):
        with self.emu._lock:
            response.lease_use_result.CopyFrom(self.emu.use_lease(request.lease, rx, self.session(context)))

    @rpc(lease_pb2.ListLeasesResponse)
    def ListLeases(self, request, context, response, rx):
        emu = self.emu
        with emu._lock:
            res = response.resources.add(resource="body")
            lease = emu.lease_proto()
            if lease is not None:
                res.lease.CopyFrom(lease)
            if emu.lease_owner is not None:
                res.lease_owner.client_name, res.lease_owner.user_name = emu.lease_owner
            res.is_stale = emu.lease_stale
        response.resource_tree.resource = "body"


# ---- power and estop ----------------------------------------------------------------------------
_POWER_STATUS = {
    "success": power_pb2.STATUS_SUCCESS,
    "in_progress": power_pb2.STATUS_IN_PROGRESS,
    "estopped": power_pb2.STATUS_ESTOPPED,
    "unknown": power_pb2.STATUS_UNKNOWN,
}


class PowerService(_Service, power_service_pb2_grpc.PowerServiceServicer):
    @rpc(power_pb2.PowerCommandResponse)
    def PowerCommand(self, request, context, response, rx):
        emu = self.emu
        R = power_pb2.PowerCommandRequest
        with emu._lock:
            if not self.leased(request, context, response, rx):
                return
            if request.request in (R.REQUEST_ON_MOTORS, R.REQUEST_ON):
                status, pid = emu.power_on(rx)
            elif request.request in (R.REQUEST_OFF_MOTORS, R.REQUEST_OFF):
                status, pid = "success", emu.power_off()
            else:
                bad_request(response, f"power request {R.Request.Name(request.request)} is not emulated")
                return
        response.status = _POWER_STATUS[status]
        response.power_command_id = pid

    @rpc(power_pb2.PowerCommandFeedbackResponse)
    def PowerCommandFeedback(self, request, context, response, rx):
        with self.emu._lock:
            self.emu._apply_safety(rx)
            response.status = _POWER_STATUS[self.emu.power_feedback(request.power_command_id)]


class EstopService(_Service, estop_service_pb2_grpc.EstopServiceServicer):
    """A software E-stop system: each configured endpoint must keep checking in at NONE for motor power."""

    def _config(self) -> estop_pb2.EstopConfig:
        emu = self.emu
        cfg = estop_pb2.EstopConfig(unique_id=str(emu.estop_config_id))
        for s in emu.estop_slots:
            ep = cfg.endpoints.add(role=s.role, name=s.name, unique_id=s.unique_id)
            ep.timeout.CopyFrom(duration(s.timeout_s))
            if s.cut_power_timeout_s is not None:
                ep.cut_power_timeout.CopyFrom(duration(s.cut_power_timeout_s))
        return cfg

    @staticmethod
    def _slot_from(ep: estop_pb2.EstopEndpoint, unique_id: str) -> EstopSlot:
        timeout = ep.timeout.ToNanoseconds() * 1e-9 if ep.HasField("timeout") else 10.0
        cut = ep.cut_power_timeout.ToNanoseconds() * 1e-9 if ep.HasField("cut_power_timeout") else None
        return EstopSlot(role=ep.role, name=ep.name, unique_id=unique_id, timeout_s=timeout, cut_power_timeout_s=cut)

    @staticmethod
    def _config_problem(config: estop_pb2.EstopConfig) -> str:
        """Why a robot refuses this configuration ("" if it takes it): exactly one endpoint with the role
        ``PDB_rooted``, with a timeout of at most 60 s (Boston Dynamics' E-stop service concept)."""
        rooted = [ep for ep in config.endpoints if ep.role == ESTOP_ROOTED_ROLE]
        if len(rooted) != 1:
            return f"an E-stop configuration needs exactly one {ESTOP_ROOTED_ROLE} endpoint (got {len(rooted)})"
        ep = rooted[0]
        if not ep.HasField("timeout") or not 0 < ep.timeout.ToNanoseconds() <= ESTOP_ROOTED_MAX_TIMEOUT_S * 1e9:
            return f"the {ESTOP_ROOTED_ROLE} endpoint needs a timeout in (0, {ESTOP_ROOTED_MAX_TIMEOUT_S:g}] s"
        return ""

    @rpc(estop_pb2.GetEstopConfigResponse)
    def GetEstopConfig(self, request, context, response, rx):
        response.request.CopyFrom(request)
        with self.emu._lock:
            response.active_config.CopyFrom(self._config())

    @rpc(estop_pb2.SetEstopConfigResponse)
    def SetEstopConfig(self, request, context, response, rx):
        emu = self.emu
        response.request.CopyFrom(request)
        problem = self._config_problem(request.config)
        if problem:
            bad_request(response, problem)
            with emu._lock:
                response.active_config.CopyFrom(self._config())
            return
        with emu._lock:
            if request.target_config_id != str(emu.estop_config_id):
                response.status = response.STATUS_INVALID_ID
            elif emu.motors != "off":
                response.status = response.STATUS_MOTORS_ON
            else:
                emu.estop_config_id += 1
                emu.estop_slots = [
                    self._slot_from(ep, ep.unique_id or f"ep-{emu.estop_config_id}-{i}")
                    for i, ep in enumerate(request.config.endpoints)
                ]
                response.status = response.STATUS_SUCCESS
            response.active_config.CopyFrom(self._config())

    @rpc(estop_pb2.RegisterEstopEndpointResponse)
    def RegisterEstopEndpoint(self, request, context, response, rx):
        emu = self.emu
        response.request.CopyFrom(request)
        with emu._lock:
            if request.target_config_id != str(emu.estop_config_id):
                response.status = response.STATUS_CONFIG_MISMATCH
                return
            target = request.target_endpoint
            for i, s in enumerate(emu.estop_slots):
                if s.role == target.role and (not target.unique_id or target.unique_id == s.unique_id):
                    new = request.new_endpoint
                    if not new.role or new.role != s.role:
                        response.status = response.STATUS_INVALID_ENDPOINT
                        return
                    uid = new.unique_id or f"ep-{emu.estop_config_id}-{i}-{emu.issue_id()}"
                    emu.estop_slots[i] = self._slot_from(new, uid)
                    response.new_endpoint.CopyFrom(new)
                    response.new_endpoint.unique_id = uid
                    response.status = response.STATUS_SUCCESS
                    return
            response.status = response.STATUS_ENDPOINT_MISMATCH

    @rpc(estop_pb2.DeregisterEstopEndpointResponse)
    def DeregisterEstopEndpoint(self, request, context, response, rx):
        emu = self.emu
        response.request.CopyFrom(request)
        with emu._lock:
            if request.target_config_id != str(emu.estop_config_id):
                response.status = response.STATUS_CONFIG_MISMATCH
                return
            if emu.motors != "off":
                response.status = response.STATUS_MOTORS_ON
                return
            for s in emu.estop_slots:
                if s.unique_id and s.unique_id == request.target_endpoint.unique_id:
                    s.unique_id, s.last_ok, s.challenge = "", None, None  # the role stays: stopped until re-registered
                    response.status = response.STATUS_SUCCESS
                    return
            response.status = response.STATUS_ENDPOINT_MISMATCH

    @rpc(estop_pb2.EstopCheckInResponse)
    def EstopCheckIn(self, request, context, response, rx):
        emu = self.emu
        response.request.CopyFrom(request)
        with emu._lock:
            slot = next((s for s in emu.estop_slots if s.unique_id and s.unique_id == request.endpoint.unique_id), None)
            if slot is None:
                response.status = response.STATUS_ENDPOINT_UNKNOWN
                return
            expected = None if slot.challenge is None else (~slot.challenge) & 0xFFFFFFFFFFFFFFFF
            slot.challenge = int.from_bytes(np.random.default_rng().bytes(8), "little")
            response.challenge = slot.challenge
            if expected is None or request.response != expected:
                response.status = response.STATUS_INCORRECT_CHALLENGE_RESPONSE
                return
            slot.level = request.stop_level
            slot.last_ok = rx
            response.status = response.STATUS_OK
            emu._apply_safety(rx)

    @rpc(estop_pb2.GetEstopSystemStatusResponse)
    def GetEstopSystemStatus(self, request, context, response, rx):
        emu = self.emu
        with emu._lock:
            cfg = self._config()
            for s, ep in zip(emu.estop_slots, cfg.endpoints, strict=True):
                e = response.status.endpoints.add(stop_level=emu.slot_level(s, rx))
                e.endpoint.CopyFrom(ep)
                if s.last_ok is not None:
                    e.time_since_valid_response.CopyFrom(duration(rx - s.last_ok))
            response.status.stop_level = emu.estop_level()
            response.status.stop_level_details = emu.estop_details()


# ---- robot state ----------------------------------------------------------------------------------
def _se3(pos, quat_xyzw) -> math_helpers.SE3Pose:
    x, y, z, w = (float(v) for v in quat_xyzw)
    return math_helpers.SE3Pose(float(pos[0]), float(pos[1]), float(pos[2]), math_helpers.Quat(w=w, x=x, y=y, z=z))


def _vision_t_odom() -> math_helpers.SE3Pose:
    x, y, yaw = VISION_T_ODOM
    return math_helpers.SE3Pose(x, y, 0.0, math_helpers.Quat.from_yaw(yaw))


def camera_t_body_optical(emu: EmulatedRobot) -> math_helpers.SE3Pose:
    """body → camera optical frame (x right, y down, z forward), from perception.camera's mounting."""
    cam = emu.cfg.perception.camera
    pitch = math.radians(cam.pitch_deg)
    # optical axes in body coordinates, before pitching down: z forward, x right (−y), y down (−z)
    base = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    c, s = math.cos(pitch), math.sin(pitch)
    pitch_down = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])  # rotation about body y
    rot = pitch_down @ base
    return math_helpers.SE3Pose(cam.mount_forward, 0.0, 0.15, math_helpers.Quat.from_matrix(rot))


def transforms_snapshot(emu: EmulatedRobot, snap, with_camera: bool = False) -> geometry_pb2.FrameTreeSnapshot:
    """body (root) → odom, vision, flat_body (and the camera), as a robot fills kinematic_state.transforms_snapshot."""
    odom_t_body = _se3(snap.pos, snap.quat)
    yaw = odom_t_body.rot.to_yaw()
    odom_t_flat = math_helpers.SE3Pose(odom_t_body.x, odom_t_body.y, odom_t_body.z, math_helpers.Quat.from_yaw(yaw))
    body_t_odom = odom_t_body.inverse()
    body_t_vision = (_vision_t_odom() * odom_t_body).inverse()
    body_t_flat = body_t_odom * odom_t_flat
    tree = geometry_pb2.FrameTreeSnapshot()
    edges = tree.child_to_parent_edge_map
    edges["body"].parent_tform_child.rotation.w = 1.0
    for child, tform in (("odom", body_t_odom), ("vision", body_t_vision), ("flat_body", body_t_flat)):
        edges[child].parent_frame_name = "body"
        edges[child].parent_tform_child.CopyFrom(tform.to_proto())
    if with_camera:
        edges[IMAGE_SOURCE].parent_frame_name = "body"
        edges[IMAGE_SOURCE].parent_tform_child.CopyFrom(camera_t_body_optical(emu).to_proto())
    return tree


def _vec3(v) -> geometry_pb2.Vec3:
    return geometry_pb2.Vec3(x=float(v[0]), y=float(v[1]), z=float(v[2]))


def robot_state(emu: EmulatedRobot) -> robot_state_pb2.RobotState:
    """RobotState of the body now (or the frozen one while ``freeze_state`` holds)."""
    RS = robot_state_pb2
    with emu._lock:
        if emu._frozen is not None and emu._frozen_state is not None:
            return emu._frozen_state
        snap = emu.state_snapshot()
        motors = emu.motors
        hardware = emu.hardware_estop
        software_level = min((emu.slot_level(s, snap.t) for s in emu.estop_slots), default=estop_pb2.ESTOP_LEVEL_NONE)
        details = emu.estop_details()
        charge = emu.battery_percent()
    st = RS.RobotState()
    t = ts(snap.t)
    ps = st.power_state
    ps.timestamp.CopyFrom(t)
    ps.motor_power_state = {
        "on": RS.PowerState.MOTOR_POWER_STATE_ON,
        "off": RS.PowerState.MOTOR_POWER_STATE_OFF,
        "powering_on": RS.PowerState.MOTOR_POWER_STATE_POWERING_ON,
    }[motors]
    ps.shore_power_state = RS.PowerState.SHORE_POWER_STATE_OFF
    ps.locomotion_charge_percentage.value = charge
    bat = st.battery_states.add(identifier="battery", status=RS.BatteryState.STATUS_DISCHARGING)
    bat.timestamp.CopyFrom(t)
    bat.charge_percentage.value = charge
    bat.current.value = snap.current
    bat.voltage.value = snap.voltage
    for name, etype, stopped in (
        ("hardware_estop", RS.EStopState.TYPE_HARDWARE, hardware),
        ("software_estop", RS.EStopState.TYPE_SOFTWARE, software_level != estop_pb2.ESTOP_LEVEL_NONE),
    ):
        e = st.estop_states.add(name=name, type=etype)
        e.timestamp.CopyFrom(t)
        e.state = RS.EStopState.STATE_ESTOPPED if stopped else RS.EStopState.STATE_NOT_ESTOPPED
        e.state_description = details if stopped else ""
    ks = st.kinematic_state
    for i, name in enumerate(JOINT_NAMES):
        js = ks.joint_states.add(name=name)
        js.position.CopyFrom(wrappers_pb2.DoubleValue(value=float(snap.q[i])))
        js.velocity.CopyFrom(wrappers_pb2.DoubleValue(value=float(snap.dq[i])))
        js.load.CopyFrom(wrappers_pb2.DoubleValue(value=float(snap.tau[i])))
    ks.acquisition_timestamp.CopyFrom(t)
    ks.transforms_snapshot.CopyFrom(transforms_snapshot(emu, snap))
    ks.velocity_of_body_in_odom.linear.CopyFrom(_vec3(snap.lin_vel))
    ks.velocity_of_body_in_odom.angular.CopyFrom(_vec3(snap.ang_vel))
    vision_rot = _vision_t_odom().rot
    ks.velocity_of_body_in_vision.linear.CopyFrom(_vec3(vision_rot.transform_point(*snap.lin_vel)))
    ks.velocity_of_body_in_vision.angular.CopyFrom(_vec3(vision_rot.transform_point(*snap.ang_vel)))
    for c in snap.contact:
        st.foot_state.add(contact=RS.FootState.CONTACT_MADE if c else RS.FootState.CONTACT_LOST)
    with emu._lock:
        if emu._frozen is not None and emu._frozen is snap:
            emu._frozen_state = st
    return st


class RobotStateService(_Service, robot_state_service_pb2_grpc.RobotStateServiceServicer):
    @rpc(robot_state_pb2.RobotStateResponse)
    def GetRobotState(self, request, context, response, rx):
        response.robot_state.CopyFrom(robot_state(self.emu))


# ---- robot command ----------------------------------------------------------------------------
_FULL_BODY_KINDS = {"stop_request": "stop", "freeze_request": "freeze", "safe_power_off_request": "safe_power_off"}
_MOBILITY_KINDS = {
    "se2_velocity_request": "velocity",
    "stand_request": "stand",
    "sit_request": "sit",
    "stop_request": "stop",
    "freeze_request": "freeze",
}


class RobotCommandService(_Service, robot_command_service_pb2_grpc.RobotCommandServiceServicer):
    """Mobility commands (velocity, stand, sit, stop, freeze) and full-body stop / freeze / safe power off."""

    def __init__(self, emu: EmulatedRobot) -> None:
        super().__init__(emu)
        self.kinds: dict[int, tuple[str, str]] = {}

    @rpc(robot_command_pb2.RobotCommandResponse)
    def RobotCommand(self, request, context, response, rx):
        emu = self.emu
        cmd = request.command
        with emu._lock:
            if not self.leased(request, context, response, rx):
                return
            which = cmd.WhichOneof("command")
            if which == "full_body_command":
                body, field = "full_body", cmd.full_body_command.WhichOneof("command") or ""
                kind = _FULL_BODY_KINDS.get(field, field)
                mc = None
            elif which == "synchronized_command":
                sc = cmd.synchronized_command
                if sc.HasField("arm_command") or sc.HasField("gripper_command"):
                    response.status, response.message = RESP_OK.STATUS_UNSUPPORTED, "this robot has no arm"
                    return
                if not sc.HasField("mobility_command"):
                    response.status, response.message = RESP_OK.STATUS_INVALID_REQUEST, "no mobility command"
                    return
                mc = sc.mobility_command
                body, field = "synchro", mc.WhichOneof("command") or ""
                kind = _MOBILITY_KINDS.get(field, field)
            else:
                response.status, response.message = RESP_OK.STATUS_INVALID_REQUEST, "empty robot command"
                return
            if kind not in ("velocity", "stand", "sit", "stop", "freeze", "safe_power_off"):
                response.status, response.message = RESP_OK.STATUS_UNSUPPORTED, f"{kind} is not emulated"
                return
            if kind not in ("stop", "freeze") and emu.motors != "on":
                why = emu.estop_details()
                response.status = RESP_OK.STATUS_NOT_POWERED_ON
                response.message = "motors are off" + (f" (E-stop: {why})" if why else "")
                return
            active = ActiveCommand(id=0, kind=kind, issued=rx, body=body)
            hint = ""
            if kind == "velocity":
                problem, hint = self._velocity(request, mc, active, rx)
                if problem is not None:
                    response.status, response.message = problem
                    return
            active.id = emu.issue_id()
            self.kinds[active.id] = (kind, body)
            if len(self.kinds) > 2000:
                for k in list(self.kinds)[:1000]:
                    del self.kinds[k]
            emu.record(active, request.header.client_name, hint)
        response.status = RESP_OK.STATUS_OK
        response.robot_command_id = active.id

    def _velocity(self, request, mc, active: ActiveCommand, rx: float) -> tuple[tuple[int, str] | None, str]:
        """Fill ``active`` from a velocity request: (None, hint name), or ((status, message), hint) if refused."""
        req = mc.se2_velocity_request
        hint = ""
        if not req.HasField("end_time"):
            return (RESP_OK.STATUS_INVALID_REQUEST, "a velocity command needs an end_time"), hint
        if self.emu.clock_samples(request.clock_identifier) is None:
            return (RESP_OK.STATUS_NO_TIMESYNC, "the client has not time-synced with this robot"), hint
        end = sec(req.end_time)
        if end < rx:
            return (RESP_OK.STATUS_EXPIRED, f"end_time is {rx - end:.3f} s in the past"), hint
        if end > rx + MAX_COMMAND_DURATION_S:
            return (RESP_OK.STATUS_TOO_DISTANT, f"end_time is more than {MAX_COMMAND_DURATION_S:g} s ahead"), hint
        if req.se2_frame_name not in ("", "body", "flat_body"):
            return (RESP_OK.STATUS_UNKNOWN_FRAME, f"velocity in frame {req.se2_frame_name!r} is not emulated"), hint
        params = spot_command_pb2.MobilityParams()
        if mc.HasField("params") and not mc.params.Unpack(params):
            return (RESP_OK.STATUS_INVALID_REQUEST, "params is not a spot.MobilityParams"), hint
        hint = spot_command_pb2.LocomotionHint.Name(params.locomotion_hint)
        gait = gait_of_hint(hint)
        if gait is None:
            return (RESP_OK.STATUS_UNSUPPORTED, f"locomotion hint {hint} is not emulated"), hint
        vx, vy, vrot = req.velocity.linear.x, req.velocity.linear.y, req.velocity.angular
        given = [vx, vy, vrot]
        if params.HasField("vel_limit"):
            lim = params.vel_limit
            given += [lim.max_vel.linear.x, lim.max_vel.linear.y, lim.max_vel.angular]
            given += [lim.min_vel.linear.x, lim.min_vel.linear.y, lim.min_vel.angular]
        if not all(math.isfinite(v) for v in given):
            return (RESP_OK.STATUS_INVALID_REQUEST, "velocity and vel_limit must be finite numbers"), hint
        hi = (BODY_V_MAX, BODY_V_MAX, BODY_OMEGA_MAX)
        lo = (-BODY_V_MAX, -BODY_V_MAX, -BODY_OMEGA_MAX)
        if params.HasField("vel_limit"):
            lim = params.vel_limit
            mx = (lim.max_vel.linear.x, lim.max_vel.linear.y, lim.max_vel.angular) if lim.HasField("max_vel") else hi
            if lim.HasField("min_vel"):
                mn = (lim.min_vel.linear.x, lim.min_vel.linear.y, lim.min_vel.angular)
            else:
                mn = tuple(-abs(m) for m in mx)
            hi = tuple(min(a, b) for a, b in zip(hi, mx, strict=True))
            lo = tuple(max(a, b) for a, b in zip(lo, mn, strict=True))
        vx, vy, vrot = (float(np.clip(v, a, b)) for v, a, b in zip((vx, vy, vrot), lo, hi, strict=True))
        active.vx, active.vy, active.vrot, active.end_time, active.gait = vx, vy, vrot, end, gait
        return None, hint

    @rpc(robot_command_pb2.RobotCommandFeedbackResponse)
    def RobotCommandFeedback(self, request, context, response, rx):
        emu = self.emu
        cid = request.robot_command_id
        with emu._lock:
            emu._apply_safety(rx)
            known = self.kinds.get(cid)
            if known is None:
                bad_request(response, f"unknown robot command id {cid}")
                return
            kind, body = known
            a = emu.active
            if a is None or a.id != cid:
                status = FB.STATUS_COMMAND_OVERRIDDEN
            elif kind == "velocity" and (a.end_time is None or rx > a.end_time):
                status = FB.STATUS_COMMAND_TIMED_OUT
            else:
                status = FB.STATUS_PROCESSING
            done = emu.transition_done(rx)
            standing, motors = emu.standing, emu.motors
        fb = response.feedback
        if body == "full_body":
            f = fb.full_body_feedback
            f.status = status
            if kind == "stop":
                f.stop_feedback.SetInParent()
            elif kind == "freeze":
                f.freeze_feedback.SetInParent()
            else:
                f.safe_power_off_feedback.status = (
                    basic_command_pb2.SafePowerOffCommand.Feedback.STATUS_POWERED_OFF
                    if motors == "off"
                    else basic_command_pb2.SafePowerOffCommand.Feedback.STATUS_IN_PROGRESS
                )
            return
        m = fb.synchronized_feedback.mobility_command_feedback
        m.status = status
        if kind == "stand":
            sf = basic_command_pb2.StandCommand.Feedback
            m.stand_feedback.status = sf.STATUS_IS_STANDING if standing and done else sf.STATUS_IN_PROGRESS
            m.stand_feedback.standing_state = sf.STANDING_CONTROLLED
        elif kind == "sit":
            sf = basic_command_pb2.SitCommand.Feedback
            m.sit_feedback.status = sf.STATUS_IS_SITTING if not standing and done else sf.STATUS_IN_PROGRESS
        elif kind == "velocity":
            m.se2_velocity_feedback.SetInParent()
        elif kind == "stop":
            m.stop_feedback.SetInParent()
        else:
            m.freeze_feedback.SetInParent()

    @rpc(robot_command_pb2.ClearBehaviorFaultResponse)
    def ClearBehaviorFault(self, request, context, response, rx):
        with self.emu._lock:
            response.lease_use_result.CopyFrom(self.emu.use_lease(request.lease, rx, self.session(context)))
        response.status = response.STATUS_CLEARED


# ---- image ----------------------------------------------------------------------------------------
class ImageService(_Service, image_service_pb2_grpc.ImageServiceServicer):
    """The simulator's forward RGB camera as image source ``front_rgb`` (JPEG or raw RGB)."""

    def _source(self) -> image_pb2.ImageSource:
        cam = self.emu.cfg.perception.camera
        src = image_pb2.ImageSource(name=IMAGE_SOURCE, cols=cam.width, rows=cam.height)
        src.image_type = image_pb2.ImageSource.IMAGE_TYPE_VISUAL
        src.pixel_formats.extend([image_pb2.Image.PIXEL_FORMAT_RGB_U8, image_pb2.Image.PIXEL_FORMAT_GREYSCALE_U8])
        src.image_formats.extend([image_pb2.Image.FORMAT_JPEG, image_pb2.Image.FORMAT_RAW])
        intr = src.pinhole.intrinsics
        intr.focal_length.x, intr.focal_length.y = cam.fx, cam.fy
        intr.principal_point.x, intr.principal_point.y = cam.cx, cam.cy
        return src

    @rpc(image_pb2.ListImageSourcesResponse)
    def ListImageSources(self, request, context, response, rx):
        if self.emu.camera_enabled:
            response.image_sources.append(self._source())

    @rpc(image_pb2.GetImageResponse)
    def GetImage(self, request, context, response, rx):
        emu = self.emu
        IMG = image_pb2.Image
        for req in request.image_requests:
            out = response.image_responses.add()
            if req.image_source_name != IMAGE_SOURCE or not emu.camera_enabled:
                out.status = out.STATUS_UNKNOWN_CAMERA
                continue
            fmt = IMG.FORMAT_JPEG if req.image_format in (IMG.FORMAT_UNKNOWN, IMG.FORMAT_JPEG) else req.image_format
            pix = IMG.PIXEL_FORMAT_RGB_U8 if req.pixel_format == IMG.PIXEL_FORMAT_UNKNOWN else req.pixel_format
            ratio = req.resize_ratio or 1.0
            if fmt not in (IMG.FORMAT_JPEG, IMG.FORMAT_RAW):
                out.status = out.STATUS_UNSUPPORTED_IMAGE_FORMAT_REQUESTED
                continue
            if pix not in (IMG.PIXEL_FORMAT_RGB_U8, IMG.PIXEL_FORMAT_GREYSCALE_U8):
                out.status = out.STATUS_UNSUPPORTED_PIXEL_FORMAT_REQUESTED
                continue
            if not 0.0 < ratio <= 1.0:
                out.status = out.STATUS_UNSUPPORTED_RESIZE_RATIO_REQUESTED
                continue
            quality = int(req.quality_percent) if req.quality_percent > 0 else 75
            with emu._lock:
                frame, snap = emu.frame, emu.snapshot
            if frame is None:
                out.status = out.STATUS_SOURCE_DATA_ERROR
                continue
            key = (fmt, pix, ratio, quality if fmt == IMG.FORMAT_JPEG else 0)
            data = frame.encoded.get(key)
            img = frame.rgb
            if ratio != 1.0:
                img = cv2.resize(
                    img,
                    (max(1, round(img.shape[1] * ratio)), max(1, round(img.shape[0] * ratio))),
                    interpolation=cv2.INTER_AREA,
                )
            if data is None:
                if pix == IMG.PIXEL_FORMAT_GREYSCALE_U8:
                    arr = cv2.cvtColor(img, cv2.COLOR_RGB2GRAY)
                else:
                    arr = img
                if fmt == IMG.FORMAT_JPEG:
                    bgr = arr if arr.ndim == 2 else cv2.cvtColor(arr, cv2.COLOR_RGB2BGR)
                    ok, buf = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, quality])
                    if not ok:
                        out.status = out.STATUS_IMAGE_DATA_ERROR
                        continue
                    data = buf.tobytes()
                else:
                    data = np.ascontiguousarray(arr).tobytes()
                frame.encoded[key] = data
            out.shot.acquisition_time.CopyFrom(ts(frame.t))
            out.shot.frame_name_image_sensor = IMAGE_SOURCE
            out.shot.transforms_snapshot.CopyFrom(transforms_snapshot(emu, snap, with_camera=True))
            out.shot.image.cols, out.shot.image.rows = img.shape[1], img.shape[0]
            out.shot.image.format, out.shot.image.pixel_format = fmt, pix
            out.shot.image.data = data
            out.source.CopyFrom(self._source())
            out.status = out.STATUS_OK


def add_services(emu: EmulatedRobot, server: grpc.Server) -> None:
    """Attach every emulated service to ``server``."""
    auth_service_pb2_grpc.add_AuthServiceServicer_to_server(AuthService(emu), server)
    directory_service_pb2_grpc.add_DirectoryServiceServicer_to_server(DirectoryService(emu), server)
    robot_id_service_pb2_grpc.add_RobotIdServiceServicer_to_server(RobotIdService(emu), server)
    time_sync_service_pb2_grpc.add_TimeSyncServiceServicer_to_server(TimeSyncService(emu), server)
    lease_service_pb2_grpc.add_LeaseServiceServicer_to_server(LeaseService(emu), server)
    power_service_pb2_grpc.add_PowerServiceServicer_to_server(PowerService(emu), server)
    estop_service_pb2_grpc.add_EstopServiceServicer_to_server(EstopService(emu), server)
    robot_state_service_pb2_grpc.add_RobotStateServiceServicer_to_server(RobotStateService(emu), server)
    robot_command_service_pb2_grpc.add_RobotCommandServiceServicer_to_server(RobotCommandService(emu), server)
    if emu.camera_enabled:
        image_service_pb2_grpc.add_ImageServiceServicer_to_server(ImageService(emu), server)
