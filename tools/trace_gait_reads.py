"""Re-run one eval episode of a proprioceptive method and print each gait decision: what the window read as.

    python tools/trace_gait_reads.py --method pronav --scenario scenario1 --seed 0

Per decision (at a full window, then every hop; after a switch, one window later): t, the gait walked, the terrain
type the window reads as, the gait that type's smallest ellipse names (the next gait), and why: for ProNav (the PCA
rule) the window's PCA point and its squared Mahalanobis distance to each terrain's ellipse of the gait walked; for
RFC the forest's class probabilities. The episode is the eval's own (EpisodeRunner, the method preset, the seed), so
the gait oscillation of docs/results/claims.md can be looked at decision by decision.

    python tools/trace_gait_reads.py --method inbuilt --scenario scenario1 --seed 0 --read-as pronav

``--read-as pronav`` drives any method (a fixed trot, say) and reads each of its windows, once per hop, with
ProNav's rule on the shipped ellipses, without acting on it: what that rule makes of a steady navigation walk.
"""

from __future__ import annotations

import argparse
import math
import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import numpy as np  # noqa: E402

from amco_cli.core.resources import resource  # noqa: E402
from amco_cli.core.terrain import TERRAIN_TYPES, Label  # noqa: E402
from amco_cli.evaluation.executors import EpisodeRunner  # noqa: E402
from amco_cli.evaluation.plan import EpisodeSpec, EvalPlan  # noqa: E402
from amco_cli.perception.proprio import EllipseModel  # noqa: E402
from amco_cli.planning import gaits  # noqa: E402


def _row(t: float, walking: gaits.Gait, read: Label, nxt: gaits.Gait, why: str) -> None:
    print(f"{t:6.1f} {walking.value:5s} reads {read.name.lower():15s} → {nxt.value:5s} | {why}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--method", required=True, help="pronav or rfc")
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--read-as", choices=["pronav"], default=None,
                    help="read the driven method's windows with ProNav's rule (no effect on the walk)")
    args = ap.parse_args()
    now = {"t": 0.0, "read": -math.inf}
    at_step = gaits.GaitChooser.at_step
    reader = gaits.PcaGait(EllipseModel.load(resource("models/ellipses/default.yaml"))) if args.read_as else None

    def timed(self, t, features):
        now["t"] = t
        if reader is not None and features is not None and t - now["read"] >= reader.model.hop_s - 1e-9:
            now["read"] = t
            reader.terrain(features, self.gait)  # printed by the wrapped terrain below
        return at_step(self, t, features)

    pca_terrain, forest_terrain = gaits.PcaGait.terrain, gaits.ForestGait.terrain

    def pca(self, features, walking):
        p = self.model.project(features)
        m2 = {}
        for t in TERRAIN_TYPES:
            if (t, walking) in self.inv:
                d = p - self.model.ellipses[(t, walking)].mean
                m2[t.name.lower()] = float(d @ self.inv[(t, walking)] @ d)
        read = pca_terrain(self, features, walking)
        why = f"p ({p[0]:+.2f}, {p[1]:+.2f}) m2 " + " ".join(f"{k} {v:,.1f}" for k, v in m2.items())
        _row(now["t"], walking, read, self.model.best_gait(read), why)
        return read

    def forest(self, features, walking):
        x = np.concatenate([features, gaits._gait_onehot(np.array([walking.value]))[0]])[None, :]
        prob = self.forest.predict_proba(x)[0]
        read = forest_terrain(self, features, walking)
        why = "P " + " ".join(f"{Label(int(c)).name.lower()} {q:.2f}" for c, q in zip(self.forest.classes_, prob,
                                                                                      strict=True))
        _row(now["t"], walking, read, self.model.best_gait(read), why)
        return read

    gaits.GaitChooser.at_step = timed  # type: ignore[method-assign]
    gaits.PcaGait.terrain = pca  # type: ignore[method-assign]
    gaits.ForestGait.terrain = forest  # type: ignore[method-assign]
    runner = EpisodeRunner(EvalPlan(methods=[args.method], scenarios=[args.scenario], seeds=[args.seed]))
    rec = runner.run(EpisodeSpec(args.method, args.scenario, args.seed))
    error = f" ({rec['error']})" if rec["error"] else ""
    print(f"{rec['failure'] or 'goal'} after {rec['duration_s']:.1f} s{error}")
    runner.close()


if __name__ == "__main__":
    main()
