"""The crawl's method-free check (issue 40): does the static walk stand where the trot walks on?

    python tools/probe_crawl.py                                   # the bank table and the support table
    python tools/probe_crawl.py --depths 0.09 --slopes 0.3 --seeds 0 1 --gaits crawl

No planner and no method: each gait walks straight at its navigation speed (the collection's heading hold, y = 0),
its state logged every physics step. Two tables:

* **Bank course.** Grass (its firm layer 3 cm down), a 3 m bog of sandy loam 32 % (Wong 2008; friction 0.45, as
  mech_crossclass's bogs) from x = 1.5 m whose firm layer lies ``--depths`` down and rises to the grass's at the
  bank slope ``--slopes`` (world.FIRM_EDGE_SLOPE, 0.3 in every scenario), then grass to x = 7.5 m. Per depth, slope
  and gait: how many seeds cross (x > 6.5 m, no failure), fall, or stop, and the peak |roll| (°).
* **Support through the crawl's swings** on flat concrete, dry sand and the bank course (9 cm, slope 0.5): per
  swing, the share of its time during which ≥ 3 feet each carry ≥ 15 % of the weight (soil + rigid contact normal
  forces) and the smallest static margin of the whole robot's COM (every link's mass) to the triangle of the three
  other feet's measured positions; in the bog, each swing's apex clearance (the toe bottom's highest point above
  the undisturbed surface, z = 0). Criterion (decided in issue 40 before any run): ≥ 95 % of swing time with ≥ 3
  loaded feet, margin ≥ 2 cm, apex clearance ≥ 3 cm in the 6 and 9 cm bogs.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

import numpy as np
import pybullet as p

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import amco_pybullet.world as world_mod  # noqa: E402
from amco_pybullet.backend import PybulletBackend  # noqa: E402
from amco_pybullet.limits import LIMITS  # noqa: E402
from amco_pybullet.robot import TOE_RADIUS  # noqa: E402

from amco_cli import Command, Gait  # noqa: E402
from amco_cli.app.collect import _heading_hold  # noqa: E402
from amco_cli.core.config import load_config  # noqa: E402
from amco_cli.core.motion_gate import limit_motion, unwrapped  # noqa: E402
from amco_cli.planning.planner import navigation_speed  # noqa: E402

BOG = (1.5, 4.5)  # x range of the bog (m)
FINISH_X = 6.5  # crossed: the trunk beyond this x (m) with no failure
SPEED: dict[str, float | None] = {}  # a speed per gait instead of its navigation speed (--speed crawl=0.12)


def bank_course(depth: float) -> dict:
    """Grass (firm layer 3 cm down), a bog ``depth`` deep from x = 1.5 to 4.5 m, grass again to 7.5 m."""
    bog = {"soil": "sandy_loam_32", "soil_depth": depth, "friction": 0.45}
    return {
        "name": f"probe-bank-{depth:g}", "bounds": [-2.0, 9.0, -2.5, 2.5], "base": "concrete",
        "start": [0.0, 0.0, 0.0], "goal": None, "time_limit_s": 1e9, "stuck_s": 10.0, "obstacles": [],
        "patches": [
            {"material": "grass", "rect": [-2.0, 9.0, -2.5, 2.5], "name": "grass", "physics": {"soil_depth": 0.03}},
            {"material": "grass", "rect": [BOG[0], BOG[1], -2.5, 2.5], "name": "bog", "physics": bog},
        ],
    }


def flat_course(material: str) -> dict:
    """A straight course of one material."""
    return {
        "name": f"probe-{material}", "bounds": [-2.0, 12.0, -2.5, 2.5], "base": material,
        "start": [0.0, 0.0, 0.0], "goal": None, "time_limit_s": 1e9, "stuck_s": 10.0, "obstacles": [],
        "patches": [],
    }


class StepLog:
    """Per physics step: each foot's normal load, the whole robot's COM, the feet, the controller's swing legs."""

    def __init__(self, sim: PybulletBackend) -> None:
        self.sim = sim
        robot = sim.robot
        cid, body = sim.client, robot.body_id
        n = p.getNumJoints(body, physicsClientId=cid)
        self.links = list(range(n))
        self.masses = np.array([p.getDynamicsInfo(body, j, physicsClientId=cid)[0] for j in range(-1, n)])
        self.rows: list[tuple] = []
        inner = sim._physics_step

        def logged(command: Command, gait: str) -> None:
            inner(command, gait)
            self.record()

        sim._physics_step = logged  # type: ignore[method-assign]

    def loads(self) -> np.ndarray:
        """Normal force (N) on each toe: Bullet's rigid contacts plus the soil law's."""
        sim = self.sim
        robot = sim.robot
        index = {link: i for i, link in enumerate(robot.foot_links)}
        out = np.array(sim.soil.normal, dtype=float) if sim.world.any_soil else np.zeros(4)
        for cp in p.getContactPoints(bodyA=robot.body_id, physicsClientId=sim.client):
            i = index.get(cp[3])
            if i is not None and cp[2] != robot.body_id:
                out[i] += cp[9]
        return out

    def record(self) -> None:
        sim = self.sim
        cid, body = sim.client, sim.robot.body_id
        st = sim._state
        ls = p.getLinkStates(body, self.links, physicsClientId=cid)
        pts = np.array([st.base_pos] + [s[0] for s in ls])
        com = (self.masses[:, None] * pts).sum(axis=0) / self.masses.sum()
        swing = tuple(bool(s) for s in sim.controller.swing)
        self.rows.append((sim.sim_t, self.loads(), com, st.foot_pos.copy(), swing))


def margin(point: np.ndarray, tri: np.ndarray) -> float:
    """Signed distance (m) of ``point`` (x, y) inside the triangle ``tri`` (3 × 2): positive inside."""
    area = (tri[1, 0] - tri[0, 0]) * (tri[2, 1] - tri[0, 1]) - (tri[1, 1] - tri[0, 1]) * (tri[2, 0] - tri[0, 0])
    sgn = 1.0 if area > 0 else -1.0
    out = math.inf
    for k in range(3):
        a, b = tri[k], tri[(k + 1) % 3]
        e = b - a
        n = np.array([-e[1], e[0]]) * sgn / max(float(np.hypot(*e)), 1e-9)
        out = min(out, float(n @ (point - a)))
    return out


def swings(rows: list[tuple], weight: float, t0: float) -> list[dict]:
    """Per completed single-leg swing after ``t0``: loaded share of its time, smallest COM margin, apex height."""
    out, cur = [], None
    for t, load, com, feet, sw in rows:
        if t < t0:
            continue
        legs = [i for i in range(4) if sw[i]]
        leg = legs[0] if len(legs) == 1 else None
        if cur is not None and leg != cur["leg"]:
            if cur["n"] >= 5:
                out.append(cur)
            cur = None
        if leg is None:
            continue
        if cur is None:
            cur = {"leg": leg, "n": 0, "loaded": 0, "margin": math.inf, "apex": -math.inf, "x": float(feet[leg][0])}
        others = [i for i in range(4) if i != leg]
        cur["n"] += 1
        cur["loaded"] += int(sum(load[i] >= 0.15 * weight for i in others) >= 3)
        cur["margin"] = min(cur["margin"], margin(com[:2], feet[others, :2]))
        cur["apex"] = max(cur["apex"], float(feet[leg][2]) - TOE_RADIUS)
    return out


def walk(sim: PybulletBackend, scenario: dict, gait: str, seed: int, seconds: float, log: bool = False) -> dict:
    """One straight walk; failure, how far, peak roll, and (``log``) the per-swing support records."""
    sim.reset(scenario, seed)
    logger = StepLog(sim) if log else None
    v = navigation_speed(load_config().planner, gait) if SPEED.get(gait) is None else SPEED[gait]
    roll_max, failure = 0.0, None
    obs = None
    for _ in range(round(seconds * 50)):
        w = _heading_hold(obs) if obs is not None else 0.0
        obs = sim.step(Command(v, w, Gait(gait)))
        tr = sim.truth()
        q = sim._state.base_quat
        roll_max = max(roll_max, abs(math.degrees(p.getEulerFromQuaternion(q.tolist())[0])))
        if tr.failure:
            failure = tr.failure
            break
        if tr.position[0] > FINISH_X + 0.5:
            break
    x = float(sim.truth().position[0])
    out = {"failure": failure, "x": x, "t": sim.t, "roll": roll_max, "crossed": failure is None and x > FINISH_X}
    if logger is not None:
        out["swings"] = swings(logger.rows, sim.robot.MASS * 9.81, 2.0)
    return out


def bank_table(sim: PybulletBackend, depths: list[float], slopes: list[float], gaits: list[str],
               seeds: list[int], seconds: float) -> list[dict]:
    print("| firm layer (cm) | bank slope | gait | crossed | fallen | other failure / short | peak roll (°), max "
          "| mean speed (m/s) | failures at x (m) |")
    print("|---|---|---|---|---|---|---|---|---|")
    rows = []
    for depth in depths:
        for slope in slopes:
            world_mod.FIRM_EDGE_SLOPE = slope
            for gait in gaits:
                rs = [walk(sim, bank_course(depth), gait, s, seconds) for s in seeds]
                n = len(rs)
                crossed = sum(r["crossed"] for r in rs)
                fallen = sum(r["failure"] == "fallen" for r in rs)
                where = ", ".join(f"{r['x']:.1f}" for r in rs if not r["crossed"])
                print(f"| {100 * depth:.0f} | {slope:g} | {gait} | {crossed}/{n} | {fallen}/{n} | "
                      f"{n - crossed - fallen}/{n} | {max(r['roll'] for r in rs):.1f} | "
                      f"{np.mean([r['x'] / max(r['t'], 1e-3) for r in rs]):.3f} | {where or '—'} |", flush=True)
                rows.append({"depth": depth, "slope": slope, "gait": gait, "runs": rs})
    world_mod.FIRM_EDGE_SLOPE = 0.3
    return rows


def support_table(sim: PybulletBackend, seeds: list[int], seconds: float) -> None:
    print("\n| ground | swings | share of swing time with ≥ 3 feet ≥ 15 % W: mean / worst swing | swings ≥ 95 % "
          "| COM margin (cm): median / worst | swings ≥ 2 cm | bog apex clearance (cm): min, fore / hind |")
    print("|---|---|---|---|---|---|---|")
    courses = [("concrete", flat_course("concrete"), 0.3), ("sand", flat_course("sand"), 0.3),
               ("bank 9 cm, slope 0.5", bank_course(0.09), 0.5), ("bank 6 cm, slope 0.5", bank_course(0.06), 0.5)]
    for name, scen, slope in courses:
        world_mod.FIRM_EDGE_SLOPE = slope
        sw = []
        for s in seeds:
            r = walk(sim, scen, "crawl", s, seconds, log=True)
            sw += r["swings"]
        world_mod.FIRM_EDGE_SLOPE = 0.3
        if not sw:
            print(f"| {name} | 0 | — | — | — | — | — |")
            continue
        share = np.array([w["loaded"] / w["n"] for w in sw])
        marg = np.array([w["margin"] for w in sw])
        bog = [w for w in sw if BOG[0] + 0.1 < w["x"] < BOG[1] - 0.1]
        apex = "—"
        if bog and "bank" in name:
            fore = [w["apex"] for w in bog if w["leg"] < 2]
            hind = [w["apex"] for w in bog if w["leg"] >= 2]
            apex = f"{100 * min(fore, default=math.nan):.1f} / {100 * min(hind, default=math.nan):.1f}"
        print(f"| {name} | {len(sw)} | {100 * share.mean():.0f} % / {100 * share.min():.0f} % | "
              f"{100 * np.mean(share >= 0.95):.0f} % | {100 * np.median(marg):.1f} / {100 * marg.min():.1f} | "
              f"{100 * np.mean(marg >= 0.02):.0f} % | {apex} |", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--depths", nargs="+", type=float, default=[0.06, 0.09, 0.12])
    ap.add_argument("--slopes", nargs="+", type=float, default=[0.3, 0.5])
    ap.add_argument("--gaits", nargs="+", default=["trot", "amble", "crawl"])
    ap.add_argument("--seeds", nargs="+", type=int, default=list(range(10)))
    ap.add_argument("--support-seeds", nargs="+", type=int, default=[0, 1])
    ap.add_argument("--seconds", type=float, default=100.0, help="the longest walk (a gait stops once past the bank)")
    ap.add_argument("--no-bank", action="store_true")
    ap.add_argument("--no-support", action="store_true")
    ap.add_argument("--support-seconds", type=float, default=30.0, help="each support walk's length (the check: 30)")
    args = ap.parse_args()
    sim = limit_motion(PybulletBackend(load_config(overrides=["backend.pybullet.camera_hz=0"])), LIMITS)
    inner = unwrapped(sim)
    t0 = time.perf_counter()
    if not args.no_bank:
        bank_table(inner, args.depths, args.slopes, args.gaits, args.seeds, args.seconds)
    if not args.no_support:
        support_table(inner, args.support_seeds, args.support_seconds)
    print(f"\n{time.perf_counter() - t0:.0f} s wall", file=sys.stderr)
    inner.close()


if __name__ == "__main__":
    main()
