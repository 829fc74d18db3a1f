"""Re-run one eval episode and print the gait controller's state at 50 Hz from a given time on.

    python tools/trace_episode.py --method rfc --scenario scenario4 --seed 3 --from 16.5

Per row: t, x, the command (gait, v, ω), the filtered forward speed and the speed integral, the stride
velocity, gait frequency and duty, planned swing legs (S) and feet in contact (c), each foot's fore-aft
target in the trunk frame, each toe's soil sinkage (cm), the trunk height above the stance feet, roll and
pitch (deg). The episode is the eval's own (EpisodeRunner, the method preset, the scenario's seed), so a
failure in a report can be looked at step by step.
"""

from __future__ import annotations

import argparse
import math
import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import pybullet as p  # noqa: E402

from amco_cli.core.motion_gate import unwrapped  # noqa: E402
from amco_cli.evaluation.executors import EpisodeRunner  # noqa: E402
from amco_cli.evaluation.plan import EpisodeSpec, EvalPlan  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--method", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--from", dest="t_from", type=float, default=0.0, help="first simulated second to print")
    args = ap.parse_args()
    runner = EpisodeRunner(EvalPlan(methods=[args.method], scenarios=[args.scenario], seeds=[args.seed]))
    sim = unwrapped(runner._sim())  # the simulator behind its motion gate: wrapping the gate's step recurses
    step = sim.step

    def traced(cmd):
        obs = step(cmd)
        if obs.t >= args.t_from:
            c, st = sim.controller, sim.robot.read_state()
            roll, pitch, _ = p.getEulerFromQuaternion(st.base_quat)
            swing = "".join("S" if s else "." for s in c.swing)
            contact = "".join("c" if x else "-" for x in st.foot_contact)
            feet = " ".join(f"{f[0]:+.2f}" for f in c.feet)
            sink = " ".join(f"{s * 100:.0f}" for s in sim.soil.sinkage)
            print(f"{obs.t:6.2f} x {obs.pose[0]:.2f} | {cmd.gait.value} {cmd.v:.2f} {cmd.omega:+.2f} "
                  f"| v {c.v_f[0]:+.2f} i {c.i_v[0]:+.2f} vs {c.stride_v:.2f} "
                  f"| f {c.freq:.2f} d {c.duty:.2f} {swing} {contact} | x {feet} "
                  f"| sink {sink} | h {c.h_meas:.3f} | roll {math.degrees(roll):+.0f} pitch {math.degrees(pitch):+.0f}")
        return obs

    sim.step = traced
    rec = runner.run(EpisodeSpec(args.method, args.scenario, args.seed))
    print(f"{rec['failure'] or 'goal'} after {rec['duration_s']:.1f} s")
    runner.close()


if __name__ == "__main__":
    main()
