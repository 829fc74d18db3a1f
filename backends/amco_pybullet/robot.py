"""The Unitree A1 quadruped in PyBullet: loading, joint bookkeeping, state read-out and PD/torque control.

Joint angles are the raw A1 URDF joint angles, only reordered to the Spot convention (legs fl, fr, hl, hr; per
leg hx = hip abduction, hy = hip flexion (A1 "upper"), kn = knee (A1 "lower")).  The A1 abduction axis is +x for
every leg, so a positive ``hx`` moves the foot to +y (outward for left legs, inward for right legs); a positive
``hy`` swings the foot backwards; the knee is always negative (about -2.7 .. -0.92 rad).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pybullet as p
import pybullet_data

TIME_STEP = 1.0 / 500.0
SOLVER_ITERATIONS = 30
GRAVITY = -9.81

LEGS: tuple[str, ...] = ("fl", "fr", "hl", "hr")
SPOT_ORDER: tuple[str, ...] = tuple(f"{leg}.{j}" for leg in LEGS for j in ("hx", "hy", "kn"))
_A1_LEG = {"fl": "FL", "fr": "FR", "hl": "RL", "hr": "RR"}
_A1_JOINT = {"hx": "hip", "hy": "upper", "kn": "lower"}

# Geometry of the A1 URDF (metres), body frame: x forward, y left, z up.
HIP_OFFSETS = np.array([[0.183, 0.047, 0.0], [0.183, -0.047, 0.0], [-0.183, 0.047, 0.0], [-0.183, -0.047, 0.0]])
TRUNK_COM = np.array([0.012731, 0.002186, 0.000515])  # base (inertial) frame origin in the trunk link frame
ABD_OFFSET = np.array([0.08505, -0.08505, 0.08505, -0.08505])  # hip-flexion axis offset along y, per leg
THIGH_LENGTH = 0.2
CALF_LENGTH = 0.2
TOE_RADIUS = 0.02

STAND_Q = np.tile(np.array([0.0, 0.8, -1.6]), 4)  # nominal standing joint angles, Spot order
TORQUE_LIMIT = 33.0
KP = 200.0
KD = 3.0
FOOT_FRICTION = 1.0  # Bullet multiplies the two friction coefficients: the ground's value is what counts


def configure_physics(client: int) -> None:
    """The physics settings the locomotion controller is tuned for (500 Hz, gravity, solver iterations)."""
    p.setTimeStep(TIME_STEP, physicsClientId=client)
    p.setGravity(0.0, 0.0, GRAVITY, physicsClientId=client)
    p.setPhysicsEngineParameter(numSolverIterations=SOLVER_ITERATIONS, physicsClientId=client)


@dataclass
class RobotState:
    """Proprioceptive state; joints in Spot order (12,), feet in leg order fl, fr, hl, hr (4,)."""

    q: np.ndarray = field(default_factory=lambda: np.zeros(12))
    dq: np.ndarray = field(default_factory=lambda: np.zeros(12))
    tau: np.ndarray = field(default_factory=lambda: np.zeros(12))
    base_pos: np.ndarray = field(default_factory=lambda: np.zeros(3))  # trunk inertial frame (COM), world
    base_quat: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 0.0, 1.0]))  # x, y, z, w
    base_lin_vel: np.ndarray = field(default_factory=lambda: np.zeros(3))  # world frame
    base_ang_vel: np.ndarray = field(default_factory=lambda: np.zeros(3))  # world frame
    foot_contact: np.ndarray = field(default_factory=lambda: np.zeros(4, dtype=bool))
    foot_pos: np.ndarray = field(default_factory=lambda: np.zeros((4, 3)))  # world frame, toe-sphere centres
    foot_vel: np.ndarray = field(default_factory=lambda: np.zeros((4, 3)))  # world frame, toe-sphere centres
    #: normal force on each toe (N): Bullet's rigid contacts plus the soil law's (the A1's foot force sensors)
    foot_force: np.ndarray = field(default_factory=lambda: np.zeros(4))


def _yaw_quat(yaw: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, float(np.sin(yaw / 2.0)), float(np.cos(yaw / 2.0)))


class A1Robot:
    """An A1 loaded into ``client``; torque-controlled, state read with a handful of batched calls."""

    def __init__(self, client: int, start_pos=(0.0, 0.0, 0.32), start_yaw: float = 0.0):
        self.client = client
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=client)
        flags = p.URDF_USE_INERTIA_FROM_FILE
        self.body_id = p.loadURDF(
            "a1/a1.urdf", start_pos, _yaw_quat(start_yaw), useFixedBase=False, flags=flags, physicsClientId=client
        )
        names = {}
        for j in range(p.getNumJoints(self.body_id, physicsClientId=client)):
            info = p.getJointInfo(self.body_id, j, physicsClientId=client)
            names[info[1].decode()] = j
            names["link:" + info[12].decode()] = j
        self.joint_ids: list[int] = [
            names[f"{_A1_LEG[n.split('.')[0]]}_{_A1_JOINT[n.split('.')[1]]}_joint"] for n in SPOT_ORDER
        ]
        self.foot_links: list[int] = [names[f"link:{_A1_LEG[leg]}_toe"] for leg in LEGS]
        self.lower_leg_links: list[int] = [names[f"link:{_A1_LEG[leg]}_lower"] for leg in LEGS]
        self._foot_index = {link: i for i, link in enumerate(self.foot_links)}
        self.MASS = float(
            sum(
                p.getDynamicsInfo(self.body_id, j, physicsClientId=client)[0]
                for j in range(-1, p.getNumJoints(self.body_id, physicsClientId=client))
            )
        )
        for link in self.foot_links:
            p.changeDynamics(
                self.body_id,
                link,
                lateralFriction=FOOT_FRICTION,
                spinningFriction=0.0,
                rollingFriction=0.0,
                physicsClientId=client,
            )
        for j in range(-1, p.getNumJoints(self.body_id, physicsClientId=client)):
            p.changeDynamics(self.body_id, j, linearDamping=0.0, angularDamping=0.0, physicsClientId=client)
        for j in self.joint_ids:
            p.changeDynamics(self.body_id, j, jointDamping=0.0, physicsClientId=client)
        p.setJointMotorControlArray(
            self.body_id, self.joint_ids, p.VELOCITY_CONTROL, forces=[0.0] * 12, physicsClientId=client
        )
        self._tau = np.zeros(12)
        #: foot contacts that Bullet does not see (the soil law's, set by the backend each step)
        self.extra_contact = [False] * 4
        #: the soil law's normal force on each toe (N), set by the backend each step with ``extra_contact``
        self.extra_force = [0.0] * 4
        self.reset(start_pos, start_yaw)

    # ------------------------------------------------------------------ control
    def reset(self, pos=(0.0, 0.0, 0.32), yaw: float = 0.0) -> None:
        """Put the robot at ``pos``/``yaw`` with the nominal standing joint angles and zero velocity."""
        c = self.client
        p.resetBasePositionAndOrientation(self.body_id, pos, _yaw_quat(yaw), physicsClientId=c)
        p.resetBaseVelocity(self.body_id, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), physicsClientId=c)
        for j, q in zip(self.joint_ids, STAND_Q, strict=True):
            p.resetJointState(self.body_id, j, float(q), 0.0, physicsClientId=c)
        self._tau = np.zeros(12)

    def apply_torques(self, tau_spot_order: np.ndarray) -> np.ndarray:
        """Clip to ±TORQUE_LIMIT and apply with TORQUE_CONTROL; returns the clipped torques."""
        # np.minimum/np.maximum: np.clip's Python wrapper costs more than the clip on 12 numbers, 500 times a second
        tau = np.minimum(np.maximum(np.asarray(tau_spot_order, dtype=float), -TORQUE_LIMIT), TORQUE_LIMIT)
        p.setJointMotorControlArray(
            self.body_id, self.joint_ids, p.TORQUE_CONTROL, forces=tau.tolist(), physicsClientId=self.client
        )
        self._tau = tau
        return tau

    def pd_torques(self, q_des: np.ndarray, state: RobotState, kp: float = KP, kd: float = KD) -> np.ndarray:
        """τ = Kp (q_des − q) − Kd dq (not clipped)."""
        return kp * (q_des - state.q) - kd * state.dq

    # ------------------------------------------------------------------ state
    def read_state(self) -> RobotState:
        """The state now, from five batched PyBullet calls (once per physics step: every consumer shares it)."""
        c, body = self.client, self.body_id
        js = p.getJointStates(body, self.joint_ids, physicsClientId=c)
        pos, quat = p.getBasePositionAndOrientation(body, physicsClientId=c)
        lin, ang = p.getBaseVelocity(body, physicsClientId=c)
        ls = p.getLinkStates(body, self.foot_links, computeLinkVelocity=1, computeForwardKinematics=1,
                             physicsClientId=c)
        contact = list(self.extra_contact)
        force = list(self.extra_force)
        index = self._foot_index
        for cp in p.getContactPoints(bodyA=body, physicsClientId=c):
            if cp[2] != body:  # self-contact does not count
                i = index.get(cp[3])
                if i is not None:
                    contact[i] = True
                    force[i] += cp[9]
        return RobotState(
            q=np.array([s[0] for s in js]),
            dq=np.array([s[1] for s in js]),
            tau=self._tau,  # apply_torques makes a new array each step: nothing writes into it
            base_pos=np.array(pos),
            base_quat=np.array(quat),
            base_lin_vel=np.array(lin),
            base_ang_vel=np.array(ang),
            foot_contact=np.array(contact),
            foot_pos=np.array([s[4] for s in ls]),
            foot_vel=np.array([s[6] for s in ls]),
            foot_force=np.array(force),
        )
