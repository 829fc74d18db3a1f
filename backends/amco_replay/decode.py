"""Decoded ROS messages → the numbers of an Observation (images to RGB uint8, quaternions to yaw, …).

Each function takes a rosbags message object and raises ``ValueError`` with a short reason when the
message cannot be used; the backend turns that into a DataError naming the bag and the topic.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from amco_cli.core.errors import short_repr
from amco_cli.core.files import MAX_IMAGE_PIXELS, image_size

from .spot import CONTACT_MADE, joint_index

#: Raw sensor_msgs/Image encodings replay decodes: channels, and the conversion to RGB.
IMAGE_ENCODINGS: dict[str, tuple[int, int | None]] = {
    "rgb8": (3, None),
    "bgr8": (3, cv2.COLOR_BGR2RGB),
    "mono8": (1, cv2.COLOR_GRAY2RGB),
    "8uc1": (1, cv2.COLOR_GRAY2RGB),
    "8uc3": (3, cv2.COLOR_BGR2RGB),  # OpenCV's channel order
    "rgba8": (4, cv2.COLOR_RGBA2RGB),
    "bgra8": (4, cv2.COLOR_BGRA2RGB),
}

#: CompressedImage formats (the image_transport ``format`` string contains one of these).
COMPRESSED_FORMATS = ("jpeg", "jpg", "png")


def stamp_ns(msg: object) -> int | None:
    """The header stamp of a message in ns (None without a header or with a zero stamp)."""
    header = getattr(msg, "header", None)
    if header is None:
        return None
    st = header.stamp
    ns = int(st.sec) * 1_000_000_000 + int(st.nanosec)
    return ns if ns > 0 else None


def decode_image(msg: object, msgtype: str) -> np.ndarray:
    """sensor_msgs/Image (rgb8, bgr8, mono8, …) or CompressedImage (jpeg, png) → (H, W, 3) uint8 RGB."""
    if msgtype.endswith("CompressedImage"):
        fmt = str(msg.format).lower()  # type: ignore[attr-defined]
        if fmt and not any(f in fmt for f in COMPRESSED_FORMATS):
            raise ValueError(f"unknown compressed image format {msg.format!r} (expected jpeg or png)")  # type: ignore[attr-defined]
        buf = np.asarray(msg.data, dtype=np.uint8)  # type: ignore[attr-defined]
        size = image_size(buf)
        if size is not None and size[0] * size[1] > MAX_IMAGE_PIXELS:
            raise ValueError(f"compressed image of {size[0]}×{size[1]} pixels (larger than AMCO decodes)")
        img = cv2.imdecode(buf, cv2.IMREAD_UNCHANGED) if buf.size else None
        if img is None:
            raise ValueError(f"compressed image ({msg.format or 'no format'}) does not decode")  # type: ignore[attr-defined]
        if img.dtype != np.uint8:
            raise ValueError(f"compressed image of {img.dtype} pixels (expected 8-bit)")
        if img.ndim == 2:
            return cv2.cvtColor(img, cv2.COLOR_GRAY2RGB)
        return cv2.cvtColor(img, cv2.COLOR_BGRA2RGB if img.shape[2] == 4 else cv2.COLOR_BGR2RGB)
    enc = str(msg.encoding).strip().lower()  # type: ignore[attr-defined]
    if enc not in IMAGE_ENCODINGS:
        known = ", ".join(IMAGE_ENCODINGS)
        raise ValueError(f"unknown image encoding {msg.encoding!r} (replay decodes {known})")  # type: ignore[attr-defined]
    ch, conversion = IMAGE_ENCODINGS[enc]
    h, w, step = int(msg.height), int(msg.width), int(msg.step)  # type: ignore[attr-defined]
    data = np.asarray(msg.data, dtype=np.uint8)  # type: ignore[attr-defined]
    if h <= 0 or w <= 0 or step < w * ch or data.size < h * step:
        raise ValueError(f"image of {w}×{h} {enc} with step {step} holds {data.size} bytes (truncated?)")
    pixels = data[: h * step].reshape(h, step)[:, : w * ch].reshape(h, w, ch)
    if conversion is None:
        return np.ascontiguousarray(pixels)
    return cv2.cvtColor(np.ascontiguousarray(pixels), conversion)


def finite(field: str, *values: float) -> None:
    """ValueError naming ``field`` when one of ``values`` is NaN or infinite: a replayed NaN yaw made the planner
    command v = ω = 0 for a whole log, and a NaN or inf pose a conversion traceback (issue 45)."""
    for v in values:
        if not math.isfinite(v):
            raise ValueError(f"{field} is {v} (expected a finite number)")


def joint_values(msg: object) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(indices in JOINT_NAMES, positions, velocities, efforts) of the leg joints of a JointState.

    Joints that are not legs (Spot's arm) are skipped; an empty velocity array reads as zeros; an
    empty effort array is an error (the joint loads are proprioception's core signal).
    """
    names = list(msg.name)  # type: ignore[attr-defined]
    pos = np.asarray(msg.position, dtype=float)  # type: ignore[attr-defined]
    vel = np.asarray(msg.velocity, dtype=float)  # type: ignore[attr-defined]
    eff = np.asarray(msg.effort, dtype=float)  # type: ignore[attr-defined]
    if len(pos) != len(names):
        raise ValueError(f"{len(names)} joint names but {len(pos)} positions")
    if len(eff) != len(names):
        raise ValueError(f"{len(names)} joint names but {len(eff)} efforts (joint loads are needed)")
    if len(vel) == 0:
        vel = np.zeros(len(names))
    elif len(vel) != len(names):
        raise ValueError(f"{len(names)} joint names but {len(vel)} velocities")
    idx, rows = [], []
    for k, name in enumerate(names):
        i = joint_index(str(name))
        if i is not None:
            idx.append(i)
            rows.append(k)
    for what, arr in (("position", pos), ("velocity", vel), ("effort", eff)):
        bad = next((k for k in rows if not math.isfinite(arr[k])), None)
        if bad is not None:
            finite(f"{what} of joint {short_repr(str(names[bad]), 40, quote=False)}", float(arr[bad]))
    return np.asarray(idx, dtype=int), pos[rows], vel[rows], eff[rows]


def battery_values(msg: object, msgtype: str) -> tuple[float, float] | None:
    """(current A, voltage V): summed over spot_msgs/BatteryStateArray's packs (voltage: their mean); None if empty."""
    if msgtype.endswith("BatteryStateArray"):
        packs = list(msg.battery_states)  # type: ignore[attr-defined]
        if not packs:
            return None
        current, voltage = float(sum(p.current for p in packs)), float(np.mean([p.voltage for p in packs]))
    else:
        current, voltage = float(msg.current), float(msg.voltage)  # type: ignore[attr-defined]
    finite("battery current", current)
    finite("battery voltage", voltage)
    return current, voltage


def yaw_of(q: object) -> float:
    """Heading of a geometry_msgs/Quaternion."""
    x, y, z, w = float(q.x), float(q.y), float(q.z), float(q.w)  # type: ignore[attr-defined]
    finite("orientation (quaternion)", x, y, z, w)
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def odometry_values(msg: object) -> tuple[tuple[float, float, float], float, float]:
    """((x, y, yaw), v, ω) of a nav_msgs/Odometry: its pose, and its twist (body frame)."""
    pose = msg.pose.pose  # type: ignore[attr-defined]
    twist = msg.twist.twist  # type: ignore[attr-defined]
    x, y = float(pose.position.x), float(pose.position.y)
    finite("odometry position", x, y)
    v, w = float(twist.linear.x), float(twist.angular.z)
    finite("odometry twist", v, w)
    return (x, y, yaw_of(pose.orientation)), v, w


def twist_values(msg: object, msgtype: str) -> tuple[float, float]:
    """(v, ω) of a geometry_msgs/Twist or TwistStamped."""
    tw = msg.twist if msgtype.endswith("TwistStamped") else msg  # type: ignore[attr-defined]
    v, w = float(tw.linear.x), float(tw.angular.z)
    finite("twist", v, w)
    return v, w


def imu_values(msg: object) -> tuple[np.ndarray, np.ndarray]:
    """(linear acceleration, angular velocity) of a sensor_msgs/Imu."""
    a, g = msg.linear_acceleration, msg.angular_velocity  # type: ignore[attr-defined]
    acc, gyro = np.array([a.x, a.y, a.z], dtype=float), np.array([g.x, g.y, g.z], dtype=float)
    finite("imu linear_acceleration", *acc)
    finite("imu angular_velocity", *gyro)
    return acc, gyro


def feet_values(msg: object) -> np.ndarray | None:
    """Contacts (fl, fr, hl, hr) of a spot_msgs/FootStateArray (Spot's foot order); None unless it has 4 feet."""
    states = list(msg.states)  # type: ignore[attr-defined]
    if len(states) != 4:
        return None
    return np.array([int(s.contact) == CONTACT_MADE for s in states], dtype=bool)
