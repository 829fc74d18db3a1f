"""The backend contract: what every backend (simulator, robot, log replay) offers the core.

A backend is the one place where AMCO meets a robot. The core drives it like a Gymnasium ``Env``:
``reset`` starts an episode and returns the first observation, ``step`` applies one command and
returns the next, ``close`` lets the robot go. Everything else the core reads is listed here too, so
a backend in another package can be written against this page alone (docs/backends.md):

- ``period_s``: the control period of one ``step`` (s of the backend's clock);
- ``termination()``: why the episode is over on the backend's side (a simulator's physical failure:
  ``"fallen"``, ``"stuck"``, ``"sunk"``, ``"collided"``), or None to go on;
- ``scenario_info()``: what the backend knows of the scenario it was reset to (goal, time limit, a
  layout for figures), or None;
- ``reset`` options every backend may honour (and may ignore): ``{"camera": False}`` — the caller
  reads no images (a method without vision), so a simulator need not render them; the physics and
  every other sensor must stay the same;
- exceptions from ``step``: :class:`~amco_cli.core.errors.EndOfLog` when a recorded log has ended,
  :class:`~amco_cli.core.errors.RobotError` when a real robot cannot go on (link lost, E-stop);
- ``enforces_limits``: False (the default) when the backend leaves its plugin's :class:`MotionLimits` to the
  gate ``load_backend`` puts in front of it (``core.motion_gate``: every command clipped there, once); True
  when the backend clips every command itself, also when it is made directly (a real robot: Spot), and the
  gate then lets it be.

A simulator may also implement :class:`GroundTruth`: what only a simulator knows (the terrain under
the feet, pixel labels). Evaluation and data collection may read it; no method may.

A backend package registers a :class:`BackendPlugin` under the entry-point group ``amco.backends``
(``name = "package:PLUGIN"``); the plugin names its config dataclass and its defaults, and the
config loader builds ``backend.<name>`` from them with the same validation as every other section.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from amco_cli.core.datatypes import Command, Observation

if TYPE_CHECKING:
    from amco_cli.core.config_schema import Config

GROUP = "amco.backends"


@runtime_checkable
class GroundLayout(Protocol):
    """A scenario's ground seen from above, as figures draw it (metres, odometry frame).

    ``patches`` have ``rect`` (x0, x1, y0, y1), ``material``, ``look`` (the material it looks like, or
    None), ``physics`` (overrides; non-empty when it behaves unlike its look) and ``name``;
    ``obstacles`` have ``x``, ``y``, ``radius`` and ``kind``.
    """

    bounds: tuple[float, float, float, float]
    base: str
    patches: Any
    obstacles: Any
    start: tuple[float, float, float]
    goal: tuple[float, float] | None


@dataclass(frozen=True)
class ScenarioInfo:
    """What a backend knows of a scenario: its goal, its own time limit and its layout (all optional)."""

    name: str
    goal: tuple[float, float] | None = None
    time_limit_s: float | None = None
    layout: GroundLayout | None = None
    colors: Mapping[str, tuple[int, int, int]] = field(default_factory=dict)  # material → the RGB it looks like
    extra: Mapping[str, Any] = field(default_factory=dict)
    #: s: the window over which the episode judges a freeze (runtime/freeze.py; the simulator's stuck window);
    #: None: the backend names none and no freeze is judged (a replayed log, a real robot)
    stuck_s: float | None = None


@runtime_checkable
class Backend(Protocol):
    """The contract every backend fulfils (see the module docstring for what each member means)."""

    period_s: float

    def reset(self, scenario: str | None, seed: int, options: Mapping[str, Any] | None = None) -> Observation:
        """Start an episode of ``scenario`` (None: whatever the robot or log is doing) and observe once."""
        ...

    def step(self, command: Command) -> Observation:
        """Apply ``command`` for one control period and return what the robot senses then."""
        ...

    def termination(self) -> str | None:
        """Why the episode is over from the backend's side, or None."""
        ...

    def scenario_info(self) -> ScenarioInfo | None:
        """The scenario of the last reset, if the backend knows one."""
        ...

    def close(self) -> None:
        """Stop the robot and release it; safe to call twice."""
        ...

    def __enter__(self) -> Backend: ...

    def __exit__(self, *exc: object) -> None: ...


@runtime_checkable
class GroundTruth(Protocol):
    """What only a simulator knows: ``truth()`` returns the terrain under the feet, labels, failure."""

    def truth(self) -> Any: ...


class BackendBase:
    """Defaults for the optional members of :class:`Backend`, so a new backend writes only what it has."""

    period_s: float = 0.02
    #: the backend clips every command to its plugin's limits itself (the gate skips it); False: the gate clips
    enforces_limits: bool = False

    def termination(self) -> str | None:
        """Nothing ends an episode on the backend's side unless the backend says so."""
        return None

    def scenario_info(self) -> ScenarioInfo | None:
        """No scenario knowledge by default (a robot, a log)."""
        return None

    def close(self) -> None:
        """Nothing to release by default."""

    def __enter__(self) -> BackendBase:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@dataclass(frozen=True)
class MotionLimits:
    """Hard limits of the robot a backend drives: no configuration can raise them (checked against the planner
    when the config loads and again when the backend loads; every command is clipped to ``v_max`` and
    ``omega_max`` once, by ``load_backend``'s gate or by a backend that enforces its limits itself). The
    plugin's declaration is the one place the numbers are written. ``source`` says where they come from."""

    v_max: float  # m/s, forward
    omega_max: float  # rad/s, yaw
    accel_v: float | None = None  # m/s² (None: the robot publishes none; its own controller limits it)
    accel_omega: float | None = None  # rad/s²
    source: str = ""

    def clip(self, command: Command) -> Command:
        """The command within the limits (the gait is kept)."""
        v = min(max(command.v, -self.v_max), self.v_max)
        w = min(max(command.omega, -self.omega_max), self.omega_max)
        return command if (v, w) == (command.v, command.omega) else Command(v, w, command.gait)


@dataclass(frozen=True)
class BackendPlugin:
    """What a backend package registers: how to create it, its config section and what it needs.

    ``defaults`` is the ``backend.<name>`` section as YAML data (a mapping, or a path to a YAML file);
    ``config_class`` the dataclass it is validated into (None: kept as a plain mapping). ``requires``
    lists modules that must import for the backend to work and ``extra`` the pip extra that brings
    them (``amco[spot]``), so a missing dependency is reported with the command that fixes it.
    ``scenario`` answers what the backend knows of a named scenario without starting it (for plans
    and figures), raising UsageError for a name it does not know. ``recorders`` maps a file suffix
    (``.mcap``) to a :class:`Recorder` factory for ``--record`` (its ``requires`` apply to it too);
    ``commands`` adds subcommands to ``amco`` (typer functions, e.g. ``amco spot-emulator``);
    ``limits`` are the robot's hard :class:`MotionLimits`, which the planner's settings may not exceed and
    ``load_backend``'s gate clips every command to (the one place the numbers are written).
    ``default_scenario`` is what ``amco navigate`` resets it to when neither ``--scenario`` nor
    ``scenario.name`` names one (None: the backend's own default, "whatever the robot is doing").
    ``random_scenario(seed, index)`` draws course ``index`` of ``seed`` as a scenario mapping (what a scenario YAML
    holds, with its ``name``), the same on every machine: ``amco eval scenarios --random N --seed S`` runs on
    courses 0 … N−1 of S (None: the backend draws none).
    """

    name: str
    create: Callable[[Config], Backend]
    description: str = ""
    config_class: type | None = None
    defaults: Mapping[str, Any] | str | Path | None = None
    requires: tuple[str, ...] = ()
    extra: str | None = None
    scenario: Callable[[str], ScenarioInfo] | None = None
    recorders: Mapping[str, Callable[[Path, Config], Recorder]] = field(default_factory=dict)
    commands: Mapping[str, Callable[..., Any]] = field(default_factory=dict)
    limits: MotionLimits | None = None
    default_scenario: str | None = None
    random_scenario: Callable[[int, int], dict[str, Any]] | None = None


@runtime_checkable
class Recorder(Protocol):
    """Writes a run as a log (``--record FILE``): a plugin offers one per file suffix (``.mcap``)."""

    def write(self, obs: Observation, command: Command) -> None: ...

    def close(self) -> None: ...

    def abort(self) -> None: ...
