"""Every crawl → trot start in traced episodes: the trot's speed loop in its first 2 s, and whether the fall followed.

    python tools/trace_episode.py --method rfc --scenario scenario4 --seed 8 > rfc-s4-8.txt
    python tools/switch_starts.py rfc-s4-8.txt [more traces ...]

Reads the output of tools/trace_episode.py (traced from t = 0). Per start: its time, the lowest filtered forward
speed, the largest speed integral and stride velocity, the largest pitch, the largest pitch within 0.3 s of the
trot's first lift-off (positive: nose-down; docs/results/windup-check-2026-12-25/), and "fatal" when the episode ended
`fallen` within 2.6 s of it with no switch between; then, over all starts, how often the fatal and the other starts
reached the integral's clamp and a stride velocity above --stride (docs/results/handback-check-2026-12-25/).
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

ROW = re.compile(r"\s*([\d.]+) x [\d.\-]+ \| (\w+) [\d.\-]+ [+\-\d.]+ \| v ([+\-\d.]+) i ([+\-\d.]+) vs ([+\-\d.]+) "
                 r"\| f ([\d.]+) d [\d.]+ (\S+) .*\| roll [+\-\d]+ pitch ([+\-\d]+)")
#: the trot's clock runs once the frequency is the trot's (2.5 Hz; the static walk's rows show 0.2–0.3)
CLOCK_HZ = 2.0


def starts(path: Path) -> list[dict]:
    """The crawl → trot starts of one trace."""
    rows, fell = [], False
    for line in path.read_text(encoding="utf-8").splitlines():
        m = ROW.match(line)
        if m:
            rows.append({"t": float(m[1]), "gait": m[2], "v": float(m[3]), "i": float(m[4]), "vs": float(m[5]),
                         "f": float(m[6]), "swing": "S" in m[7], "pitch": int(m[8])})
        elif line.startswith("fallen after"):
            fell = True
    out = []
    for k in range(1, len(rows)):
        if rows[k]["gait"] == "trot" and rows[k - 1]["gait"] == "crawl":
            t0 = rows[k]["t"]
            first = [r for r in rows[k:] if r["t"] <= t0 + 2.0]
            fatal = fell and rows[-1]["t"] - t0 <= 2.6 and all(r["gait"] == "trot" for r in rows[k:])
            lift = next((r["t"] for r in rows[k:] if r["f"] >= CLOCK_HZ and r["swing"]), None)
            after = [r["pitch"] for r in rows[k:] if lift is not None and lift <= r["t"] <= lift + 0.3]
            out.append({"trace": path.name, "t": t0, "v_min": min(r["v"] for r in first),
                        "i_max": max(r["i"] for r in first), "vs_max": max(r["vs"] for r in first),
                        "pitch_max": max(r["pitch"] for r in first), "pitch_lift": max(after, default=None),
                        "fatal": fatal})
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("traces", type=Path, nargs="+")
    ap.add_argument("--clamp", type=float, default=0.399, help="the speed integral's clamp, less rounding (0.40)")
    ap.add_argument("--stride", type=float, default=1.15, help="stride velocity threshold (m/s)")
    ap.add_argument("--pitch", type=int, default=10, help="nose-down pitch within 0.3 s of the lift-off (deg)")
    args = ap.parse_args()
    found = [s for p in args.traces for s in starts(p)]
    for s in found:
        print(f"{s['trace']} t {s['t']:6.2f} v_min {s['v_min']:+.2f} i_max {s['i_max']:+.2f} vs_max {s['vs_max']:.2f} "
              f"pitch_max {s['pitch_max']:+d} pitch_lift {s['pitch_lift'] if s['pitch_lift'] is not None else '-'}"
              f"{' FATAL' if s['fatal'] else ''}")
    for name, group in (("fatal", [s for s in found if s["fatal"]]), ("other", [s for s in found if not s["fatal"]])):
        clamp = sum(s["i_max"] >= args.clamp for s in group)
        stride = sum(s["vs_max"] > args.stride for s in group)
        pitched = sum(s["pitch_lift"] is not None and s["pitch_lift"] >= args.pitch for s in group)
        print(f"{name}: {len(group)} starts, integral at its clamp in {clamp}, stride velocity > {args.stride} in "
              f"{stride}, pitch ≥ {args.pitch}° within 0.3 s of the first lift-off in {pitched}")


if __name__ == "__main__":
    main()
