"""A gait controller for the A1: trot, crawl and amble driven by (v, omega).

The trot and the amble are dynamic gaits on a clock (this module); the crawl is a static walk driven by events
(static_walk.StaticWalk): the controller hands the legs to it once every foot stands and takes them back between
two of its steps.

Structure of the clock gaits (vectorised over the four legs, order fl, fr, hl, hr):

* Gait clock.  A master clock and one phase per leg, counted from lift-off: a leg swings for ``1 - duty`` of the
  cycle, then stands.  Gaits differ by frequency, duty factor, swing height and ``lag``, the delay from a hind leg's
  lift-off to that of the fore leg on the same side (0.3: the amble, 0.5: trot).  A swing always keeps the duration
  it started with.  Gait switches are blended: the leg phases converge on the new offsets through a bounded phase
  correction (each leg at most ±50 % faster or slower, never backwards), and frequency, duty and swing height are
  rate-limited, so a switch never makes a leg jump or lift off early.  A switch into the crawl lets the swings under
  way land, lifts no other leg, and starts the static walk when every foot stands.
* Foot targets, trunk frame, relative to the trunk centre.  A stance foot moves backwards with the stride velocity
  (forward, lateral, yaw); a swing foot goes from its lift-off point to a Raibert foothold (half the stance stride
  plus a gain times the velocity error; laterally the measured velocity) on a cycloid with a raised-cosine lift.
* Feedback.  A PI loop on the measured forward speed and one on the yaw rate set the stride velocity and the
  differential stride (so that the speed matches the command on soft or draggy ground), bounded by the leg's reach
  (``STRIDE_REACH``; the speed integral stops at the bound), a slow integral removes lateral drift, a roll/pitch-rate
  term (IMU) shortens or lengthens the stance legs, and an integrator holds the trunk height above the stance feet.
  Targets in the trunk frame make stiff stance legs hold the trunk parallel to the stance feet's plane.
* Soft ground.  A foot that sank during its stance (world height at first contact minus its lowest height) swings
  that much higher on its next step, so that it comes out of its hole.
* Joints.  Analytic leg IK, joint PD, plus a feed-forward on the stance legs, τ = Jᵀ f, with f the vertical force of
  a stance force distribution (``_stance_forces``): the least-norm forces that carry the weight about the whole
  robot's COM, each foot weighted by a load ramp that vanishes at touch-down and lift-off.  Over the same ramp a
  leaving foot's target rises by ``UNLOAD_DZ``, so that the position-controlled leg gives its load to the others
  before it lifts.

The ``t`` argument of :meth:`GaitController.torques` is accepted for the interface; the controller keeps its own
clock, advanced by ``control_dt`` per call, which keeps it deterministic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from amco_cli.core.datatypes import GAIT_NAMES

from .legs import BODY_HEIGHT, HIP_LIST, NOM, NOMINAL_FEET, leg_ik
from .limits import LIMITS
from .robot import CALF_LENGTH, KD, KP, RobotState
from .static_walk import StaticWalk

GAITS = GAIT_NAMES  # the controller's gaits: the core's (trot, crawl, amble)


def liftoff_offsets(lag: float) -> np.ndarray:
    """Lift-off time of each leg (fl, fr, hl, hr) as a fraction of the cycle for a lateral-sequence gait whose fore
    leg lifts ``lag`` after the hind leg of the same side, centred so that changing ``lag`` moves the front and the
    hind legs by the same amount (trot <-> amble <-> crawl switches move a phase by at most 0.125)."""
    return (np.array([lag, 0.5 + lag, 0.0, 0.5]) - lag / 2.0) % 1.0


GAIT_PARAMS: dict[str, dict[str, float]] = {
    "trot": {"freq": 2.5, "duty": 0.55, "lift": 0.07, "lag": 0.5},
    "amble": {"freq": 2.0, "duty": 0.65, "lift": 0.07, "lag": 0.3},
    "crawl": {"freq": 1.0, "duty": 0.8, "lift": 0.07, "lag": 0.25},
}
_LIFTOFF = {g: liftoff_offsets(v["lag"]) for g, v in GAIT_PARAMS.items()}
_LIFTOFF_LISTS = {g: v.tolist() for g, v in _LIFTOFF.items()}

_TWO_PI = 2.0 * math.pi


def _clip(x: float, lo: float, hi: float) -> float:
    return lo if x < lo else hi if x > hi else x


@dataclass(slots=True)
class _StepVars:
    """What one control step's sections (:meth:`GaitController.torques`) hand on to the next: made once with the
    controller and overwritten every step, so splitting the step into methods adds no allocation to it."""

    r20: float = 0.0  # third row of the trunk's rotation matrix (gravity in the trunk frame)
    r21: float = 0.0
    r22: float = 1.0
    roll: float = 0.0
    pitch: float = 0.0
    vel_filter: float = 0.0  # the velocity filter's gain this step, dt / (VEL_FILTER_TAU + dt)
    h_ref: float = 0.0  # trunk height to hold
    vsx: float = 0.0  # stride velocity: forward, lateral, yaw
    vsy: float = 0.0
    ws: float = 0.0
    half: float = 0.0  # half a stance's duration (s)
    rx: float = 0.0  # Raibert foothold offsets
    ry: float = 0.0
    c_roll: float = 0.0  # attitude terms of the stance legs' lengths
    c_pitch: float = 0.0
    z0: float = 0.0  # foot height target below the trunk
    targets: list = field(default_factory=list)  # per leg (x, y, dz, feed-forward weight), trunk frame
    load_w: list = field(default_factory=list)  # per leg load weight of the stance force distribution
    legs: list = field(default_factory=list)  # per leg IK results (lx, ly, lz, zp, hip, thigh + knee, weight)
    q_des: list = field(default_factory=list)  # joint set points (12,)
    wsum: float = 0.0  # sum of the stance legs' feed-forward weights


class GaitController:
    """Joint torques (Spot order) for a commanded forward speed ``v_cmd`` (m/s) and yaw rate ``omega_cmd`` (rad/s)."""

    # fastest speed each gait held within ±5 % with no fall on every probe ground, straight and turning
    # (tools/probe_locomotion.py; flat alone: trot 1.0, amble 0.7). The crawl is a static walk (static_walk.py,
    # issue 40): its body moves only while four feet stand, and a step's shift, unload and swing take 0.7–0.8 s,
    # so it tops out at 0.09 m/s on the probe grounds (tools/probe_crawl.py; the clock crawl it replaced ran 0.2).
    # Nothing clips to these: the trot's, the fastest, is the plugin's hard limit (limits.LIMITS.v_max, which
    # load_backend's gate clips every command to); the slower gaits' are what planner.v_max_amble and v_max_crawl
    # stay under (docs/backends.md).
    V_MAX: ClassVar[dict[str, float]] = {"trot": LIMITS.v_max, "amble": 0.6, "crawl": 0.09}

    MASS = 12.458  # kg, the A1 URDF
    # joint gains: stance / swing
    KP_STANCE = KP
    KD_STANCE = KD
    KP_SWING = KP
    KD_SWING = KD
    FF_GAIN = 1.0  # fraction of the weight in the stance feed-forward
    FF_RAMP = 0.15  # fraction of the stance over which the feed-forward ramps in / out
    # speed / yaw loops
    K_SPEED_P = 0.3
    K_SPEED_I = 1.5
    SPEED_I_MAX = 0.4
    K_LAT_I = 0.5
    K_YAW_P = 0.3
    K_YAW_I = 1.5
    YAW_I_MAX = 0.6
    # foot placement
    K_RAIBERT = 0.05
    K_RAIBERT_Y = 0.03
    # m, the farthest a stance foot goes fore or aft of its nominal point (the stride's half). An assumption: half the
    # A1 leg's horizontal reach at the standing height, √(0.4² − 0.27²) = 0.295 m (docs/scenarios.md)
    STRIDE_REACH = 0.15
    # attitude / height (leg-length corrections)
    K_ATT_P = 0.0  # trunk-frame targets already level the trunk through the stiff stance legs
    K_ATT_I = 0.0
    K_ATT_D = 0.08
    ATT_I_MAX = 0.25
    K_HEIGHT_I = 2.0
    HEIGHT_I_MAX = 0.05
    # the trunk's shift over the feet (the static walk's sway) decays over this long once the clock gaits walk
    SHIFT_TAU = 0.15
    # stance force distribution: the feed-forward vertical force of each stance foot from the balance of the weight
    # about the whole robot's COM over the stance feet, each foot weighted by a load
    # ramp that vanishes at touch-down and lift-off (_stance_forces); over the same ramp a leaving foot's target rises
    # by UNLOAD_DZ, so that the position-controlled leg sheds its load onto the others before it lifts
    FORCE_DIST = True
    COM_OFFSET = (-0.018, 0.0)  # whole robot's COM in the trunk (inertial) frame, A1 URDF at the stand pose (m)
    LOAD_IN = 0.08  # fraction of the stance over which a foot's load ramps in after touch-down
    LOAD_OUT = 0.08  # ... and out before lift-off (the crawl's four-foot phase is 0.0625 of its stance)
    LOAD_FLOOR = 0.02  # the smallest load weight of a stance foot
    UNLOAD_DZ = 0.02  # m: a stance foot's target rises this much over its load ramp-out before lift-off
    SWAY_H = 0.25  # m, the whole robot's COM above the toes (the lever of the feet's horizontal forces)
    COM_X = 0.0  # trunk ahead of the feet's centre (m), every gait: the whole robot's COM over the feet
    CRAWL_DROP = 0.0  # the crawl may carry the trunk this much lower (m); 0.03 did not help in wet sand
    # soft ground: a foot that sank during its stance lifts higher by this fraction of its sinkage
    K_SINK_LIFT = 1.0
    SINK_LIFT_MAX = 0.06
    # the static walk takes the legs once every foot stands on the clock and the stance has settled: three feet or
    # more on the ground and the trunk within this tilt (rad, 5.7°) — or after SETTLE_MAX_S all the same (a robot
    # dropped onto rocks starts on two feet, pitched 15°, and a step from there fell)
    SETTLED_TILT = 0.1
    SETTLED_V = 0.05  # m/s: ... and the trunk this slow
    SETTLE_MAX_S = 1.5
    # a switch lowers the step frequency only once every leg's phase is within SYNC_TOL (cycles) of the new gait's
    # offsets: re-sequencing the legs at 1 Hz left a trot's diagonal pair in the crawl's first steps (an assumption)
    SYNC_TOL = 0.05
    # filters and ramps
    VEL_FILTER_TAU = 0.05
    RATE_FILTER_TAU = 0.01
    ACCEL = LIMITS.accel_v  # m/s², command ramp (the plugin's declared accel_v)
    ALPHA_ACCEL = LIMITS.accel_omega  # rad/s², command ramp (the plugin's declared accel_omega)
    SYNC_RATE = 1.5  # phase correction per unit phase error during gait switches
    DUTY_RATE = 0.5  # 1/s
    FREQ_RATE = 2.0  # Hz/s
    LIFT_RATE = 0.1  # m/s

    def __init__(self, control_dt: float = 1 / 500):
        self.dt = float(control_dt)
        self._sv = _StepVars()
        self.reset()

    def reset(self) -> None:
        """Forget all state; the next call starts the requested gait from a four-foot stance."""
        self.gait = ""
        self._start_gait("trot")
        self.feet = NOMINAL_FEET.tolist()  # per leg [x, y], trunk frame
        self.lift_xy = NOMINAL_FEET.tolist()
        self.v_ref = 0.0
        self.w_ref = 0.0
        self.v_f = [0.0, 0.0]
        self.w_f = 0.0
        self.rate_f = [0.0, 0.0]
        self.i_v = [0.0, 0.0]
        self.i_w = 0.0
        self.i_att = [0.0, 0.0]
        self.stride_v = 0.0  # the forward stride velocity of the last step (m/s), after the reach bound
        self.i_h = 0.0
        self.h_meas = BODY_HEIGHT
        self.shift = [0.0, 0.0]
        self.shift_v = [0.0, 0.0]  # filtered rate of the shift (removed from the measured velocity)
        self.z_td = [None] * 4  # world height of each stance foot at its first contact
        self.sink = [0.0] * 4  # how far each stance foot sank since then (m)
        self.lift_extra = [0.0] * 4  # extra swing height of each leg (m)
        self.sync_err = 0.0  # the largest phase error of a leg against the gait's offsets, last step (cycles)
        self.started = False
        self.q_des = np.zeros(12)
        self.walk = StaticWalk(self)  # the crawl: a static walk that takes the legs once they all stand
        self._hold = False  # the crawl is asked for: no leg lifts off on the clock, until all stand
        self._held = 0.0  # s the clock's stance has held for the crawl

    def _start_gait(self, gait: str) -> None:
        prm = GAIT_PARAMS[gait]
        self.freq = prm["freq"]
        self.duty = prm["duty"]
        self.lift = prm["lift"]
        self.clock = 0.0
        # every leg starts in stance (its phase past its swing part)
        self.phase = np.maximum((self.clock - _LIFTOFF[gait]) % 1.0, 1.0 - self.duty).tolist()
        self.swing = [False] * 4
        self.swing_len = [1.0 - self.duty] * 4

    def _stance_forces(self, targets: list, load_w: list, fz: float, mx: float, my: float) -> list[float]:
        """Vertical force per stance foot (N): the weighted least-norm solution of Σf = ``fz``, Σf·(x − c_x) =
        ``my``, Σf·(y − c_y) = ``mx`` (feet relative to the whole robot's COM c), min Σ f²/w with w the feet's
        load ramps, so a foot about to lift or just down takes little; clipped at 0 and rescaled to ``fz``.
        With three feet the moments fix the forces (the static share of a three-legged stance); two feet
        (trot) or a COM outside the support polygon give the least-squares compromise."""
        cx = self.shift[0] + self.COM_X + self.COM_OFFSET[0]
        cy = self.shift[1] + self.COM_OFFSET[1]
        out = [0.0] * 4
        # normal equations M·λ = (fz, my, mx), M = Σ wᵢ·rᵢ·rᵢᵀ + regularisation, rᵢ = (1, xᵢ − c_x, yᵢ − c_y);
        # fᵢ = wᵢ·rᵢ·λ (pure Python: a 3 × 3 solve per control step)
        s0 = s1 = s2 = s11 = s12 = s22 = 0.0
        rows = []
        for i in range(4):
            wi = load_w[i]
            if wi <= 0.0:
                continue
            x, y = targets[i][0] - cx, targets[i][1] - cy
            rows.append((i, wi, x, y))
            s0 += wi
            s1 += wi * x
            s2 += wi * y
            s11 += wi * x * x
            s12 += wi * x * y
            s22 += wi * y * y
        if not rows:
            return out
        s11 += 1e-4 * s0
        s22 += 1e-4 * s0
        s00 = s0 + 1e-9 * s0
        c00 = s11 * s22 - s12 * s12  # cofactors of the symmetric M = [[s00, s1, s2], [s1, s11, s12], [s2, s12, s22]]
        c01 = s2 * s12 - s1 * s22
        c02 = s1 * s12 - s2 * s11
        c11 = s00 * s22 - s2 * s2
        c12 = s1 * s2 - s00 * s12
        c22 = s00 * s11 - s1 * s1
        det = s00 * c00 + s1 * c01 + s2 * c02
        l0 = (c00 * fz + c01 * my + c02 * mx) / det
        l1 = (c01 * fz + c11 * my + c12 * mx) / det
        l2 = (c02 * fz + c12 * my + c22 * mx) / det
        tot = 0.0
        for i, wi, x, y in rows:
            fi = wi * (l0 + l1 * x + l2 * y)
            fi = fi if fi > 0.0 else 0.0
            out[i] = fi
            tot += fi
        scale = fz / tot if tot > 0.0 else 0.0
        for i, wi, _, _ in rows:
            out[i] = out[i] * scale if tot > 0.0 else wi * fz / s0
        return out

    @property
    def stance(self) -> np.ndarray:
        """Planned stance legs (fl, fr, hl, hr)."""
        return ~np.array(self.swing)

    def torques(self, t: float, state: RobotState, v_cmd: float, omega_cmd: float, gait: str) -> np.ndarray:
        """Joint torques (12,), Spot order, unclipped; call once per control step of ``control_dt``."""
        prm = GAIT_PARAMS.get(gait)
        if prm is None:
            raise ValueError(f"unknown gait {gait!r}; expected one of {GAITS}")
        self._sense(state)
        if gait == "crawl" and not self.walk.active:  # the clock stands still while the crawl waits for its feet
            v_cmd = omega_cmd = 0.0
        self._ramp_commands(v_cmd, omega_cmd)
        walk = self.walk
        if not (walk.active or self._hold):
            self._held = 0.0
        if walk.active:
            if gait == "crawl" or not walk.can_hand_back():
                return self._static_step(state, v_cmd, omega_cmd)
            walk.deactivate()  # every foot stands: the clock gait starts from a four-foot stance
            self._start_gait(gait)
            self.gait = gait
        self._hold = gait == "crawl"
        if self._hold:  # finish the swings under way on the clock; the static walk starts when every foot stands
            self._held += self.dt
            sv = self._sv
            vx, vy, vz = state.base_lin_vel.tolist()
            settled = (int(state.foot_contact.sum()) >= 3 and abs(sv.roll) < self.SETTLED_TILT > abs(sv.pitch)
                       and vx * vx + vy * vy + vz * vz < self.SETTLED_V * self.SETTLED_V)
            if not any(self.swing) and (settled or self._held >= self.SETTLE_MAX_S):
                walk.activate(state)
                return self._static_step(state, v_cmd, omega_cmd)
            held = self.gait or "trot"
            self._blend_gait(held, GAIT_PARAMS[held])
        else:
            self._blend_gait(gait, prm)
        self._stride(v_cmd, omega_cmd)
        if self._hold:  # the stance stands still while it waits (a stride without steps would leave the feet behind)
            sv = self._sv
            sv.vsx = sv.vsy = sv.ws = sv.rx = sv.ry = 0.0
            self.i_v = [0.0, 0.0]
            self.i_w = 0.0
            self.v_ref = self.w_ref = 0.0
        self._height_and_attitude(state)
        self._foot_targets()
        self._trunk_shift()
        self._leg_ik()
        return self._joint_torques(state)

    def _static_step(self, state: RobotState, v_cmd: float, omega_cmd: float) -> np.ndarray:
        """The crawl: the static walk's step (static_walk.StaticWalk) on this controller's speed loops."""
        sv = self._sv
        self.gait = "crawl"
        sv.h_ref = BODY_HEIGHT - self.CRAWL_DROP
        standing = v_cmd == 0.0 and omega_cmd == 0.0 and abs(self.v_ref) < 0.02 and abs(self.w_ref) < 0.02
        return np.array(self.walk.control(state, standing))

    def _sense(self, state: RobotState) -> None:
        """Attitude from the quaternion (ZYX Euler), and the filtered velocities and body rates in the heading frame."""
        dt = self.dt
        sin, cos, atan2 = math.sin, math.cos, math.atan2
        x, y, z, w = state.base_quat.tolist()
        r20 = 2.0 * (x * z - y * w)
        r21 = 2.0 * (y * z + x * w)
        r22 = 1.0 - 2.0 * (x * x + y * y)
        yaw = atan2(2.0 * (x * y + z * w), 1.0 - 2.0 * (y * y + z * z))
        pitch = -math.asin(_clip(r20, -1.0, 1.0))
        roll = atan2(r21, r22)
        cy, sy = cos(yaw), sin(yaw)
        lvx, lvy, _ = state.base_lin_vel.tolist()
        awx, awy, awz = state.base_ang_vel.tolist()
        a = dt / (self.VEL_FILTER_TAU + dt)
        v_f = self.v_f
        v_f[0] += a * (cy * lvx + sy * lvy - v_f[0])
        v_f[1] += a * (-sy * lvx + cy * lvy - v_f[1])
        self.w_f += a * (awz - self.w_f)
        b = dt / (self.RATE_FILTER_TAU + dt)
        rate_f = self.rate_f
        rate_f[0] += b * (cy * awx + sy * awy - rate_f[0])
        rate_f[1] += b * (-sy * awx + cy * awy - rate_f[1])
        sv = self._sv
        sv.r20 = r20
        sv.r21 = r21
        sv.r22 = r22
        sv.roll = roll
        sv.pitch = pitch
        sv.vel_filter = a

    def _ramp_commands(self, v_cmd: float, omega_cmd: float) -> None:
        """Ramp the speed and yaw-rate references towards the command at the controller's accelerations."""
        dt = self.dt
        self.v_ref += _clip(v_cmd - self.v_ref, -self.ACCEL * dt, self.ACCEL * dt)
        self.w_ref += _clip(omega_cmd - self.w_ref, -self.ALPHA_ACCEL * dt, self.ALPHA_ACCEL * dt)

    def _blend_gait(self, gait: str, prm: dict[str, float]) -> None:
        """Rate-limit frequency, duty and swing height towards ``gait``'s, and advance the master clock."""
        dt = self.dt
        if not self.gait:
            self._start_gait(gait)
        self.gait = gait
        f_down = 0.0 if self.SYNC_TOL > 0.0 and self.sync_err > self.SYNC_TOL else -self.FREQ_RATE * dt
        self.freq += _clip(prm["freq"] - self.freq, f_down, self.FREQ_RATE * dt)
        self.duty += _clip(prm["duty"] - self.duty, -self.DUTY_RATE * dt, self.DUTY_RATE * dt)
        self.lift += _clip(prm["lift"] - self.lift, -self.LIFT_RATE * dt, self.LIFT_RATE * dt)
        freq = self.freq
        sv = self._sv
        sv.h_ref = BODY_HEIGHT
        self.clock = (self.clock + freq * dt) % 1.0

    def _stride(self, v_cmd: float, omega_cmd: float) -> None:
        """Speed, lateral and yaw loops -> stride velocity (on the velocity less the crawl's body sway), bounded by
        the leg's reach, and the Raibert foothold offsets."""
        dt = self.dt
        v_f, shv = self.v_f, self.shift_v
        vfx, vfy = v_f[0] - shv[0], v_f[1] - shv[1]
        ev = self.v_ref - vfx
        ew = self.w_ref - self.w_f
        if self.started or v_cmd != 0.0 or omega_cmd != 0.0:
            self.started = True
            self.i_v[0] = _clip(self.i_v[0] + self.K_SPEED_I * ev * dt, -self.SPEED_I_MAX, self.SPEED_I_MAX)
            self.i_v[1] = _clip(self.i_v[1] - self.K_LAT_I * vfy * dt, -self.SPEED_I_MAX, self.SPEED_I_MAX)
            self.i_w = _clip(self.i_w + self.K_YAW_I * ew * dt, -self.YAW_I_MAX, self.YAW_I_MAX)
        vsx = self.v_ref + self.K_SPEED_P * ev + self.i_v[0]
        vsy = self.i_v[1]
        ws = self.w_ref + self.K_YAW_P * ew + self.i_w
        half = 0.5 * self.duty / self.freq
        # the leg's reach bounds the stride: |vsx|·half ≤ STRIDE_REACH, and the speed integral stops at that bound
        vs_max = self.STRIDE_REACH / half
        lim = _clip(vsx, -vs_max, vs_max)
        self.i_v[0] += lim - vsx
        self.stride_v = vsx = lim
        sv = self._sv
        sv.vsx = vsx
        sv.vsy = vsy
        sv.ws = ws
        sv.half = half
        sv.rx = half * vsx + self.K_RAIBERT * (vfx - self.v_ref)  # Raibert foothold offsets
        sv.ry = (half + self.K_RAIBERT_Y) * vfy

    def _height_and_attitude(self, state: RobotState) -> None:
        """Height hold (trunk above the planned-stance feet that touch the ground, each foot's sinkage tracked) and
        the attitude feedback that sets the stance legs' lengths."""
        dt = self.dt
        sv = self._sv
        h_ref = sv.h_ref
        contact = state.foot_contact.tolist()
        foot_z = state.foot_pos[:, 2].tolist()
        n, hs = 0, 0.0
        for i in range(4):
            if contact[i] and not self.swing[i]:
                n += 1
                hs += foot_z[i]
            if not self.swing[i]:
                if self.z_td[i] is None:
                    if contact[i]:
                        self.z_td[i] = foot_z[i]
                else:
                    self.sink[i] = max(self.sink[i], self.z_td[i] - foot_z[i])
        if n:
            self.h_meas = float(state.base_pos[2]) - hs / n
            self.i_h = _clip(
                self.i_h + self.K_HEIGHT_I * (h_ref - self.h_meas) * dt, -self.HEIGHT_I_MAX, self.HEIGHT_I_MAX
            )
        # attitude feedback -> stance leg lengths
        roll, pitch, rate_f = sv.roll, sv.pitch, self.rate_f
        if self.K_ATT_I:
            self.i_att[0] = _clip(self.i_att[0] + self.K_ATT_I * roll * dt, -self.ATT_I_MAX, self.ATT_I_MAX)
            self.i_att[1] = _clip(self.i_att[1] + self.K_ATT_I * pitch * dt, -self.ATT_I_MAX, self.ATT_I_MAX)
        k_att = self.K_ATT_P
        sv.c_roll = k_att * roll + self.i_att[0] + self.K_ATT_D * rate_f[0]
        sv.c_pitch = k_att * pitch + self.i_att[1] + self.K_ATT_D * rate_f[1]
        sv.z0 = -(h_ref + self.i_h)

    def _foot_targets(self) -> None:
        """Per leg: advance the phase (lift-off, touch-down), place the foot (swing cycloid or stance stride) and
        weigh it for the feed-forward, the load distribution and the support centroid."""
        dt = self.dt
        sin, cos = math.sin, math.cos
        sv = self._sv
        rx, ry = sv.rx, sv.ry
        ws, half = sv.ws, sv.half
        vsx, vsy = sv.vsx, sv.vsy
        clock, offsets = self.clock, _LIFTOFF_LISTS[self.gait]
        duty, lift = self.duty, self.lift
        phase, swing, swing_len, feet, lift_xy = self.phase, self.swing, self.swing_len, self.feet, self.lift_xy
        sync, fdt = self.SYNC_RATE, self.freq * dt
        inv_ramp = 1.0 / self.FF_RAMP
        targets = [None] * 4
        load_w = [0.0] * 4
        inv_lin, inv_lout = 1.0 / self.LOAD_IN, 1.0 / self.LOAD_OUT
        e_max = 0.0
        for i in range(4):
            err = (clock - offsets[i] - phase[i] + 0.5) % 1.0 - 0.5
            a_err = -err if err < 0.0 else err
            if a_err > e_max:
                e_max = a_err
            ph = phase[i] + fdt * (1.0 + _clip(sync * err, -0.5, 0.5))
            foot = feet[i]
            if ph >= 1.0 and self._hold:  # the crawl is asked for: this leg stands until the static walk starts
                ph = 1.0 - 1e-9
            if ph >= 1.0:  # lift-off
                ph -= 1.0
                swing[i] = True
                self.lift_extra[i] = min(self.K_SINK_LIFT * self.sink[i], self.SINK_LIFT_MAX)
                self.z_td[i] = None
                self.sink[i] = 0.0
                swing_len[i] = 1.0 - duty
                lift_xy[i] = [foot[0], foot[1]]
            phase[i] = ph
            s = ph / swing_len[i]
            if swing[i] and s >= 1.0:  # touch-down
                swing[i] = False
            nx, ny = NOM[i]
            if swing[i]:
                sig = s - sin(_TWO_PI * s) / _TWO_PI
                lx0, ly0 = lift_xy[i]
                fx = lx0 + (nx + rx - ws * half * ny - lx0) * sig
                fy = ly0 + (ny + ry + ws * half * nx - ly0) * sig
                dz = 0.5 * (lift + self.lift_extra[i]) * (1.0 - cos(_TWO_PI * s))
                wgt = 0.0
            else:
                fx0, fy0 = foot
                fx = fx0 + (ws * fy0 - vsx) * dt
                fy = fy0 + (-ws * fx0 - vsy) * dt
                u = (ph - swing_len[i]) / (1.0 - swing_len[i])
                wgt = _clip(min(u, 1.0 - u) * inv_ramp, 0.1, 1.0)
                lw = _clip(min(u * inv_lin, (1.0 - u) * inv_lout, 1.0), 0.0, 1.0)
                load_w[i] = max(lw * lw * (3.0 - 2.0 * lw), self.LOAD_FLOOR)
                r_out = _clip((1.0 - u) * inv_lout, 0.0, 1.0)  # a leaving foot's target rises: its load goes first
                dz = self.UNLOAD_DZ * (1.0 - r_out * r_out * (3.0 - 2.0 * r_out))
            foot[0] = fx
            foot[1] = fy
            targets[i] = (fx, fy, dz, wgt)
        self.sync_err = e_max
        sv.targets = targets
        sv.load_w = load_w

    def _trunk_shift(self) -> None:
        """The trunk's shift over the feet decays to zero (a static-walk crawl hands the legs back with its last
        sway), and its rate is filtered for the speed loops."""
        dt = self.dt
        sv = self._sv
        sh, shv = self.shift, self.shift_v
        c_sh = dt / (self.SHIFT_TAU + dt)
        dx = -c_sh * sh[0]
        dy = -c_sh * sh[1]
        sh[0] += dx
        sh[1] += dy
        a = sv.vel_filter
        shv[0] += a * (dx / dt - shv[0])
        shv[1] += a * (dy / dt - shv[1])

    def _leg_ik(self) -> None:
        """Analytic leg IK of every foot target (relative to the shifted trunk, leg lengths set by the height and
        attitude terms) to the joints' set points."""
        sv = self._sv
        targets = sv.targets
        z0, c_roll, c_pitch = sv.z0, sv.c_roll, sv.c_pitch
        sh = self.shift
        shx, shy = sh[0] + self.COM_X, sh[1]
        q_des = [0.0] * 12
        legs = [None] * 4
        wsum = 0.0
        for i in range(4):
            fx, fy, dz, wgt = targets[i]
            nx, ny = NOM[i]
            hxo, hyo, hzo, d = HIP_LIST[i]
            lx = fx - shx - hxo
            ly = fy - shy - hyo
            lz = z0 + c_roll * ny - c_pitch * nx + dz - hzo
            hx, hy, kn, zp = leg_ik(lx, ly, lz, d)
            q_des[3 * i] = hx
            q_des[3 * i + 1] = hy
            q_des[3 * i + 2] = kn
            legs[i] = (lx, ly, lz, zp, hx, hy + kn, wgt)
            wsum += wgt
        sv.q_des = q_des
        sv.legs = legs
        sv.wsum = wsum

    def _joint_torques(self, state: RobotState) -> np.ndarray:
        """Joint PD plus the gravity feed-forward on the stance legs, tau = J^T F with F the foot's force on the
        ground (from the stance force distribution, or the load weights)."""
        sin, cos = math.sin, math.cos
        sv = self._sv
        q_des, legs, wsum = sv.q_des, sv.legs, sv.wsum
        r20, r21, r22 = sv.r20, sv.r21, sv.r22
        l2, swing = CALF_LENGTH, self.swing
        self.q_des[:] = q_des
        q = state.q.tolist()
        dq = state.dq.tolist()
        tau = [0.0] * 12
        fscale = self.FF_GAIN * self.MASS * 9.81 / wsum if wsum > 0.0 else 0.0
        ff = None
        if self.FORCE_DIST:  # Σf = W about the whole robot's COM
            ff = self._stance_forces(sv.targets, sv.load_w, self.FF_GAIN * self.MASS * 9.81, 0.0, 0.0)
        kps, kds, kpw, kdw = self.KP_STANCE, self.KD_STANCE, self.KP_SWING, self.KD_SWING
        for i in range(4):
            lx, ly, lz, zp, hx, a12, wgt = legs[i]
            j = 3 * i
            if swing[i]:
                kp, kd = kpw, kdw
                t0 = t1 = t2 = 0.0
            else:
                kp, kd = kps, kds
                f = ff[i] if ff is not None else wgt * fscale
                gx, gy, gz = -f * r20, -f * r21, -f * r22
                sphi, cphi = sin(hx), cos(hx)
                s12, c12 = sin(a12), cos(a12)
                t0 = ly * gz - lz * gy
                t1 = zp * gx + lx * (sphi * gy - cphi * gz)
                t2 = l2 * (s12 * (cphi * gz - sphi * gy) - c12 * gx)
            tau[j] = t0 + kp * (q_des[j] - q[j]) - kd * dq[j]
            tau[j + 1] = t1 + kp * (q_des[j + 1] - q[j + 1]) - kd * dq[j + 1]
            tau[j + 2] = t2 + kp * (q_des[j + 2] - q[j + 2]) - kd * dq[j + 2]
        return np.array(tau)
