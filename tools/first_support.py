"""The support a trot starts on: at each first lift-off after the static walk hands the legs back, how far the trunk
stands from the line through the stance diagonal's two feet, measured in the world, and whether the fall followed.

    python tools/first_support.py --method pronav --scenario scenario3 --seed 0

Per start: its time, the pair that lifted first (fl+hr or fr+hl), the distance (m) of the trunk's ground projection
from the line through the two feet left standing ("left"), the same for the other diagonal's line ("best" is the
smaller of the two), "worse" when the clock left the farther one, and "fatal" when the episode ended `fallen` within
2.6 s of the last start (the switch_starts.py convention). PyBullet's foot and trunk positions, not the controller's
foot targets: at a hand-back these differ, and the diagonal check judged by the targets
(docs/results/diagonal-check-2026-12-25/). The whole robot's COM lies 1.8 cm behind the trunk's origin.
"""

from __future__ import annotations

import argparse
import math
import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

from amco_cli.core.motion_gate import unwrapped  # noqa: E402
from amco_cli.evaluation.executors import EpisodeRunner  # noqa: E402
from amco_cli.evaluation.plan import EpisodeSpec, EvalPlan  # noqa: E402


def line_distance(p: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    """Distance of the point ``p`` from the line through ``a`` and ``b`` (x, y; metres)."""
    ex, ey = b[0] - a[0], b[1] - a[1]
    return abs(ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / (math.hypot(ex, ey) or 1e-9)


def supports(feet: list, trunk: list) -> tuple[float, float]:
    """(the fr–hl line's distance, the fl–hr line's) from the trunk: the support left when fl + hr, or fr + hl, lift."""
    return line_distance(trunk, feet[1], feet[2]), line_distance(trunk, feet[0], feet[3])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--method", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    runner = EpisodeRunner(EvalPlan(methods=[args.method], scenarios=[args.scenario], seeds=[args.seed]))
    sim = unwrapped(runner._sim())  # the simulator behind its motion gate (trace_episode.py)
    step = sim.step
    walked, armed, found = False, False, []

    def traced(cmd):
        nonlocal walked, armed
        obs = step(cmd)
        c = sim.controller
        if c.walk.active:
            walked, armed = True, False
        elif walked:
            walked, armed = False, True
        if armed and any(c.swing):
            st = sim.robot.read_state()
            left_12, left_03 = supports(st.foot_pos.tolist(), st.base_pos.tolist())
            first = "fl+hr" if c.swing[0] else "fr+hl"
            found.append((obs.t, first, left_12 if first == "fl+hr" else left_03, min(left_12, left_03)))
            armed = False
        return obs

    sim.step = traced
    rec = runner.run(EpisodeSpec(args.method, args.scenario, args.seed))
    end, fell = rec["duration_s"], rec["failure"] == "fallen"
    for k, (t, first, left, best) in enumerate(found):
        fatal = fell and end - t <= 2.6 and k == len(found) - 1
        print(f"{args.method}-{args.scenario}-{args.seed} t {t:.2f} first {first} left {left:.3f} best {best:.3f} "
              f"worse {int(left > best + 1e-9)} fatal {int(fatal)}")
    print(f"{rec['failure'] or 'goal'} after {rec['duration_s']:.1f} s")
    runner.close()


if __name__ == "__main__":
    main()
