"""A frame's tabletop lift shared by the stage processes of one host.

The segmenter and the proposer are sent each frame at once. In one process they lift it once
(`geometry.shared_tabletop`); in two on one host each lifted it for itself (74 ms at 1280×720), on the same cores.
With OVALGRASP_TABLETOP_SHARE_DIR naming a folder both can write (tmpfs: /dev/shm), the first to ask lifts the
frame and writes the result there; the other waits on the frame's lock and maps the file. A file holds the depth
it was lifted from, compared in full with the caller's before use: the checksum in its name proves nothing.
`ovalgrasp up` sets the folder for the stages it starts; stages on other hosts leave it unset.

The orchestrator writes each frame's depth and pixels there once too (`HostFrames`): its requests to stages on
this host then name the file (`SharedArray`) instead of carrying 6.4 MB at 1280×720 to each of three stages.

A writer reuses the oldest file's pages (tmpfs allocates and zeroes a new file's: writing 20 MB afresh took 16 ms,
over an existing file 4 ms), never one a process has mapped: a reader holds a shared flock on the file for as long
as its mapping lives (mmap keeps a duplicate of the descriptor), and a writer takes only a file it can lock alone.
"""
from __future__ import annotations

import dataclasses
import fcntl
import json
import logging
import mmap
import os
import re
import threading
import uuid
import zlib
from pathlib import Path

import numpy as np
from prometheus_client import Counter

from .camera import Intrinsics

SHARE_DIR_VARIABLE = "OVALGRASP_TABLETOP_SHARE_DIR"
KEEP_FRAMES = 4  # lifts kept in the folder (~17 MB each at 1280×720): the frames in flight on the host
# Frames' files kept for reuse (6.4 MB each at 1280×720): those of the requests in flight and of the stages' memos
# (a stage keeps its last two frames mapped), which no writer may take.
KEEP_SHARED_FRAMES = 8
FRAME_SUFFIX = ".frame"
_FRAME_NAME = re.compile(r"[0-9a-f]{32}\.frame")
_ARRAYS = ("pixels", "points_cam", "points_world", "height", "background", "extent")
_HEADER = 8  # bytes: the JSON header's length
_ALIGN = 16  # arrays start on this boundary: aligned for every dtype

log = logging.getLogger("ovalgrasp.host_share")
LIFTS = Counter("ovalgrasp_tabletop_lifts_total", "Frames' tabletop lifts through the host's share: lifted here "
                "and written, or mapped from another process's file", ["how"])


def _aligned(offset: int) -> int:
    return -(-offset // _ALIGN) * _ALIGN


def _data_start(header_size: int) -> int:
    """Where a file's arrays begin: after the header's length and the header, aligned (the writer's and the reader's
    one rule)."""
    return _aligned(_HEADER + header_size)


def _checksum(depth: np.ndarray, intr: Intrinsics, pose: np.ndarray | None) -> str:
    """A file name for a frame's lift: crc32 of the depth's bytes (2 ms at 1280×720; a cryptographic hash 10×
    that), of its camera and its pose."""
    head = json.dumps([dataclasses.astuple(intr), None if pose is None else pose.ravel().tolist()]).encode()
    return f"{zlib.crc32(memoryview(depth).cast('B')):08x}{zlib.crc32(head):08x}-{depth.shape[0]}x{depth.shape[1]}"


def _temporary(path: Path) -> Path:
    """Where a writer prepares `path`: a name no reader asks for and no writer's scan of the folder matches."""
    return path.with_name(f"{path.name}.tmp{os.getpid()}-{threading.get_ident()}")


def _by_age(folder: Path, suffix: str) -> list[Path]:
    """The folder's files ending in `suffix`, oldest first."""
    files = []
    for p in folder.glob(f"*{suffix}"):
        try:
            files.append((p.stat().st_mtime_ns, p))
        except FileNotFoundError:  # another process pruned or reused it meanwhile
            pass
    return [p for _, p in sorted(files)]


def _reuse(folder: Path, suffix: str, keep: int, tmp: Path) -> tuple[int, Path] | None:
    """The oldest file beyond the newest `keep - 1` that no process has mapped (nor holds locked), renamed to `tmp`
    and open for writing: (descriptor, the name it had); None when every such file is in use (or there are too
    few). Its exclusive lock is held; no other writer finds it under `tmp`."""
    for old in _by_age(folder, suffix)[:-(keep - 1) or None]:
        try:
            fd = os.open(old, os.O_RDWR)
        except FileNotFoundError:  # another writer took it meanwhile
            continue
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)  # fails while a reader maps it
            if os.stat(old).st_ino == os.fstat(fd).st_ino:  # still that file, not renamed by another writer
                os.rename(old, tmp)
                return fd, old
        except OSError:  # BlockingIOError: in use; FileNotFoundError: gone between open and stat
            pass
        os.close(fd)
    return None


def _prune(folder: Path, suffix: str, keep: int, companions: tuple[str, ...] = ()) -> None:
    """The oldest files beyond `keep` go, with their companions (same stem); there are more when all were in use
    as one was written. A process that mapped one keeps its pages until it lets go."""
    for old in _by_age(folder, suffix)[:-keep]:
        for p in (old, *(old.with_suffix(c) for c in companions)):
            p.unlink(missing_ok=True)


def _layout(arrays: dict[str, np.ndarray]) -> tuple[dict[str, int], int]:
    """Where each array's bytes go, one after another, each aligned: (offsets, their end)."""
    offsets, offset = {}, 0
    for key, a in arrays.items():
        offset = _aligned(offset)
        offsets[key] = offset
        offset += a.nbytes
    return offsets, offset


def _write_arrays(fd: int, arrays: dict[str, np.ndarray], start: int) -> dict[str, int]:
    """The arrays' bytes from `start` as `_layout` places them, the file cut after them: their offsets."""
    offsets, end = _layout(arrays)
    for key, a in arrays.items():
        os.pwrite(fd, memoryview(np.ascontiguousarray(a)).cast("B"), start + offsets[key])
    os.ftruncate(fd, start + end)  # a reused file may have been longer
    return offsets


def _map_shared(path: Path) -> mmap.mmap:
    """`path` mapped read-only with a shared lock held while the mapping lives (mmap's own duplicate of the
    descriptor): no writer reuses the file under it. FileNotFoundError, ValueError (empty) as the caller's."""
    with open(path, "rb") as f:
        fcntl.flock(f, fcntl.LOCK_SH)
        if os.stat(path).st_ino != os.fstat(f.fileno()).st_ino:  # reused for another frame before the lock
            raise FileNotFoundError(path)
        # Every page is read: mapped at once (20 MB in 2.5 ms, page by page on first touch 3.3 ms).
        return mmap.mmap(f.fileno(), 0, flags=mmap.MAP_SHARED | getattr(mmap, "MAP_POPULATE", 0),
                         prot=mmap.PROT_READ)


class HostTabletops:
    """Lifts in `folder`, one file per frame (`<checksum>.top`, with a `.lock` beside it), the last `keep`."""

    def __init__(self, folder: str | os.PathLike, keep: int = KEEP_FRAMES):
        self.folder = Path(folder)
        self.keep = keep
        self.lifted = 0  # frames this process lifted and wrote, and …
        self.mapped = 0  # … those it found written by another
        self._warned = False

    def get(self, depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray | None, compute):
        """The frame's Tabletop: mapped from the folder when a process lifted it, else `compute()`d and written.
        The folder failing (missing, full, unreadable) costs only the sharing: the lift is computed here."""
        depth = np.ascontiguousarray(depth)
        pose = None if T_world_cam is None else np.ascontiguousarray(T_world_cam, float)
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            name = _checksum(depth, intr, pose)
            path = self.folder / f"{name}.top"
            lock = os.open(self.folder / f"{name}.lock", os.O_CREAT | os.O_RDWR, 0o600)
        except OSError as exc:
            self._warn(exc)
            return compute()
        try:
            fcntl.flock(lock, fcntl.LOCK_EX)  # a process lifting this frame holds it: wait for its file
            top = self._read(path, depth, intr, pose)
            if top is not None:
                self.mapped += 1
                LIFTS.labels("mapped").inc()
                return top
            top = compute()
            self.lifted += 1
            LIFTS.labels("lifted").inc()
            try:
                self._write(path, depth, intr, pose, top)
                _prune(self.folder, ".top", self.keep, (".lock",))
            except OSError as exc:
                self._warn(exc)
            return top
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)
            os.close(lock)

    def _warn(self, exc: OSError) -> None:
        if not self._warned:
            log.warning("tabletop lifts not shared through %s (%s): each process lifts its own", self.folder, exc)
            self._warned = True

    def _write(self, path: Path, depth: np.ndarray, intr: Intrinsics, pose: np.ndarray | None, top) -> None:
        arrays = {"depth": depth, **{k: np.ascontiguousarray(getattr(top, k)) for k in _ARRAYS
                                     if getattr(top, k) is not None}}
        offsets, _ = _layout(arrays)
        layout = {key: [a.dtype.str, list(a.shape), offsets[key]] for key, a in arrays.items()}
        header = json.dumps({"intrinsics": dataclasses.astuple(intr),
                             "pose": None if pose is None else pose.ravel().tolist(),
                             "T_world_cam": np.asarray(top.T_world_cam, float).ravel().tolist(),
                             "table_z": float(top.table_z), "estimated_gravity": bool(top.estimated_gravity),
                             "stride": int(top.stride), "arrays": layout}).encode()
        tmp = _temporary(path)
        reused = _reuse(self.folder, ".top", self.keep, tmp)
        fd = None
        try:
            if reused is not None:
                fd, old = reused
                old.with_suffix(".lock").unlink(missing_ok=True)
            else:
                fd = os.open(tmp, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o600)
            os.pwrite(fd, len(header).to_bytes(_HEADER, "little") + header, 0)
            _write_arrays(fd, arrays, _data_start(len(header)))
            os.replace(tmp, path)  # readers see a whole file or none
        finally:
            if fd is not None:
                os.close(fd)
            tmp.unlink(missing_ok=True)

    @staticmethod
    def _read(path: Path, depth: np.ndarray, intr: Intrinsics, pose: np.ndarray | None):
        try:
            mapped = _map_shared(path)
        except (FileNotFoundError, ValueError):  # none yet (ValueError: an empty file)
            return None
        try:
            return HostTabletops._parse(mapped, depth, intr, pose)
        except (ValueError, KeyError, TypeError):  # not a file this version wrote whole: lifted here and replaced
            return None

    @staticmethod
    def _parse(mapped: mmap.mmap, depth: np.ndarray, intr: Intrinsics, pose: np.ndarray | None):
        from .geometry import Tabletop
        size = int.from_bytes(mapped[:_HEADER], "little")
        header = json.loads(mapped[_HEADER:_HEADER + size])
        start = _data_start(size)

        def array(key):
            dtype, shape, offset = header["arrays"][key]
            count = int(np.prod(shape))
            return np.frombuffer(mapped, np.dtype(dtype), count, start + offset).reshape(shape)  # read-only
        stored = array("depth")
        same_pose = (pose is None if header["pose"] is None
                     else pose is not None and np.array_equal(np.asarray(header["pose"]), pose.ravel()))
        if (stored.shape != depth.shape or stored.dtype != depth.dtype or Intrinsics(*header["intrinsics"]) != intr
                or not same_pose or not np.array_equal(stored.view(np.uint8), depth.view(np.uint8))):
            return None  # another frame under the same checksum: this one is lifted here and replaces it
        return Tabletop(np.asarray(header["T_world_cam"]).reshape(4, 4), header["table_z"],
                        *(array(k) for k in ("pixels", "points_cam", "points_world", "height")),
                        header["estimated_gravity"],
                        array("background") if "background" in header["arrays"] else None, header["stride"],
                        array("extent") if "extent" in header["arrays"] else None)


class SharedFrame:
    """A frame's arrays written once to a file of the share folder: its name there, each array's byte offset. The
    writer holds a shared lock on the file until `close()`, so no writer reuses it while the request reads it."""

    def __init__(self, file: str, offsets: dict[str, int], fd: int):
        self.file, self.offsets, self._fd = file, offsets, fd

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    def __del__(self):
        self.close()


class HostFrames:
    """Frames' arrays in `folder`, one file per frame (`<uuid>.frame`), for the stage processes of this host; the
    last `keep` files stay for their pages to be reused."""

    def __init__(self, folder: str | os.PathLike, keep: int = KEEP_SHARED_FRAMES):
        self.folder = Path(folder)
        self.keep = keep
        self._warned = False

    def put(self, arrays: dict[str, np.ndarray]) -> SharedFrame | None:
        """The arrays written to a new name, or None when the folder fails (then they go inline; warned once)."""
        path = self.folder / f"{uuid.uuid4().hex}{FRAME_SUFFIX}"
        tmp = _temporary(path)
        fd = None
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            reused = _reuse(self.folder, FRAME_SUFFIX, self.keep, tmp)
            fd = reused[0] if reused is not None else os.open(tmp, os.O_CREAT | os.O_EXCL | os.O_RDWR, 0o600)
            offsets = _write_arrays(fd, arrays, 0)
            fcntl.flock(fd, fcntl.LOCK_SH)  # readers may lock it too once it has its name; writers may not
            os.rename(tmp, path)
            _prune(self.folder, FRAME_SUFFIX, self.keep)
        except OSError as exc:
            if fd is not None:
                os.close(fd)
            tmp.unlink(missing_ok=True)
            if not self._warned:
                log.warning("frames not shared through %s (%s): sent inline", self.folder, exc)
                self._warned = True
            return None
        return SharedFrame(path.name, offsets, fd)


_SHARED_DTYPES = {"float32": np.float32, "uint8": np.uint8}


def shared_array(file: str, dtype: str, shape: tuple[int, ...], offset: int, field: str) -> np.ndarray:
    """A read-only array another process of this host wrote (`HostFrames.put`), mapped from this process's share
    folder. InvalidInput, naming `field`, when there is no folder, no such file, or the layout does not fit it."""
    from .errors import InvalidInput
    folder = share_folder()
    if folder is None:
        raise InvalidInput(field, f"this stage has no share folder ({SHARE_DIR_VARIABLE}): send the array inline")
    if not _FRAME_NAME.fullmatch(file):
        raise InvalidInput(field, f"file must be a name like <32 hex digits>{FRAME_SUFFIX}, got {file[:80]!r}")
    if dtype not in _SHARED_DTYPES:
        raise InvalidInput(field, f"dtype must be one of {', '.join(_SHARED_DTYPES)}, got {dtype[:20]!r}")
    if not 2 <= len(shape) <= 3 or min(shape) < 1 or offset < 0 or offset % _ALIGN:
        raise InvalidInput(field, f"shape {list(shape)} or offset {offset} is not that of an image in the file")
    try:
        mapped = _map_shared(Path(folder) / file)
    except (FileNotFoundError, ValueError):
        raise InvalidInput(field, f"no file {file} in this stage's share folder (another host's?)") from None
    count = int(np.prod(shape))
    if offset + count * np.dtype(_SHARED_DTYPES[dtype]).itemsize > len(mapped):
        raise InvalidInput(field, f"the file holds {len(mapped)} bytes, fewer than {dtype} {list(shape)} at {offset}")
    return np.frombuffer(mapped, _SHARED_DTYPES[dtype], count, offset).reshape(shape)  # read-only


_SHARES: dict[str, HostTabletops] = {}
_SHARES_LOCK = threading.Lock()


def share_folder() -> str | None:
    """The folder OVALGRASP_TABLETOP_SHARE_DIR names, or None (unset: nothing is shared between processes)."""
    return os.environ.get(SHARE_DIR_VARIABLE, "").strip() or None


def host_tabletops() -> HostTabletops | None:
    """The share of tabletop lifts in `share_folder()`, or None (unset: lifts stay within a process)."""
    folder = share_folder()
    if folder is None:
        return None
    with _SHARES_LOCK:
        if folder not in _SHARES:
            _SHARES[folder] = HostTabletops(folder)
        return _SHARES[folder]
