"""The pinhole camera that links ground points ahead of the robot to image pixels."""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from amco_cli.perception.config import CameraConfig


@dataclass(frozen=True)
class PinholeCamera:
    """A forward camera at ``mount_height`` above flat ground, pitched down by ``pitch_deg``.

    Robot frame: X forward, Y left, Z up, origin on the ground below the body centre; the camera
    sits ``mount_forward`` ahead of it. Image: u to the right, v down.
    """

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    mount_height: float
    mount_forward: float
    pitch_deg: float

    @classmethod
    def from_config(cls, cfg: CameraConfig) -> PinholeCamera:
        """The camera of the configuration."""
        return cls(
            cfg.width, cfg.height, cfg.fx, cfg.fy, cfg.cx, cfg.cy, cfg.mount_height, cfg.mount_forward, cfg.pitch_deg
        )

    def resized(self, width: int, height: int) -> PinholeCamera:
        """The same camera for an image of another size (intrinsics scale with it)."""
        if (width, height) == (self.width, self.height):
            return self
        sx, sy = width / self.width, height / self.height
        return PinholeCamera(
            width,
            height,
            self.fx * sx,
            self.fy * sy,
            self.cx * sx,
            self.cy * sy,
            self.mount_height,
            self.mount_forward,
            self.pitch_deg,
        )

    def project_ground(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Ground points (robot frame, metres) → pixel (u, v) and a mask of points in front of the lens."""
        th = math.radians(self.pitch_deg)
        dx = np.asarray(x, dtype=float) - self.mount_forward
        dy = np.asarray(y, dtype=float)
        h = self.mount_height
        xc = -dy
        yc = -dx * math.sin(th) + h * math.cos(th)
        zc = dx * math.cos(th) + h * math.sin(th)
        front = zc > 1e-6
        zs = np.where(front, zc, 1.0)
        return self.cx + self.fx * xc / zs, self.cy + self.fy * yc / zs, front

    def ground_patch_mask(self, ahead_m: float, size_m: float) -> np.ndarray:
        """Pixels that see the square ground patch [ahead, ahead+size] × [−size/2, size/2] ahead of the camera.

        The patch is clipped to the part in front of the lens; an empty mask means the patch is not
        in view.
        """
        x0 = self.mount_forward + ahead_m
        xs = np.array([x0, x0 + size_m, x0 + size_m, x0])
        ys = np.array([size_m / 2, size_m / 2, -size_m / 2, -size_m / 2])
        u, v, front = self.project_ground(xs, ys)
        mask = np.zeros((self.height, self.width), dtype=np.uint8)
        if front.all():
            poly = np.round(np.stack([u, v], axis=1) * 16).astype(np.int32)  # 4 fractional bits
            cv2.fillConvexPoly(mask, poly, 1, lineType=cv2.LINE_8, shift=4)
        return mask.astype(bool)


def pixels_to_ground(cam: PinholeCamera, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Inverse of ``project_ground``: where pixel rays meet flat ground (robot frame), and which do."""
    th = math.radians(cam.pitch_deg)
    xc = (np.asarray(u, dtype=float) - cam.cx) / cam.fx
    yc = (np.asarray(v, dtype=float) - cam.cy) / cam.fy
    rx = -yc * math.sin(th) + math.cos(th)
    ry = -xc
    rz = -yc * math.cos(th) - math.sin(th)
    hits = rz < -1e-6
    lam = np.where(hits, cam.mount_height / np.where(hits, -rz, 1.0), 0.0)
    return cam.mount_forward + lam * rx, lam * ry, hits
