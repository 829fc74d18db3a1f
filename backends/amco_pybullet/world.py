"""The simulated ground and obstacles: one static body per merged patch rectangle, each with the
physics of its material (friction, soft contacts, rock bumps, leg drag) and a tiled texture."""

from __future__ import annotations

import math
import tempfile
import zlib
from dataclasses import dataclass, replace
from pathlib import Path

import cv2
import numpy as np
import pybullet as p

from amco_cli.core.errors import DataError
from amco_cli.core.terrain import Label

from . import soil as sl
from .robot import TOE_RADIUS
from .scenario import (
    GROUND_RES_M,
    MAX_GRID_CELLS,
    Material,
    Physics,
    Scenario,
    Soil,
    grid_cells,
    load_soils,
    with_overrides,
)
from .textures import make_texture

#: How far a soft ground box reaches under its neighbours (m): more than any foot sinks.
SEAM_OVERLAP = 0.15
BOX_DEPTH = 0.5  # soft ground is a thick box: on a heightfield soft contacts let feet tunnel through
OBSTACLE_COLORS = {
    "tree": (0.36, 0.25, 0.14, 1.0),
    "pole": (0.55, 0.55, 0.58, 1.0),
    "bush": (0.16, 0.36, 0.13, 1.0),
    "boulder": (0.45, 0.43, 0.40, 1.0),
}
#: ground rectangles (one Bullet body, mesh and texture each) the patches may cut the ground into: ~1 ms each to
#: build, and every body costs each physics step and frame; the shipped scenarios cut at most 36 (segtrain)
MAX_GROUND_RECTS = 2_000


@dataclass(frozen=True)
class Region:
    """One patch as built: material, look, label and the physics after overrides and jitter."""

    index: int
    name: str
    material: str
    look: str
    label: Label
    physics: Physics


def _jitter(phys: Physics, rng: np.random.Generator) -> Physics:
    """Per-seed variation of a patch's physics (relative, uniform in ±jitter)."""
    j = phys.jitter

    def f(v: float | None) -> float | None:
        return None if v is None else float(v * (1.0 + rng.uniform(-j, j)))

    return replace(
        phys,
        friction=f(phys.friction),
        stiffness=f(phys.stiffness),
        damping=f(phys.damping),
        drag=f(phys.drag),
        snag=f(phys.snag),
        soil_scale=f(phys.soil_scale),
    )


def merge_rectangles(grid: np.ndarray) -> list[tuple[int, int, int, int, int]]:
    """Cover a 2-D grid of region ids with rectangles (i0, i1, j0, j1, id), greedy by rows."""
    nx, ny = grid.shape
    rects: list[list[int]] = []
    open_runs: dict[tuple[int, int, int], int] = {}
    for j in range(ny):
        col = grid[:, j]
        edges = np.flatnonzero(np.diff(col)) + 1
        starts = np.concatenate([[0], edges])
        ends = np.concatenate([edges, [nx]])
        new_runs: dict[tuple[int, int, int], int] = {}
        for a, b in zip(starts, ends, strict=True):
            key = (int(a), int(b), int(col[a]))
            if key in open_runs:
                k = open_runs[key]
                rects[k][3] = j + 1
            else:
                rects.append([int(a), int(b), j, j + 1, int(col[a])])
                k = len(rects) - 1
            new_runs[key] = k
        open_runs = new_runs
    return [tuple(r) for r in rects]  # type: ignore[misc]


#: m, the largest side of one ground quad in the render mesh: TinyRenderer tests every pixel of a triangle's
#: screen bounding box, so a rectangle drawn as tiles of this size renders faster than two large triangles
#: (benchmarks/bench_sim.py); the image is the same (UVs from world coordinates)
QUAD_TILE_M = 2.0


def _quad_obj(path: Path, sx: float, sy: float, cx: float, cy: float, tile: float) -> None:
    """A flat rectangle, as tiles of at most ``QUAD_TILE_M``, with UVs from world coordinates, so the texture
    tiles continuously."""
    nx, ny = max(1, math.ceil(sx / QUAD_TILE_M - 1e-9)), max(1, math.ceil(sy / QUAD_TILE_M - 1e-9))
    xs = [-sx / 2 + sx * i / nx for i in range(nx + 1)]
    ys = [-sy / 2 + sy * j / ny for j in range(ny + 1)]
    verts = [(x, y) for x in xs for y in ys]
    lines = [f"v {x:.4f} {y:.4f} 0" for x, y in verts]
    lines += [f"vt {(x + cx) / tile:.5f} {(y + cy) / tile:.5f}" for x, y in verts]
    lines.append("vn 0 0 1")
    for i in range(nx):
        for j in range(ny):
            a = i * (ny + 1) + j + 1
            b, c, d = a + ny + 1, a + ny + 2, a + 1
            lines += [f"f {a}/{a}/1 {b}/{b}/1 {c}/{c}/1", f"f {a}/{a}/1 {c}/{c}/1 {d}/{d}/1"]
    path.write_text("\n".join(lines) + "\n")


def _grid_obj(path: Path, hx: np.ndarray, hy: np.ndarray, z: np.ndarray, cx: float, cy: float, tile: float) -> None:
    """A height-mapped grid mesh (rocks) with world-coordinate UVs."""
    X, Y = np.meshgrid(hx, hy, indexing="ij")
    n, m = X.shape
    lines = [f"v {x:.4f} {y:.4f} {h:.4f}" for x, y, h in zip(X.ravel(), Y.ravel(), z.ravel(), strict=True)]
    lines += [f"vt {(x + cx) / tile:.5f} {(y + cy) / tile:.5f}" for x, y in zip(X.ravel(), Y.ravel(), strict=True)]
    lines.append("vn 0 0 1")
    idx = np.arange(n * m).reshape(n, m) + 1
    for i in range(n - 1):
        for j in range(m - 1):
            a, b, c, d = idx[i, j], idx[i + 1, j], idx[i + 1, j + 1], idx[i, j + 1]
            lines.append(f"f {a}/{a}/1 {b}/{b}/1 {c}/{c}/1")
            lines.append(f"f {a}/{a}/1 {c}/{c}/1 {d}/{d}/1")
    path.write_text("\n".join(lines) + "\n")


#: A soil's rigid firm layer rises to the ground beside it with this slope (m per m, ~17°): a basin's edge, not a
#: wall. Without it a foot sunk 9 cm in deep mud met the vertical face of the concrete beside the patch and the
#: robot fell at the exit edge in every trial of every method (mech_dusk, seed 0). Assumption: no published
#: value for the banks of a mud patch.
FIRM_EDGE_SLOPE = 0.3
FIRM_RES_M = GROUND_RES_M  # m, the firm layer's heightfield spacing (scenario.MAX_GRID_CELLS bounds its size)


def firm_heights(top: np.ndarray, res: float, slope: float = FIRM_EDGE_SLOPE) -> np.ndarray:
    """The firm layer's height on a grid (m; 0 is the undisturbed surface) from each cell's own layer top
    (0 for rigid ground, −soil_depth for a soil): no cell lower than any higher cell's height less
    ``slope`` × their distance, so a soil's layer ramps up to the ground beside it (vectorised: one Euclidean
    distance transform per distinct layer height)."""
    from scipy.ndimage import distance_transform_edt

    out = top.astype(float).copy()
    for level in np.unique(top)[1:]:  # every height above the lowest: cells below it ramp up towards it
        above = top >= level
        if above.all():
            continue
        dist = distance_transform_edt(~above) * res
        out = np.maximum(out, level - slope * dist)
    return out


def rock_heights(x: np.ndarray, y: np.ndarray, amplitude: float, scale: float, seed: int) -> np.ndarray:
    """Static rock bumps on a regular grid (x, y from ``meshgrid(..., indexing="ij")``): Gaussian-
    smoothed noise scaled to [0, amplitude], tapered to 0 over 0.2 m at the borders so that a rock
    field meets the flat ground around it without a step."""
    rng = np.random.default_rng(seed)
    nx, ny = x.shape
    dx = float(x[1, 0] - x[0, 0]) if nx > 1 else 1.0
    dy = float(y[0, 1] - y[0, 0]) if ny > 1 else 1.0
    noise = rng.standard_normal((nx, ny))
    kx = np.fft.fftfreq(nx, dx)[:, None]
    ky = np.fft.fftfreq(ny, dy)[None, :]
    sigma = scale / 3.0
    field = np.real(np.fft.ifft2(np.fft.fft2(noise) * np.exp(-2 * (np.pi * sigma) ** 2 * (kx**2 + ky**2))))
    field = (field - field.min()) / max(float(np.ptp(field)), 1e-12) * amplitude
    ramp_x = np.clip(np.minimum(x - x.min(), x.max() - x) / 0.2, 0.0, 1.0)
    ramp_y = np.clip(np.minimum(y - y.min(), y.max() - y) / 0.2, 0.0, 1.0)
    return field * ramp_x * ramp_y


class World:
    """Builds a scenario's ground and obstacles in a PyBullet client and answers questions about it."""

    def __init__(
        self, client: int, scenario: Scenario, library: dict[str, Material], seed: int,
        soils: dict[str, Soil] | None = None,
    ) -> None:
        self.client = client
        self.soils = soils if soils is not None else load_soils()
        self.scenario = scenario
        self.library = library
        self.seed = seed
        rng = np.random.default_rng([seed, 7919])
        sc = scenario
        self._where = sc.source or f"scenario {sc.name!r}"  # its file, for messages
        cells = grid_cells(sc.bounds, sc.cell_m)  # parse_scenario checked it; a Scenario built in code may not be
        if not cells <= MAX_GRID_CELLS:
            raise DataError(f"{self._where}: bounds/cell_m: {cells:.3g} grid cells, at most {MAX_GRID_CELLS:,} allowed")
        base = library[sc.base]
        # the ground outside every patch is named by its material, as the figures draw it ("concrete"), unless a
        # patch already has that name
        base_name = base.name if base.name not in {p.name for p in sc.patches} else f"{base.name} (base)"
        self.regions: list[Region] = [Region(0, base_name, base.name, base.name, base.label,
                                             _jitter(base.physics, rng))]
        for i, patch in enumerate(sc.patches, start=1):
            mat = library[patch.material]
            look = patch.look or patch.material
            phys = _jitter(with_overrides(mat.physics, patch.physics), rng)
            self.regions.append(Region(i, patch.name, mat.name, look, mat.label, phys))
        x0, x1, y0, y1 = sc.bounds
        c = sc.cell_m
        self.nx, self.ny = int(math.ceil((x1 - x0) / c)), int(math.ceil((y1 - y0) / c))
        xc = x0 + (np.arange(self.nx) + 0.5) * c
        yc = y0 + (np.arange(self.ny) + 0.5) * c
        grid = np.zeros((self.nx, self.ny), dtype=np.int32)
        for i, patch in enumerate(sc.patches, start=1):
            px0, px1, py0, py1 = patch.rect
            sx = (xc >= px0) & (xc < px1)
            sy = (yc >= py0) & (yc < py1)
            grid[np.ix_(sx, sy)] = i
        self.grid = grid
        self._rects = merge_rectangles(grid)
        if len(self._rects) > MAX_GROUND_RECTS:
            raise DataError(
                f"{self._where}: patches: they cut the ground into {len(self._rects):,} rectangles, at most "
                f"{MAX_GROUND_RECTS:,} allowed (one body each): use fewer or larger patches"
            )
        self.region_label = np.array([r.label for r in self.regions], dtype=np.uint8)
        self.region_drag = np.array([r.physics.drag for r in self.regions])
        self.region_drag_h = np.array([r.physics.drag_height for r in self.regions])
        self.region_soil = np.vstack([self._soil_row(r) for r in self.regions])
        #: some region has a soil, a canopy or a snag (else the foot-soil law has nothing to do)
        self.any_soil = bool(self.region_soil[:, [sl.SOFT, sl.DRAG, sl.SNAG]].any())
        # the same, as plain rows and lists, for the per-physics-step lookups of soil_rows
        self._soil_rows = self.region_soil.tolist()
        #: the trunk plate's rows (soil.TrunkSoil), looked up like the toes' (trunk_rows)
        self._trunk_rows = [self._soil_row(r, "trunk").tolist() for r in self.regions]
        self._grid_rows = grid.tolist()
        self.body_label: dict[int, int] = {}
        self.ground_ids: set[int] = set()
        self.obstacle_ids: set[int] = set()
        self._textures: dict[str, int] = {}
        self._tmp = tempfile.TemporaryDirectory(prefix="amco-world-")
        self.tmp = Path(self._tmp.name)
        self._build_ground()
        self._build_obstacles()
        # Bullet has read every mesh and texture by now: remove them at once, so that an eval worker ended by a
        # signal (which runs no finalizer) leaves nothing in the temp folder.
        self._tmp.cleanup()

    # ---- building ----------------------------------------------------------------------------
    def _soil_row(self, region: Region, plate: str = "foot") -> np.ndarray:
        """The foot-soil law's parameters of a region (a row of soil.N_COLS, SI units) for the toes (``foot``:
        Bekker's b the toe radius, the region's drag and snag) or the trunk's plate points (``trunk``: b the
        trunk's width, its points' area share, no drag or snag: soil.TrunkSoil)."""
        ph = region.physics
        row = np.zeros(sl.N_COLS)
        if plate == "foot":
            row[sl.DRAG], row[sl.DRAG_H], row[sl.SNAG] = ph.drag, ph.drag_height, ph.snag
            b, area, what = TOE_RADIUS, math.pi * TOE_RADIUS**2, "the foot"
        else:
            b, area, what = sl.TRUNK_PLATE_B, sl.TRUNK_BOX[0] * sl.TRUNK_BOX[1] / math.prod(sl.TRUNK_GRID), "the trunk"
        row[sl.K], row[sl.DEPTH], row[sl.SLIN] = 0.02, 0.0, 1e-6
        if ph.soil is None:
            return row
        if ph.soil not in self.soils:
            known = ", ".join(sorted(self.soils))
            where = f"{self._where}: region {region.name!r}"
            raise DataError(f"{where}: unknown soil {ph.soil!r} (soils: {known})")
        so = self.soils[ph.soil]
        keq = (so.k_c / b + so.k_phi) * ph.soil_scale
        if not keq > 0:  # Bekker fits may have k_c < 0, but a soil must bear a foot and a trunk
            where = f"{self._where}: region {region.name!r}: soil {so.name!r}"
            raise DataError(f"{where}: k_c/b + k_phi (b = {b:g} m, {what}) must be > 0, got {keq:g}")
        row[sl.SOFT], row[sl.KEQ], row[sl.N] = 1.0, keq, so.n
        row[sl.C], row[sl.TANPHI], row[sl.K] = so.c * ph.soil_scale, math.tan(math.radians(so.phi_deg)), so.K
        row[sl.DEPTH] = ph.soil_depth
        row[sl.SLIN] = sl.s_lin(keq, so.n, area)
        return row

    def _texture(self, look: str) -> int:
        if look not in self._textures:
            lk = self.library[look].look
            seed = zlib.crc32(f"{look}:{self.seed}".encode()) % (2**31)  # stable across processes, unlike hash()
            img = make_texture(lk.pattern, lk.color, lk.contrast, seed=seed)
            path = self.tmp / f"{look}.png"
            cv2.imwrite(str(path), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
            self._textures[look] = p.loadTexture(str(path), physicsClientId=self.client)
        return self._textures[look]

    def _firm_grid(self) -> None:
        """The firm layer's heights over the scenario at FIRM_RES_M (firm_heights of each point's layer top)."""
        x0, x1, y0, y1 = self.scenario.bounds
        self.firm_x = np.round(x0 + FIRM_RES_M * np.arange(int(round((x1 - x0) / FIRM_RES_M)) + 1), 6)
        self.firm_y = np.round(y0 + FIRM_RES_M * np.arange(int(round((y1 - y0) / FIRM_RES_M)) + 1), 6)
        tops = np.array([-r.physics.soil_depth if r.physics.soil is not None else 0.0 for r in self.regions])
        gx, gy = np.meshgrid(self.firm_x, self.firm_y, indexing="ij")
        # the slope read now, not at import: tools/probe_crawl.py varies it
        self.firm = firm_heights(tops[self.region_index(gx, gy)], FIRM_RES_M, FIRM_EDGE_SLOPE)

    def _firm_patch(self, rx0: float, rx1: float, ry0: float, ry1: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Heightfield axes (relative to the rectangle's centre) and heights of the firm layer under a rectangle."""
        i = np.flatnonzero((self.firm_x >= rx0 - 1e-6) & (self.firm_x <= rx1 + 1e-6))
        j = np.flatnonzero((self.firm_y >= ry0 - 1e-6) & (self.firm_y <= ry1 + 1e-6))
        hx = self.firm_x[i] - (rx0 + rx1) / 2
        hy = self.firm_y[j] - (ry0 + ry1) / 2
        return hx, hy, self.firm[np.ix_(i, j)]

    def _build_ground(self) -> None:
        self._firm_grid()
        x0, _, y0, _ = self.scenario.bounds
        c = self.scenario.cell_m
        cid = self.client
        for k, (i0, i1, j0, j1, rid) in enumerate(self._rects):
            region = self.regions[rid]
            phys = region.physics
            rx0, rx1 = x0 + i0 * c, x0 + i1 * c
            ry0, ry1 = y0 + j0 * c, y0 + j1 * c
            sx, sy = rx1 - rx0, ry1 - ry0
            cx, cy = (rx0 + rx1) / 2, (ry0 + ry1) / 2
            tile = self.library[region.look].look.tile_m
            # soft contacts tunnel through heightfields: soft grounds are boxes
            if phys.bumps > 0 and phys.stiffness is None and phys.soil is None:
                res = 0.05
                hx = np.linspace(-sx / 2, sx / 2, max(2, int(round(sx / res)) + 1))
                hy = np.linspace(-sy / 2, sy / 2, max(2, int(round(sy / res)) + 1))
                X, Y = np.meshgrid(hx + cx, hy + cy, indexing="ij")
                z = rock_heights(X, Y, phys.bumps, phys.bump_scale, seed=self.seed * 1000 + k)
                col = p.createCollisionShape(
                    p.GEOM_HEIGHTFIELD,
                    meshScale=[hx[1] - hx[0], hy[1] - hy[0], 1.0],
                    heightfieldData=z.T.ravel().tolist(),  # x fastest
                    numHeightfieldRows=len(hx),
                    numHeightfieldColumns=len(hy),
                    physicsClientId=cid,
                )
                obj = self.tmp / f"ground{k}.obj"
                vis_step = max(1, int(round(0.1 / res)))
                _grid_obj(obj, hx[::vis_step], hy[::vis_step], z[::vis_step, ::vis_step], cx, cy, tile)
                vis = p.createVisualShape(p.GEOM_MESH, fileName=str(obj), physicsClientId=cid)
                zc = (z.max() + z.min()) / 2.0
                body = p.createMultiBody(0, col, -1, basePosition=[cx, cy, zc], physicsClientId=cid)
                vbody = p.createMultiBody(0, -1, vis, basePosition=[cx, cy, 0.0], physicsClientId=cid)
                p.changeVisualShape(vbody, -1, textureUniqueId=self._texture(region.look), physicsClientId=cid)
                self.body_label[vbody] = int(region.label)
                self.ground_ids.add(vbody)
            else:
                # A foot sunk into soft ground would catch the vertical face of the next box at a seam
                # (a trip no real sand has): soft boxes reach SEAM_OVERLAP under their neighbours, so
                # near a seam the nearest face of both boxes is the top one.
                # A soil (phys.soil) has no collision at its surface: the foot-soil law carries the toes and
                # its rigid firm layer, soil_depth down, is what every link collides with: a heightfield that
                # rises to the ground beside it at FIRM_EDGE_SLOPE (a bank, not a wall; firm_heights).
                m = SEAM_OVERLAP if (phys.stiffness is not None and phys.soil is None) else 0.0
                obj = self.tmp / f"ground{k}.obj"
                _quad_obj(obj, sx, sy, cx, cy, tile)
                if phys.soil is not None:  # the firm layer: a heightfield that ramps up to the ground beside it
                    hx, hy, z = self._firm_patch(rx0, rx1, ry0, ry1)
                    col = p.createCollisionShape(
                        p.GEOM_HEIGHTFIELD, meshScale=[hx[1] - hx[0], hy[1] - hy[0], 1.0],
                        heightfieldData=z.T.ravel().tolist(), numHeightfieldRows=len(hx),
                        numHeightfieldColumns=len(hy), physicsClientId=cid,
                    )
                    zc = (float(z.max()) + float(z.min())) / 2.0  # Bullet centres a heightfield on its height range
                    vis = p.createVisualShape(
                        p.GEOM_MESH, fileName=str(obj), visualFramePosition=[0, 0, -zc], physicsClientId=cid
                    )
                    body = p.createMultiBody(0, col, vis, basePosition=[cx, cy, zc], physicsClientId=cid)
                else:
                    col = p.createCollisionShape(
                        p.GEOM_BOX, halfExtents=[sx / 2 + m, sy / 2 + m, BOX_DEPTH / 2], physicsClientId=cid
                    )
                    vis = p.createVisualShape(
                        p.GEOM_MESH, fileName=str(obj), visualFramePosition=[0, 0, BOX_DEPTH / 2],
                        physicsClientId=cid,
                    )
                    body = p.createMultiBody(0, col, vis, basePosition=[cx, cy, -BOX_DEPTH / 2], physicsClientId=cid)
                p.changeVisualShape(body, -1, textureUniqueId=self._texture(region.look), physicsClientId=cid)
            dyn: dict = {"lateralFriction": phys.friction, "restitution": 0.0}
            if phys.stiffness is not None and phys.soil is None:
                dyn["contactStiffness"] = phys.stiffness
                dyn["contactDamping"] = phys.damping
            p.changeDynamics(body, -1, physicsClientId=cid, **dyn)
            self.body_label[body] = int(region.label)
            self.ground_ids.add(body)

    def _build_obstacles(self) -> None:
        cid = self.client
        for ob in self.scenario.obstacles:
            color = OBSTACLE_COLORS[ob.kind]
            if ob.kind in ("tree", "pole"):
                col = p.createCollisionShape(p.GEOM_CYLINDER, radius=ob.radius, height=ob.height, physicsClientId=cid)
                vis = p.createVisualShape(
                    p.GEOM_CYLINDER, radius=ob.radius, length=ob.height, rgbaColor=color, physicsClientId=cid
                )
                z = ob.height / 2
            else:
                col = p.createCollisionShape(p.GEOM_SPHERE, radius=ob.radius, physicsClientId=cid)
                vis = p.createVisualShape(p.GEOM_SPHERE, radius=ob.radius, rgbaColor=color, physicsClientId=cid)
                z = ob.radius * (0.6 if ob.kind == "bush" else 0.4)
            body = p.createMultiBody(0, col, vis, basePosition=[ob.x, ob.y, z], physicsClientId=cid)
            self.body_label[body] = int(Label.OBSTACLE)
            self.obstacle_ids.add(body)
            if ob.kind == "tree":
                crown = p.createVisualShape(
                    p.GEOM_SPHERE, radius=1.2, rgbaColor=(0.2, 0.42, 0.16, 1.0), physicsClientId=cid
                )
                top = p.createMultiBody(0, -1, crown, basePosition=[ob.x, ob.y, ob.height + 0.6], physicsClientId=cid)
                self.body_label[top] = int(Label.OBSTACLE)

    # ---- queries -----------------------------------------------------------------------------
    def region_index(self, x: np.ndarray | float, y: np.ndarray | float) -> np.ndarray:
        """Region id at world points (the base region outside every patch and the bounds)."""
        x0, _, y0, _ = self.scenario.bounds
        c = self.scenario.cell_m
        # np.minimum/np.maximum, not np.clip: this runs every physics step, and np.clip's wrapper costs ~2 µs a call
        i = np.minimum(np.maximum(((np.asarray(x) - x0) / c).astype(int), 0), self.nx - 1)
        j = np.minimum(np.maximum(((np.asarray(y) - y0) / c).astype(int), 0), self.ny - 1)
        return self.grid[i, j]

    def trunk_rows(self, points: list) -> list[list[float]]:
        """:meth:`soil_rows` with the trunk plate's parameters (soil.TrunkSoil)."""
        return self.soil_rows(points, self._trunk_rows)

    def soil_rows(self, points: list, table: list | None = None) -> list[list[float]]:
        """:meth:`soil_at` for a few (x, y, …) points as plain rows: the per-physics-step lookup under the toes
        (the same cell rule as region_index, in floats: numpy's per-call overhead was most of its cost)."""
        x0, _, y0, _ = self.scenario.bounds
        c = self.scenario.cell_m
        nx, ny, grid = self.nx - 1, self.ny - 1, self._grid_rows
        rows = self._soil_rows if table is None else table
        out = []
        for pt in points:
            fx, fy = (pt[0] - x0) / c, (pt[1] - y0) / c
            i = int(fx) if fx == fx else 0  # (NaN: numpy's cast gives the most negative int, clipped to 0)
            j = int(fy) if fy == fy else 0
            i = 0 if i < 0 else nx if i > nx else i
            j = 0 if j < 0 else ny if j > ny else j
            out.append(rows[grid[i][j]])
        return out

    def soil_at(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Rows of the foot-soil law's parameters (soil.N_COLS) at world points."""
        return self.region_soil[self.region_index(x, y)]

    def region_at(self, x: float, y: float) -> Region:
        """The region under a point."""
        return self.regions[int(self.region_index(x, y))]

    def label_lut(self, robot_id: int) -> np.ndarray:
        """Segmentation body id (+1) → AMCO label; sky and the robot map to background."""
        size = max([*self.body_label, robot_id]) + 2
        lut = np.full(size, int(Label.BACKGROUND), dtype=np.uint8)
        for body, label in self.body_label.items():
            lut[body + 1] = label
        return lut

    def close(self) -> None:
        """Remove the temporary texture and mesh files if the build stopped before it did."""
        self._tmp.cleanup()
