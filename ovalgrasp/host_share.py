"""A frame's tabletop lift shared by the stage processes of one host.

The segmenter and the proposer are sent each frame at once. In one process they lift it once
(`geometry.shared_tabletop`); in two on one host each lifted it for itself (74 ms at 1280×720), on the same cores.
With OVALGRASP_TABLETOP_SHARE_DIR naming a folder both can write (tmpfs: /dev/shm), the first to ask lifts the
frame and writes the result there; the other waits on the frame's lock and maps the file. A file holds the depth
it was lifted from, compared in full with the caller's before use: the checksum in its name proves nothing.
`ovalgrasp up` sets the folder for the stages it starts; stages on other hosts leave it unset.
"""
from __future__ import annotations

import dataclasses
import fcntl
import json
import logging
import mmap
import os
import threading
import zlib
from pathlib import Path

import numpy as np
from prometheus_client import Counter

from .camera import Intrinsics

SHARE_DIR_VARIABLE = "OVALGRASP_TABLETOP_SHARE_DIR"
KEEP_FRAMES = 4  # lifts kept in the folder (~17 MB each at 1280×720): the frames in flight on the host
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
                self._prune()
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

    @staticmethod
    def _write(path: Path, depth: np.ndarray, intr: Intrinsics, pose: np.ndarray | None, top) -> None:
        arrays = {"depth": depth, **{k: np.ascontiguousarray(getattr(top, k)) for k in _ARRAYS
                                     if getattr(top, k) is not None}}
        layout, offset = {}, 0
        for key, a in arrays.items():
            offset = _aligned(offset)
            layout[key] = [a.dtype.str, list(a.shape), offset]
            offset += a.nbytes
        header = json.dumps({"intrinsics": dataclasses.astuple(intr),
                             "pose": None if pose is None else pose.ravel().tolist(),
                             "T_world_cam": np.asarray(top.T_world_cam, float).ravel().tolist(),
                             "table_z": float(top.table_z), "estimated_gravity": bool(top.estimated_gravity),
                             "stride": int(top.stride), "arrays": layout}).encode()
        start = _data_start(len(header))
        tmp = path.with_suffix(f".tmp{os.getpid()}-{threading.get_ident()}")
        try:
            with open(tmp, "wb") as f:
                f.write(len(header).to_bytes(_HEADER, "little") + header)
                for key, a in arrays.items():
                    f.seek(start + layout[key][2])
                    f.write(memoryview(a).cast("B"))
            os.replace(tmp, path)  # readers see a whole file or none
        finally:
            tmp.unlink(missing_ok=True)

    @staticmethod
    def _read(path: Path, depth: np.ndarray, intr: Intrinsics, pose: np.ndarray | None):
        try:
            with open(path, "rb") as f:
                mapped = mmap.mmap(f.fileno(), 0, prot=mmap.PROT_READ)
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

    def _prune(self) -> None:
        """The oldest lifts beyond `keep` go (a process that mapped one keeps its pages until it lets go)."""
        files = []
        for p in self.folder.glob("*.top"):
            try:
                files.append((p.stat().st_mtime_ns, p))
            except FileNotFoundError:  # another process pruned it meanwhile
                pass
        for _, old in sorted(files)[:-self.keep]:
            for p in (old, old.with_suffix(".lock")):
                p.unlink(missing_ok=True)


_SHARES: dict[str, HostTabletops] = {}
_SHARES_LOCK = threading.Lock()


def host_tabletops() -> HostTabletops | None:
    """The share OVALGRASP_TABLETOP_SHARE_DIR names, or None (unset: lifts stay within a process)."""
    folder = os.environ.get(SHARE_DIR_VARIABLE, "").strip()
    if not folder:
        return None
    with _SHARES_LOCK:
        if folder not in _SHARES:
            _SHARES[folder] = HostTabletops(folder)
        return _SHARES[folder]
