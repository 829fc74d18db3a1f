"""The simulator camera's height and pitch as the trunk carries it, per gait, against perception.camera's mount.

    python tools/probe_camera_attitude.py [--seconds 8]

Walks `flat` straight ahead in each gait at its navigation speed and prints the camera's mean and standard
deviation of height (m) and downward pitch (degrees) after the first 3 s: the numbers behind docs/method.md
"Routes", reading 4 (2026-12-23: trot 0.493 m, 21.06° ± 0.27°; crawl 0.497 m, 20.23°; the mount 0.5 m, 20°).
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Command, Gait
from amco_cli.core.plugins import load_backend
from amco_cli.planning.planner import navigation_speed


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=8.0)
    args = ap.parse_args()
    cfg = load_config()
    cam = cfg.perception.camera
    print(f"mount: {cam.mount_height:.3f} m, pitch {cam.pitch_deg:.2f}°")
    for gait in (Gait.TROT, Gait.CRAWL, Gait.AMBLE):
        backend = load_backend("pybullet", cfg)
        try:
            backend.reset(scenario="flat", seed=0)
            v = navigation_speed(cfg.planner, gait)
            z, pitch = [], []
            for k in range(int(args.seconds / backend.period_s)):
                backend.step(Command(v, 0.0, gait))
                if k * backend.period_s > 3.0:
                    st = backend._state  # the simulator's truth: this is a probe of the simulator, not a method
                    eye, fwd, _ = backend.camera.pose(np.asarray(st.base_pos), np.asarray(st.base_quat))
                    z.append(eye[2])
                    pitch.append(math.degrees(math.asin(-fwd[2])))
        finally:
            backend.close()
        print(f"{gait.value}: camera height {np.mean(z):.3f} ± {np.std(z):.3f} m, "
              f"pitch {np.mean(pitch):.2f} ± {np.std(pitch):.2f}°")


if __name__ == "__main__":
    main()
