"""Files in and out: atomic writes, run directories, images that fail with a clear message."""

from __future__ import annotations

import contextlib
import os
import re
import stat
import tempfile
from collections.abc import Iterator
from datetime import datetime
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import yaml

from amco_cli.core.errors import DataError, UsageError, short_repr

#: Bounds on any YAML AMCO reads (configs, scenarios, ellipse models, eval plans): a config is a few kB (the
#: largest shipped YAML, configs/default.yaml, is 8.6 kB and ~700 nodes), so 4 MiB, 1,000 aliases and 1,000,000
#: nodes once every alias is expanded leave room for any real file, while a "billion laughs" alias bomb is refused
#: at once — whether it spends many aliases (472 bytes) or nests a few per level inside a valid key (320 bytes,
#: 9 aliases a level, 9**9 nodes expanded): the expanded count is taken over the composed graph, not the text.
YAML_MAX_BYTES = 4 * 1024 * 1024
YAML_MAX_ALIASES = 1000
YAML_MAX_NODES = 1_000_000
#: nesting (the shipped files nest 6 levels; the composer recurses per level, so 10,000 ``[`` were a RecursionError)
YAML_MAX_DEPTH = 64
#: the characters of an integer literal (a 5,000-digit one passed Python's int-conversion limit: a ValueError; any
#: value AMCO reads — a seed, a count — has at most 20 digits)
YAML_MAX_INT_CHARS = 100


class YamlTooLarge(DataError):
    """A YAML text past one of the bounds above: refused outright, never read as plain text instead."""


class _YamlBound(yaml.YAMLError):
    pass


class _BoundedLoader(yaml.SafeLoader):
    """safe_load that refuses documents with more than YAML_MAX_ALIASES aliases (no exponential expansion)."""

    def compose_node(self, parent: object, index: object) -> object:  # type: ignore[override]
        if self.check_event(yaml.AliasEvent):
            self._aliases = getattr(self, "_aliases", 0) + 1
            if self._aliases > YAML_MAX_ALIASES:
                raise _YamlBound(f"more than {YAML_MAX_ALIASES} aliases (an alias bomb expands without bound)")
        depth = getattr(self, "_depth", 0) + 1
        if depth > YAML_MAX_DEPTH:
            mark = self.peek_event().start_mark
            raise _YamlBound(f"line {mark.line + 1}: nested deeper than {YAML_MAX_DEPTH} levels")
        self._depth = depth
        try:
            return super().compose_node(parent, index)  # type: ignore[arg-type]
        finally:
            self._depth = depth - 1

    def construct_yaml_int(self, node: yaml.ScalarNode) -> int:
        text = str(node.value)
        if len(text) > YAML_MAX_INT_CHARS:
            raise _YamlBound(f"line {node.start_mark.line + 1}: an integer of {len(text):,} characters "
                             f"(at most {YAML_MAX_INT_CHARS})")
        return super().construct_yaml_int(node)

    def compose_document(self) -> object:  # type: ignore[override]
        node = super().compose_document()
        if node is not None and expanded_nodes(node, YAML_MAX_NODES) > YAML_MAX_NODES:
            raise _YamlBound(f"more than {YAML_MAX_NODES:,} nodes once its aliases are expanded "
                                 "(an alias bomb expands without bound)")
        return node

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:  # type: ignore[override]
        """A mapping whose key is written twice is an error (PyYAML keeps the last one silently); keys brought in
        by a ``<<`` merge may still be overridden, as YAML allows."""
        if isinstance(node, yaml.MappingNode):
            seen: set = set()
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key = self.construct_object(key_node, deep=True)
                try:
                    dup = key in seen
                except TypeError:  # an unhashable key: the base constructor says so
                    break
                if dup:
                    raise yaml.constructor.ConstructorError(
                        None, None, f"key {short_repr(key, 40)} given twice in one mapping", key_node.start_mark)
                seen.add(key)
        return super().construct_mapping(node, deep=deep)


_BoundedLoader.add_constructor("tag:yaml.org,2002:int", _BoundedLoader.construct_yaml_int)


def expanded_nodes(root: yaml.Node, cap: int) -> int:
    """How many nodes ``root`` stands for once every alias is expanded: counted over the composed graph with one
    entry per distinct node (an aliased node is shared, so the walk is linear in the text), stopping past ``cap``."""
    sizes: dict[int, int] = {}

    def size(node: yaml.Node) -> int:
        known = sizes.get(id(node))
        if known is not None:
            return known
        sizes[id(node)] = 1  # a self-referencing node counts once, as the constructor builds it once
        total = 1
        if isinstance(node, yaml.SequenceNode):
            for child in node.value:
                total += size(child)
                if total > cap:
                    break
        elif isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                total += size(key) + size(value)
                if total > cap:
                    break
        sizes[id(node)] = total
        return total

    return size(root)


def load_yaml_text(text: str, where: str) -> Any:
    """YAML text → data with the safe loader, bounded in size and aliases; DataError naming ``where``."""
    if len(text) > YAML_MAX_BYTES:
        raise YamlTooLarge(f"{where}: larger than {YAML_MAX_BYTES // (1024 * 1024)} MiB: not a YAML file AMCO reads")
    try:
        return yaml.load(text, Loader=_BoundedLoader)
    except _YamlBound as exc:
        raise YamlTooLarge(f"{where}: {exc}") from None
    except RecursionError:  # a bound above should come first; never a traceback
        raise YamlTooLarge(f"{where}: nested too deeply") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f" line {mark.line + 1}:" if mark is not None else ""
        what = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise DataError(f"{where}:{line} not valid YAML ({str(what)[:120]})") from None


def _size_text(n: int) -> str:
    return f"{n // (1024 * 1024)} MiB" if n % (1024 * 1024) == 0 else f"{n // 1024} kB"


def read_bounded(path: str | Path, limit: int, what: str, *, missing: str = "file", note: str = "") -> bytes:
    """The bytes of a regular file, at most ``limit`` of them, read by what is read (a device or a pipe never
    blocks or fills memory: it is refused first); one-line DataError naming the file, ``what`` it was expected to
    be, and ``note`` (e.g. the config key that named it)."""
    path = Path(path)
    try:
        if path.is_dir():
            raise DataError(f"{path}: is a directory, expected {what}{note}")
        if not stat.S_ISREG(path.stat().st_mode):  # a device, a pipe, a socket: st_size says nothing, reads may block
            raise DataError(f"{path}: not a regular file, expected {what}{note}")
        with path.open("rb") as fh:  # bounded by what is read, not by what st_size claims
            data = fh.read(limit + 1)
    except FileNotFoundError:
        raise DataError(f"{path}: {missing} not found{note}") from None
    except OSError as exc:
        raise DataError(f"{path}: cannot read ({exc.strerror or exc}){note}") from None
    if len(data) > limit:
        raise DataError(f"{path}: larger than {_size_text(limit)}: not {what} AMCO reads{note}")
    return data


def read_yaml(path: str | Path) -> Any:
    """A YAML file → data (safe, bounded); one-line DataError for a missing, unreadable, non-UTF-8 or bad file."""
    data = read_bounded(path, YAML_MAX_BYTES, "a YAML file")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise DataError(f"{path}: not UTF-8 text (byte {exc.start})") from None
    return load_yaml_text(text, str(path))


IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".webp")


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; it replaces ``path`` only if the block succeeds."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp" + path.suffix, dir=path.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp_path, 0o666 & ~umask)  # mkstemp makes 0600 files; outputs get the usual mode
        os.replace(tmp_path, path)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def write_text(path: str | Path, text: str) -> None:
    """Write a text file atomically, as UTF-8. A file name that is not UTF-8 (Python holds its bytes as lone
    surrogates) is written escaped, ``caf\\udce9.png``, rather than failing the whole run (issue 45: costmaps on such
    a folder ended in a UnicodeEncodeError once every frame was mapped)."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(text.encode("utf-8", errors="backslashreplace"))


def write_npy(path: str | Path, array: np.ndarray) -> None:
    """Write a .npy file atomically."""
    with atomic_path(path) as tmp, tmp.open("wb") as fh:
        np.save(fh, array)


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", text).strip("-") or "run"


#: A run holds an advisory lock (flock) on this file inside its directory while it writes there, so two
#: runs on one ``--out`` (or two ``--resume`` of one eval) cannot interleave. The lock dies with its process:
#: a stale file left by a killed run locks nothing.
LOCK_NAME = ".amco.lock"
_LOCKS: dict[Path, int] = {}


def lock_run_dir(path: str | Path) -> None:
    """Take the directory's run lock; UsageError when another amco run holds it."""
    import fcntl

    path = Path(path)
    key = path.resolve()
    if key in _LOCKS:
        return
    fd = os.open(path / LOCK_NAME, os.O_CREAT | os.O_RDWR, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        raise UsageError(f"{path}: another amco run is writing there (wait for it, or choose another directory)") \
            from None
    _LOCKS[key] = fd


def unlock_run_dir(path: str | Path) -> None:
    """Release the run lock (the run is over) and remove its file."""
    path = Path(path)
    fd = _LOCKS.pop(path.resolve(), None)
    if fd is None:
        return
    with contextlib.suppress(OSError):
        (path / LOCK_NAME).unlink()
    os.close(fd)


def refuse_existing(paths: list[Path] | tuple[Path, ...], how: str = "--force replaces it") -> None:
    """Never overwrite a user's file: UsageError naming the first that exists, and how to say otherwise."""
    for path in paths:
        if Path(path).exists():
            raise UsageError(f"{path} already exists: choose another path ({how})")


def make_run_dir(root: str | Path, command: str, name: str, out: str | Path | None) -> Path:
    """A new, empty run directory, locked for this run: ``out`` if given, else ``root/command/<timestamp>_<name>``.

    An existing non-empty directory is never reused, so no earlier run is overwritten.
    """
    if out is not None:
        path = Path(out)
        if path.is_symlink():  # a link to a folder is that folder: the run is written there, and the link still leads
            try:  # to it (moving a finished run onto the link itself failed after the whole run: issue 45)
                path = path.resolve(strict=False)
            except (RuntimeError, OSError):
                raise UsageError(f"--out {out}: a symbolic link that leads nowhere (a loop)") from None
        if path.exists() and not path.is_dir():
            raise UsageError(f"--out {path}: exists and is not a directory")
        if path.exists() and any(p.name != LOCK_NAME for p in path.iterdir()):
            raise UsageError(f"--out {path}: already exists and is not empty (choose another directory)")
        if path.resolve() == Path.cwd().resolve() or not path.resolve().name:
            raise UsageError(f"--out {path}: name a new directory, not the current one")
        for parent in path.parents:
            if parent.exists() and not parent.is_dir():
                raise UsageError(f"--out {path}: {parent} is a file, not a directory")
        try:
            path.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise UsageError(f"--out {path}: cannot create it ({exc.strerror})") from None
        lock_run_dir(path)
        if any(p.name != LOCK_NAME for p in path.iterdir()):  # another run got there between the checks
            unlock_run_dir(path)
            raise UsageError(f"--out {path}: already exists and is not empty (choose another directory)")
        return path
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    base = Path(root) / command / f"{stamp}_{_slug(name or command)}"
    path, k = base, 1
    while True:
        try:
            path.mkdir(parents=True, exist_ok=False)
            lock_run_dir(path)
            return path
        except FileExistsError:
            k += 1
            path = base.with_name(f"{base.name}-{k}")


def new_stage(target: str | Path, *subdirs: str) -> Path:
    """A fresh hidden folder beside ``target`` to write a run into (``.NAME.XXXX.partial``, with ``subdirs``).

    Outputs are staged there and moved onto ``target`` by :func:`commit_stage` only when the run has
    succeeded, so a run that fails or is killed never leaves a half-written ``target``. Each stage has
    a unique name: a second run beside it never deletes the first one's stage.
    """
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    clean_stale(target.parent)
    stage = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".partial", dir=target.parent))
    lock_run_dir(stage)  # held while the run lives: a stage whose lock is free was left by a killed run
    for sub in subdirs:
        (stage / sub).mkdir(parents=True, exist_ok=True)
    return stage


#: a stage without a lock file (written before stages were locked) counts as left over once this old
STALE_UNLOCKED_S = 24 * 3600.0
#: a leftover is only ever taken once this old: a run that has just made its folder and lock file may not hold the
#: lock yet (lock_run_dir opens the file, then takes the flock), and a free lock must not be read as a dead run
STALE_MIN_AGE_S = 60.0


def _lock_is_free(lock: Path) -> bool:
    """Whether nobody holds the flock of ``lock`` (its run was killed: the kernel released it), tried without
    waiting; a held lock, even by this process's live run, is not free."""
    import fcntl

    try:
        fd = os.open(lock, os.O_RDWR)
    except OSError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        return True
    except OSError:
        return False
    finally:
        os.close(fd)  # (closing releases the trial lock)


def clean_stale(parent: str | Path) -> list[Path]:
    """Remove what killed runs left in ``parent`` (SIGKILL or a power cut, which no handler sees): hidden stages
    ``.NAME.XXXX.partial`` whose lock is free, and run directories that hold nothing but a free lock file. A live
    run's are locked and kept. Returns what was removed."""
    import shutil
    import time

    removed: list[Path] = []
    try:
        entries = list(Path(parent).iterdir())
    except OSError:
        return removed
    for p in entries:
        try:
            if not p.is_dir() or p.is_symlink():
                continue
            lock = p / LOCK_NAME
            age = time.time() - p.stat().st_mtime
            if age < STALE_MIN_AGE_S:
                continue
            if p.name.startswith(".") and p.name.endswith(".partial"):
                if _lock_is_free(lock) if lock.exists() else age > STALE_UNLOCKED_S:
                    shutil.rmtree(p, ignore_errors=True)
                    removed.append(p)
            elif [c.name for c in p.iterdir()] == [LOCK_NAME] and _lock_is_free(lock):
                lock.unlink(missing_ok=True)
                p.rmdir()
                removed.append(p)
        except OSError:
            continue
    return removed


def discard_stage(stage: Path, target: str | Path) -> None:
    """A run failed: remove its stage, and ``target`` too if it is the empty folder reserved for it."""
    import shutil

    unlock_run_dir(stage)
    shutil.rmtree(stage, ignore_errors=True)
    target = Path(target)
    unlock_run_dir(target)
    with contextlib.suppress(OSError):
        if target.is_dir() and not any(target.iterdir()):
            target.rmdir()


def commit_stage(stage: Path, target: str | Path, *, keep_lock: bool = False) -> None:
    """A run succeeded: its stage becomes ``target`` (which must be absent or the empty folder reserved).

    ``keep_lock``: the run goes on writing in ``target`` (an eval's set-up, committed before its episodes): the
    stage's lock moves with it and is held, never released between the two."""
    target = Path(target)
    unlock_run_dir(target)
    if target.is_dir():
        target.rmdir()  # the empty run directory make_run_dir reserved; a non-empty one raises
    if not keep_lock:
        unlock_run_dir(stage)  # its lock file goes; the finished run holds none
        os.replace(stage, target)
        return
    fd = _LOCKS.pop(stage.resolve(), None)
    try:
        os.replace(stage, target)
    except BaseException:
        if fd is not None:
            _LOCKS[stage.resolve()] = fd
        raise
    if fd is not None:
        _LOCKS[target.resolve()] = fd  # the same flocked file, now target's .amco.lock


def commit_files(stage: Path, moves: list[tuple[str, Path]], remove: tuple[Path, ...] = ()) -> None:
    """Move each ``stage/NAME`` onto its path and delete each of ``remove``, all or none (issue 45: a signal between
    the moves left a model's figure without the model). The stop signals are held meanwhile (a SIGTERM takes effect
    once the set is whole), and should a move fail or be interrupted (a full disk, a KeyboardInterrupt) those done
    are undone: each file replaced is put back from the stage, where it was set aside. An OSError is a one-line
    DataError naming the path."""
    from amco_cli.core.interrupts import held_stops

    done: list[tuple[Path, Path | None]] = []
    with held_stops():
        try:
            for k, (name, dest) in enumerate([*moves, *((None, p) for p in remove)]):
                backup = stage / f".replaced.{k}"
                try:
                    if dest.is_file() or dest.is_symlink():
                        os.replace(dest, backup)
                        done.append((dest, backup))
                    else:
                        done.append((dest, None))
                    if name is not None:
                        os.replace(stage / name, dest)
                except OSError as exc:
                    raise DataError(f"{dest}: cannot write ({exc.strerror or exc})") from None
        except BaseException:
            for dest, backup in reversed(done):
                with contextlib.suppress(OSError):
                    if backup is not None:
                        os.replace(backup, dest)
                    elif dest.is_file():  # a file this commit put there, where none was
                        dest.unlink()
            raise


def list_images(folder: str | Path) -> list[Path]:
    """Image files of a folder, sorted by name; a clear error if there are none."""
    folder = Path(folder)
    if not folder.is_dir():
        raise UsageError(f"{folder}: not a directory of images")
    files = sorted(p for p in folder.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES and p.is_file())
    if not files:
        raise UsageError(f"{folder}: no images found (expected {', '.join(IMAGE_SUFFIXES)})")
    return files


#: The largest image AMCO decodes: 8192 × 8192 (a 67 MP frame, beyond any robot camera's). A header that
#: claims more is refused before any pixel is allocated (a 100000² PNG header would ask for 30 GB).
MAX_IMAGE_PIXELS = 8192 * 8192


#: The largest image file AMCO reads: an uncompressed 16-bit RGBA frame of MAX_IMAGE_PIXELS, with room for its
#: header. A larger file (a sparse one of 4 GiB behind a small header) is refused before a byte is read.
MAX_IMAGE_BYTES = MAX_IMAGE_PIXELS * 8 + 1024 * 1024


def image_size(data: bytes | np.ndarray | Path) -> tuple[int, int] | None:
    """(width, height) from an encoded image's header (its bytes, or a file's path: then only the header is read)
    without decoding it (None: a format PIL cannot read)."""
    import io

    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(data if isinstance(data, Path) else io.BytesIO(bytes(data))) as im:  # lazy: the header
            return im.size
    except Image.DecompressionBombError as exc:  # PIL's own bound (~179 MP) is past ours too
        dims = re.search(r"\((\d+) pixels\)", str(exc))
        return (int(dims.group(1)) if dims else MAX_IMAGE_PIXELS + 1, 1)
    except (UnidentifiedImageError, OSError, ValueError):
        return None


def check_image_size(data: bytes | np.ndarray | Path, where: str) -> None:
    """DataError naming ``where`` when an encoded image claims more than MAX_IMAGE_PIXELS."""
    size = image_size(data)
    if size is not None and size[0] * size[1] > MAX_IMAGE_PIXELS:
        what = f"{size[0]}×{size[1]}" if size[1] > 1 else f"{size[0]}"
        raise DataError(f"{where}: image of {what} pixels is larger than AMCO decodes "
                        f"({MAX_IMAGE_PIXELS // 1_000_000} MP)")


def _decode(data: np.ndarray) -> np.ndarray | None:
    """cv2.imdecode that answers None for anything it refuses (its own size guard raises cv2.error)."""
    if not data.size:
        return None
    try:
        return cv2.imdecode(data, cv2.IMREAD_UNCHANGED)
    except cv2.error:
        return None


def _image_bytes(path: Path) -> np.ndarray:
    """An image file's bytes, once its header's size is checked (from the file: a header that claims 100000² is
    refused before the rest is read) and the file is a regular one of at most MAX_IMAGE_BYTES."""
    if not path.is_file():
        raise DataError(f"{path}: image not found")
    check_image_size(path, str(path))
    with contextlib.suppress(OSError):  # a regular file's size is known: a 4 GiB one is refused unread
        if path.stat().st_size > MAX_IMAGE_BYTES:
            raise DataError(f"{path}: larger than {_size_text(MAX_IMAGE_BYTES)}: not an image AMCO reads")
    data = np.frombuffer(read_bounded(path, MAX_IMAGE_BYTES, "an image"), dtype=np.uint8)
    check_image_size(data, str(path))  # the bytes read are those whose header was checked
    return data


def read_rgb(path: str | Path) -> np.ndarray:
    """An image as H×W×3 uint8 RGB; a corrupt or truncated file is a DataError naming it."""
    path = Path(path)
    data = _image_bytes(path)
    img = _decode(data)
    if img is None:
        raise DataError(f"{path}: cannot decode image (corrupt, truncated or not an image)")
    if img.dtype != np.uint8:
        if img.dtype == np.uint16:
            img = (img >> 8).astype(np.uint8)
        else:
            raise DataError(f"{path}: unsupported pixel type {img.dtype} (expected 8-bit)")
    if img.ndim == 2:
        return cv2.cvtColor(img, cv2.COLOR_GRAY2RGB)
    if img.shape[2] == 4:
        return cv2.cvtColor(img, cv2.COLOR_BGRA2RGB)
    return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)


def read_raw(path: str | Path) -> np.ndarray:
    """An image exactly as stored (index labels stay indices); DataError if unreadable."""
    path = Path(path)
    data = _image_bytes(path)
    img = _decode(data)
    if img is None:
        raise DataError(f"{path}: cannot decode image (corrupt, truncated or not an image)")
    if img.ndim == 3 and img.shape[2] >= 3:
        img = cv2.cvtColor(img[..., :3], cv2.COLOR_BGR2RGB)
    return img


def write_png(path: str | Path, rgb: np.ndarray) -> None:
    """Write an RGB (or single-channel) image as PNG, atomically."""
    arr = rgb if rgb.ndim == 2 else cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)
    ok, buf = cv2.imencode(".png", arr)
    if not ok:
        raise DataError(f"{path}: cannot encode PNG")
    with atomic_path(path) as tmp:
        tmp.write_bytes(buf.tobytes())
