"""The simulated sensors: body camera (RGB + label mask) with a physical image-sensor model (light in
lux, auto-exposure then gain, shot and read noise, motion blur over the exposure), lidar-like ranges,
a stereo depth sensor whose returns fail with light and texture, and the battery's current from a
motor power model. Sources of every parameter: docs/scenarios.md, "Camera and depth sensors"."""

from __future__ import annotations

import contextlib
import importlib.util
import math
import os
from dataclasses import dataclass

import cv2
import numpy as np
import pybullet as p

from amco_cli.perception.camera import PinholeCamera

from .quiet import quiet_c_output

GRAVITY = np.array([0.0, 0.0, -9.81])


def projection_matrix(cam: PinholeCamera, near: float = 0.05, far: float = 60.0) -> list[float]:
    """OpenGL projection of a pinhole camera with any principal point (column-major, for PyBullet)."""
    w, h = cam.width, cam.height
    m = np.array(
        [
            [2 * cam.fx / w, 0.0, 1.0 - 2 * cam.cx / w, 0.0],
            [0.0, 2 * cam.fy / h, 2 * cam.cy / h - 1.0, 0.0],
            [0.0, 0.0, -(far + near) / (far - near), -2 * far * near / (far - near)],
            [0.0, 0.0, -1.0, 0.0],
        ]
    )
    return m.T.ravel().tolist()


def rotation(quat: np.ndarray) -> np.ndarray:
    """3×3 rotation matrix of an (x, y, z, w) quaternion."""
    return np.array(p.getMatrixFromQuaternion(quat.tolist())).reshape(3, 3)


# ---- image sensor -------------------------------------------------------------------------------

# Photons per second per m² in 1 lux at 555 nm: 1 lm = 1/683 W there (SI definition of the candela),
# one photon is h·c/λ = 3.58e-19 J, so 1 lx = (1/683) / 3.58e-19 = 4.09e15 photons/(s·m²).
PHOTONS_PER_LUX_S_M2 = 4.09e15


@dataclass(frozen=True)
class SensorModel:
    """One eye of the ZED 2i as an EMVA 1288 linear camera: photons → electrons → digital numbers.

    Scene light ``lux`` on a Lambertian surface of reflectance ρ gives the image plane
    E_i = lux·ρ·T / (4·N²) (the camera equation, on axis), i.e. μ_e = k_e·lux·ρ·t electrons in a
    pixel during an exposure t, with k_e = QE · 4.09e15 · A_pixel · T / (4·N²). Noise is the photon
    shot noise (variance μ_e) and the read noise σ_r (EMVA 1288's dark noise), then 8-bit
    quantization at ``full_well_e / (255·gain)`` electrons per digital number.

    Sources (docs/scenarios.md): 2 µm pixels and ƒ/1.8 from the ZED 2i datasheet (its sensors are
    OmniVision OV4689, Stereolabs support); QE, T, full well, read noise and the gain cap are values
    typical of 2 µm back-side-illuminated CMOS pixels (assumptions; the OV4689's own figures are not
    public), the shortest exposure one sensor line (Stereolabs: line time 15.6–61.9 µs).
    """

    pixel_pitch_m: float = 2.0e-6
    f_number: float = 1.8
    lens_transmission: float = 0.9
    quantum_efficiency: float = 0.6
    full_well_e: float = 10_000.0
    read_noise_e: float = 2.5
    max_gain: float = 16.0
    min_exposure_s: float = 20e-6

    @property
    def k_e(self) -> float:
        """Electrons per pixel per second per lux of scene light on a white (ρ = 1) Lambertian surface."""
        a = self.pixel_pitch_m**2
        return self.quantum_efficiency * PHOTONS_PER_LUX_S_M2 * a * self.lens_transmission / (4 * self.f_number**2)

    def auto_exposure(self, lux: float, max_exposure_s: float) -> tuple[float, float]:
        """Exposure (s) and gain: a white surface just fills the well, by exposure up to its cap, then by gain.

        For this simulator's renders (mean pixel ≈ 0.45 of white) that is a mean level near 115 of 255.
        """
        need = self.full_well_e / (self.k_e * max(lux, 1e-6))  # exposure × gain that fills the well
        t = float(np.clip(need, self.min_exposure_s, max_exposure_s))
        gain = float(np.clip(need / t, 1.0, self.max_gain))
        return t, gain

    def electrons(self, reflectance: np.ndarray | float, lux: float, exposure_s: float) -> np.ndarray | float:
        """Mean signal electrons μ_e of a surface of ``reflectance`` (0–1)."""
        return self.k_e * lux * exposure_s * reflectance

    def noise_e(self, mu_e: np.ndarray | float, gain: float) -> np.ndarray | float:
        """Temporal noise (electrons): shot, read and 8-bit quantization (EMVA 1288: σ_q² = 1/12 DN²)."""
        q = self.full_well_e / (255.0 * gain)
        return np.sqrt(np.asarray(mu_e) + self.read_noise_e**2 + q * q / 12.0)

    def snr(self, mu_e: np.ndarray | float, gain: float) -> np.ndarray | float:
        """Signal-to-noise ratio of a uniform surface (linear, not dB)."""
        return np.asarray(mu_e) / self.noise_e(mu_e, gain)

    def digitize(self, mu_e: np.ndarray, gain: float) -> np.ndarray:
        """uint8 image of mean electrons ``mu_e`` (float32): shot + read noise, full well, gain, 8 bits.

        Shot noise is Poisson, drawn as its Gaussian limit N(μ, μ) (cv2.randn, 3× faster than numpy's;
        the caller seeds it with cv2.setRNGSeed), exact enough above a few electrons.
        """
        e = np.empty_like(mu_e)
        cv2.randn(e.reshape(len(e), -1), 0.0, 1.0)  # one channel: a scalar σ would only reach channel 0
        sigma = mu_e + np.float32(self.read_noise_e**2)
        np.sqrt(sigma, out=sigma)
        e *= sigma
        e += mu_e
        # gain ≥ 1: the full well maps to ≥ 255, so clipping the digital number clips the well too
        e *= np.float32(gain * 255.0 / self.full_well_e)
        e += np.float32(0.5)  # round half up on the cast
        np.clip(e, 0.0, 255.49, out=e)
        return e.astype(np.uint8)


ZED2I = SensorModel()


def motion_blur(
    rates_b: np.ndarray,
    vels_b: np.ndarray,
    exposure_s: float,
    axes_b: tuple[np.ndarray, np.ndarray, np.ndarray],
    fx: float,
    fy: float,
    r_mean: float,
    depth_m: float,
) -> tuple[float, float]:
    """Length (px) and direction (deg) of the image's motion during one exposure.

    ``rates_b`` and ``vels_b`` (n, 3): body-frame angular (rad/s) and linear (m/s) velocity sampled
    evenly over the exposure; ``axes_b``: the camera's right, up and forward axes in the body frame.
    Rotation about up/right shifts the image by f·Δθ; translation across the view by f·Δx/Z at the
    scene's depth Z; roll and motion along the view spread it radially, by r_mean·Δθ and r_mean·Δz/Z
    at ``r_mean`` pixels from the centre. The length is the extent of that path (its bounding box).
    """
    right, up, fwd = axes_b
    dt = exposure_s / max(len(rates_b), 1)
    ang = np.vstack([np.zeros(3), np.cumsum(np.atleast_2d(rates_b), axis=0) * dt])
    pos = np.vstack([np.zeros(3), np.cumsum(np.atleast_2d(vels_b), axis=0) * dt])
    z = max(depth_m, 0.05)
    u = fx * (ang @ up - (pos @ right) / z)
    v = fy * (ang @ right + (pos @ up) / z)
    radial = r_mean * (np.ptp(ang @ fwd) + np.ptp(pos @ fwd) / z)
    length = math.hypot(np.ptp(u), np.ptp(v)) + radial
    return float(length), math.degrees(math.atan2(v[-1], u[-1]))


# ---- renderer -----------------------------------------------------------------------------------

RENDERERS = ("tiny", "egl")
#: TinyRenderer: on this machine's Mesa llvmpipe the EGL plugin costs 1.6× its CPU time per 320×240
#: frame (a fixed ~25 ms even at 64×48) and its label edges differ on ~1 % of the pixels
#: (benchmarks/bench_sim.py, docs/scenarios.md). EGL stays a choice for machines with a real GPU.
DEFAULT_RENDERER = "tiny"


def load_egl(client: int) -> bool:
    """Load PyBullet's EGL renderer plugin into ``client``; False where it is missing or fails."""
    spec = importlib.util.find_spec("eglRenderer")  # pybullet ships it next to its own module
    if spec is None or not spec.origin:
        return False
    try:
        with quiet_c_output():
            plugin = p.loadPlugin(spec.origin, "_eglRendererPlugin", physicsClientId=client)
    except Exception:  # a broken GL stack must not stop the simulator
        return False
    return plugin >= 0


def select_renderer(client: int, prefer: str = DEFAULT_RENDERER) -> str:
    """``egl`` when asked for and its plugin loads into ``client``, else ``tiny`` (TinyRenderer, always there).

    ``AMCO_RENDERER`` in the environment overrides ``prefer``.
    """
    prefer = os.environ.get("AMCO_RENDERER", prefer)
    if prefer not in RENDERERS:
        raise ValueError(f"renderer {prefer!r}: expected one of {', '.join(RENDERERS)}")
    if prefer == "egl" and load_egl(client):
        return "egl"
    return "tiny"


# ---- camera -------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Frame:
    """One camera frame: the RGB as the robot sees it, the true label mask, and how it was exposed."""

    t: float
    rgb: np.ndarray
    labels: np.ndarray
    gain: float
    blur_px: float
    exposure_s: float = 0.0
    lux: float = 0.0


class BodyCamera:
    """A pinhole camera rigidly mounted on the body, ``dz`` above the base and pitched down.

    It uses the same intrinsics and pitch as the cost-map projection. The render is taken as the
    scene's reflectance; the sensor model (``SensorModel``) turns it into electrons for the scene's
    light and the auto-exposure, the body's motion during the exposure blurs it, and shot, read and
    quantization noise make the 8-bit RGB. The label mask is the renderer's, untouched.
    """

    def __init__(
        self,
        client: int,
        cam: PinholeCamera,
        dz: float,
        seed: int,
        renderer: str = "tiny",
        sensor: SensorModel = ZED2I,
    ) -> None:
        self.client = client
        self.seed = seed
        self.frames = 0  # frames taken: with the seed, the state of the sensor noise of the next one
        self.cam = cam
        self.dz = dz
        self.sensor = sensor
        self.renderer = renderer
        self.near, self.far = 0.05, 60.0
        self.proj = projection_matrix(cam, self.near, self.far)
        th = math.radians(cam.pitch_deg)
        self.forward_b = np.array([math.cos(th), 0.0, -math.sin(th)])
        self.up_b = np.array([math.sin(th), 0.0, math.cos(th)])
        self.right_b = np.cross(self.forward_b, self.up_b)
        self.r_mean = 0.38 * math.hypot(cam.width, cam.height)  # mean distance of a pixel from the centre
        v = np.arange(cam.height, dtype=np.float32)[:, None] / cam.height
        self.sky = np.broadcast_to(
            np.stack([120 + 50 * v, 165 + 40 * v, 235 + 0 * v], axis=-1), (cam.height, cam.width, 3)
        ).astype(np.float32)

    def pose(self, base_pos: np.ndarray, base_quat: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Camera position, viewing direction and up vector in the world."""
        r = rotation(base_quat)
        eye = base_pos + r @ np.array([self.cam.mount_forward, 0.0, self.dz])
        return eye, r @ self.forward_b, r @ self.up_b

    def capture(
        self, base_pos: np.ndarray, base_quat: np.ndarray, label_lut: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The ideal image (float32 0–255, sky filled in), the label mask, and the metric depth (m) of every
        4th pixel in both directions (sky: the far plane)."""
        eye, fwd, up = self.pose(base_pos, base_quat)
        view = p.computeViewMatrix(eye.tolist(), (eye + fwd).tolist(), up.tolist(), physicsClientId=self.client)
        w, h = self.cam.width, self.cam.height
        egl = self.renderer == "egl"
        with quiet_c_output() if egl else contextlib.nullcontext():  # the plugin prints its GL vendor
            _, _, rgba, zbuf, seg = p.getCameraImage(
                w, h, view, self.proj, renderer=p.ER_BULLET_HARDWARE_OPENGL if egl else p.ER_TINY_RENDERER,
                shadow=0, lightDirection=[0.4, 0.3, 1.0], physicsClientId=self.client,
            )
        rgba = np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)
        seg = np.asarray(seg).reshape(h, w)
        labels = np.take(np.asarray(label_lut, dtype=np.uint8), seg + 1, mode="clip")
        img = np.empty((h, w, 3), dtype=np.float32)
        img[...] = rgba[..., :3]
        sky = seg < 0
        np.copyto(img, self.sky, where=sky[..., None])
        z = np.asarray(zbuf, dtype=np.float32).reshape(h, w)[::4, ::4]
        depth = self.far * self.near / (self.far - (self.far - self.near) * z)
        depth[sky[::4, ::4]] = self.far
        return img, labels, depth

    def render(
        self,
        t: float,
        base_pos: np.ndarray,
        base_quat: np.ndarray,
        rates_b: np.ndarray,
        vels_b: np.ndarray,
        lux: float,
        max_exposure_s: float,
        label_lut: np.ndarray,
    ) -> Frame:
        """One frame; ``rates_b``/``vels_b`` (n, 3) are the body's angular/linear velocity (body frame)
        over the last ``max_exposure_s``, oldest first; the exposure uses their last part."""
        img, labels, depth = self.capture(base_pos, base_quat, label_lut)
        exposure, gain = self.sensor.auto_exposure(lux, max_exposure_s)
        rates_b, vels_b = np.atleast_2d(rates_b), np.atleast_2d(vels_b)
        n = max(1, int(round(len(rates_b) * exposure / max_exposure_s)))
        sample = depth[depth < self.far]  # the scene's depth for the translation blur: median of what is not sky
        z = float(np.median(sample)) if sample.size else self.far
        length, angle = motion_blur(
            rates_b[-n:], vels_b[-n:], exposure, (self.right_b, self.up_b, self.forward_b),
            self.cam.fx, self.cam.fy, self.r_mean, z,
        )
        img = line_blur(img, length, angle)
        img *= np.float32(self.sensor.electrons(1.0 / 255.0, lux, exposure))  # now electrons
        # OpenCV's RNG is per thread: seed it per frame, so the noise is the same whichever thread renders
        cv2.setRNGSeed((self.seed * 1_000_003 + self.frames) & 0x7FFFFFFF)
        self.frames += 1
        out = self.sensor.digitize(img, gain)
        return Frame(t, out, labels, gain, length, exposure, lux)


def line_blur(img: np.ndarray, length: float, angle_deg: float) -> np.ndarray:
    """The image averaged along a line of ``length`` pixels at ``angle_deg`` (image axes: x right, y down).

    A box filter along x after turning the line onto x (and back): its cost does not grow with the
    length, unlike a 2-D line kernel (filter2D took 10–25 ms at 8 px, this ~1.5 ms).
    """
    n = int(round(length))
    if n < 2:
        return img
    a = angle_deg % 180.0
    if min(a, 180.0 - a) < 1.0:
        return cv2.blur(img, (n, 1), borderType=cv2.BORDER_REFLECT)
    if abs(a - 90.0) < 1.0:
        return cv2.blur(img, (1, n), borderType=cv2.BORDER_REFLECT)
    h, w = img.shape[:2]
    rot = cv2.getRotationMatrix2D((w / 2.0, h / 2.0), angle_deg, 1.0)  # the line's direction onto +x
    turned = cv2.warpAffine(img, rot, (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
    turned = cv2.blur(turned, (n, 1), borderType=cv2.BORDER_REFLECT)
    flags = cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP
    return cv2.warpAffine(turned, rot, (w, h), flags=flags, borderMode=cv2.BORDER_REFLECT)


# ---- stereo depth -------------------------------------------------------------------------------


@dataclass(frozen=True)
class StereoModel:
    """Which stereo depth returns survive, and how noisy they are.

    A match is valid with probability 1 / (1 + exp(−(SNR_dB − snr50_db) / width_db)), where SNR_dB
    is 20·log10 of the sensor's SNR on the surface times its texture contrast relative to
    ``texture_ref``: area-based matchers hold up until the image SNR falls to ~15 dB and then fail
    (Leclercq & Morris, "Robustness to noise of stereo matching", ICIAP 2003, measured on textured
    benchmark pairs, hence ``texture_ref``: the RMS contrast those scenes have). Depth noise
    σ_Z = Z²·σ_d / (f·B) with the ZED 2i's 12 cm baseline and a 0.11 px matching error (Point Grey /
    FLIR, "Stereo accuracy and error modeling"). Sources and assumptions: docs/scenarios.md.
    """

    snr50_db: float = 15.0
    width_db: float = 3.0
    texture_ref: float = 0.3
    baseline_m: float = 0.12
    focal_px: float = 448.0  # HD720 of a 110° lens: 640 / tan(55°)
    disparity_sigma_px: float = 0.11
    max_range_m: float = 6.0

    def valid_probability(self, snr: np.ndarray | float, texture: np.ndarray | float) -> np.ndarray:
        """Probability that a surface with sensor ``snr`` (linear) and RMS ``texture`` contrast matches."""
        snr_db = 20.0 * np.log10(np.maximum(np.asarray(snr) * np.asarray(texture) / self.texture_ref, 1e-9))
        return 1.0 / (1.0 + np.exp(-(snr_db - self.snr50_db) / self.width_db))


class StereoDepth:
    """Obstacle ranges as a stereo camera ring sees them (Spot's body cameras are stereo pairs all round).

    The beams are the lidar's ray casts (the geometry is the same world); each beam that hits an
    obstacle returns its range, with stereo depth noise, only where the match is valid for the light,
    the obstacle's reflectance and texture, under the same image-sensor law as the body camera.
    """

    def __init__(
        self,
        angles: np.ndarray,
        seed: int,
        model: StereoModel | None = None,
        sensor: SensorModel = ZED2I,
        texture: float = 0.3,
    ) -> None:
        self.angles = angles
        self.model = model or StereoModel()
        self.sensor = sensor
        self.texture = texture
        self.max_range = self.model.max_range_m
        self.rng = np.random.default_rng([seed, 1212])

    def valid_fraction(self, lux: float, reflectance: np.ndarray | float, max_exposure_s: float) -> np.ndarray:
        """Expected share of valid returns on surfaces of ``reflectance`` in ``lux`` of light."""
        t, gain = self.sensor.auto_exposure(lux, max_exposure_s)
        mu = self.sensor.electrons(np.asarray(reflectance, dtype=float), lux, t)
        return self.model.valid_probability(self.sensor.snr(mu, gain), self.texture)

    def scan(
        self, ranges: np.ndarray, reflectance: np.ndarray, lux: float, max_exposure_s: float
    ) -> np.ndarray:
        """Stereo ranges from the true obstacle ``ranges`` (inf: no obstacle) and each hit's reflectance."""
        m = self.model
        hit = np.isfinite(ranges) & (ranges < m.max_range_m)
        p_valid = self.valid_fraction(lux, np.where(hit, reflectance, 0.0), max_exposure_s)
        ok = hit & (self.rng.random(len(ranges)) < p_valid)
        sigma = np.where(ok, ranges, 0.0) ** 2 * m.disparity_sigma_px / (m.focal_px * m.baseline_m)
        noisy = ranges + sigma * self.rng.standard_normal(len(ranges))
        return np.where(ok, np.clip(noisy, 0.0, m.max_range_m), m.max_range_m)


class Lidar:
    """Horizontal ray casts around the body: distance to the nearest obstacle per beam."""

    def __init__(self, client: int, beams: int, max_range: float, start_r: float = 0.35, height: float = 0.1) -> None:
        self.client = client
        self.angles = np.linspace(-math.pi, math.pi, beams, endpoint=False)
        self.max_range = max_range
        self.start_r = start_r
        self.height = height

    def cast(self, base_pos: np.ndarray, yaw: float, obstacle_ids: set[int]) -> tuple[np.ndarray, np.ndarray]:
        """Distance (m; inf where no obstacle is hit) and body id (−1: none) of the obstacle per beam."""
        a = self.angles + yaw
        d = np.stack([np.cos(a), np.sin(a), np.zeros_like(a)], axis=1)
        origin = np.array([base_pos[0], base_pos[1], base_pos[2] + self.height])
        starts = origin + self.start_r * d
        ends = origin + self.max_range * d
        hits = p.rayTestBatch(starts.tolist(), ends.tolist(), physicsClientId=self.client)
        ids = np.array([h[0] for h in hits], dtype=np.int64)
        frac = np.array([h[2] for h in hits], dtype=float)
        obstacle = np.array([h[0] in obstacle_ids for h in hits], dtype=bool)  # (np.isin: ~90 µs a scan)
        ranges = np.where(obstacle, self.start_r + frac * (self.max_range - self.start_r), np.inf)
        return ranges, np.where(obstacle, ids, -1)

    def scan(self, base_pos: np.ndarray, yaw: float, obstacle_ids: set[int]) -> np.ndarray:
        """Ranges (m) per beam, in the robot frame's angle order; max_range where nothing is hit."""
        ranges, _ = self.cast(base_pos, yaw, obstacle_ids)
        return np.where(np.isfinite(ranges), ranges, self.max_range)


@dataclass
class MotorPowerModel:
    """Battery current from the motors: idle draw + mechanical power / efficiency + copper loss.

    Constants are those of a small quadruped's 25 V pack (A1 class): torque constant at the joint
    (after the gearbox) and winding resistance per motor, drive efficiency, electronics idle power.
    """

    voltage_oc: float = 25.2
    internal_r: float = 0.06
    idle_w: float = 28.0
    kt: float = 1.2  # N·m/A at the joint
    winding_r: float = 0.35  # Ω
    efficiency: float = 0.85
    regen: float = 0.2  # share of negative mechanical power recovered

    def power(self, tau: np.ndarray, dq: np.ndarray) -> float:
        """Electrical power (W) drawn for joint torques ``tau`` at joint speeds ``dq``."""
        mech = tau * dq
        drive = float(np.maximum(mech, 0.0).sum()) / self.efficiency + self.regen * float(np.minimum(mech, 0.0).sum())
        copper = float(((tau / self.kt) ** 2).sum()) * self.winding_r
        return self.idle_w + max(drive, 0.0) + copper

    def current_voltage(self, power_w: float) -> tuple[float, float]:
        """Pack current and terminal voltage for a power draw: P = V·I with V = Voc − R·I."""
        disc = self.voltage_oc**2 - 4 * self.internal_r * power_w
        i = (self.voltage_oc - math.sqrt(max(disc, 0.0))) / (2 * self.internal_r)
        return i, self.voltage_oc - self.internal_r * i
