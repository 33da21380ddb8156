"""Freed buffers kept in the heap (ovalgrasp.memory), read off glibc's own accounting in real processes."""
import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHILD = """
import ovalgrasp, ctypes, json
import numpy as np
from ovalgrasp import memory

class MallInfo2(ctypes.Structure):
    _fields_ = [(name, ctypes.c_size_t) for name in
                ("arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks", "fsmblks", "uordblks", "fordblks",
                 "keepcost")]
libc = ctypes.CDLL("libc.so.6")
libc.mallinfo2.restype = MallInfo2
a = np.ones(6 * 2 ** 20)  # 48 MB: beyond the ceiling of glibc's dynamic threshold (32 MiB)
mapped = libc.mallinfo2().hblkhd
del a
print(json.dumps({"kept": not memory.USER_SET, "mapped": mapped, "free_in_heap": libc.mallinfo2().fordblks}))
"""


def _child(**env):
    out = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, check=True,
                         env={**os.environ, "PYTHONPATH": str(ROOT), **env})
    return json.loads(out.stdout)


def test_a_requests_large_buffers_come_from_the_heap_and_stay_there_when_freed():
    kept = _child()
    assert kept["kept"] and kept["mapped"] < 48 * 2 ** 20  # not mapped afresh (and faulted in page by page) …
    assert kept["free_in_heap"] >= 48 * 2 ** 20  # … and kept for the next request when freed
    glibc_own = _child(MALLOC_ARENA_MAX="8")  # the user set a MALLOC_ variable: glibc's thresholds stand
    assert not glibc_own["kept"] and glibc_own["mapped"] >= 48 * 2 ** 20
    assert glibc_own["free_in_heap"] < 48 * 2 ** 20
