"""The planner's view of the image-space maps: a robot-centred rolling grid on the ground (odometry
frame) of the vision part of the coupled cost, ξ·clip(C_g + C_h), fed by back-projecting each
mapped frame through the pinhole camera, with memory.

Like Nav2's rolling local costmap: the grid is aligned with the odometry axes and re-centred on the
robot at every update; a cell the camera sees takes the cost of the image cell it projects into; a
cell out of view (the near field under and beside the robot, ground it has turned away from) keeps
the last cost it was given; a cell never seen is unknown (NaN). The paper's maps stay in image space
(what ``amco costmaps`` draws); C_p, which depends on where the robot is now, is added at planning
time at each ground point (docs/method.md "Eq. 7–9").
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from amco_cli.perception.camera import PinholeCamera


class GroundGrid:
    """A square grid of ``size_m`` with cells of ``cell_m``, centred on the robot, NaN where unknown."""

    def __init__(self, cell_m: float = 0.1, size_m: float = 12.0, view_range_m: float = 6.0) -> None:
        if not 0 < cell_m < size_m:
            raise ValueError("ground grid: need 0 < cell_m < size_m")
        self.cell = float(cell_m)
        self.n = int(round(size_m / cell_m))
        self.view_range = float(view_range_m)
        self.values = np.full((self.n, self.n), np.nan)  # [ix, iy]: world cell (origin + ix, origin + iy)
        self.origin = (-(self.n // 2), -(self.n // 2))  # world cell index of values[0, 0]
        idx = (np.arange(self.n) + 0.5) * self.cell
        self._off_x, self._off_y = np.meshgrid(idx, idx, indexing="ij")  # cell centres relative to the origin
        self._cams: dict[tuple[int, int], PinholeCamera] = {}
        #: full-resolution image quantities (``pixels``), each (n, n): the value of the pixel every cell's centre
        #: projects to, NaN where never written (the route's labels: docs/method.md "Routes", reading 1)
        self.pixels: dict[str, np.ndarray] = {}

    # ---- geometry ---------------------------------------------------------------------------------
    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        """World (odometry) coordinates of every cell centre, each (n, n) like ``values``."""
        return self.origin[0] * self.cell + self._off_x, self.origin[1] * self.cell + self._off_y

    def recentre(self, x: float, y: float) -> None:
        """Roll the window so the robot's cell is at its centre; cells that leave it are forgotten."""
        new = (math.floor(x / self.cell) - self.n // 2, math.floor(y / self.cell) - self.n // 2)
        dx, dy = new[0] - self.origin[0], new[1] - self.origin[1]
        if dx == 0 and dy == 0:
            return
        self.values = self._rolled(self.values, dx, dy)
        self.pixels = {k: self._rolled(v, dx, dy) for k, v in self.pixels.items()}
        self.origin = new

    def _rolled(self, a: np.ndarray, dx: int, dy: int) -> np.ndarray:
        out = np.full_like(a, np.nan)
        if abs(dx) < self.n and abs(dy) < self.n:
            src_x = slice(max(dx, 0), self.n + min(dx, 0))
            dst_x = slice(max(-dx, 0), self.n + min(-dx, 0))
            src_y = slice(max(dy, 0), self.n + min(dy, 0))
            dst_y = slice(max(-dy, 0), self.n + min(-dy, 0))
            out[dst_x, dst_y] = a[src_x, src_y]
        return out

    def _robot_frame(self, pose: tuple[float, float, float]) -> tuple[np.ndarray, np.ndarray]:
        wx, wy = self.centres()
        x, y, yaw = pose
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = wx - x, wy - y
        return c * dx + s * dy, -s * dx + c * dy

    # ---- writing ----------------------------------------------------------------------------------
    def update(
        self, pose: tuple[float, float, float], image_map: np.ndarray, image_hw: tuple[int, int],
        camera: PinholeCamera, n: int, pixels: dict[str, np.ndarray] | None = None,
        pixel_camera: PinholeCamera | None = None,
    ) -> int:
        """Back-project one frame's image-grid map (cells of n×n px of an ``image_hw`` image) onto the
        ground at the robot's pose: each grid cell in view within ``view_range`` takes the value of the
        image cell its centre projects into; each ``pixels`` array (H, W) of the full image is kept in
        :attr:`pixels` at the pixel the centre projects to through ``pixel_camera`` (the camera as the body
        carried it; default ``camera``). Returns the number of ground cells written."""
        self.recentre(pose[0], pose[1])
        cam = self._cams.get(image_hw)
        if cam is None:
            cam = self._cams[image_hw] = camera.resized(image_hw[1], image_hw[0])
        xr, yr = self._robot_frame(pose)
        near = (xr > 0.0) & (xr * xr + yr * yr < self.view_range**2)
        u, v, front = cam.project_ground(xr[near], yr[near])
        gh, gw = image_map.shape
        i = np.floor(v / n).astype(np.intp)
        j = np.floor(u / n).astype(np.intp)
        inside = front & (i >= 0) & (i < gh) & (j >= 0) & (j < gw)
        sel = np.flatnonzero(near.ravel())[inside]
        self.values.ravel()[sel] = image_map[i[inside], j[inside]]
        if pixels:
            h, w = image_hw
            if pixel_camera is not None and pixel_camera != camera:
                pu_, pv_, pfront = pixel_camera.resized(w, h).project_ground(xr[near], yr[near])
                ok = pfront & (pv_ >= 0) & (pv_ < h) & (pu_ >= 0) & (pu_ < w)
                sel = np.flatnonzero(near.ravel())[ok]
                pv, pu = np.floor(pv_[ok]).astype(np.intp), np.floor(pu_[ok]).astype(np.intp)
            else:
                pv = np.minimum(np.floor(v[inside]).astype(np.intp), h - 1)
                pu = np.minimum(np.floor(u[inside]).astype(np.intp), w - 1)
            for name, arr in pixels.items():
                if arr.shape[:2] != (h, w):
                    raise ValueError(f"ground grid: pixels[{name!r}] is {arr.shape[:2]}, the image {image_hw}")
                ch = self.pixels.get(name)
                if ch is None:
                    ch = self.pixels[name] = np.full((self.n, self.n), np.nan)
                ch.ravel()[sel] = arr[pv, pu]
        return int(inside.sum())

    def fill_world(self, value_at: Callable[[np.ndarray, np.ndarray], np.ndarray]) -> None:
        """Set every cell from ``value_at(wx, wy)`` (vectorized; NaN = unknown): synthetic maps for tests."""
        wx, wy = self.centres()
        self.values = np.asarray(value_at(wx, wy), dtype=float) * np.ones_like(wx)

    # ---- reading ----------------------------------------------------------------------------------
    def lookup(self, pose: tuple[float, float, float], x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Cost at robot-frame ground points (any shape) for the robot at ``pose``; NaN where unknown."""
        px, py, yaw = pose
        k = 1.0 / self.cell
        c, s = math.cos(yaw) * k, math.sin(yaw) * k
        # grid coordinates straight from the robot frame (one affine map), then whole cells
        fx = np.floor((px * k - self.origin[0]) + c * x - s * y)
        fy = np.floor((py * k - self.origin[1]) + s * x + c * y)
        n = self.n
        ok = (fx >= 0) & (fx < n) & (fy >= 0) & (fy < n)
        flat = np.where(ok, fx * n + fy, 0).astype(np.intp)
        return np.where(ok, self.values.ravel()[flat], np.nan)

    def at_world(self, wx: float, wy: float) -> float:
        """Cost of the cell holding a world point (NaN if unknown or outside the window)."""
        return float(self.lookup((0.0, 0.0, 0.0), np.array([wx]), np.array([wy]))[0])
