"""An open ROS bag (ROS 1 .bag; ROS 2 sqlite3 or mcap, as a bag directory or one storage file) through rosbags.

Topics of the configured mapping are resolved against the bag, every connection gets a type store
(the bag's own definitions when it embeds them, else the ROS distribution's standard types plus
the shipped spot_msgs), and messages come in log (receive) time order. Whatever is wrong with the
file surfaces as one-line :class:`~amco_cli.core.errors.DataError` naming the bag and, where one is
concerned, the topic.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from amco_cli.core.errors import DataError, UsageError

from .spot import spot_types

#: Message types each stream accepts.
STREAM_TYPES: dict[str, tuple[str, ...]] = {
    "image": ("sensor_msgs/msg/Image", "sensor_msgs/msg/CompressedImage"),
    "joint_states": ("sensor_msgs/msg/JointState",),
    "battery": ("spot_msgs/msg/BatteryStateArray", "sensor_msgs/msg/BatteryState"),
    "odometry": ("nav_msgs/msg/Odometry",),
    "feet": ("spot_msgs/msg/FootStateArray",),
    "imu": ("sensor_msgs/msg/Imu",),
    "cmd_vel": ("geometry_msgs/msg/Twist", "geometry_msgs/msg/TwistStamped"),
}

STORAGE_SUFFIXES = (".mcap", ".db3")


#: the most characters of a library's message quoted in one of ours (rosbags quotes a whole embedded definition)
QUOTE_MAX = 100


def one_line(exc: BaseException | str) -> str:
    """An exception's message on one line, at most QUOTE_MAX characters (issue 45 fuzz: an embedded definition that
    did not parse was quoted whole, a message of kilobytes)."""
    text = " ".join(str(exc).split())
    if len(text) > QUOTE_MAX:
        text = text[: QUOTE_MAX - 1] + "…"
    return text or type(exc).__name__


@dataclass
class Stream:
    """One configured stream resolved in the bag: its topic, type and connections."""

    key: str
    topic: str
    msgtype: str
    connections: list = field(default_factory=list)


def _ckey(conn: object) -> tuple:
    return (conn.id, conn.topic, conn.msgtype)  # type: ignore[attr-defined]


def _normalize(topic: str) -> str:
    return topic.strip().strip("/")


def _candidates(key: str, name: str) -> list[str]:
    """Topic names tried for a configured name: the name, and for the camera its compressed siblings."""
    n = _normalize(name)
    out = [n]
    if key == "image" and not n.endswith("compressed"):
        out.append(f"{n}/compressed")
        if n.endswith("/image"):
            out.append(n[: -len("/image")] + "/compressed")
    return out


class BagLog:
    """A recorded bag opened for replay: ``open``, ``messages``, ``decode``, ``close``."""

    def __init__(self, path: str | Path, topics: dict[str, str | None], required: tuple[str, ...]) -> None:
        self.path = Path(path).expanduser()
        self.topics = topics
        self.required = required
        self.reader = None
        self.ros1 = False
        self.streams: dict[str, Stream] = {}
        self.start_ns = 0
        self.end_ns: int | None = None  # just after the last message (rosbags' end_time); None: unknown
        self._by_conn: dict[tuple, tuple[Stream, object]] = {}

    # ---- opening -----------------------------------------------------------------------------
    def _storage_path(self) -> Path:
        p = self.path
        if not p.exists():
            raise UsageError(f"backend.replay.path: {p}: no such bag (file or ROS 2 bag directory)")
        if p.is_dir():
            if (p / "metadata.yaml").is_file():
                return p
            files = [f for f in sorted(p.iterdir()) if f.suffix in STORAGE_SUFFIXES]
            if len(files) == 1:
                if not files[0].is_file():
                    raise DataError(f"backend.replay.path: {files[0]}: not a regular file (expected a ROS bag)")
                return files[0]
            raise DataError(f"{p}: not a ROS 2 bag (no metadata.yaml and {len(files)} .mcap/.db3 files)")
        if p.suffix in (".bag", *STORAGE_SUFFIXES):
            if not p.is_file():  # a FIFO or a device: opening it blocks or reads without end (issue 45: a hang)
                raise DataError(f"backend.replay.path: {p}: not a regular file (expected a ROS bag)")
            return p
        raise DataError(f"{p}: not a ROS bag (expected a ROS 1 .bag, a ROS 2 .mcap or .db3, or a bag directory)")

    def open(self) -> BagLog:
        """Open the bag, resolve the topics and prepare a deserializer for every connection used."""
        from rosbags.rosbag1 import Reader as Reader1
        from rosbags.rosbag2 import Reader as Reader2

        storage = self._storage_path()
        self.ros1 = storage.suffix == ".bag"
        try:
            reader = Reader1(storage) if self.ros1 else Reader2(storage)
            reader.open()
        except Exception as exc:  # rosbags, sqlite (apsw), yaml, OS errors: all mean the same to a user
            raise DataError(f"{self.path}: cannot read the bag, truncated or corrupt? ({one_line(exc)})") from None
        self.reader = reader
        try:
            self._resolve()
            start = int(reader.start_time)
            self.start_ns = start if 0 < start < 2**63 - 1 else 0
            end = int(reader.end_time)
            self.end_ns = end if self.start_ns < end < 2**63 else None
        except BaseException:
            self.close()
            raise
        return self

    def _bag_topics(self) -> dict[str, list]:
        topics: dict[str, list] = {}
        for conn in self.reader.connections:  # type: ignore[union-attr]
            topics.setdefault(conn.topic, []).append(conn)
        return topics

    def _find(self, key: str, name: str, bag: dict[str, list]) -> str | None:
        by_norm = {_normalize(t): t for t in bag}
        for cand in _candidates(key, name):
            if cand in by_norm:
                return by_norm[cand]
            under = sorted({t for n, t in by_norm.items() if n.endswith("/" + cand)})
            if len(under) == 1:
                return under[0]
            if len(under) > 1:
                raise DataError(f"{self.path}: topic '{name}' is ambiguous in the bag ({', '.join(under)}); "
                                f"set backend.replay.topics.{key} to one of them")
        return None

    def _resolve(self) -> None:
        bag = self._bag_topics()
        fallback = None
        for key, name in self.topics.items():
            if not name:
                continue
            topic = self._find(key, name, bag)
            if topic is None:
                if key in self.required:
                    listed = ", ".join(sorted(bag)) or "none"
                    raise DataError(f"{self.path}: topic '{name}' (backend.replay.topics.{key}) is not in the bag "
                                    f"(topics: {listed})")
                continue
            conns = bag[topic]
            stores = []
            for conn in conns:  # first: can the bag be read at all (definitions embedded or registered)?
                store = self._store_for(conn)
                if store is None:
                    if fallback is None:
                        fallback = self._fallback_store()
                    if conn.msgtype not in fallback.fielddefs:
                        raise DataError(f"{self.path}: topic '{topic}': the bag has no definition of {conn.msgtype} "
                                        "and no registered type provides one")
                    store = fallback
                stores.append(store)
            msgtype = conns[0].msgtype
            if msgtype not in STREAM_TYPES[key] or any(c.msgtype != msgtype for c in conns):
                types = ", ".join(sorted({c.msgtype for c in conns}))
                raise DataError(f"{self.path}: topic '{topic}' has type {types}; "
                                f"backend.replay.topics.{key} expects {' or '.join(STREAM_TYPES[key])}")
            stream = Stream(key, topic, msgtype, conns)
            for conn, store in zip(conns, stores, strict=True):
                self._by_conn[_ckey(conn)] = (stream, store)
            self.streams[key] = stream

    def _store_for(self, conn: object):
        """A type store from the connection's embedded definition (None: the bag does not embed one)."""
        from rosbags.interfaces import MessageDefinitionFormat
        from rosbags.typesys import Stores, get_types_from_idl, get_types_from_msg, get_typestore

        msgdef = conn.msgdef  # type: ignore[attr-defined]
        if msgdef.format == MessageDefinitionFormat.NONE or not msgdef.data.strip():
            return None
        try:
            if msgdef.format == MessageDefinitionFormat.MSG:
                typs = get_types_from_msg(msgdef.data, conn.msgtype)  # type: ignore[attr-defined]
            else:
                sep = "=" * 80 + "\n"
                typs = {}
                parts = msgdef.data.split(sep)[1:] if msgdef.data.startswith(f"{sep}IDL: ") else [msgdef.data]
                for part in parts:
                    typs.update(get_types_from_idl(part.split("\n", 1)[1] if part.startswith("IDL: ") else part))
            store = get_typestore(Stores.EMPTY)
            store.register(typs)
        except Exception as exc:
            raise DataError(f"{self.path}: topic '{conn.topic}': its embedded definition of {conn.msgtype} "  # type: ignore[attr-defined]
                            f"cannot be parsed ({one_line(exc)})") from None
        return store

    def _fallback_store(self):
        """Standard types of the driver's distribution (ROS 1 Noetic, ROS 2 Humble) and the shipped spot_msgs."""
        from rosbags.typesys import Stores, get_typestore

        store = get_typestore(Stores.ROS1_NOETIC if self.ros1 else Stores.ROS2_HUMBLE)
        store.register(spot_types(self.ros1))
        return store

    # ---- reading -----------------------------------------------------------------------------
    def messages(self, start_ns: int | None = None) -> Iterator[tuple[Stream, int, object, bytes]]:
        """(stream, log time ns, connection, raw bytes) of the resolved streams, in log time order."""
        conns = [c for s in self.streams.values() for c in s.connections]
        if not conns:
            return
        names = ", ".join(sorted(s.topic for s in self.streams.values()))
        try:
            for conn, log_ns, raw in self.reader.messages(connections=conns, start=start_ns):  # type: ignore[union-attr]
                yield self._by_conn[_ckey(conn)][0], int(log_ns), conn, raw
        except DataError:
            raise
        except Exception as exc:
            raise DataError(f"{self.path}: truncated or corrupt while reading {names} ({one_line(exc)})") from None

    def decode(self, conn: object, raw: bytes, log_ns: int) -> object:
        """The message object of one raw message (a DataError naming the topic when it does not decode)."""
        stream, store = self._by_conn[_ckey(conn)]
        try:
            if self.ros1:
                return store.deserialize_ros1(raw, stream.msgtype)  # type: ignore[attr-defined]
            return store.deserialize_cdr(raw, stream.msgtype)  # type: ignore[attr-defined]
        except Exception as exc:
            t = (log_ns - self.start_ns) / 1e9
            raise DataError(f"{self.path}: topic '{stream.topic}': message at t={t:.3f} s does not decode as "
                            f"{stream.msgtype}, corrupt? ({one_line(exc)})") from None

    def close(self) -> None:
        """Release the file."""
        reader, self.reader = self.reader, None
        if reader is not None:
            try:
                reader.close()
            except Exception:
                pass
