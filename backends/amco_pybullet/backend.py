"""The PyBullet simulator as an AMCO backend: reset(scenario, seed), step(command), truth(), close().

Outcomes come from physics and perception only: the world and the robot know nothing of which
method drives; failures are read off the simulated body: fallen (tilted over, or the trunk low above the rigid
ground), collided, sunk (high-centred: the soil carries the trunk), stuck (no progress).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import pybullet as p

from amco_cli.core.backend import BackendBase, ScenarioInfo
from amco_cli.core.config import Config, load_config
from amco_cli.core.datatypes import FAILURES, Command, Gait, Observation
from amco_cli.core.errors import UsageError
from amco_cli.core.resources import resource
from amco_cli.core.terrain import Label
from amco_cli.perception.camera import PinholeCamera

from .locomotion import BODY_HEIGHT, GaitController
from .quiet import quiet_c_output
from .robot import TOE_RADIUS, A1Robot, RobotState, configure_physics
from .scenario import (
    Scenario,
    load_library,
    load_scenario,
    load_soils,
    look_colors,
    parse_scenario,
    single_terrain,
)
from .sensors import (
    DEFAULT_RENDERER,
    GRAVITY,
    BodyCamera,
    Frame,
    Lidar,
    MotorPowerModel,
    StereoDepth,
    rotation,
    select_renderer,
)
from .soil import DEPTH, SOFT, FootSoil, TrunkSoil
from .world import Region, World

SETTLE_S = 0.5  # standing still after reset, before the first observation
FALL_HEIGHT = 0.12  # m: body this low above the rigid ground (the firm layer under a soil) is a fall
SUNK_HOLD_S = 1.0  # s the soil must carry the trunk (backend.pybullet.sunk_load_share) before it is sunk
FALL_TILT_DEG = 50.0
STEREO_HZ = 10.0  # depth frames per second of the stereo sensor (the ZED 2i streams depth at 15–100 Hz)


@dataclass(frozen=True)
class Truth:
    """What only the simulator knows: for evaluation and data collection, never for a method."""

    t: float
    fallen: bool
    stuck: bool
    collided: bool
    sunk: bool
    terrain: str  # material under the body
    terrain_label: Label
    region: str
    labels: np.ndarray | None  # label mask of the last camera frame
    base_height: float
    position: tuple[float, float, float]
    #: m of each toe's bottom below the undisturbed soil surface (0 on rigid ground), legs fl, fr, hl, hr
    foot_sinkage: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    #: m/s of each stance toe relative to the ground (0 for a foot in the air), legs fl, fr, hl, hr
    foot_slip: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    #: N the soil carries under the trunk (soil.TrunkSoil; 0 while the trunk is clear of the soil)
    trunk_load: float = 0.0

    @property
    def failure(self) -> str | None:
        """The first failure that happened (in the order of core.datatypes.FAILURES), or None."""
        for name in FAILURES:
            if getattr(self, name):
                return name
        return None


def hide_from_camera(client: int, body: int) -> None:
    """Make a body's visual shapes transparent, which the renderers skip: the body camera never sees the
    robot it is mounted on (its lower edge meets the ground ~0.8 m ahead of the body), and the robot's
    meshes were a third of TinyRenderer's time per frame (28 → 18 ms at 320×240). Collisions are untouched."""
    for link in range(-1, p.getNumJoints(body, physicsClientId=client)):
        p.changeVisualShape(body, link, rgbaColor=[0.0, 0.0, 0.0, 0.0], physicsClientId=client)


def yaw_of(quat: np.ndarray) -> float:
    """Heading of an (x, y, z, w) quaternion."""
    x, y, z, w = quat
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def roll_pitch_of(quat: np.ndarray) -> tuple[float, float]:
    """Roll and pitch of an (x, y, z, w) quaternion (rad)."""
    roll, pitch, _ = p.getEulerFromQuaternion(quat.tolist())
    return roll, pitch


class PybulletBackend(BackendBase):
    """A walking A1 quadruped on the terrains of a scenario, with camera, lidar, IMU and battery."""

    def __init__(self, config: Config | None = None, renderer: str = DEFAULT_RENDERER) -> None:
        """``renderer``: ``tiny`` (TinyRenderer, the default: fastest here) or ``egl`` (PyBullet's EGL
        plugin, TinyRenderer where it does not load); the environment variable ``AMCO_RENDERER`` overrides it."""
        self.cfg = config or load_config()
        pb = self.cfg.backend.pybullet
        if pb.physics_hz % pb.step_hz or pb.physics_hz < pb.step_hz:
            raise UsageError("backend.pybullet: physics_hz must be a whole multiple of step_hz")
        self.client = p.connect(p.GUI if pb.gui else p.DIRECT)
        self.renderer = "tiny" if pb.gui else select_renderer(self.client, renderer)
        self.library = load_library(resource(pb.terrains))
        self.soils = load_soils(resource(pb.terrains))
        self.soil = FootSoil()
        self.trunk_soil = TrunkSoil()
        self.substeps = int(pb.physics_hz // pb.step_hz)
        self.dt = 1.0 / pb.physics_hz
        self.camera_model = PinholeCamera.from_config(self.cfg.perception.camera)
        self.power = MotorPowerModel()
        self.world: World | None = None
        self.robot: A1Robot | None = None
        self.scenario: Scenario | None = None
        self._render = True

    # ---- episode -----------------------------------------------------------------------------
    @property
    def period_s(self) -> float:
        """Simulated time one ``step`` covers (the navigator's control period)."""
        return self.substeps * self.dt

    def reset(
        self, scenario: str | Scenario | dict | None = "flat", seed: int = 0, options: Mapping[str, Any] | None = None
    ) -> Observation:
        """Build the scenario with this seed, stand the robot at its start, return the first observation.

        ``scenario``: a name in configs/scenarios/, a path to a scenario YAML, a parsed mapping, or
        ``terrain:NAME`` for a long straight course of one material (data collection).
        ``options``: ``{"camera": False}`` renders no frames this episode (the caller reads no images;
        rendering is most of a step's cost, and the camera draws nothing from the physics or its RNG).
        """
        self._render = bool((options or {}).get("camera", True))
        self.scenario = scenario = self._resolve(scenario)
        if self.world is not None:
            self.world.close()
        cid = self.client
        p.resetSimulation(physicsClientId=cid)
        configure_physics(cid)
        p.setTimeStep(self.dt, physicsClientId=cid)
        self.seed = seed
        self.rng = np.random.default_rng([seed, 31337])
        self.world = World(cid, scenario, self.library, seed, soils=self.soils)
        self.soil.reset()
        self.trunk_soil.reset()
        sx, sy, syaw = scenario.start
        hit = p.rayTest([sx, sy, 2.0], [sx, sy, -1.0], physicsClientId=cid)[0]
        ground_z = float(hit[3][2]) if hit[0] >= 0 else 0.0  # rocks: start above the stones
        # feet just above the ground: a drop would press the feet into soft soil deeper than standing does
        start = (sx, sy, max(ground_z, 0.0) + BODY_HEIGHT + TOE_RADIUS + 0.005)
        self.robot = A1Robot(cid, start_pos=start, start_yaw=syaw)
        self.robot.reset(start, syaw)
        if not self.cfg.backend.pybullet.gui:
            hide_from_camera(cid, self.robot.body_id)
        self.controller = GaitController(self.dt)
        self.controller.reset()
        self.lut = self.world.label_lut(self.robot.body_id)
        pb = self.cfg.backend.pybullet
        self.lidar = Lidar(cid, pb.lidar_beams, pb.lidar_range_m)
        self.stereo = StereoDepth(self.lidar.angles, seed)
        self.stereo_ranges = np.full(len(self.lidar.angles), self.stereo.max_range)
        self._reflectance = {  # mean of each obstacle's colour: its reflectance for the stereo sensor
            oid: float(np.mean(p.getVisualShapeData(oid, physicsClientId=cid)[0][7][:3]))
            for oid in self.world.obstacle_ids
        }
        self.t = 0.0
        self.sim_t = 0.0
        self.command = Command.stop()
        #: the trunk's (quaternion, angular, linear velocity) of the last exposure time's physics steps, rotated into
        #: the body frame only when a frame is rendered (what the motion blur reads); none kept without a camera
        self._motion: deque[tuple[np.ndarray, np.ndarray, np.ndarray]] = deque(
            maxlen=max(1, int(pb.max_exposure_s / self.dt)))
        self._keep_motion = self._render and pb.camera_hz > 0
        self._vel_hist: deque[np.ndarray] = deque(maxlen=5)
        self._progress: deque[tuple[float, float, float, float]] = deque()
        self._sunk_since: float | None = None
        self._flags = dict.fromkeys(FAILURES, False)
        self.frame: Frame | None = None
        self._next_frame_t = 0.0
        self._next_stereo_t = 0.0
        self._next_scan_t = 0.0
        self._scan: tuple = ()
        self._power_acc = 0.0
        self._power_n = 0
        self._tau_acc = np.zeros(12)
        self._state = self.robot.read_state()
        stop = Command.stop()
        for _ in range(int(SETTLE_S / self.dt)):
            self._physics_step(stop, stop.gait.value)
        st = self._state
        dz = self.camera_model.mount_height - float(st.base_pos[2])
        self.camera = BodyCamera(cid, self.camera_model, dz, seed, self.renderer)
        self.sim_t = 0.0
        self.t = 0.0
        return self._observe(st)

    def _resolve(self, scenario: str | Scenario | dict | None) -> Scenario:
        """A scenario from a name, a path, a mapping or ``terrain:NAME`` (reset's argument)."""
        scenario = "flat" if scenario is None else scenario
        if isinstance(scenario, str) and scenario.startswith("terrain:"):
            material = scenario.split(":", 1)[1]
            if material not in self.library:
                known = ", ".join(self.library)
                raise UsageError(f"unknown terrain {material!r} (terrain library: {known})")
            return parse_scenario(single_terrain(material), scenario, self.library)
        if isinstance(scenario, str):
            return load_scenario(scenario, self.library)
        if isinstance(scenario, dict):
            return parse_scenario(scenario, "scenario", self.library)
        return scenario

    def step(self, command: Command) -> Observation:
        """Apply ``command`` for one step period (1/step_hz) of physics, then observe. The command is applied as
        given: ``load_backend`` puts the gate in front that clips it to ``LIMITS`` (a backend made directly is
        not limited; wrap it with ``amco_cli.core.motion_gate.limit_motion(b, LIMITS)``)."""
        if self.robot is None:
            raise UsageError("call reset() before step()")
        self.command = command  # already within the plugin's limits: load_backend's gate clipped it
        gait = Gait(command.gait).value
        for _ in range(self.substeps):
            self._physics_step(command, gait)
        self.t += self.substeps * self.dt
        st = self._state
        self._check_failures(st)
        return self._observe(st)

    def _physics_step(self, command: Command, gait: str) -> None:
        """One physics step: torques from the state read after the last one, the soil's forces, Bullet's step,
        then the state read once for every consumer (controller, soil, sensors, failures, truth)."""
        robot = self.robot
        st = self._state
        tau = self.controller.torques(self.sim_t, st, float(command.v), float(command.omega), gait)
        applied = robot.apply_torques(tau)
        self._apply_soil(st)
        p.stepSimulation(physicsClientId=self.client)
        self.sim_t += self.dt
        self._power_acc += self.power.power(applied, st.dq)
        self._tau_acc += applied
        self._power_n += 1
        if self._keep_motion:
            self._motion.append((st.base_quat, st.base_ang_vel, st.base_lin_vel))
        self._vel_hist.append(st.base_lin_vel)  # a state's arrays are its own: no copy needed
        self._state = robot.read_state()

    def _apply_soil(self, st: RobotState) -> None:
        """The foot-soil law under the toes, the stems' snag on a swinging toe and the drag of stems, water
        or mud on the lower legs (soil.py); sets the soil's foot-contact flags for the next state read."""
        w, robot, cid = self.world, self.robot, self.client
        if not w.any_soil:  # rigid ground everywhere (flat, rocks): the soil has nothing to do
            return
        pos, vel = st.foot_pos.tolist(), st.foot_vel.tolist()
        toe, leg = self.soil.step_rows(pos, vel, w.soil_rows(pos))
        robot.extra_contact = self.soil.contact_list()
        robot.extra_force = [f[2] for f in toe]
        apply, body, frame = p.applyExternalForce, robot.body_id, p.WORLD_FRAME
        for k in range(len(pos)):
            f = toe[k]
            if f[0] or f[1] or f[2]:  # (any non-zero component, as |f|₁ > 0)
                x, y, z = pos[k]
                apply(body, robot.foot_links[k], f, (x, y, z - TOE_RADIUS), frame, physicsClientId=cid)
            f = leg[k]
            if f[0] or f[1] or f[2]:
                x, y, z = pos[k]
                apply(body, robot.lower_leg_links[k], f, (x, y, z + 0.1), frame, physicsClientId=cid)  # above the toe
        trunk = self.trunk_soil
        if st.base_pos[2] < trunk.reach or trunk.engaged:  # the trunk's bottom may be in the soil
            pts, vels = trunk.world_points(st.base_pos.tolist(), rotation(st.base_quat).tolist(),
                                           st.base_lin_vel.tolist(), st.base_ang_vel.tolist())
            for pt, f in zip(pts, trunk.step(pts, vels, w.trunk_rows(pts)), strict=True):
                if f[0] or f[1] or f[2]:
                    apply(body, -1, f, pt, frame, physicsClientId=cid)

    # ---- sensing -----------------------------------------------------------------------------
    def _observe(self, st: RobotState) -> Observation:
        pb = self.cfg.backend.pybullet
        yaw = yaw_of(st.base_quat)
        if self.t + 1e-9 >= self._next_scan_t:  # a scan at lidar_hz; between scans the latest one is what is read
            self._scan = self.lidar.cast(st.base_pos, yaw, self.world.obstacle_ids)
            self._next_scan_t += 1.0 / pb.lidar_hz
        true_ranges, hit_ids = self._scan
        if self._render and pb.camera_hz > 0 and self.t + 1e-9 >= self._next_frame_t:
            lux = self.scenario.lighting.at(float(st.base_pos[0]))
            rates, vels = self._body_motion()
            self.frame = self.camera.render(
                self.t, st.base_pos, st.base_quat, rates, vels, lux, pb.max_exposure_s, self.lut
            )
            self._next_frame_t += 1.0 / pb.camera_hz
        if self.t + 1e-9 >= self._next_stereo_t:  # the stereo pairs: the same light and sensor law
            lux = self.scenario.lighting.at(float(st.base_pos[0]))
            refl = np.array([self._reflectance.get(int(i), 0.0) for i in hit_ids])
            self.stereo_ranges = self.stereo.scan(true_ranges, refl, lux, pb.max_exposure_s)
            self._next_stereo_t += 1.0 / STEREO_HZ
        # what a decimating sensor reads: the means over the physics steps since the last observation. One step's
        # torque, read at 50 Hz, aliases its millisecond spikes at touch-down and lift-off at instants locked to the
        # gait clock (every gait's frequency divides 50 Hz): docs/method.md "The crawl's steady states"
        n = max(self._power_n, 1)
        power = self._power_acc / n
        torque = self._tau_acc / n if self._power_n else st.tau.copy()
        self._power_acc, self._power_n = 0.0, 0
        self._tau_acc = np.zeros(12)
        current, voltage = self.power.current_voltage(power)
        r = rotation(st.base_quat)
        if len(self._vel_hist) >= 2:
            acc = (self._vel_hist[-1] - self._vel_hist[0]) / ((len(self._vel_hist) - 1) * self.dt)
        else:
            acc = np.zeros(3)
        specific_force = r.T @ (acc - GRAVITY) + self.rng.normal(0, 0.05, 3)
        gyro = r.T @ st.base_ang_vel + self.rng.normal(0, 0.005, 3)
        ranges = np.where(np.isfinite(true_ranges), true_ranges, self.lidar.max_range)
        return Observation(
            t=self.t,
            joint_position=st.q.copy(),
            joint_velocity=st.dq.copy(),
            joint_torque=torque,
            foot_contact=st.foot_contact.copy(),
            battery_current=float(current),
            battery_voltage=float(voltage),
            pose=(float(st.base_pos[0]), float(st.base_pos[1]), float(yaw)),
            rgb=self.frame.rgb if self.frame else None,
            rgb_t=self.frame.t if self.frame else None,
            imu_accel=specific_force,
            imu_gyro=gyro,
            ranges=ranges,
            range_angles=self.lidar.angles.copy(),
            attitude=(float(math.atan2(r[2, 1], r[2, 2])), float(math.asin(max(-1.0, min(1.0, -r[2, 0]))))),
            extra={
                "range_max": self.lidar.max_range,
                # Spot-like stereo depth on the same beams (max where no valid return): configs/methods obstacles
                "stereo_ranges": self.stereo_ranges.copy(),
                "stereo_range_max": self.stereo.max_range,
            },
        )

    def _body_motion(self) -> tuple[np.ndarray, np.ndarray]:
        """Body-frame angular and linear velocities over the last exposure time (the camera's motion blur)."""
        if not self._motion:
            return np.zeros((1, 3)), np.zeros((1, 3))
        rates, vels = [], []
        for quat, ang, lin in self._motion:
            r = rotation(quat)
            rates.append(r.T @ ang)
            vels.append(r.T @ lin)
        return np.array(rates), np.array(vels)

    def _check_failures(self, st: RobotState) -> None:
        f = self._flags
        roll, pitch = roll_pitch_of(st.base_quat)
        row = self.world.soil_rows([st.base_pos.tolist()])[0]
        firm = -row[DEPTH] if row[SOFT] else 0.0  # the rigid ground under the trunk
        if st.base_pos[2] - firm < FALL_HEIGHT or max(abs(roll), abs(pitch)) > math.radians(FALL_TILT_DEG):
            f["fallen"] = True
        obstacles = self.world.obstacle_ids  # one query for the robot's contacts, not one per obstacle
        if obstacles and any(cp[2] in obstacles
                             for cp in p.getContactPoints(bodyA=self.robot.body_id, physicsClientId=self.client)):
            f["collided"] = True
        # Sunk: high-centred, the soil under the trunk carrying a share of the robot's weight for SUNK_HOLD_S
        if self.trunk_soil.load >= self.cfg.backend.pybullet.sunk_load_share * self.robot.MASS * -GRAVITY[2]:
            self._sunk_since = self.t if self._sunk_since is None else self._sunk_since
            if self.t - self._sunk_since >= SUNK_HOLD_S - 1e-9:
                f["sunk"] = True
        else:
            self._sunk_since = None
        # Stuck: commanded forward but no progress over the scenario's stuck window.
        self._progress.append((self.t, float(st.base_pos[0]), float(st.base_pos[1]), float(self.command.v)))
        window = self.scenario.stuck_s
        while self._progress and self._progress[0][0] < self.t - window:
            self._progress.popleft()
        t0, x0, y0, _ = self._progress[0]
        if self.t - t0 >= window - 1e-6:
            moved = math.hypot(st.base_pos[0] - x0, st.base_pos[1] - y0)
            mean_v = float(np.mean([q[3] for q in self._progress]))
            if mean_v > 0.1 and moved < 0.2 * mean_v * window:
                f["stuck"] = True

    def termination(self) -> str | None:
        """A physical failure (core.datatypes.FAILURES: fallen, collided, sunk, stuck) ends the episode."""
        for name in FAILURES:
            if self._flags.get(name):
                return name
        return None

    def scenario_info(self) -> ScenarioInfo | None:
        """The goal, time limit and layout of the scenario of the last reset."""
        sc = self.scenario
        return None if sc is None else ScenarioInfo(sc.name, sc.goal, sc.time_limit_s, sc, look_colors(self.library),
                                                  stuck_s=sc.stuck_s)

    def truth(self) -> Truth:
        """The simulator's ground truth now (never for a method)."""
        st = self._state
        region: Region = self.world.region_at(float(st.base_pos[0]), float(st.base_pos[1]))
        slip = np.where(st.foot_contact, np.hypot(st.foot_vel[:, 0], st.foot_vel[:, 1]), 0.0)
        return Truth(
            t=self.t,
            labels=self.frame.labels if self.frame else None,
            terrain=region.material,
            terrain_label=region.label,
            region=region.name,
            base_height=float(st.base_pos[2]),
            position=tuple(float(v) for v in st.base_pos),  # type: ignore[arg-type]
            foot_sinkage=tuple(float(v) for v in self.soil.sinkage),  # type: ignore[arg-type]
            foot_slip=tuple(float(v) for v in slip),  # type: ignore[arg-type]
            trunk_load=self.trunk_soil.load,
            **self._flags,
        )

    def close(self) -> None:
        """Disconnect the physics client and remove temporary files."""
        if self.world is not None:
            self.world.close()
            self.world = None
        if self.client is not None and p.isConnected(self.client):
            with quiet_c_output():  # the EGL plugin says goodbye on stdout
                p.disconnect(self.client)
        self.client = None
