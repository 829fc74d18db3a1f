"""Gait choice in one place: the map policy (eq. 2), ProNav's PCA point, RFC's random forest, fixed gaits."""

from __future__ import annotations

import numpy as np

from amco_cli.core.config import load_config
from amco_cli.core.datatypes import Gait
from amco_cli.core.terrain import TERRAIN_TYPES, Label
from amco_cli.perception.proprio import EllipseModel, collect_windows, log_files
from amco_cli.planning.gaits import (
    FixedGait,
    ForestGait,
    GaitChooser,
    GaitInput,
    MapGait,
    PcaGait,
    make_gait_policy,
)

from .conftest import DEFAULT_ELLIPSES, ROOT, SAMPLE_PROPRIO


def _features_at(model: EllipseModel, p: np.ndarray) -> np.ndarray:
    """A feature vector whose PCA point is p (the components are orthonormal rows)."""
    return model.ref_mean + model.scale * (model.components.T @ p)


def test_pca_gait_names_the_terrain_whose_ellipse_holds_the_point():
    model = EllipseModel.load(DEFAULT_ELLIPSES)
    pca = PcaGait(model)
    for (terrain, gait), e in model.ellipses.items():
        f = _features_at(model, e.mean)
        assert np.allclose(model.project(f), e.mean)
        assert pca.terrain(f, gait) == terrain
        assert pca(GaitInput(gait, f)) == model.best_gait(terrain)
    assert pca(GaitInput(Gait.AMBLE, None)) == Gait.AMBLE  # no full window yet: keep walking


def test_forest_reads_terrain_from_windows_it_never_saw(tmp_path):
    """Train on the first 70 % of every log, test on the windows of the last 30 %."""
    model = EllipseModel.load(DEFAULT_ELLIPSES)
    train, test = [], []
    for log in log_files([SAMPLE_PROPRIO]):
        lines = log.read_text().splitlines()
        cut = 1 + int(0.7 * (len(lines) - 1))
        (tmp_path / f"train_{log.name}").write_text("\n".join(lines[:cut]) + "\n")
        (tmp_path / f"test_{log.name}").write_text("\n".join([lines[0], *lines[cut:]]) + "\n")
        train.append(tmp_path / f"train_{log.name}")
        test.append(tmp_path / f"test_{log.name}")
    forest = ForestGait(model, train, trees=50, seed=0)
    w = collect_windows(test, model.signals, model.stats, model.window_s, model.hop_s)
    keep = np.isin(w.terrain, [int(t) for t in TERRAIN_TYPES])
    pred = [int(forest.terrain(f, Gait(g))) for f, g in zip(w.features[keep], w.gait[keep], strict=True)]
    acc = float(np.mean(np.asarray(pred) == w.terrain[keep]))
    assert keep.sum() > 50 and acc > 0.8, acc


def test_map_policy_is_eq_2_and_every_method_names_its_policy():
    model = EllipseModel.load(DEFAULT_ELLIPSES)
    policy = MapGait(model)
    assert not policy.from_proprio
    assert policy(GaitInput(Gait.CRAWL, None, None)) == Gait.CRAWL  # no terrain in view: keep the gait
    for terrain in TERRAIN_TYPES:  # argmin over gaits of the ellipse area
        best = min(model.gaits_for(terrain), key=lambda g, t=terrain: model.area(t, g))
        assert policy(GaitInput(Gait.TROT, None, terrain)) == best
    assert FixedGait("amble")(GaitInput(Gait.TROT, None, Label.GRANULAR)) == Gait.AMBLE
    kinds = {}
    for method in ("amco", "ganav", "pronav", "inbuilt"):
        cfg = load_config([ROOT / "configs" / "methods" / f"{method}.yaml"])
        kinds[method] = type(make_gait_policy(cfg.method, model)).__name__
    assert kinds == {"amco": "MapGait", "ganav": "FixedGait", "pronav": "PcaGait", "inbuilt": "FixedGait"}


class _Flip:
    """A proprioceptive policy that always answers the other of trot and crawl."""

    from_proprio = True

    def __call__(self, inp: GaitInput) -> Gait:
        return Gait.CRAWL if inp.walking == Gait.TROT else Gait.TROT


def test_the_gait_changes_in_one_place_the_chooser():
    """Map policies change the gait at a frame and never at a step; proprioceptive ones at a step, after a full
    window, then once per hop and a window after a switch; a frame never changes their gait."""
    model = EllipseModel.load(DEFAULT_ELLIPSES)
    terrain = next(t for t in TERRAIN_TYPES if model.best_gait(t) != Gait.AMBLE)
    seen = GaitChooser(MapGait(model), Gait.AMBLE, 2.0, 0.5)
    assert seen.at_step(10.0, np.zeros(3)) == Gait.AMBLE  # a map policy does not decide from a window
    assert seen.at_frame(None) == Gait.AMBLE  # nothing in view: keep
    assert seen.at_frame(terrain) == model.best_gait(terrain) == seen.gait
    felt = GaitChooser(_Flip(), Gait.TROT, 2.0, 0.5)
    assert felt.at_frame(terrain) == Gait.TROT
    assert felt.at_step(1.0, np.zeros(3)) == Gait.TROT  # before a full window
    assert felt.at_step(2.0, None) == Gait.TROT  # no window yet
    assert felt.at_step(2.0, np.zeros(3)) == Gait.CRAWL  # switched: the next decision a window later
    assert felt.at_step(3.9, np.zeros(3)) == Gait.CRAWL
    assert felt.at_step(4.0, np.zeros(3)) == Gait.TROT
