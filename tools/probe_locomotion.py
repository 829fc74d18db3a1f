"""Measure the A1 gait controller on several ground types and print a table.

    python tools/probe_locomotion.py                 # every ground x gait, straight and turning
    python tools/probe_locomotion.py --grounds flat rocks --gaits trot --seconds 10
    python tools/probe_locomotion.py --switch        # also gait switches while walking

Grounds: flat (rigid plane, friction 0.8), sand (thick box, contact stiffness 700 / damping 150, friction 0.6),
mud (350 / 250), rocks (static seeded heightfield, bumps up to 4.5 cm, 10-20 cm scale), vegetation (flat plus a
horizontal drag F = -c v_xy on each calf link while its foot is below 0.15 m, c = 8 N s/m).
Metrics: mean forward speed (heading frame) and yaw rate over the last 5 s, roll/pitch std (deg) over the last
5 s, minimum trunk height above the ground under it, fell (height < 0.15 m or |roll|/|pitch| > 45 deg), and the
real-time factor of the physics loop (read_state + controller + stepSimulation (+ drag), no camera).
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
import pybullet as p
import pybullet_data
from amco_pybullet.locomotion import GaitController
from amco_pybullet.robot import TIME_STEP, A1Robot, configure_physics

GROUNDS = ("flat", "sand", "mud", "rocks", "vegetation")
COMMANDS = {"trot": 0.5, "amble": 0.4, "crawl": 0.09}  # the crawl at its navigation speed (0.2 until issue 40)
VEG_DRAG = 8.0
VEG_HEIGHT = 0.15


class Ground:
    """A ground in its own DIRECT client; ``height(x, y)`` is the ground surface height."""

    def __init__(self, kind: str, seed: int = 0):
        self.kind = kind
        self.client = p.connect(p.DIRECT)
        c = self.client
        configure_physics(c)
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=c)
        self.hf = None
        if kind in ("flat", "vegetation"):
            gid = p.loadURDF("plane.urdf", physicsClientId=c)
            p.changeDynamics(gid, -1, lateralFriction=0.8, physicsClientId=c)
        elif kind in ("sand", "mud"):
            half = (10.0, 7.0, 0.25)  # wider than the 20 x 4 m world strip so that turning runs stay on it
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
            gid = p.createMultiBody(0, col, basePosition=(0.0, 0.0, -half[2]), physicsClientId=c)
            k, d = (700.0, 150.0) if kind == "sand" else (350.0, 250.0)
            p.changeDynamics(gid, -1, contactStiffness=k, contactDamping=d, lateralFriction=0.6, physicsClientId=c)
        elif kind == "rocks":
            gid = self._rocks(seed)
        else:
            raise ValueError(kind)
        self.ground_id = gid

    def _rocks(self, seed: int, size=(14.0, 12.0), res=0.025, amp=0.045) -> int:
        c = self.client
        rng = np.random.default_rng(seed)
        nx, ny = round(size[0] / res), round(size[1] / res)
        noise = rng.standard_normal((ny, nx))
        kx = np.fft.fftfreq(nx, res)[None, :]
        ky = np.fft.fftfreq(ny, res)[:, None]
        sigma = 0.05  # Gaussian smoothing (m): bumps of about 10-20 cm
        field = np.real(np.fft.ifft2(np.fft.fft2(noise) * np.exp(-2 * (np.pi * sigma) ** 2 * (kx**2 + ky**2))))
        field = (field - field.min()) / (field.max() - field.min()) * amp
        self.hf = (field, res, size)
        col = p.createCollisionShape(
            p.GEOM_HEIGHTFIELD,
            meshScale=[res, res, 1.0],
            heightfieldData=field.ravel().tolist(),
            numHeightfieldRows=nx,
            numHeightfieldColumns=ny,
            physicsClientId=c,
        )
        # Bullet centres a heightfield on the middle of its height range
        gid = p.createMultiBody(0, col, basePosition=(0.0, 0.0, amp / 2.0), physicsClientId=c)
        p.changeDynamics(gid, -1, lateralFriction=0.8, physicsClientId=c)
        return gid

    def height(self, x: float, y: float) -> float:
        if self.hf is None:
            return 0.0
        field, res, size = self.hf
        ny, nx = field.shape
        i = int(round((x + size[0] / 2) / res))
        j = int(round((y + size[1] / 2) / res))
        return float(field[min(max(j, 0), ny - 1), min(max(i, 0), nx - 1)])

    def close(self) -> None:
        p.disconnect(self.client)


def run(ground: Ground, gait: str, v: float, omega: float, seconds: float = 10.0, schedule=None) -> dict:
    """Walk for ``seconds``; ``schedule`` is an optional list of (t, gait) switches."""
    c = ground.client
    x0 = -4.0 if ground.kind != "rocks" else -5.0
    y0 = -2.5 * math.copysign(1.0, omega) if omega else 0.0  # turning runs curve back towards y = 0
    robot = A1Robot(c, start_pos=(x0, y0, 0.32 + ground.height(x0, y0)))
    ctrl = GaitController(TIME_STEP)
    n = round(seconds / TIME_STEP)
    tail = round(min(5.0, seconds / 2) / TIME_STEP)
    log = np.zeros((n, 6))  # vx_heading, yaw rate, roll, pitch, height, yaw
    veg = ground.kind == "vegetation"
    cur = gait
    sched = list(schedule or [])
    fell = False
    wall = time.perf_counter()
    for k in range(n):
        t = k * TIME_STEP
        while sched and t >= sched[0][0]:
            cur = sched.pop(0)[1]
        s = robot.read_state()
        tau = ctrl.torques(t, s, v, omega, cur)
        robot.apply_torques(tau)
        if veg:
            ls = p.getLinkStates(robot.body_id, robot.lower_leg_links, computeLinkVelocity=1, physicsClientId=c)
            for i, st in enumerate(ls):
                if s.foot_pos[i, 2] < VEG_HEIGHT:
                    vel = st[6]
                    p.applyExternalForce(
                        robot.body_id,
                        robot.lower_leg_links[i],
                        (-VEG_DRAG * vel[0], -VEG_DRAG * vel[1], 0.0),
                        st[0],
                        p.WORLD_FRAME,
                        physicsClientId=c,
                    )
        p.stepSimulation(physicsClientId=c)
        qx, qy, qz, qw = s.base_quat
        roll = math.atan2(2 * (qw * qx + qy * qz), 1 - 2 * (qx * qx + qy * qy))
        pitch = math.asin(max(-1.0, min(1.0, 2 * (qw * qy - qz * qx))))
        yaw = math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
        vx = math.cos(yaw) * s.base_lin_vel[0] + math.sin(yaw) * s.base_lin_vel[1]
        h = s.base_pos[2] - ground.height(s.base_pos[0], s.base_pos[1])
        log[k] = (vx, s.base_ang_vel[2], roll, pitch, h, yaw)
        if h < 0.15 or abs(roll) > math.radians(45) or abs(pitch) > math.radians(45):
            fell = True
            log = log[: k + 1]
            break
    wall = time.perf_counter() - wall
    p.removeBody(robot.body_id, physicsClientId=c)
    last = log[-tail:]
    return {
        "v": float(last[:, 0].mean()),
        "w": float(last[:, 1].mean()),
        "roll_std": float(np.degrees(last[:, 2].std())),
        "pitch_std": float(np.degrees(last[:, 3].std())),
        "hmin": float(log[round(0.5 / TIME_STEP) :, 4].min()) if len(log) > 300 else float(log[:, 4].min()),
        "fell": fell,
        "rtf": len(log) * TIME_STEP / wall,
        "us_per_step": wall / len(log) * 1e6,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--grounds", nargs="+", default=list(GROUNDS), choices=GROUNDS)
    ap.add_argument("--gaits", nargs="+", default=list(COMMANDS), choices=list(COMMANDS))
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--omega", type=float, default=0.2, help="yaw rate of the turning runs (0: no turning runs)")
    ap.add_argument("--speed", type=float, default=None, help="override the commanded speed of every gait")
    ap.add_argument("--switch", action="store_true", help="also run gait switches while walking")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()

    head = f"{'ground':<11}{'gait':<7}{'v_cmd':>6}{'v':>7}{'v%':>6}{'w_cmd':>7}{'w':>7}"
    head += f"{'roll_sd':>8}{'pit_sd':>8}{'h_min':>7}{'fell':>6}{'RTF':>6}{'us/st':>7}"
    print(head)
    for g in args.grounds:
        ground = Ground(g, seed=args.seed)
        for gait in args.gaits:
            v = COMMANDS[gait] if args.speed is None else args.speed
            for w in (0.0, args.omega) if args.omega else (0.0,):
                r = run(ground, gait, v, w, args.seconds)
                pct = 100 * (r["v"] / v - 1) if v else float("nan")
                print(
                    f"{g:<11}{gait:<7}{v:>6.2f}{r['v']:>7.3f}{pct:>+6.0f}{w:>7.2f}{r['w']:>7.3f}"
                    f"{r['roll_std']:>8.2f}{r['pitch_std']:>8.2f}{r['hmin']:>7.3f}{'YES' if r['fell'] else 'no':>6}"
                    f"{r['rtf']:>6.1f}{r['us_per_step']:>7.0f}",
                    flush=True,
                )
        if args.switch:
            for a, b in [
                ("trot", "amble"),
                ("amble", "trot"),
                ("trot", "crawl"),
                ("crawl", "trot"),
                ("amble", "crawl"),
                ("crawl", "amble"),
            ]:
                v = min(COMMANDS[a], COMMANDS[b])
                sched = [(3.0, b), (6.0, a), (9.0, b)]
                r = run(ground, a, v, 0.0, 12.0, schedule=sched)
                print(
                    f"{g:<11}{a + '>' + b:<13}{v:>4.2f}{r['v']:>7.3f}  switch  roll_sd {r['roll_std']:.2f} "
                    f"pitch_sd {r['pitch_std']:.2f} h_min {r['hmin']:.3f} fell {'YES' if r['fell'] else 'no'}",
                    flush=True,
                )
        ground.close()


if __name__ == "__main__":
    main()
