"""Real-time factor of the PyBullet backend on one core (simulated seconds per wall second), per renderer.

    python benchmarks/bench_sim.py [--seconds 10] [--renderers tiny,egl] [--frames 30]

Runs trot at 0.4 m/s with the camera at 10 Hz, 320×240 (the defaults), on `flat` and on `scenario1`,
and once without the camera, so the share of rendering is visible in the same run; then times one
camera frame alone (render + sensor model) per renderer, CPU time of the whole process (llvmpipe's
threads included) and wall time, and prints each renderer's ratio against TinyRenderer from this run;
last, TinyRenderer's frame with the ground drawn as 2 m tiles (world.QUAD_TILE_M, the default) against
one quad per ground rectangle, on scenarios 1–4.
llvmpipe (EGL) is held to one thread (LP_NUM_THREADS=1) unless --lp-threads says otherwise.
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"

import argparse  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from amco_cli import Command, Gait  # noqa: E402
from amco_cli.core.config import load_config  # noqa: E402


def backend(camera_hz: float, renderer: str):  # -> PybulletBackend, imported late (pybullet)
    from amco_pybullet.backend import PybulletBackend

    cfg = load_config(overrides=[f"backend.pybullet.camera_hz={camera_hz}"])
    return PybulletBackend(cfg, renderer=renderer)


def run(scenario: str, seconds: float, camera_hz: float, renderer: str) -> tuple[float, float, str]:
    """Real-time factors of ``seconds`` of trot, by wall time and by this process's CPU time (one core's
    worth when the machine is shared), and the renderer that ran."""
    sim = backend(camera_hz, renderer)
    try:
        sim.reset(scenario, 0)
        steps = int(seconds * sim.cfg.backend.pybullet.step_hz)
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(steps):
            sim.step(Command(0.4, 0.05, Gait.TROT))
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        return seconds / wall, seconds / cpu, sim.renderer
    finally:
        sim.close()


def frame_cost(scenario: str, renderer: str, frames: int) -> tuple[float, float, float, str, np.ndarray]:
    """Per camera frame: render-only CPU ms, render + sensor model CPU ms, wall ms; renderer; last labels."""
    sim = backend(10.0, renderer)
    try:
        sim.reset(scenario, 0)
        for _ in range(25):
            sim.step(Command(0.4, 0.0, Gait.TROT))
        st = sim.robot.read_state()
        cam = sim.camera
        cam.capture(st.base_pos, st.base_quat, sim.lut)
        c0 = time.process_time()
        for _ in range(frames):
            _, labels, _ = cam.capture(st.base_pos, st.base_quat, sim.lut)
        render = (time.process_time() - c0) / frames
        rates, vels = np.zeros((40, 3)), np.zeros((40, 3))
        rates[:, 2] = 0.5
        c0, w0 = time.process_time(), time.perf_counter()
        for _ in range(frames):
            cam.render(0.0, st.base_pos, st.base_quat, rates, vels, 10_000.0, 0.066, sim.lut)
        full = (time.process_time() - c0) / frames
        wall = (time.perf_counter() - w0) / frames
        return 1e3 * render, 1e3 * full, 1e3 * wall, sim.renderer, labels
    finally:
        sim.close()


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--frames", type=int, default=30)
    ap.add_argument("--renderers", default="tiny,egl")
    ap.add_argument("--lp-threads", default="1", help="llvmpipe threads for EGL (0: render in the calling thread)")
    args = ap.parse_args()
    os.environ.setdefault("LP_NUM_THREADS", args.lp_threads)
    cv2.setNumThreads(1)
    renderers = args.renderers.split(",")
    lp = os.environ["LP_NUM_THREADS"]
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores; LP_NUM_THREADS={lp}")
    print(f"{'renderer':>8} | {'scenario':>10} | {'camera':>8} | real-time factor (wall) | (CPU time)")
    rtf: dict[tuple[str, str, float], float] = {}
    for renderer in renderers:
        for scenario, cam in (("flat", 0.0), ("flat", 10.0), ("scenario1", 10.0)):
            if cam == 0.0 and renderer != renderers[0]:
                continue  # no camera: the renderer does not matter
            value, cpu, used = run(scenario, args.seconds, cam, renderer)
            rtf[(renderer, scenario, cam)] = cpu
            camera = f"{cam:g} Hz" if cam else "off"
            note = "" if used == renderer else f"  ({renderer} unavailable: ran {used})"
            print(f"{renderer:>8} | {scenario:>10} | {camera:>8} | {value:22.2f}× | {cpu:9.2f}×{note}")
    print(f"\nper camera frame, scenario1, 320×240, {args.frames} frames")
    print(f"{'renderer':>8} | render CPU ms | + sensor model CPU ms | wall ms | labels = tiny's | vs tiny (CPU)")
    base: tuple[float, np.ndarray] | None = None
    for renderer in renderers:
        render, full, wall, used, labels = frame_cost("scenario1", renderer, args.frames)
        if used != renderer:
            print(f"{renderer:>8} | unavailable (ran {used})")
            continue
        if base is None:
            base = (render, labels)
        agree = float((labels == base[1]).mean())
        ratio = render / base[0]
        print(f"{renderer:>8} | {render:13.1f} | {full:21.1f} | {wall:7.1f} | {100 * agree:14.2f} % | {ratio:5.2f}×")
    if "tiny" in renderers:
        import amco_pybullet.world as world

        tiled = world.QUAD_TILE_M
        print(f"\nTinyRenderer, render CPU ms per frame: ground as one quad per rectangle vs {tiled:g} m tiles")
        print(f"{'scenario':>10} | one quad | tiles | tiles / one quad")
        for scenario in ("scenario1", "scenario2", "scenario3", "scenario4"):
            cost = {}
            for tile in (1e9, tiled):
                world.QUAD_TILE_M = tile
                cost[tile] = frame_cost(scenario, "tiny", args.frames)[0]
            world.QUAD_TILE_M = tiled
            print(f"{scenario:>10} | {cost[1e9]:8.1f} | {cost[tiled]:5.1f} | {cost[tiled] / cost[1e9]:16.2f}")
    if ("tiny", "scenario1", 10.0) in rtf and ("egl", "scenario1", 10.0) in rtf:
        ratio = rtf[("egl", "scenario1", 10.0)] / rtf[("tiny", "scenario1", 10.0)]
        print(f"\nscenario1 real-time factor (CPU time), EGL / TinyRenderer: {ratio:.2f}")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
