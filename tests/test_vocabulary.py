"""The gait names and the failure names are written once, in core.datatypes; every other module imports them."""

from __future__ import annotations

import ast

from amco_cli.core.config import METHOD_GAITS
from amco_cli.core.datatypes import FAILURES, FROZEN, GAIT_NAMES, GAITS, Gait
from amco_cli.evaluation import results_table
from amco_cli.evaluation.results_table import results_csv

from .conftest import ROOT

SOURCE = ("amco_cli", "backends")
HOME = ROOT / "amco_cli" / "core" / "datatypes.py"


def vocabulary_literals(words: set[str]) -> list[str]:
    """Every tuple, list or set display of two or more of ``words`` outside core/datatypes.py (``file:line``)."""
    found = []
    for folder in SOURCE:
        for path in sorted((ROOT / folder).rglob("*.py")):
            if path == HOME:
                continue
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                if isinstance(node, ast.Tuple | ast.List | ast.Set):
                    names = [e.value for e in node.elts if isinstance(e, ast.Constant) and e.value in words]
                    if len(names) >= 2:
                        found.append(f"{path.relative_to(ROOT)}:{node.lineno}")
    return found


def test_the_vocabularies_are_the_cores():
    assert GAIT_NAMES == ("trot", "crawl", "amble") == tuple(g.value for g in GAITS) == tuple(Gait)
    assert FAILURES == ("fallen", "collided", "sunk", "stuck")
    assert results_table.GAIT_NAMES is GAIT_NAMES and results_table.FAILURES == (*FAILURES, FROZEN, "timeout")
    assert METHOD_GAITS == ("map", "pca", "rfc", *GAIT_NAMES)


def test_the_simulator_reads_them_from_the_core():
    from amco_pybullet.backend import Truth
    from amco_pybullet.locomotion import GAITS as CONTROLLER_GAITS

    assert CONTROLLER_GAITS is GAIT_NAMES
    flags = dict.fromkeys(FAILURES, False)
    base = dict(t=0.0, terrain="sand", terrain_label=0, region="", labels=None, base_height=0.3, position=(0, 0, 0))
    assert Truth(**base, **flags).failure is None
    for name in reversed(FAILURES):  # the first in FAILURES' order wins
        flags[name] = True
        assert Truth(**base, **flags).failure == name


def test_no_other_module_spells_them_out():
    assert not vocabulary_literals(set(GAIT_NAMES)), "gait names listed outside core.datatypes"
    assert not vocabulary_literals(set(FAILURES)), "failure names listed outside core.datatypes"


def test_results_csv_columns_keep_their_order():
    header = results_csv([]).strip().split(",")
    assert header[-13:] == ["failures_fallen", "failures_collided", "failures_sunk", "failures_stuck",
                            "failures_frozen", "failures_timeout", "failures_other", "gait_share_trot",
                            "gait_share_crawl", "gait_share_amble", "xi_mean", "wall_s_mean", "cpu_s_mean"]
