"""Replay of recorded ROS 1 / ROS 2 bags through rosbags (optional extra ``replay``)."""

from __future__ import annotations

from amco_cli.errors import NotImplementedYet

STATUS = "not implemented yet (issue 8)"


def create(config: object) -> object:
    """The replay backend; not built yet."""
    raise NotImplementedYet("the replay backend", "issue 8")
