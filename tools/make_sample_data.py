"""Generate the small synthetic sample data shipped in datasets/ (seeded, reproducible).

    python tools/make_sample_data.py

- datasets/sample_proprio/<terrain>_<gait>.csv: labelled proprio logs, 10 s at 50 Hz per pair.
  SYNTHETIC: gait-phase oscillations plus slow terrain- and gait-dependent disturbances; the
  spread per (terrain, gait) is a table below, not physics. The PyBullet simulator (issue 3)
  will collect real logs that replace these.
- datasets/sample_scenes/: rendered RGB frames of a walk over concrete, sand, grass and rocks
  through the default pinhole camera, their AMCO label images, rgb/timestamps.csv, and proprio.csv
  (an unlabelled log of the same walk in which the sand is wet: it feels worse than sand
  usually does, which is what the history map is for). Frame 5 is dark, frame 6 motion-blurred.
"""

from __future__ import annotations

import csv
import math
import sys
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from amco_cli.config import load_config  # noqa: E402
from amco_cli.terrain import Label  # noqa: E402
from amco_cli.types import JOINT_NAMES, LEGS  # noqa: E402

RATE = 50.0
GAIT_FREQ = {"trot": 2.0, "crawl": 2.0, "amble": 2.0}  # one cycle per 0.5 s window
GAIT_PHASE = {  # per leg fl, fr, hl, hr (fraction of a cycle)
    "trot": (0.0, 0.5, 0.5, 0.0),
    "crawl": (0.0, 0.5, 0.75, 0.25),
    "amble": (0.0, 0.5, 0.25, 0.75),
}
# Slow disturbance strength per (terrain, gait): SYNTHETIC, chosen so that the best gait differs
# between terrains.
SPREAD = {
    "stable": {"trot": 0.5, "crawl": 0.8, "amble": 0.7},
    "granular": {"trot": 1.4, "crawl": 1.15, "amble": 1.0},
    "poor_foothold": {"trot": 2.3, "crawl": 1.4, "amble": 1.9},
    "high_resistance": {"trot": 1.5, "crawl": 1.9, "amble": 1.25},
}
# Mean shift of the terrain (sinkage, drag, roughness), in the same arbitrary units.
SHIFT = {"stable": 0.0, "granular": 1.5, "poor_foothold": 2.5, "high_resistance": 2.0}


def _ar(rng: np.random.Generator, n: int, tau_s: float) -> np.ndarray:
    """Unit-variance AR(1) noise with time constant tau_s."""
    a = math.exp(-1.0 / (RATE * tau_s))
    e = rng.standard_normal(n) * math.sqrt(1 - a * a)
    out = np.empty(n)
    acc = rng.standard_normal()
    for i in range(n):
        acc = a * acc + e[i]
        out[i] = acc
    return out


def proprio_signals(
    rng: np.random.Generator,
    terrain: str,
    gait: str,
    n: int,
    t0: float,
    spread: float | None = None,
    shift: float | None = None,
) -> dict[str, np.ndarray]:
    """Synthetic proprio signals of n samples."""
    t = t0 + np.arange(n) / RATE
    f = GAIT_FREQ[gait]
    sp = SPREAD[terrain][gait] if spread is None else spread
    sh = SHIFT[terrain] if shift is None else shift
    slow = _ar(rng, n, 0.8)  # a shared slow disturbance
    out: dict[str, np.ndarray] = {"t": t}
    for li, leg in enumerate(LEGS):
        ph = 2 * math.pi * (f * t + GAIT_PHASE[gait][li])
        own = _ar(rng, n, 0.5)
        amp = 0.04 * (1 + 0.25 * sp * (0.6 * slow + 0.4 * own))
        hx = 0.02 * (1 if leg in ("fl", "hl") else -1) + 0.01 * sh + amp * np.sin(ph) + 0.004 * rng.standard_normal(n)
        hy = 0.75 + 0.05 * sh + 0.25 * np.sin(ph + 0.3) + 0.01 * rng.standard_normal(n)
        kn = -1.5 - 0.04 * sh + 0.3 * np.sin(ph + 1.2) + 0.01 * rng.standard_normal(n)
        stance = (np.sin(ph) > (-0.3 if gait == "crawl" else 0.0)).astype(float)
        load = 18 * stance * (1 + 0.12 * sh + 0.18 * sp * (0.5 * slow + 0.5 * own)) + 1.5 * rng.standard_normal(n)
        out[f"joint_position.{leg}.hx"] = hx
        out[f"joint_position.{leg}.hy"] = hy
        out[f"joint_position.{leg}.kn"] = kn
        out[f"joint_torque.{leg}.hx"] = 2.0 * np.sin(ph) + 0.5 * rng.standard_normal(n)
        out[f"joint_torque.{leg}.hy"] = 6.0 * np.sin(ph + 0.5) + 0.8 * rng.standard_normal(n)
        out[f"joint_torque.{leg}.kn"] = load
        out[f"foot_contact.{leg}"] = stance
    out["battery_current"] = 4.0 + 0.9 * sh + 0.6 * sp * slow + 0.3 * rng.standard_normal(n)
    out["battery_voltage"] = 58.0 - 0.05 * out["battery_current"] + 0.02 * rng.standard_normal(n)
    return out


COLUMNS = (
    ["t"]
    + [f"joint_position.{j}" for j in JOINT_NAMES]
    + [f"joint_torque.{j}" for j in JOINT_NAMES]
    + [f"foot_contact.{leg}" for leg in LEGS]
    + ["battery_current", "battery_voltage"]
)


def write_log(path: Path, parts: list[tuple[str | None, str | None, dict[str, np.ndarray]]]) -> None:
    """Write signal blocks to one CSV (terrain/gait columns only when labelled)."""
    labelled = parts[0][0] is not None
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(COLUMNS + (["terrain", "gait"] if labelled else []))
        for terrain, gait, sig in parts:
            for i in range(len(sig["t"])):
                row = [f"{sig[c][i]:.4g}" if c != "t" else f"{sig[c][i]:.3f}" for c in COLUMNS]
                if labelled:
                    row += [terrain, gait]
                w.writerow(row)


# ---- scenes -------------------------------------------------------------------------------------
MATERIAL_COLORS = {
    "concrete": (150, 150, 146),
    "sand": (206, 184, 136),
    "grass": (62, 128, 48),
    "rocks": (118, 112, 104),
}
MATERIAL_LABEL = {
    "concrete": Label.STABLE,
    "sand": Label.GRANULAR,
    "grass": Label.HIGH_RESISTANCE,
    "rocks": Label.POOR_FOOTHOLD,
}


def material_at(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """World layout: concrete path, sand from x=3 (right side first), grass on the left, rocks far."""
    m = np.full(x.shape, 0)  # concrete
    m[(x > 3.0) & (y < 0.8)] = 1  # sand
    m[y > 1.2] = 2  # grass
    m[(x > 8.0) & (np.abs(y - 0.2) < 1.0)] = 3  # rocks
    return m


def texture(rng_phases: np.ndarray, x: np.ndarray, y: np.ndarray, scale: float) -> np.ndarray:
    """Procedural texture in world coordinates: a sum of oriented sinusoids, in [-1, 1]."""
    acc = np.zeros_like(x)
    for k, (ang, ph, fr) in enumerate(rng_phases):
        f = scale * fr
        acc += np.sin(f * (x * math.cos(ang) + y * math.sin(ang)) + ph) / (1 + 0.3 * k)
    return acc / np.abs(acc).max()


def grain_noise(x: np.ndarray, y: np.ndarray, cell_m: float) -> np.ndarray:
    """Crisp per-grain noise in [-1, 1]: a hash of the world cell each point falls in."""
    ix = np.floor(x / cell_m).astype(np.int64)
    iy = np.floor(y / cell_m).astype(np.int64)
    h = (ix * 73856093) ^ (iy * 19349663)
    h = (h ^ (h >> 13)) * 1274126177
    return ((h & 0xFFFF) / 32767.5) - 1.0


def render(cam, pose_x: float, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """RGB and labels of the ground seen from a robot at (pose_x, 0), yaw 0."""
    h, w = cam.height, cam.width
    u, v = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
    xc = (u - cam.cx) / cam.fx
    yc = (v - cam.cy) / cam.fy
    th = math.radians(cam.pitch_deg)
    rx = yc * -math.sin(th) + math.cos(th)
    ry = -xc
    rz = yc * -math.cos(th) - math.sin(th)
    ground = rz < -1e-3
    lam = np.where(ground, cam.mount_height / np.where(ground, -rz, 1.0), 0.0)
    gx = pose_x + cam.mount_forward + lam * rx
    gy = lam * ry
    mat = material_at(gx, gy)
    rgb = np.zeros((h, w, 3))
    labels = np.full((h, w), Label.BACKGROUND, dtype=np.uint8)
    phases = np.random.default_rng(7).uniform(0, 2 * math.pi, size=(6, 3)) + np.array([0, 0, 1.0])
    for k, name in enumerate(MATERIAL_COLORS):
        sel = ground & (mat == k)
        scale = {"concrete": 9.0, "sand": 14.0, "grass": 40.0, "rocks": 6.0}[name]
        tex = texture(phases, gx[sel], gy[sel], scale)
        if name == "rocks":
            tex = np.sign(tex) * np.abs(tex) ** 0.3
        amp = {"concrete": 12, "sand": 18, "grass": 35, "rocks": 45}[name]
        grain_m = {"concrete": 0.01, "sand": 0.008, "grass": 0.015, "rocks": 0.03}[name]
        grain = grain_noise(gx[sel], gy[sel], grain_m)
        gamp = {"concrete": 22, "sand": 26, "grass": 40, "rocks": 30}[name]
        rgb[sel] = np.array(MATERIAL_COLORS[name]) + amp * tex[:, None] + gamp * grain[:, None]
        labels[sel] = MATERIAL_LABEL[name]
    sky = ~ground
    rgb[sky] = np.stack([120 + 40 * v[sky] / h, 160 + 40 * v[sky] / h, 235 * np.ones(sky.sum())], axis=1)
    # A tree trunk (obstacle) at world (6.5, 1.6), 0.3 m wide, 3 m tall.
    tx, ty, r = 6.5, 1.6, 0.15
    dx = tx - (pose_x + cam.mount_forward)
    if dx > 0.5:
        zc = dx * math.cos(th) + cam.mount_height * math.sin(th)
        u0 = cam.cx + cam.fx * (-(ty + r)) / zc
        u1 = cam.cx + cam.fx * (-(ty - r)) / zc
        vb = cam.cy + cam.fy * (-dx * math.sin(th) + cam.mount_height * math.cos(th)) / zc
        top_dz = 3.0 - cam.mount_height
        vt = cam.cy + cam.fy * (-dx * math.sin(th) - top_dz * math.cos(th)) / (
            dx * math.cos(th) - top_dz * math.sin(th)
        )
        trunk = (u >= u0) & (u <= u1) & (v <= vb) & (v >= vt)
        rgb[trunk] = np.array([90, 60, 35]) + 10 * np.sin(u[trunk] * 0.9)[:, None]
        labels[trunk] = Label.OBSTACLE
    rgb += rng.normal(0, 2.0, rgb.shape)
    return np.clip(rgb, 0, 255).astype(np.uint8), labels


def main() -> None:
    rng = np.random.default_rng(0)
    out = ROOT / "datasets" / "sample_proprio"
    for terrain in SPREAD:
        for gait in GAIT_FREQ:
            sig = proprio_signals(rng, terrain, gait, int(10 * RATE), 0.0)
            write_log(out / f"{terrain}_{gait}.csv", [(terrain, gait, sig)])
    cfg = load_config()
    from amco_cli.camera import PinholeCamera

    cam = PinholeCamera.from_config(cfg.perception.camera)
    scenes = ROOT / "datasets" / "sample_scenes"
    (scenes / "rgb").mkdir(parents=True, exist_ok=True)
    (scenes / "labels").mkdir(parents=True, exist_ok=True)
    frames = 8
    stamps = []
    for k in range(frames):
        pose_x = 0.9 * k
        rgb, labels = render(cam, pose_x, rng)
        if k == 5:
            rgb = (rgb.astype(float) * 0.18).astype(np.uint8)  # dusk
        if k == 6:
            kernel = np.zeros((17, 17))
            kernel[8, :] = 1.0 / 17  # horizontal motion blur, 17 px
            rgb = cv2.filter2D(rgb, -1, kernel, borderType=cv2.BORDER_REFLECT)
        name = f"frame_{k:03d}"
        cv2.imwrite(str(scenes / "rgb" / f"{name}.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        cv2.imwrite(str(scenes / "labels" / f"{name}.png"), labels)
        stamps.append((f"{name}.png", float(k)))
    with (scenes / "rgb" / "timestamps.csv").open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["image", "t"])
        w.writerows(stamps)
    # The walk's proprio log: 0.9 m/s along x; wet sand (x in [3, 8)) feels like rocks.
    parts = []
    dt = 1.0 / RATE
    t = 0.0
    for k in range(frames):
        x = 0.9 * k
        if 3.0 <= x < 8.0:
            spread, shift = 2.3, 3.0  # wet sand: worse than sand usually is
        elif x >= 8.0:
            spread, shift = SPREAD["poor_foothold"]["trot"], SHIFT["poor_foothold"]
        else:
            spread, shift = SPREAD["stable"]["trot"], SHIFT["stable"]
        sig = proprio_signals(rng, "stable", "trot", int(RATE), t, spread, shift)
        parts.append((None, None, sig))
        t += RATE * dt
    write_log(scenes / "proprio.csv", parts)
    print(f"wrote {out} and {scenes}")


if __name__ == "__main__":
    main()
