"""The episode tracer runs the eval's own episode and prints the controller's state (tools/trace_episode.py): it
wraps the simulator behind the motion gate; wrapping the gate itself recursed (issue 32 to 2026-12-25)."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

TOOLS = Path(__file__).resolve().parents[1] / "tools"


def test_trace_episode_prints_the_controller_and_reaches_the_goal_on_flat() -> None:
    out = subprocess.run(
        [sys.executable, str(TOOLS / "trace_episode.py"), "--method", "inbuilt", "--scenario", "flat", "--seed", "0",
         "--from", "17.0"],
        capture_output=True, text=True, timeout=120, check=True,
    ).stdout
    rows = [line for line in out.splitlines() if "| trot" in line]
    assert rows, out[-500:]
    assert all(float(r.split()[0]) >= 17.0 for r in rows)
    assert "roll" in rows[0] and "sink" in rows[0]
    assert out.strip().endswith("s") and "goal after" in out


def _rec(method: str, seed: int, success: bool, ys: list[float], gaits: list[str]) -> dict:
    xs = [float(i) for i in range(len(ys))]
    return {"method": method, "scenario": "s.yaml", "seed": seed, "success": success, "failure": None if success
            else "fallen", "track": {"t": [0.1 * i for i in range(len(ys))], "x": xs, "y": ys, "gait": gaits}}


def test_episode_table_counts_routes_off_the_line_and_pairs_two_runs() -> None:
    sys.path.insert(0, str(TOOLS))
    from episode_table import _groups, falls, lateral, paired

    trot = ["trot"] * 5
    a = [_rec("amco", 0, True, [0, 0, 2.5, 0, 0], trot), _rec("amco", 1, True, [0, 0, 0.5, 0, 0], trot),
         _rec("amco", 2, False, [0, 0.1], ["crawl", "trot"])]
    rows = lateral(_groups(a), 2.0, 3.0, 2.0)
    assert rows[2] == "| s | amco | 1 | 2 |"  # seed 2 never reached x 2; of the two that did, one went past 2 m
    fell = falls(_groups(a))[2]
    assert "| 2 | fallen | 1.0 | trot | crawl → trot | 0.0 |" in fell
    b = [_rec("amco", k, ok, [0], ["trot"]) for k, ok in ((0, False), (1, True), (2, False))]
    text = paired(a, b)[0]
    assert "reached in both 1, only in DIR 1, only in OTHER 0, in neither 1" in text
    assert "gait switches 1 in DIR" in text
    # costs, episode by episode where both reached the goal: IMU per metre halved on every seed, so ×0.5 exactly
    a = [{**_rec("amco", k, True, [0], ["trot"]), "imu_energy_per_metre": 100.0 * (k + 1)} for k in range(3)]
    b = [{**_rec("amco", k, True, [0], ["trot"]), "imu_energy_per_metre": 200.0 * (k + 1)} for k in range(3)]
    imu = next(line for line in paired(a, b) if "imu_energy_per_metre" in line)
    assert imu.startswith("amco imu_energy_per_metre: DIR / OTHER ×0.500 [0.500, 0.500] over 3 episodes")


def test_first_support_measures_the_trunk_against_each_diagonal() -> None:
    sys.path.insert(0, str(TOOLS))
    from first_support import line_distance, supports

    assert line_distance((0.0, 0.0), (1.0, -1.0), (1.0, 1.0)) == 1.0
    assert abs(line_distance((0.0, 0.0), (0.0, 1.0), (1.0, 0.0)) - math.sqrt(0.5)) < 1e-12
    # feet fl, fr, hl, hr on a 0.4 × 0.26 m rectangle; trunk 0.1 m ahead of its centre: the fr–hl line is y = −0.65 x,
    # so the trunk stands 0.1·0.65/√(1 + 0.65²) from it; the fl–hr line (y = 0.65 x), the same by symmetry
    feet = [[0.2, 0.13], [0.2, -0.13], [-0.2, 0.13], [-0.2, -0.13]]
    d12, d03 = supports(feet, [0.1, 0.0])
    assert abs(d12 - 0.065 / math.sqrt(1 + 0.65**2)) < 1e-12 and abs(d03 - d12) < 1e-12
    # the hind left foot drawn back 0.1 m: fr–hl passes behind the trunk, fl–hr through it
    feet[2] = [-0.3, 0.13]
    d12, d03 = supports(feet, [0.0, 0.0])
    assert d03 < 1e-12 < 0.01 < d12


def test_switch_starts_reads_the_pitch_after_the_trots_first_lift_off(tmp_path) -> None:
    sys.path.insert(0, str(TOOLS))
    from switch_starts import starts

    def row(t: float, gait: str, f: float, swing: str, pitch: int) -> str:
        return (f"{t:6.2f} x 1.00 | {gait} 0.10 +0.00 | v +0.00 i +0.00 vs 0.00 | f {f:.2f} d 0.55 {swing} cccc "
                f"| x +0.18 +0.18 -0.18 -0.18 | sink 0 0 0 0 | h 0.270 | roll +0 pitch {pitch:+d}")

    lines = [row(0.98, "crawl", 0.26, "....", 0), row(1.00, "trot", 0.26, "S...", 2),  # the walk's last swing
             row(1.10, "trot", 2.50, "....", 3), row(1.20, "trot", 2.50, "S..S", 4),  # the clock's first lift-off
             row(1.40, "trot", 2.50, "S..S", 12), row(1.50, "trot", 2.50, ".SS.", 11),
             row(1.60, "trot", 2.50, ".SS.", 30), "fallen after 1.6 s"]  # 30° comes 0.4 s after the lift-off
    trace = tmp_path / "t.txt"
    trace.write_text("\n".join(lines), encoding="utf-8")
    (s,) = starts(trace)
    assert s["t"] == 1.0 and s["fatal"] and s["pitch_max"] == 30 and s["pitch_lift"] == 12
