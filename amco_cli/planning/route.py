"""The route layer (Nav2's planner server, under the DWA's controller): a minimum-cost route over the
robot-centred ground grid, whose look-ahead point is the goal the DWA aims at.

The DWA prices *arcs* (the mean cost along a constant-curvature path a few metres long) against a distance-to-goal
term; nothing prices a *route*, so a costly patch on the straight line was crossed however costly it was
(docs/results/mechanisms/). Here a route's cost is its length plus the cost it crosses, integrated over length, in
the DWA's own exchange rate (docs/method.md "Routes"): a metre of ground of vision cost ``c`` costs
``1 + (β3/β1)·c`` metres (β1 prices the goal distance, β3 the mean surface cost), so a patch is walked around when
the cost it adds exceeds the detour's length at the cost of the ground beside it.

- The grid is the planner's ground grid (``mapping/ground_grid.py``: ξ·clip(C_g + C_h) back-projected with memory)
  coarsened to ``route_cell_m`` (block mean of the known cells). C_p is not on the route: it is what the robot feels
  *now*, faded with the distance from the robot, the same for every route leaving the robot's cell.
- A cell never seen costs the mean of the known cells (the DWA's own rule for unseen ground: it neither attracts
  nor repels); with nothing seen, every cell costs the same and the route is the straight line. The paper's
  U = 127 was the other candidate: in a ξ-weighted grid it lies above most seen ground (concrete ≈ 30·ξ, mud ≈
  97.5·ξ), so a route would keep to seen ground, mud included, rather than to an unseen bypass.
- Obstacle points (lidar, robot frame) block every cell within the robot radius of them.
- Beyond the grid the ground is unknown: a goal outside it is reached from the grid's boundary cell that minimizes
  the route's cost to that cell plus the straight line on to the goal at the unseen-ground cost per metre.
- Shortest paths: scipy's Dijkstra (``scipy.sparse.csgraph``) on the 8-connected cell graph, each move costing its
  length times the mean of its two cells' per-metre costs (the rule of skimage's MCP_Geometric).
- Hysteresis: the search prices the previous route's cells ``hysteresis`` (a fraction) cheaper, so a new route
  replaces it only when cheaper by about that margin, and two bypasses of equal cost do not alternate frame by
  frame; the route's reported cost is without the discount. (Re-pricing the old route instead kept a stale exit:
  its straight line on to the goal, priced at the unseen cost, ran through mud seen since.)
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import maximum_filter
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree

from amco_cli.mapping.ground_grid import GroundGrid

#: the 8 neighbour moves (di, dj) and their lengths in cells
_MOVES = [(di, dj) for di in (-1, 0, 1) for dj in (-1, 0, 1) if (di, dj) != (0, 0)]
_LENGTHS = np.array([math.hypot(di, dj) for di, dj in _MOVES])
#: unseen ground costs this percentile of the seen route cells (docs/method.md "Routes", reading 2)
PRIOR_PERCENTILE = 10.0


@dataclass(frozen=True)
class Route:
    """A route in the odometry frame: cell centres from the robot's cell to the exit (or goal) cell, its cost
    (metre-equivalents, the grid part plus the straight line beyond), and whether it ends at the goal."""

    xy: np.ndarray  # (K, 2) world points
    cost: float
    reaches_goal: bool

    def lookahead(self, x: float, y: float, distance: float) -> tuple[float, float]:
        """The point ``distance`` metres along the route from its point nearest to (x, y) (its end if shorter)."""
        pts = self.xy
        if len(pts) == 1:
            return float(pts[0, 0]), float(pts[0, 1])
        k = int(np.argmin(np.hypot(pts[:, 0] - x, pts[:, 1] - y)))
        seg = np.hypot(np.diff(pts[k:, 0]), np.diff(pts[k:, 1]))
        if not len(seg):
            return float(pts[-1, 0]), float(pts[-1, 1])
        along = np.concatenate([[0.0], np.cumsum(seg)])
        if distance >= along[-1]:
            return float(pts[-1, 0]), float(pts[-1, 1])
        i = int(np.searchsorted(along, distance, side="right")) - 1
        f = (distance - along[i]) / max(seg[i], 1e-12)
        a, b = pts[k + i], pts[k + i + 1]
        return float(a[0] + f * (b[0] - a[0])), float(a[1] + f * (b[1] - a[1]))

    def visible_lookahead(self, x: float, y: float, distance: float, obstacles: np.ndarray | None,
                          reach: float, step: float = 0.05) -> tuple[float, float]:
        """The look-ahead point in line of sight (docs/method.md "Five planner fixes", 4): the farthest point within
        ``distance`` along the route from its point nearest (x, y) such that the route up to it, and the straight
        line from the robot to it, keep ``reach`` (or the robot's own clearance, if it stands nearer) from every
        obstacle point of ``obstacles`` (M, 2, odometry frame); the route's point ``step`` ahead if none does. The
        route bends round an obstacle; the straight line to a point past the bend cuts the corner."""
        if obstacles is None or not len(obstacles) or len(self.xy) < 2:
            return self.lookahead(x, y, distance)
        s = np.arange(1, int(math.ceil(distance / step - 1e-9)) + 1) * step
        s[-1] = min(s[-1], distance)
        pts = self.xy[int(np.argmin(np.hypot(self.xy[:, 0] - x, self.xy[:, 1] - y))):]
        along = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(pts[:, 0]), np.diff(pts[:, 1])))])
        cand = np.stack([np.interp(s, along, pts[:, 0]), np.interp(s, along, pts[:, 1])], axis=1)  # along the route
        tree = cKDTree(obstacles)
        own = float(tree.query([x, y])[0])
        need = min(reach, own - 1e-6)
        on_route = tree.query(cand)[0] >= need
        ok_route = np.cumsum(~on_route) == 0  # the route itself clear up to each point
        f = np.linspace(0.0, 1.0, 21)[1:]  # samples of the straight line from the robot, every 5 % of it
        lx = x + f[None, :] * (cand[:, 0:1] - x)
        ly = y + f[None, :] * (cand[:, 1:2] - y)
        line = tree.query(np.stack([lx.ravel(), ly.ravel()], axis=1))[0].reshape(lx.shape).min(axis=1) >= need
        ok = ok_route & line
        k = int(np.flatnonzero(ok)[-1]) if ok.any() else 0
        return float(cand[k, 0]), float(cand[k, 1])


def to_world(points_robot: np.ndarray | None, pose: tuple[float, float, float]) -> np.ndarray | None:
    """(M, 2) points in the robot frame (x forward, y left) → the odometry frame at ``pose``; None if there are none."""
    if points_robot is None or not len(points_robot):
        return None
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    ox, oy = points_robot[:, 0], points_robot[:, 1]
    return np.stack([x + c * ox - s * oy, y + s * ox + c * oy], axis=1)


#: Nav2's cost of a cell inside the robot's inscribed radius (costmap_2d's INSCRIBED_INFLATED_OBSTACLE − 1 = 252), the
#: inflation's cost at the blocked reach.
INSCRIBED_COST = 252.0


class RoutePlanner:
    """Minimum-cost routes over a :class:`GroundGrid`, with hysteresis between replans."""

    def __init__(self, cell_m: float = 0.2, per_cost: float = 0.05 / 2.4, robot_radius: float = 0.35,
                 hysteresis: float = 0.05, inflation_m: float = 0.0, inflation_scaling: float = 10.0) -> None:
        self.cell = float(cell_m)
        self.inflation_m = float(inflation_m)  # m from an obstacle point: the inflation's reach (0: none)
        self.inflation_scaling = float(inflation_scaling)  # 1/m: its decay past the blocked reach
        self.per_cost = float(per_cost)  # metres of route per cost unit per metre: β3 / β1
        self.radius = float(robot_radius)
        self.hysteresis = float(hysteresis)
        self.route: Route | None = None
        self._edges: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        self._indptr: dict[int, np.ndarray] = {}
        self._size = self.cell  # the route grid's cell size (m) at the last plan: cell_m rounded to the ground grid's

    def reach_at(self, size: float) -> float:
        """The distance from an obstacle point within which a route cell (side ``size``) is blocked, centre to point
        (m): the robot radius and half a cell."""
        return self.radius + 0.5 * size

    @property
    def reach(self) -> float:
        """The blocked reach on the route grid's cells (the last plan's cell size, else ``cell_m``): also what the
        look-ahead's line of sight keeps (Route.visible_lookahead)."""
        return self.reach_at(self._size)

    # ---- the cell graph ------------------------------------------------------------------------------
    def _edge_list(self, m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(from, to, length in cells) of every 8-neighbour move of an m × m grid (built once per size)."""
        if m not in self._edges:
            i, j = np.meshgrid(np.arange(m), np.arange(m), indexing="ij")
            src, dst, length = [], [], []
            for (di, dj), ln in zip(_MOVES, _LENGTHS, strict=True):
                ok = (i + di >= 0) & (i + di < m) & (j + dj >= 0) & (j + dj < m)
                src.append((i * m + j)[ok])
                dst.append(((i + di) * m + (j + dj))[ok])
                length.append(np.full(int(ok.sum()), ln))
            s_, d_, ln_ = np.concatenate(src), np.concatenate(dst), np.concatenate(length)
            order = np.lexsort((d_, s_))  # sorted by source: the CSR layout, built once, its weights set per plan
            self._edges[m] = (s_[order], d_[order], ln_[order])
            self._indptr[m] = np.concatenate([[0], np.cumsum(np.bincount(s_, minlength=m * m))])
        return self._edges[m]

    def costs(self, grid: GroundGrid, obstacles_world: np.ndarray | None = None,
              values: np.ndarray | None = None) -> tuple[np.ndarray, float, int, float, tuple[float, float]]:
        """Per-metre cost of every route cell (inf: blocked), the unseen-ground cost per metre, the route grid's
        size in cells, its cell size (m) and the world position of its cell (0, 0)'s corner. ``values``: the
        grid's cells priced by the caller (NaN unknown), else the grid's own values."""
        k = max(1, int(round(self.cell / grid.cell)))
        m, size = grid.n // k, grid.cell * k
        self._size = size
        vals = (grid.values if values is None else values)[: m * k, : m * k].reshape(m, k, m, k)
        known = np.isfinite(vals)
        count = known.sum(axis=(1, 3))
        total = np.where(known, vals, 0.0).sum(axis=(1, 3))
        seen = count > 0
        mean = total / np.maximum(count, 1)
        # unseen ground: the freespace assumption, at the cheapest ground seen (its 10th percentile, so one odd cell
        # does not set it); nothing seen: every cell alike
        prior = float(np.percentile(mean[seen], PRIOR_PERCENTILE)) if seen.any() else 0.0
        cell_cost = np.where(seen, mean, prior)
        per_m = 1.0 + self.per_cost * np.maximum(cell_cost, 0.0)
        # the robot on a cell stands on the ground within its radius: the dearest of it prices the cell (Nav2's
        # footprint cost; docs/method.md "Routes", reading 5), so a route keeps its body off a costly patch's edge
        per_m = maximum_filter(per_m, footprint=self._footprint(size), mode="nearest")
        corner = (grid.origin[0] * grid.cell, grid.origin[1] * grid.cell)
        if obstacles_world is not None and len(obstacles_world):
            cx = corner[0] + (np.arange(m) + 0.5) * size
            cy = corner[1] + (np.arange(m) + 0.5) * size
            reach = self.reach_at(size)  # a cell whose centre is within half a cell of the radius
            gx, gy = np.meshgrid(cx, cy, indexing="ij")
            far = max(reach, self.inflation_m)
            d, _ = cKDTree(obstacles_world).query(np.stack([gx.ravel(), gy.ravel()], axis=1),
                                                  distance_upper_bound=far * (1 + 1e-12))
            d = d.reshape(m, m)  # (a cell with no point within reach: d = inf)
            # Nav2's inflation layer: past the blocked reach a cell costs 252·exp(−k·(d − reach)) cost units out to
            # the inflation radius, combined with the ground's cost by the larger (Nav2's rule for layers), so a
            # route keeps off an obstacle where there is room and the DWA can follow it (docs/method.md "Routes")
            ring = (d > reach) & (d <= far)
            inflated = np.where(ring, INSCRIBED_COST * np.exp(-self.inflation_scaling * (d - reach)), 0.0)
            per_m = np.maximum(per_m, 1.0 + self.per_cost * inflated)
            per_m[d <= reach] = np.inf
        return per_m, 1.0 + self.per_cost * max(prior, 0.0), m, size, corner

    # ---- planning ----------------------------------------------------------------------------------------
    def plan(self, grid: GroundGrid, pose: tuple[float, float, float], goal: tuple[float, float],
             obstacles_robot: np.ndarray | None = None, values: np.ndarray | None = None) -> Route:
        """The route from the robot to the goal on the grid now (the previous route's cells discounted by the
        hysteresis); ``obstacles_robot`` are (M, 2) points in the robot frame; ``values`` the grid's cells priced
        by the caller (aligned with the grid after its recentring on the robot), else its own values."""
        x, y, _ = pose
        grid.recentre(x, y)
        obstacles = to_world(obstacles_robot, pose)
        per_m, prior_m, m, size, corner = self.costs(grid, obstacles, values)
        start = self._cell_of(x, y, corner, size, m)
        if start is None:  # (the grid is centred on the robot: never)
            return self._store(Route(np.array([[goal[0], goal[1]]]), math.inf, True))
        if not np.isfinite(per_m[start]):  # an obstacle within the radius of the robot's own cell: leave it
            per_m[start] = prior_m
        src, dst, length = self._edge_list(m)
        priced = per_m.copy()  # the costs a route is reported in; the search's carry the hysteresis
        if self.route is not None and self.hysteresis > 0.0 and len(self.route.xy) > 1:
            keep = self._cells_along(self._from_robot(self.route.xy, x, y), corner, size, m)
            per_m[keep] *= 1.0 - self.hysteresis  # the previous route's cells are cheaper by the margin
        flat = per_m.ravel()
        w = length * size * 0.5 * (flat[src] + flat[dst])  # inf into or out of a blocked cell: never taken
        graph = csr_matrix((w, dst, self._indptr[m]), shape=(m * m, m * m))
        s_idx = start[0] * m + start[1]
        dist, pred = dijkstra(graph, directed=True, indices=s_idx, return_predecessors=True)
        centres = corner[0] + (np.arange(m) + 0.5) * size, corner[1] + (np.arange(m) + 0.5) * size
        gcell = self._cell_of(goal[0], goal[1], corner, size, m)
        if gcell is not None and np.isfinite(dist[gcell[0] * m + gcell[1]]):
            end, beyond, reaches = gcell[0] * m + gcell[1], 0.0, True
        else:
            ring = self._ring(m)
            cx, cy = centres[0][ring // m], centres[1][ring % m]
            total = dist[ring] + prior_m * np.hypot(goal[0] - cx, goal[1] - cy)
            if not np.isfinite(total).any():
                return self._store(Route(np.array([[x, y]]), math.inf, False))
            best = int(np.argmin(total))
            end, beyond, reaches = int(ring[best]), float(total[best] - dist[ring[best]]), False
        cells = [end]
        while cells[-1] != s_idx and pred[cells[-1]] >= 0:
            cells.append(int(pred[cells[-1]]))
        cells.reverse()
        idx = np.array(cells)
        xy = np.stack([centres[0][idx // m], centres[1][idx % m]], axis=1)
        xy[0] = (x, y)  # from the robot itself, not its cell's centre
        if reaches:
            xy[-1] = goal
        xy, cost = self.taut(xy, priced, prior_m, corner, size, m)
        return self._store(Route(xy, cost + beyond, reaches))

    def _per_m_at(self, px: np.ndarray, py: np.ndarray, per_m: np.ndarray, prior_m: float,
                  corner: tuple[float, float], size: float, m: int) -> np.ndarray:
        """Per-metre cost at world points (any shape): their cell's, the unseen cost outside the grid."""
        i = np.floor((px - corner[0]) / size).astype(np.intp)
        j = np.floor((py - corner[1]) / size).astype(np.intp)
        inside = (i >= 0) & (i < m) & (j >= 0) & (j < m)
        return np.where(inside, per_m[np.clip(i, 0, m - 1), np.clip(j, 0, m - 1)], prior_m)

    def _segment_costs(self, starts: np.ndarray, ends: np.ndarray, per_m: np.ndarray, prior_m: float,
                       corner: tuple[float, float], size: float, m: int) -> np.ndarray:
        """The cost of each straight segment starts[k] → ends[k] (``starts`` may be one point for all), sampled at
        most a quarter cell apart (trapezoids of the per-metre cost of the cells the samples fall in; inf if one is
        blocked)."""
        starts = np.broadcast_to(starts, ends.shape)
        d = ends - starts
        length = np.hypot(d[:, 0], d[:, 1])
        steps = max(1, int(math.ceil(length.max() / (0.25 * size)))) if len(length) else 1
        f = np.linspace(0.0, 1.0, steps + 1)[None, :]
        c = self._per_m_at(starts[:, 0:1] + f * d[:, 0:1], starts[:, 1:2] + f * d[:, 1:2], per_m, prior_m, corner,
                           size, m)
        return length / steps * (c.sum(axis=1) - 0.5 * (c[:, 0] + c[:, -1]))

    def taut(self, xy: np.ndarray, per_m: np.ndarray, prior_m: float, corner: tuple[float, float], size: float,
             m: int) -> tuple[np.ndarray, float]:
        """The route pulled taut (docs/method.md "Routes", reading 3) and its cost: from each kept point, straight on
        to the farthest route point whose straight segment (sampled every quarter cell, crossing no blocked cell)
        costs no more than the route's own stretch to it (its moves sampled alike; a move whose samples touch a
        blocked corner priced as the search priced it, by its two end cells). In a uniform
        corridor every 8-connected cell path of one length ties; the taut line is the one shortest among them."""
        moves = self._segment_costs(xy[:-1], xy[1:], per_m, prior_m, corner, size, m)
        touched = ~np.isfinite(moves)  # a move past a blocked cell's corner, which its quarter-cell samples touch:
        moves[touched] = self._move_costs(xy, per_m, prior_m, corner, size, m)[touched]  # priced as the search did
        if len(xy) < 3:
            return xy, float(moves.sum())
        along = np.concatenate([[0.0], np.cumsum(moves)])  # the route's own cost from its start to each point
        keep, a, total = [0], 0, 0.0
        while a < len(xy) - 1:
            rest = np.arange(a + 1, len(xy))
            line = self._segment_costs(xy[a], xy[rest], per_m, prior_m, corner, size, m)
            ok = np.isfinite(line) & (line <= (along[rest] - along[a]) * (1.0 + 1e-9) + 1e-9)
            if ok.any():
                j = int(np.flatnonzero(ok)[-1])
                total += float(line[j])
                a = int(rest[j])
            else:  # no straight segment beats the next move (one past a blocked corner): the move itself
                total += float(moves[a])
                a += 1
            keep.append(a)
        return xy[keep], total

    def _move_costs(self, pts: np.ndarray, per_m: np.ndarray, prior_m: float, corner: tuple[float, float],
                    size: float, m: int) -> np.ndarray:
        """Each segment's length times the mean per-metre cost of the cells at its two ends: the rule the search
        prices its moves by (the unseen cost outside the grid)."""
        c = self._per_m_at(pts[:, 0], pts[:, 1], per_m, prior_m, corner, size, m)
        return np.hypot(np.diff(pts[:, 0]), np.diff(pts[:, 1])) * 0.5 * (c[1:] + c[:-1])

    def _cells_along(self, pts: np.ndarray, corner: tuple[float, float], size: float,
                     m: int) -> tuple[np.ndarray, np.ndarray]:
        """The grid cells a polyline passes through (sampled at a quarter cell), as index arrays."""
        seg = np.hypot(np.diff(pts[:, 0]), np.diff(pts[:, 1]))
        steps = np.maximum(1, np.ceil(seg / (0.25 * size))).astype(int)
        k = np.repeat(np.arange(len(seg)), steps)  # the segment of every sample
        f = np.arange(len(k)) - np.repeat(np.cumsum(steps) - steps, steps)  # its index within the segment
        f = f / steps[k]
        xs = np.append(pts[k, 0] + f * (pts[k + 1, 0] - pts[k, 0]), pts[-1, 0])
        ys = np.append(pts[k, 1] + f * (pts[k + 1, 1] - pts[k, 1]), pts[-1, 1])
        i = np.floor((xs - corner[0]) / size).astype(int)
        j = np.floor((ys - corner[1]) / size).astype(int)
        ok = (i >= 0) & (i < m) & (j >= 0) & (j < m)
        return i[ok], j[ok]

    def _store(self, route: Route) -> Route:
        self.route = route
        return route

    @staticmethod
    def _from_robot(xy: np.ndarray, x: float, y: float) -> np.ndarray:
        """The route from its point nearest the robot on, starting at the robot."""
        k = int(np.argmin(np.hypot(xy[:, 0] - x, xy[:, 1] - y)))
        rest = xy[k + 1:] if k + 1 < len(xy) else xy[-1:]
        return np.vstack([[x, y], rest])

    @staticmethod
    def _cell_of(x: float, y: float, corner: tuple[float, float], size: float, m: int) -> tuple[int, int] | None:
        i, j = math.floor((x - corner[0]) / size), math.floor((y - corner[1]) / size)
        return (i, j) if 0 <= i < m and 0 <= j < m else None

    def _footprint(self, size: float) -> np.ndarray:
        """The route cells under the robot standing on the centre one: centres within the radius and half a cell."""
        reach = self.reach_at(size)
        k = int(reach // size)
        d = np.hypot(*np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1), indexing="ij")) * size
        return d <= reach + 1e-9

    @staticmethod
    @functools.cache
    def _ring(m: int) -> np.ndarray:
        """Flat indices of the grid's boundary cells."""
        i, j = np.meshgrid(np.arange(m), np.arange(m), indexing="ij")
        return ((i * m + j)[(i == 0) | (j == 0) | (i == m - 1) | (j == m - 1)]).astype(np.intp)
