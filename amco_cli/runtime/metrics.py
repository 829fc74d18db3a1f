"""The four metrics of the paper's §V-C, computed from an episode record."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass
class Episode:
    """What a run recorded, at the observation rate."""

    t: np.ndarray  # (N,) s
    xy: np.ndarray  # (N, 2) m, odometry frame
    imu_accel: np.ndarray | None  # (N, 3) specific force, body frame; None without an IMU
    hip: np.ndarray  # (N, 4) hip joint positions (rad), the joints the vibration cost watches
    start: tuple[float, float]
    goal: tuple[float, float]
    success: bool
    failure: str | None = None
    gait: np.ndarray | None = None  # (N,) the gait being walked at each sample (names); None: unknown


def step_lengths(xy: np.ndarray) -> np.ndarray:
    """(N-1,) length of each segment of a polyline (m)."""
    return np.hypot(*np.diff(np.asarray(xy, dtype=float), axis=0).T)


def path_length(xy: np.ndarray) -> float:
    """Length of a polyline (m)."""
    return float(step_lengths(xy).sum()) if len(xy) > 1 else 0.0


def normalized_trajectory_length(ep: Episode) -> float:
    """Path length / straight-line distance from start to goal (all trials, successful or not)."""
    d = math.hypot(ep.goal[0] - ep.start[0], ep.goal[1] - ep.start[1])
    return path_length(ep.xy) / d if d > 0 else math.nan


#: s: the trunk's position is averaged over this centred window before the path is measured on it: a whole number
#: of cycles of every gait (trot 2.5 Hz: 5, amble 2 Hz: 4, crawl 1 Hz: 2), so the trunk's sway within a gait cycle
#: is not counted as path (a crawl straight across `flat` read 1.11 on the raw track, the trot 0.97)
CYCLE_WINDOW_S = 2.0


def cycle_averaged(t: np.ndarray, xy: np.ndarray, window_s: float = CYCLE_WINDOW_S) -> np.ndarray:
    """The track averaged over a centred window of ``window_s``, shrunk symmetrically near the ends (so the first
    and last points stay the start and the end); vectorized with cumulative sums."""
    t, xy = np.asarray(t, dtype=float), np.asarray(xy, dtype=float)
    n = len(t)
    if n < 3:
        return xy.copy()
    i = np.arange(n)
    lo = np.searchsorted(t, t - 0.5 * window_s, side="left")
    hi = np.searchsorted(t, t + 0.5 * window_s, side="right") - 1
    half = np.minimum(np.minimum(i - lo, hi - i), np.minimum(i, n - 1 - i))
    cs = np.vstack([np.zeros((1, 2)), np.cumsum(xy, axis=0)])
    return (cs[i + half + 1] - cs[i - half]) / (2 * half + 1)[:, None]


def normalized_trajectory_length_cycle(ep: Episode) -> float:
    """The normalized trajectory length measured on the cycle-averaged track (:func:`cycle_averaged`)."""
    d = math.hypot(ep.goal[0] - ep.start[0], ep.goal[1] - ep.start[1])
    return path_length(cycle_averaged(ep.t, ep.xy)) / d if d > 0 else math.nan


def imu_energy_density(accel: np.ndarray | None) -> float:
    """E_total = Σ_n a_x² + Σ_n a_y² + Σ_n a_z² over the trajectory (Try et al.).

    The IMU measures specific force, which holds gravity; its mean over the episode is removed per
    axis first, so that what is summed is the vibration and not 9.81² per sample. NaN without IMU.
    """
    if accel is None or len(accel) == 0:
        return math.nan
    a = _vibration(accel)
    return float((a * a).sum())


def _vibration(accel: np.ndarray) -> np.ndarray:
    """The IMU samples less their mean per axis (gravity out), as the IMU energy reads them."""
    a = np.asarray(accel, dtype=float)
    return a - a.mean(axis=0)


def imu_energy_samples(accel: np.ndarray) -> np.ndarray:
    """(N,) each sample's share of the IMU energy density (a_x² + a_y² + a_z², the episode's mean removed)."""
    a = _vibration(accel)
    return (a * a).sum(axis=1)


def imu_energy_per_metre(accel: np.ndarray | None, xy: np.ndarray) -> float:
    """imu_energy_density / path length (m): comparable between a slow and a fast gait (a sum charges a
    slow gait for its duration; a per-second rate would reward slowness). NaN without IMU or path."""
    length = path_length(xy)
    return imu_energy_density(accel) / length if length > 0 else math.nan


def vibration_cost(hip: np.ndarray, ref_min: np.ndarray, ref_max: np.ndarray) -> float:
    """Σ over time and hip joints of how far each position leaves its [min, max] range on the reference.

    ``ref_min``/``ref_max``: (4,) one range for every sample, or (N, 4) one per sample."""
    h = np.asarray(hip, dtype=float)
    below = np.clip(np.asarray(ref_min) - h, 0.0, None)
    above = np.clip(h - np.asarray(ref_max), 0.0, None)
    return float((below + above).sum())


#: Per gait name: the (min, max) hip range of that gait on the stable reference terrain.
HipRanges = dict[str, tuple[np.ndarray, np.ndarray]]


def own_gait_ranges(
    gaits: np.ndarray | None, n: int, ranges: HipRanges, ref_min: np.ndarray, ref_max: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(N, 4) per-sample [min, max]: the range of the gait walked at each sample; the reference range
    where the gait is unknown or has no range of its own."""
    lo = np.tile(np.asarray(ref_min, dtype=float), (n, 1))
    hi = np.tile(np.asarray(ref_max, dtype=float), (n, 1))
    if gaits is None or len(gaits) != n:
        return lo, hi
    g = np.asarray(gaits).astype(str)
    for name, (gmin, gmax) in ranges.items():
        sel = g == name
        lo[sel], hi[sel] = gmin, gmax
    return lo, hi


def episode_metrics(
    ep: Episode, ref_min: np.ndarray, ref_max: np.ndarray, gait_ranges: HipRanges | None = None
) -> dict[str, object]:
    """metrics.json of one episode.

    ``ref_min``/``ref_max``: the hip range of the reference (trot on stable ground), the literal §V-C
    reading (``vibration_cost_trot_reference``); ``gait_ranges``: each gait's own range on stable
    ground, against which ``vibration_cost`` measures every sample by the gait walked then.
    """
    lo, hi = own_gait_ranges(ep.gait, len(ep.hip), gait_ranges or {}, ref_min, ref_max)
    return {
        "success": bool(ep.success),
        "failure": ep.failure,
        "normalized_trajectory_length": normalized_trajectory_length(ep),
        "normalized_trajectory_length_cycle": normalized_trajectory_length_cycle(ep),
        "imu_energy_density": imu_energy_density(ep.imu_accel),
        "imu_energy_per_metre": imu_energy_per_metre(ep.imu_accel, ep.xy),
        "vibration_cost": vibration_cost(ep.hip, lo, hi),
        "vibration_cost_trot_reference": vibration_cost(ep.hip, ref_min, ref_max),
        "duration_s": float(ep.t[-1] - ep.t[0]) if len(ep.t) > 1 else 0.0,
        "path_length_m": path_length(ep.xy),
        "path_length_cycle_m": path_length(cycle_averaged(ep.t, ep.xy)),
    }
