"""The tabletop lift shared by the stage processes of one host (ovalgrasp.host_share), with real processes."""
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ovalgrasp import host_share
from ovalgrasp.contracts import warm_up_frame
from ovalgrasp.geometry import lift_tabletop
from ovalgrasp.host_share import SHARE_DIR_VARIABLE, HostTabletops

ROOT = Path(__file__).resolve().parents[1]
FIELDS = ("pixels", "points_cam", "points_world", "height", "background", "extent", "T_world_cam")

# A stage process: lifts the saved frame through geometry.shared_tabletop, as the segmenter and the proposer do.
CHILD = """
import ovalgrasp, json, pickle, sys
import numpy as np
import pytest
from ovalgrasp.geometry import shared_tabletop
from ovalgrasp.host_share import host_tabletops
depth = np.load(sys.argv[1])
intr = pickle.load(open(sys.argv[2], "rb"))
top = shared_tabletop(depth, intr)
share = host_tabletops()
print(json.dumps({"lifted": share.lifted, "mapped": share.mapped,
                  "sums": [float(np.nansum(getattr(top, k))) for k in %r]}))
""" % (FIELDS,)


def _same(a, b):
    for k in FIELDS:
        x, y = getattr(a, k), getattr(b, k)
        assert (x is None and y is None) or np.array_equal(x, y, equal_nan=True), k
    assert (a.table_z, a.stride, a.estimated_gravity) == (b.table_z, b.stride, b.estimated_gravity)


def test_two_processes_on_one_host_lift_a_frame_once(tmp_path):
    import pickle
    frame = warm_up_frame()
    np.save(tmp_path / "depth.npy", frame.depth)
    pickle.dump(frame.intrinsics, open(tmp_path / "intr.pkl", "wb"))
    env = {**os.environ, SHARE_DIR_VARIABLE: str(tmp_path / "share"),
           "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    children = [subprocess.Popen([sys.executable, "-c", CHILD, str(tmp_path / "depth.npy"), str(tmp_path / "intr.pkl")],
                                 stdout=subprocess.PIPE, env=env, text=True) for _ in range(2)]  # side by side
    answers = [json.loads(c.communicate(timeout=120)[0]) for c in children]
    assert sorted((a["lifted"], a["mapped"]) for a in answers) == [(0, 1), (1, 0)]
    ref = lift_tabletop(frame.depth, frame.intrinsics)
    expected = [float(np.nansum(getattr(ref, k))) for k in FIELDS]
    assert answers[0]["sums"] == answers[1]["sums"] == expected


def test_a_mapped_lift_is_the_lift_read_only(tmp_path):
    frame = warm_up_frame()
    share = HostTabletops(tmp_path)
    share.get(frame.depth, frame.intrinsics, None, lambda: lift_tabletop(frame.depth, frame.intrinsics))
    mapped = share.get(frame.depth.copy(), frame.intrinsics, None, lambda: 1 / 0)  # not lifted again
    assert (share.lifted, share.mapped) == (1, 1)
    _same(mapped, lift_tabletop(frame.depth, frame.intrinsics))
    assert not mapped.points_world.flags.writeable


def test_another_frame_under_the_same_file_name_is_lifted_not_taken(tmp_path, monkeypatch):
    monkeypatch.setattr(host_share, "_checksum", lambda *args: "same")  # two frames colliding
    frame = warm_up_frame()
    other = frame.depth.copy()
    other[100:140, 140:180] -= 0.03  # the box 3 cm taller
    share = HostTabletops(tmp_path)
    share.get(frame.depth, frame.intrinsics, None, lambda: lift_tabletop(frame.depth, frame.intrinsics))
    top = share.get(other, frame.intrinsics, None, lambda: lift_tabletop(other, frame.intrinsics))
    assert (share.lifted, share.mapped) == (2, 0)
    _same(top, lift_tabletop(other, frame.intrinsics))
    # nor another camera or pose for the same depth
    shifted = frame.intrinsics.__class__(**{**frame.intrinsics.__dict__, "cx": frame.intrinsics.cx + 1})
    share.get(frame.depth, shifted, None, lambda: lift_tabletop(frame.depth, shifted))
    share.get(frame.depth, shifted, np.eye(4), lambda: lift_tabletop(frame.depth, shifted, np.eye(4)))
    assert (share.lifted, share.mapped) == (4, 0)


def test_the_folder_keeps_the_last_frames(tmp_path):
    frame = warm_up_frame()
    share = HostTabletops(tmp_path, keep=2)
    for k in range(4):
        depth = frame.depth + np.float32(0.001 * k)
        share.get(depth, frame.intrinsics, None, lambda: lift_tabletop(depth, frame.intrinsics))
    assert len(list(tmp_path.glob("*.top"))) == 2 and len(list(tmp_path.glob("*.lock"))) == 2
    assert not list(tmp_path.glob("*.tmp*"))


def test_a_folder_that_cannot_be_written_only_costs_the_sharing(tmp_path, caplog):
    frame = warm_up_frame()
    (tmp_path / "a-file").write_text("")
    share = HostTabletops(tmp_path / "a-file")  # a file where the folder should be
    top = share.get(frame.depth, frame.intrinsics, None, lambda: lift_tabletop(frame.depth, frame.intrinsics))
    _same(top, lift_tabletop(frame.depth, frame.intrinsics))
    assert "not shared" in caplog.text


def test_a_file_this_version_did_not_write_whole_is_lifted_again_and_replaced(tmp_path, monkeypatch):
    monkeypatch.setattr(host_share, "_checksum", lambda *args: "same")
    frame = warm_up_frame()
    share = HostTabletops(tmp_path)
    for junk in (b"\x05\x00\x00\x00\x00\x00\x00\x00{\"a\":", b"\x02\x00\x00\x00\x00\x00\x00\x00{}",
                 (30).to_bytes(8, "little") + b'{"arrays": {"depth": [1, 2]}}'):  # cut short, an old layout
        (tmp_path / "same.top").write_bytes(junk)
        top = share.get(frame.depth, frame.intrinsics, None, lambda: lift_tabletop(frame.depth, frame.intrinsics))
        _same(top, lift_tabletop(frame.depth, frame.intrinsics))
    assert (share.lifted, share.mapped) == (3, 0)
    assert share.get(frame.depth, frame.intrinsics, None, lambda: 1 / 0) is not None  # the replacement is read


def test_a_writer_reuses_old_files_but_never_one_that_is_mapped(tmp_path):
    frame = warm_up_frame()
    share, reader = HostTabletops(tmp_path, keep=2), HostTabletops(tmp_path)
    depths = [frame.depth + np.float32(0.001 * k) for k in range(5)]

    def lift(k):  # the inode of the file frame k went to (the newest)
        share.get(depths[k], frame.intrinsics, None, lambda: lift_tabletop(depths[k], frame.intrinsics))
        return max((p.stat().st_mtime_ns, p.stat().st_ino) for p in tmp_path.glob("*.top"))[1]
    inodes = [lift(0), lift(1)]
    held = reader.get(depths[0], frame.intrinsics, None, lambda: 1 / 0)  # frame 0 mapped
    inodes.append(lift(2))
    assert inodes[2] not in inodes[:2]  # frame 0's file was the oldest, but mapped: a new one
    _same(held, lift_tabletop(depths[0], frame.intrinsics))  # and the mapping reads what it read
    inodes.append(lift(3))
    assert inodes[3] == inodes[1]  # frame 1's file, mapped by none, holds frame 3 now
    _same(reader.get(depths[3], frame.intrinsics, None, lambda: 1 / 0), lift_tabletop(depths[3], frame.intrinsics))
    inodes.append(lift(4))  # that mapping went with its Tabletop: frame 2's file, the oldest, is reused
    assert inodes[4] == inodes[2]
    assert len(list(tmp_path.glob("*.top"))) == 2 and not list(tmp_path.glob("*.tmp*"))


def test_a_frames_file_is_reused_only_once_no_request_holds_it_and_no_stage_maps_it(tmp_path, monkeypatch):
    from ovalgrasp.host_share import HostFrames, shared_array
    monkeypatch.setenv(SHARE_DIR_VARIABLE, str(tmp_path))
    frames = HostFrames(tmp_path, keep=2)
    depths = [np.full((48, 64), 0.5 + k, np.float32) for k in range(5)]
    shared, inodes = [], []

    def put(k):
        shared.append(frames.put({"depth": depths[k]}))
        inodes.append((tmp_path / shared[k].file).stat().st_ino)
    put(0), put(1)
    mapped = shared_array(shared[0].file, "float32", (48, 64), shared[0].offsets["depth"], "depth.shared")
    shared[0].close()  # frame 0's request is done, but a stage still maps its file
    put(2)
    assert inodes[2] not in inodes[:2] and np.array_equal(mapped, depths[0])  # nothing free: a new file
    shared[1].close()
    put(3)
    assert inodes[3] == inodes[1]  # frame 1's file: neither held nor mapped
    put(4)  # frames 2 and 3 held by their requests: a new file
    assert inodes[4] not in inodes[2:4]
    assert np.array_equal(shared_array(shared[3].file, "float32", (48, 64), 0, "d"), depths[3])
    assert len(list(tmp_path.glob("*.frame"))) == 2 and not list(tmp_path.glob("*.tmp*"))


def test_a_reader_that_opened_a_file_just_before_a_writer_reused_it_finds_no_file(tmp_path, monkeypatch):
    """Opened by its old name, locked only after another frame went into it: not that frame's."""
    from ovalgrasp.errors import InvalidInput
    from ovalgrasp.host_share import HostFrames, shared_array
    monkeypatch.setenv(SHARE_DIR_VARIABLE, str(tmp_path))
    frames = HostFrames(tmp_path, keep=2)
    old = frames.put({"depth": np.zeros((8, 8), np.float32)})
    frames.put({"depth": np.ones((8, 8), np.float32)}).close()
    old.close()  # its request is done: the oldest file is free to reuse
    flock, reused = host_share.fcntl.flock, []

    def reuse_first(fd, operation):  # the reader's first lock waits on a writer that takes its file meanwhile
        if operation == host_share.fcntl.LOCK_SH and not reused:
            reused.append(None)  # once (the writer locks too)
            reused[0] = frames.put({"depth": np.full((8, 8), 2, np.float32)})
        return flock(fd, operation)
    monkeypatch.setattr(host_share.fcntl, "flock", reuse_first)
    with pytest.raises(InvalidInput) as err:
        shared_array(old.file, "float32", (8, 8), 0, "depth.shared")
    assert "no file" in err.value.problem
    assert (tmp_path / reused[0].file).exists() and not (tmp_path / old.file).exists()  # the old file, renamed
