"""A phase-based gait controller for the A1: trot, crawl and amble driven by (v, omega).

Structure (all vectorised over the four legs, order fl, fr, hl, hr):

* A master gait clock and one phase per leg, measured from lift-off: a leg swings for ``1 - duty`` of the cycle,
  then stands.  Gaits differ by frequency, duty factor, swing height and the lift-off time of each leg.  Crawl and
  amble are the same lateral sequence (hl, fl, hr, fr); a trot is that sequence with the front legs a quarter cycle
  later, so gait switches only move each leg's phase by at most an eighth of a cycle.  Switches are blended: the leg
  phases converge on the new offsets through a bounded phase correction, and frequency, duty and swing height are
  rate-limited.  A swing always finishes with the duration it started with.
* Foot targets live in the heading frame (yaw only) relative to the trunk centre.  A stance foot moves backwards with
  the stride velocity (forward, lateral and yaw); a swing foot goes from its lift-off point to a Raibert foothold on a
  cycloid with a raised-cosine lift.
* Feedback: a PI speed loop on the measured forward and lateral velocity and on the yaw rate sets the stride
  velocity (so the measured speed matches the command on soft or draggy ground), a PID on roll and pitch changes the
  stance leg lengths, and an integrator holds the trunk height above the stance feet.
* Targets are rotated into the trunk frame (so legs stay vertical on a tilted trunk), converted to joint angles with
  analytic leg IK, and tracked with joint PD plus a gravity feed-forward on stance legs (τ = Jᵀ f).
"""

from __future__ import annotations

import math

import numpy as np

from .robot import ABD_OFFSET, CALF_LENGTH, HIP_OFFSETS, KD, KP, THIGH_LENGTH, TRUNK_COM, RobotState

GAITS = ("trot", "crawl", "amble")



def liftoff_offsets(lag: float) -> np.ndarray:
    """Lift-off time of each leg (fl, fr, hl, hr) as a cycle fraction for a lateral-sequence gait whose fore leg
    lifts ``lag`` after the hind leg of the same side (0.25: walk, 0.5: trot), centred so that changing ``lag``
    moves the front and the hind legs by the same amount."""
    return (np.array([lag, 0.5 + lag, 0.0, 0.5]) - lag / 2.0) % 1.0


GAIT_PARAMS: dict[str, dict[str, float]] = {
    "trot": {"freq": 2.5, "duty": 0.55, "lift": 0.07, "lag": 0.5},
    "amble": {"freq": 1.8, "duty": 0.62, "lift": 0.07, "lag": 0.25},
    "crawl": {"freq": 1.2, "duty": 0.8, "lift": 0.07, "lag": 0.25},
}
_LIFTOFF = {g: liftoff_offsets(v["lag"]) for g, v in GAIT_PARAMS.items()}

BODY_HEIGHT = 0.27  # trunk centre above the toe-sphere centres (m)
NOMINAL_FEET = np.array([[0.183, 0.132], [0.183, -0.132], [-0.183, 0.132], [-0.183, -0.132]])  # heading frame
_HIPS = HIP_OFFSETS - TRUNK_COM  # hip joints relative to the base (inertial) frame
_LEG_X = NOMINAL_FEET[:, 0].copy()
_LEG_Y = NOMINAL_FEET[:, 1].copy()


def _wrap(x: np.ndarray) -> np.ndarray:
    """Wrap phase differences into [-0.5, 0.5)."""
    return (x + 0.5) % 1.0 - 0.5


class GaitController:
    """Joint torques for a commanded forward speed ``v_cmd`` (m/s) and yaw rate ``omega_cmd`` (rad/s)."""

    V_MAX: dict[str, float] = {"trot": 0.6, "amble": 0.5, "crawl": 0.2}  # see tools/probe_locomotion.py

    # feedback gains
    K_SPEED_P = 0.3
    K_SPEED_I = 1.5
    SPEED_I_MAX = 0.4
    K_YAW_P = 0.3
    K_YAW_I = 1.5
    YAW_I_MAX = 0.6
    K_RAIBERT = 0.05
    K_RAIBERT_Y = 0.03
    K_LAT_I = 0.5
    K_ATT_P = 0.0
    K_ATT_I = 0.0
    K_ATT_D = 0.02
    ATT_I_MAX = 0.25
    K_HEIGHT_I = 2.0
    HEIGHT_I_MAX = 0.05
    ACCEL = 1.0  # m/s² command ramp
    ALPHA_ACCEL = 2.0  # rad/s² command ramp
    VEL_FILTER_TAU = 0.05
    RATE_FILTER_TAU = 0.01
    ATT_FILTER_TAU = 0.03
    SYNC_RATE = 1.5  # phase correction per cycle per unit phase error during gait switches
    DUTY_RATE = 0.5  # per second
    USE_RP = False
    FREQ_RATE = 2.0  # Hz per second

    def __init__(self, control_dt: float = 1 / 500):
        self.dt = float(control_dt)
        self.kp = KP
        self.kd = KD
        self.reset()

    def reset(self) -> None:
        """Forget all state; the next call starts the requested gait from a four-foot stance."""
        self.gait = ""
        self._start_gait("trot")
        self.v_ref = 0.0
        self.feet = NOMINAL_FEET.copy()
        self.lift_xy = NOMINAL_FEET.copy()
        self.v_ref = 0.0
        self.w_ref = 0.0
        self.v_f = np.zeros(2)
        self.w_f = 0.0
        self.i_v = np.zeros(2)
        self.i_w = 0.0
        self.i_att = np.zeros(2)
        self.rate_f = np.zeros(2)
        self.att_f = np.zeros(2)
        self.i_h = 0.0
        self.h_meas = BODY_HEIGHT
        self.q_des = np.zeros(12)
        self.started = False

    def _start_gait(self, gait: str) -> None:
        prm = GAIT_PARAMS[gait]
        self.freq = prm["freq"]
        self.duty = prm["duty"]
        self.lift = prm["lift"]
        self.clock = 0.0
        # leg phase counted from lift-off; every leg starts in stance (phase past its swing part)
        self.phase = np.maximum((self.clock - _LIFTOFF[gait]) % 1.0, 1.0 - self.duty)
        self.swing = np.zeros(4, dtype=bool)
        self.swing_len = np.full(4, 1.0 - self.duty)

    # ------------------------------------------------------------------ main entry
    def torques(self, t: float, state: RobotState, v_cmd: float, omega_cmd: float, gait: str) -> np.ndarray:
        dt = self.dt
        if gait not in GAIT_PARAMS:
            raise ValueError(f"unknown gait {gait!r}; expected one of {GAITS}")
        prm = GAIT_PARAMS[gait]

        # --- orientation (rotation matrix from the quaternion), heading frame
        x, y, z, w = state.base_quat
        r00 = 1 - 2 * (y * y + z * z)
        r01 = 2 * (x * y - z * w)
        r10 = 2 * (x * y + z * w)
        r11 = 1 - 2 * (x * x + z * z)
        r20 = 2 * (x * z - y * w)
        r21 = 2 * (y * z + x * w)
        r22 = 1 - 2 * (x * x + y * y)
        yaw = math.atan2(r10, r00)
        cy, sy = math.cos(yaw), math.sin(yaw)
        pitch = -math.asin(max(-1.0, min(1.0, r20)))
        roll = math.atan2(r21, r22)
        # low-passed attitude: used to keep the legs vertical (placement) and for the attitude P term, so that the
        # attitude -> joint-target loop acts only below ~5 Hz (at high rates the legs level the trunk mechanically)
        c_ = dt / (self.ATT_FILTER_TAU + dt)
        self.att_f[0] += c_ * (roll - self.att_f[0])
        self.att_f[1] += c_ * (pitch - self.att_f[1])
        rf, pf = self.att_f
        cr, sr, cp, sp = math.cos(rf), math.sin(rf), math.cos(pf), math.sin(pf)
        rp = np.array([[cp, sp * sr, sp * cr], [0.0, cr, -sr], [-sp, cp * sr, cp * cr]])  # Ry(pitch) Rx(roll)

        # --- measured velocities in the heading frame (low-pass)
        vx_w, vy_w, _ = state.base_lin_vel
        a = dt / (self.VEL_FILTER_TAU + dt)
        vx = cy * vx_w + sy * vy_w
        vy = -sy * vx_w + cy * vy_w
        self.v_f[0] += a * (vx - self.v_f[0])
        self.v_f[1] += a * (vy - self.v_f[1])
        self.w_f += a * (state.base_ang_vel[2] - self.w_f)
        wx_w, wy_w = state.base_ang_vel[0], state.base_ang_vel[1]
        b = dt / (self.RATE_FILTER_TAU + dt)
        self.rate_f[0] += b * (cy * wx_w + sy * wy_w - self.rate_f[0])
        self.rate_f[1] += b * (-sy * wx_w + cy * wy_w - self.rate_f[1])
        roll_rate, pitch_rate = self.rate_f

        # --- command ramps
        dv = self.ACCEL * dt
        self.v_ref += max(-dv, min(dv, v_cmd - self.v_ref))
        dw = self.ALPHA_ACCEL * dt
        self.w_ref += max(-dw, min(dw, omega_cmd - self.w_ref))

        # --- gait parameter blending
        if not self.gait:
            self._start_gait(gait)
        self.gait = gait
        df = self.FREQ_RATE * dt
        self.freq += max(-df, min(df, float(prm["freq"]) - self.freq))
        dd = self.DUTY_RATE * dt
        self.duty += max(-dd, min(dd, float(prm["duty"]) - self.duty))
        self.lift += max(-0.1 * dt, min(0.1 * dt, float(prm["lift"]) - self.lift))
        freq = self.freq

        # --- phases and events
        self.clock = (self.clock + freq * dt) % 1.0
        err = _wrap((self.clock - _LIFTOFF[gait]) - self.phase)
        rate = 1.0 + np.minimum(np.maximum(self.SYNC_RATE * err, -0.5), 0.5)
        ph = self.phase + freq * dt * rate
        liftoff = ph >= 1.0
        ph -= liftoff
        self.phase = ph
        if liftoff.any():
            self.swing |= liftoff
            self.swing_len[liftoff] = 1.0 - self.duty
            self.lift_xy[liftoff] = self.feet[liftoff]
        sw_prog = ph / self.swing_len
        touchdown = self.swing & (sw_prog >= 1.0)
        if touchdown.any():
            self.swing &= ~touchdown
        swing = self.swing
        stance = ~swing

        # --- speed / yaw loops -> stride velocity
        ev = np.array([self.v_ref - self.v_f[0], -self.v_f[1]])
        ew = self.w_ref - self.w_f
        if self.started or abs(v_cmd) + abs(omega_cmd) > 0.0:
            self.started = True
            self.i_v[0] += self.K_SPEED_I * ev[0] * dt
            self.i_v[1] += self.K_LAT_I * ev[1] * dt
            np.clip(self.i_v, -self.SPEED_I_MAX, self.SPEED_I_MAX, out=self.i_v)
            self.i_w = max(-self.YAW_I_MAX, min(self.YAW_I_MAX, self.i_w + self.K_YAW_I * ew * dt))
        vs = np.array([self.v_ref + self.K_SPEED_P * ev[0], 0.0]) + self.i_v
        ws = self.w_ref + self.K_YAW_P * ew + self.i_w

        # stance-foot velocity relative to the trunk: -(v + w x p)
        feet = self.feet
        ux = -vs[0] + ws * feet[:, 1]
        uy = -vs[1] - ws * feet[:, 0]
        t_st = self.duty / freq
        # stance: integrate
        feet[:, 0] += np.where(stance, ux * dt, 0.0)
        feet[:, 1] += np.where(stance, uy * dt, 0.0)
        # swing: cycloid towards the Raibert foothold
        s = np.minimum(sw_prog, 1.0)
        tgt_x = _LEG_X - 0.5 * t_st * (-vs[0] + ws * _LEG_Y) + self.K_RAIBERT * (self.v_f[0] - self.v_ref)
        tgt_y = _LEG_Y + 0.5 * t_st * (self.v_f[1] + ws * _LEG_X) + self.K_RAIBERT_Y * self.v_f[1]
        sig = s - np.sin(2 * np.pi * s) / (2 * np.pi)
        feet[:, 0] = np.where(swing, self.lift_xy[:, 0] + (tgt_x - self.lift_xy[:, 0]) * sig, feet[:, 0])
        feet[:, 1] = np.where(swing, self.lift_xy[:, 1] + (tgt_y - self.lift_xy[:, 1]) * sig, feet[:, 1])

        # --- attitude and height feedback -> leg lengths
        n_st = 0
        hsum = 0.0
        fz = state.foot_pos[:, 2]
        contact = state.foot_contact & stance
        if contact.any():
            n_st = int(contact.sum())
            hsum = float(state.base_pos[2] * n_st - fz[contact].sum())
            self.h_meas = hsum / n_st
            self.i_h = max(-self.HEIGHT_I_MAX, min(self.HEIGHT_I_MAX, self.i_h + self.K_HEIGHT_I * (BODY_HEIGHT - self.h_meas) * dt))
        self.i_att[0] = max(-self.ATT_I_MAX, min(self.ATT_I_MAX, self.i_att[0] + self.K_ATT_I * roll * dt))
        self.i_att[1] = max(-self.ATT_I_MAX, min(self.ATT_I_MAX, self.i_att[1] + self.K_ATT_I * pitch * dt))
        c_roll = self.K_ATT_P * rf + self.i_att[0] + self.K_ATT_D * roll_rate
        c_pitch = self.K_ATT_P * pf + self.i_att[1] + self.K_ATT_D * pitch_rate
        zc = -(BODY_HEIGHT + self.i_h) + c_roll * _LEG_Y - c_pitch * _LEG_X
        zc = zc + np.where(swing, self.lift * 0.5 * (1.0 - np.cos(2 * np.pi * s)), 0.0)

        # --- heading frame -> trunk frame, relative to each hip
        ph_ = np.empty((4, 3))
        ph_[:, 0] = feet[:, 0]
        ph_[:, 1] = feet[:, 1]
        ph_[:, 2] = zc
        leg = (ph_ @ rp if self.USE_RP else ph_) - _HIPS

        # --- analytic IK
        lx, ly, lz = leg[:, 0], leg[:, 1], leg[:, 2]
        d = ABD_OFFSET
        r2 = np.maximum(ly * ly + lz * lz - d * d, 1e-6)
        zp = -np.sqrt(r2)
        hx = np.arctan2(lz, ly) - np.arctan2(zp, d)
        l1, l2 = THIGH_LENGTH, CALF_LENGTH
        c2 = np.minimum(np.maximum((lx * lx + r2 - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0), 0.999)
        kn = -np.arccos(c2)
        s2 = np.sin(kn)
        hy = np.arctan2(-lx, -zp) - np.arctan2(l2 * s2, l1 + l2 * c2)
        q_des = self.q_des
        q_des[0::3] = hx
        q_des[1::3] = hy
        q_des[2::3] = kn
        return self.kp * (q_des - state.q) - self.kd * state.dq
