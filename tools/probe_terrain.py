"""Every terrain material x gait at its speeds, over seeds: what the soil law and the canopy do to a walking A1.

    python tools/probe_terrain.py                       # the full table (markdown) and the figure
    python tools/probe_terrain.py --materials sand mud --gaits trot:0.4 crawl:0.09 --seeds 0

Each run: a straight course of one material (configs/terrains.yaml, plus the scenario overrides ``wet_sand``
(scenario1) and ``deep_mud`` (scenario4)), the camera off, ``--seconds`` of walking; measured over the last
``--seconds`` − 2 s:

* sinkage: mean and max of each stance toe's bottom below the undisturbed surface (Truth.foot_sinkage, m)
* slip: mean horizontal speed of the stance toes relative to the ground (Truth.foot_slip, m/s)
* speed achieved / commanded, mean battery current (A), IMU energy per metre: ∫|f − mean f|² dt / distance of
  the specific force (m²/s³ per m), a measure of how rough the ride is
* load (soil + Bullet's rigid contacts on the toes, sampled at 50 Hz): the largest share of the load on one foot
  while three feet are down and the share of the load per leg (fl, fr, hl, hr) — how the gait carries the
  weight; and the mean peak soil force of a footprint (N, from the soil model at 500 Hz; soil only)
* fall / stuck over the seeds (stuck window 4 s)

Footprints (peak pressure, deepest sinkage) of every run on sand and on mud are plotted against the law's
curve in docs/figures/sinkage_vs_pressure.png.

    python tools/probe_terrain.py --trunk [--depths 0.10 0.15 0.20 0.25 0.35] [--seeds 0 1]

walks each gait from concrete into mud (sandy loam 32 %) whose firm layer lies ``--depths`` down, where the feet
may sink further than the legs clear and the trunk meet the soil (soil.TrunkSoil), and prints per depth and gait:
the failures (fallen / sunk / stuck / none within ``--seconds``), the deepest toe sinkage, the largest load the soil
put on the trunk (N and share of the weight), how far into the mud it got, and Bekker's static sinkage of the
gait's stance toes under the robot's weight (2 toes for trot and amble, 3 for crawl).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path

import numpy as np
import pybullet as p

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

from amco_pybullet.backend import PybulletBackend  # noqa: E402
from amco_pybullet.limits import LIMITS  # noqa: E402
from amco_pybullet.robot import TOE_RADIUS  # noqa: E402
from amco_pybullet.soil import DEPTH, KEQ, SLIN, N, bekker_force, bekker_sinkage  # noqa: E402

from amco_cli import Command, Gait  # noqa: E402
from amco_cli.core.config import load_config  # noqa: E402
from amco_cli.core.motion_gate import limit_motion  # noqa: E402

AREA = math.pi * TOE_RADIUS**2
MATERIALS = ("concrete", "gravel", "rocks", "dirt", "mulch", "sand", "wet_sand", "mud", "deep_mud", "water",
             "grass", "bush")
OVERRIDES = {  # the scenario files' hidden variants
    "wet_sand": ("sand", {"soil": "sandy_loam_32", "soil_depth": 0.08, "drag": 80.0, "drag_height": 0.0,
                          "friction": 0.5}),
    "deep_mud": ("mud", {"soil_depth": 0.09, "drag": 150.0, "friction": 0.35}),
}
RUNS = ("trot:0.4", "trot:0.8", "amble:0.4", "crawl:0.09")  # the crawl at its navigation speed (0.2 until issue 40)


def course(material: str) -> dict:
    """A straight 35 m course of one material (all four feet on it from the start)."""
    mat, phys = OVERRIDES.get(material, (material, {}))
    patch = {"material": mat, "rect": [-3.0, 32.0, -3.0, 3.0], "name": material}
    if phys:
        patch["physics"] = phys
    return {
        "name": f"probe-{material}", "bounds": [-3.0, 32.0, -3.0, 3.0], "base": mat,
        "start": [0.0, 0.0, 0.0], "goal": None, "time_limit_s": 1e9, "stuck_s": 4.0,
        "patches": [patch], "obstacles": [],
    }


def rigid_loads(sim: PybulletBackend) -> np.ndarray:
    """Normal force (N) of Bullet's rigid contacts on each toe (rigid ground, firm layers)."""
    robot = sim.robot
    index = {link: i for i, link in enumerate(robot.foot_links)}
    out = np.zeros(4)
    for cp in p.getContactPoints(bodyA=robot.body_id, physicsClientId=sim.client):
        i = index.get(cp[3])
        if i is not None and cp[2] != robot.body_id:
            out[i] += cp[9]
    return out


def run(sim: PybulletBackend, material: str, gait: str, v: float, seed: int, seconds: float) -> dict:
    """One walk; per-step records reduced to the probe's metrics."""
    sim.reset(course(material), seed)
    warm = 100
    sink, slip, cur, acc, loads, x = [], [], [], [], [], []
    failure = None
    for k in range(round(seconds * 50)):
        obs = sim.step(Command(v, 0.0, Gait(gait)))
        tr = sim.truth()
        load = sim.soil.normal + rigid_loads(sim)
        down = np.asarray(obs.foot_contact, dtype=bool)
        fs = np.array(tr.foot_sinkage)
        if k >= warm:
            sink.append(np.where(down, fs, np.nan))
            slip.append(np.where(down, np.array(tr.foot_slip), np.nan))
            cur.append(obs.battery_current)
            acc.append(obs.imu_accel)
            loads.append(load)
            x.append(tr.position[0])
        if k == warm:
            sim.soil.footprints.clear()
        if tr.failure:
            failure = tr.failure
            break
    prints = list(sim.soil.footprints)  # (peak soil force, deepest sinkage) per footprint, at 500 Hz
    if len(x) < 2:
        return {"failure": failure or "early", "prints": []}
    dist = max(x[-1] - x[0], 1e-3)
    dur = (len(x) - 1) / 50.0
    a = np.array(acc)
    loads = np.array(loads)
    three = (loads > 1.0).sum(axis=1) == 3
    share3 = loads[three].max(axis=1) / loads[three].sum(axis=1) if three.any() else np.array([np.nan])
    tot = loads.sum()
    return {
        "sink_mean": float(np.nanmean(sink)),
        "sink_max": float(np.nanmax(sink)),
        "slip": float(np.nanmean(slip)),
        "speed": (x[-1] - x[0]) / dur,
        "current": float(np.mean(cur)),
        "imu_per_m": float(((a - a.mean(axis=0)) ** 2).sum() / 50.0 / dist),
        "share3": float(np.nanmean(share3)),
        "peak_load": float(np.mean([p_ for p_, _ in prints])) if prints else float("nan"),
        "leg_share": (loads.sum(axis=0) / tot) if tot > 0 else np.full(4, np.nan),
        "failure": failure,
        "prints": prints,
    }


STANCE_TOES = {"trot": 2, "amble": 2, "crawl": 3}  # toes carrying the weight for most of a cycle


def mud_entry(depth: float) -> dict:
    """Concrete, then from x = 1 m a 4 m wide stretch of mud (sandy loam 32 %) with its firm layer ``depth`` down."""
    return {
        "name": f"probe-mud-{depth:g}", "bounds": [-3.0, 20.0, -3.0, 3.0], "base": "concrete",
        "start": [0.0, 0.0, 0.0], "goal": None, "time_limit_s": 1e9, "stuck_s": 10.0, "obstacles": [],
        "patches": [{"material": "mud", "rect": [1.0, 19.0, -2.0, 2.0], "name": "mud",
                     "physics": {"soil_depth": depth, "drag": 150.0, "friction": 0.35}}],
    }


def trunk_run(sim: PybulletBackend, depth: float, gait: str, v: float, seed: int, seconds: float) -> dict:
    """One walk into deep mud: the failure, when, the deepest toe sinkage, the largest trunk load, the distance."""
    sim.reset(mud_entry(depth), seed)
    sink = load = 0.0
    failure = None
    for _ in range(round(seconds * 50)):
        sim.step(Command(v, 0.0, Gait(gait)))
        tr = sim.truth()
        sink, load = max(sink, max(tr.foot_sinkage)), max(load, tr.trunk_load)
        if tr.failure:
            failure = tr.failure
            break
    return {"failure": failure, "t": sim.t, "sink": sink, "load": load, "x": float(sim.truth().position[0]) - 1.0}


def trunk_table(sim: PybulletBackend, depths: list[float], gaits: list[str], seeds: list[int], seconds: float) -> None:
    """The --trunk table (markdown)."""
    soil = sim.soils["sandy_loam_32"]
    weight = sim.robot.MASS * 9.81 if sim.robot is not None else 12.45 * 9.81
    print("| firm layer (cm) | gait | v | fallen / sunk / stuck / none | failed at (s) | toe sinkage max (cm) "
          "| Bekker static, stance toes (cm) | trunk load max (N, share of weight) | into the mud (m) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for depth in depths:
        for spec in gaits:
            gait, v = spec.split(":")
            rs = [trunk_run(sim, depth, gait, float(v), s, seconds) for s in seeds]
            counts = [sum(r["failure"] == k for r in rs) for k in ("fallen", "sunk", "stuck", None)]
            failed = [r["t"] for r in rs if r["failure"]]
            z = bekker_sinkage(weight / STANCE_TOES.get(gait, 2), soil.k_c / TOE_RADIUS + soil.k_phi, soil.n, AREA)
            load = max(r["load"] for r in rs)
            print(f"| {100 * depth:.0f} | {gait} | {float(v):.1f} | {' / '.join(map(str, counts))} | "
                  f"{np.mean(failed) if failed else float('nan'):.1f} | {100 * max(r['sink'] for r in rs):.1f} | "
                  f"{100 * min(float(z), depth):.1f} | {load:.0f} ({load / weight:.2f}) | "
                  f"{np.mean([r['x'] for r in rs]):.1f} |", flush=True)


def plot(prints: dict[str, list[tuple[float, float]]], sim: PybulletBackend, path: Path) -> None:
    """Footprints (peak pressure, deepest sinkage) against the Bekker curve of each soil (seed 0's jitter)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for (material, pts), color in zip(prints.items(), ("tab:orange", "tab:brown"), strict=False):
        sim.reset(course(material), 0)
        prm = sim.world.soil_at(np.array([5.0]), np.array([0.0]))[0]
        z = np.linspace(0.0, 0.12, 200)
        pcurve = bekker_force(z, prm[KEQ], prm[N], AREA, prm[SLIN]) / AREA / 1e3
        depth = prm[DEPTH]
        ax.plot(pcurve, z * 100, color=color, label=f"{material}: Bekker law (firm layer at {depth * 100:.0f} cm)")
        if pts:
            arr = np.array(pts)
            ax.scatter(arr[:, 0] / AREA / 1e3, arr[:, 1] * 100, s=4, alpha=0.35, color=color,
                       label=f"{material}: footprints (peak pressure, deepest sinkage)")
    ax.set_xlabel("peak pressure under the foot (kPa)")
    ax.set_ylabel("sinkage (cm)")
    ax.set_xlim(0, 120)
    ax.set_ylim(0, 12)
    ax.invert_yaxis()
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
    ax.set_title("A1 footprints while walking (every gait) vs the foot-soil law")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--materials", nargs="+", default=list(MATERIALS))
    ap.add_argument("--gaits", nargs="+", default=list(RUNS), help="gait:speed pairs")
    ap.add_argument("--seeds", nargs="+", type=int, default=[0, 1])
    ap.add_argument("--seconds", type=float, default=8.0)
    ap.add_argument("--figure", default="docs/figures/sinkage_vs_pressure.png")
    ap.add_argument("--trunk", action="store_true", help="the trunk-meets-the-soil cases (deep mud) instead")
    ap.add_argument("--depths", nargs="+", type=float, default=[0.10, 0.15, 0.20, 0.25, 0.35])
    args = ap.parse_args()
    # commands held to the A1's limits, as load_backend does
    sim = limit_motion(PybulletBackend(load_config(overrides=["backend.pybullet.camera_hz=0"])), LIMITS)
    t0 = time.perf_counter()
    if args.trunk:
        gaits = args.gaits if args.gaits != list(RUNS) else ["trot:0.4", "crawl:0.09", "amble:0.4"]
        trunk_table(sim, args.depths, gaits, args.seeds, max(args.seconds, 30.0))
        print(f"\n{time.perf_counter() - t0:.0f} s wall", file=sys.stderr)
        sim.close()
        return
    prints: dict[str, list] = {"sand": [], "mud": []}
    print("| material | gait | v cmd | speed | sink mean / max (cm) | slip (m/s) | current (A) | IMU /m "
          "| max share 3 feet | footprint peak (N) | load fl/fr/hl/hr | fall / stuck |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for material in args.materials:
        for spec in args.gaits:
            gait, v = spec.split(":")
            rs = [run(sim, material, gait, float(v), s, args.seconds) for s in args.seeds]
            if material in prints:
                for r in rs:
                    prints[material] += r["prints"]
            ok = [r for r in rs if "speed" in r]
            fails = [r["failure"] for r in rs]
            nfall = sum(f == "fallen" for f in fails)
            nstuck = sum(f in ("stuck", "sunk") for f in fails)

            def m(key: str, ok: list = ok) -> float:
                return float(np.mean([r[key] for r in ok])) if ok else float("nan")

            share = np.mean([r["leg_share"] for r in ok], axis=0) if ok else np.full(4, np.nan)
            print(f"| {material} | {gait} | {float(v):.1f} | {m('speed'):.2f} | {100 * m('sink_mean'):.1f} / "
                  f"{100 * m('sink_max'):.1f} | {m('slip'):.2f} | {m('current'):.1f} | {m('imu_per_m'):.0f} | "
                  f"{m('share3'):.2f} | {m('peak_load'):.0f} | {'/'.join(f'{s:.2f}' for s in share)} | "
                  f"{nfall}/{len(rs)} · {nstuck}/{len(rs)} |", flush=True)
    print(f"\n{len(args.materials) * len(args.gaits) * len(args.seeds)} runs of {args.seconds:g} s in "
          f"{time.perf_counter() - t0:.0f} s wall", file=sys.stderr)
    if args.figure and any(prints.values()):
        plot({k: v for k, v in prints.items() if k in args.materials}, sim, Path(args.figure))
    sim.close()


if __name__ == "__main__":
    main()
