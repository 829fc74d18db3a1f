"""The freeze rule (issue 42): an episode ends ``frozen`` when, for the stuck window, the planner commands the robot
to stand, the robot neither gains on the goal nor turns, and yet the arcs the planner sampled are mostly not all
blocked by obstacles.

It is judged from the commands and the pose at each new observation, the way the simulator's ``stuck`` rule judges
commanded motion without progress; the two are disjoint (``stuck`` needs a mean command above 0.1 m/s, a freeze
every command below :data:`V_FROZEN`). The thresholds, and why:

- :data:`V_FROZEN` 0.02 m/s: under a quarter of the slowest gait's top speed (the crawl's 0.09 m/s, the static
  walk's); over the scenarios' 10 s window it covers at most 0.2 m, under the robot's radius (0.35 m). Starting from
  rest the DWA passes it within two control steps (its window grows by accel_v·period = 0.01 m/s a step), so only
  a planner that keeps choosing to stand stays below it for a whole window.
- :data:`PROGRESS_M` 0.10 m toward the goal over the window: above the trunk's sway within a gait cycle (a few cm)
  and the odometry's jitter, below what any commanded motion that counts covers in the window.
- :data:`TURN_RAD` 0.2 rad (≈ 11°) of net heading change over the window: turning on the spot at the rotate rule's
  ω_max (0.2 rad/s) covers 2 rad in 10 s, so a robot turning onto its route is never frozen; the dithering yaw rate
  of the freeze reported in issue 42 (≈ 0.003 rad/s) covers 0.03 rad.
- "no obstacle blocks every arc" is the planner's own obstacle term: at most of the window's steps where the DWA ran,
  some sampled arc was collision-free (``Decision.feasible > 0``); a robot whose every arc collides at more than
  :data:`BLOCKED_SHARE` of them is boxed in — blocked, not frozen. A step where the rotate rule turned instead of the
  DWA counts as open (the route it turns to was planned around the obstacles). Until 2026-12-24 (the freeze hunt's
  pass 4) a single blocked step restarted the window, and a robot dithering at an obstacle's edge was never frozen:
  GA-Nav on random-0-014 stood 51 s at (4.45, −0.12), its DWA open at 725 of 751 steps, blocked at 26, about one
  every 0.5–2 s, each restarting the window (docs/results/freeze-hunt/ "Pass 4").
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

#: m/s: every command of the window slower than this (see the module docstring for each threshold's reason)
V_FROZEN = 0.02
#: m: less progress toward the goal than this over the window
PROGRESS_M = 0.10
#: rad: less net heading change than this over the window
TURN_RAD = 0.2
#: a window whose DWA steps had every arc blocked more often than this share is boxed in, not frozen: a majority,
#: because a robot at an obstacle's edge meets a blocked step now and then (1 in 29 at random-0-014) and one boxed in
#: meets them at every step
BLOCKED_SHARE = 0.5


@dataclass
class FreezeWatch:
    """Judges the freeze rule over a trailing window of ``window_s`` seconds, one observation at a time (O(1)
    amortized per step: a deque of the window's (t, distance to goal, unwrapped yaw))."""

    window_s: float
    #: the present run of slow steps, trimmed to the window: (t, distance to goal, unwrapped yaw, 1 if every arc of
    #: the DWA collided there, 0 if one was free, None where the rotate rule turned)
    _trail: deque[tuple[float, float, float, int | None]] = field(default_factory=deque)
    _yaw: float | None = None  # unwrapped yaw of the last sample
    _raw: float = 0.0
    _blocked: int = 0  # blocked steps in the trail
    _planned: int = 0  # steps in the trail where the DWA ran

    def add(self, t: float, v: float, distance_m: float, yaw: float, feasible: int | None) -> bool:
        """One step: the command's speed ``v``, the distance to the goal, the pose's yaw and the DWA's collision-free
        samples (None: the rotate rule turned). True when the robot is frozen as of this step."""
        if self._yaw is None:
            self._yaw = yaw
        else:
            self._yaw += (yaw - self._raw + math.pi) % (2.0 * math.pi) - math.pi
        self._raw = yaw
        if abs(v) >= V_FROZEN:
            self._trail.clear()
            self._blocked = self._planned = 0
            return False
        blocked = None if feasible is None else int(feasible == 0)
        self._trail.append((t, distance_m, self._yaw, blocked))
        self._count(blocked, +1)
        while len(self._trail) > 1 and self._trail[1][0] <= t - self.window_s + 1e-9:
            self._count(self._trail.popleft()[3], -1)  # the first sample kept is the last one at or before t − window
        t0, d0, yaw0, _ = self._trail[0]
        if t - t0 < self.window_s - 1e-9:  # the run of slow steps is shorter than the window
            return False
        if self._blocked > BLOCKED_SHARE * self._planned:  # boxed in: blocked, not frozen
            return False
        return d0 - distance_m < PROGRESS_M and abs(self._yaw - yaw0) < TURN_RAD

    def _count(self, blocked: int | None, sign: int) -> None:
        if blocked is not None:
            self._planned += sign
            self._blocked += sign * blocked
