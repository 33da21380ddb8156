"""The C heap of each process: large buffers freed are kept for the next request instead of given back to the kernel.

glibc hands allocations above a threshold (128 KiB, raised as big blocks are freed) straight to mmap and unmaps them
when freed, and trims the heap's free top; a stage then faults in every page of a request's buffers afresh (the
message, the depth copies, the masks: ~3 000 page faults per 1280×720 score request, ~30–60 ms of CPU on a VM,
against ~270 in a process that computes the same arrays without the wire). With the thresholds fixed high the
freed blocks stay in the heap and are reused. A process whose user set any MALLOC_* variable keeps glibc's own
behaviour; other C libraries (musl) are left alone.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os

M_TRIM_THRESHOLD, M_TOP_PAD, M_MMAP_THRESHOLD = -1, -2, -3  # glibc's mallopt parameters (malloc.h)
MMAP_THRESHOLD = 512 * 2 ** 20  # blocks below this come from the heap and are reused (a frame's arrays: ~7 MB)
TRIM_THRESHOLD = 1024 * 2 ** 20  # the heap's free top is kept up to this
TOP_PAD = 64 * 2 ** 20  # the heap grows by at least this at a time
USER_SET = any(name.startswith("MALLOC_") for name in os.environ)


def keep_freed_memory() -> bool:
    """Fix glibc's thresholds as above (once per process, at `import ovalgrasp`); False where it is not glibc or the
    user set MALLOC_* variables."""
    if USER_SET:
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes, mallopt.restype = [ctypes.c_int, ctypes.c_int], ctypes.c_int
    return all(mallopt(param, value) == 1 for param, value in
               ((M_MMAP_THRESHOLD, MMAP_THRESHOLD), (M_TRIM_THRESHOLD, TRIM_THRESHOLD), (M_TOP_PAD, TOP_PAD)))
