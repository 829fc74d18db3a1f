"""Procedural, seamlessly tiling textures for the terrain materials (numpy, FFT-filtered noise)."""

from __future__ import annotations

import numpy as np

SIZE = 256
#: the patterns make_texture draws (a terrain library's ``look.pattern``: checked when the library loads)
PATTERNS = ("concrete", "speckle", "ripples", "mottled", "pebbles", "chips", "wet", "stones", "blades", "leaves",
            "water")


def _periodic_noise(
    rng: np.random.Generator, scale_px: float, anisotropy: tuple[float, float] = (1.0, 1.0)
) -> np.ndarray:
    """Unit-variance noise that tiles: white noise low-passed in the Fourier domain."""
    white = rng.standard_normal((SIZE, SIZE))
    fy = np.fft.fftfreq(SIZE)[:, None] * anisotropy[0]
    fx = np.fft.fftfreq(SIZE)[None, :] * anisotropy[1]
    f = np.hypot(fx, fy)
    filt = np.exp(-((f * scale_px) ** 2))
    out = np.real(np.fft.ifft2(np.fft.fft2(white) * filt))
    return (out - out.mean()) / (out.std() + 1e-12)


def make_texture(pattern: str, color: list[int] | tuple[int, ...], contrast: float, seed: int) -> np.ndarray:
    """A SIZE×SIZE RGB uint8 tile of one material's look."""
    rng = np.random.default_rng(seed)
    base = np.asarray(color, dtype=float)
    grain = rng.standard_normal((SIZE, SIZE))
    if pattern == "concrete":
        v = 0.6 * _periodic_noise(rng, 20) + 0.4 * grain
    elif pattern == "speckle":
        v = 0.3 * _periodic_noise(rng, 12) + grain * 0.8 + (rng.random((SIZE, SIZE)) > 0.97) * 2.5
    elif pattern == "ripples":
        yy = np.arange(SIZE)[:, None] / SIZE
        warp = 0.08 * _periodic_noise(rng, 25)
        v = 0.8 * np.sin(2 * np.pi * (6 * yy + warp)) + 0.5 * grain + 0.3 * _periodic_noise(rng, 6)
    elif pattern == "mottled":
        v = 0.8 * _periodic_noise(rng, 10) + 0.4 * _periodic_noise(rng, 3) + 0.3 * grain
    elif pattern == "pebbles":
        cells = _periodic_noise(rng, 3.0)
        v = np.sign(cells) * np.abs(cells) ** 0.4 + 0.4 * grain
    elif pattern == "chips":
        v = 0.9 * _periodic_noise(rng, 4.0, (0.35, 1.0)) + 0.5 * _periodic_noise(rng, 2.0) + 0.3 * grain
    elif pattern == "wet":
        n = _periodic_noise(rng, 14)
        v = 0.7 * n + 1.5 * (n > 1.3) + 0.2 * grain
    elif pattern == "stones":
        n = _periodic_noise(rng, 9)
        cracks = np.abs(_periodic_noise(rng, 5)) < 0.15
        v = np.sign(n) * np.abs(n) ** 0.5 - 2.0 * cracks + 0.35 * grain
    elif pattern == "blades":
        v = 1.0 * _periodic_noise(rng, 1.5, (0.12, 1.0)) + 0.5 * _periodic_noise(rng, 12) + 0.3 * grain
    elif pattern == "leaves":
        n = _periodic_noise(rng, 3.5)
        v = np.sign(n) * np.abs(n) ** 0.6 + 0.6 * _periodic_noise(rng, 14) + 0.3 * grain
    elif pattern == "water":
        xx = np.arange(SIZE)[None, :] / SIZE
        v = 0.5 * np.sin(2 * np.pi * (3 * xx + 0.2 * _periodic_noise(rng, 30))) + 0.6 * _periodic_noise(rng, 16)
    else:
        raise ValueError(f"unknown texture pattern {pattern!r}")
    v = v / (np.abs(v).max() + 1e-12)
    # Crisp grains (aggregate, sand grains, pebble rims): hard-edged specks that stay sharp when
    # the texture is magnified, as a real surface photographed in focus does.
    specks = _periodic_noise(rng, 1.2)
    crisp = (specks > 1.0).astype(float) - (specks < -1.0).astype(float)
    tint = rng.normal(0.0, 0.04) + rng.normal(0.0, 0.01, 3)  # per-seed brightness and hue jitter
    shade = contrast * v + max(contrast, 0.3) * crisp
    rgb = base[None, None, :] * (1.0 + shade[..., None] + tint[None, None, :])
    return np.clip(rgb, 0, 255).astype(np.uint8)
