"""Math-library threads per process. The segmenter and the proposer run side by side on the same cores (in one
process or two), and every library (OpenBLAS, OpenMP in open3d and torch, OpenCV) starts one thread per core by
default: on 2 cores that is 8+ busy threads fighting for 2. Each stage process pins them to its share instead
(bench/bench_latency.py with OVALGRASP_THREADS=1 vs unset: the figures are in the README)."""
from __future__ import annotations

import os
import sys

LIBRARY_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
# The library variables the user set before ovalgrasp loaded: theirs stand, for the libraries that load later too.
USER_SET = frozenset(name for name in LIBRARY_VARIABLES if name in os.environ)


def stage_threads() -> int:
    """OVALGRASP_THREADS, else half the cores (two compute stages share them), at least 1."""
    configured = os.environ.get("OVALGRASP_THREADS", "").strip()
    if configured:
        if not configured.isdigit() or int(configured) < 1:
            raise ValueError(f"OVALGRASP_THREADS must be a positive integer, got {configured!r}")
        return int(configured)
    return max(1, (os.cpu_count() or 1) // 2)


def set_library_defaults() -> None:
    """Each math library sizes its pool from the environment once, when it loads, and a pool started at one
    thread per core is only partly tamed later: set this process's share first (the user's own values stand).
    Run by `import ovalgrasp`, which every service does before numpy, OpenCV or open3d load."""
    try:
        n = stage_threads()
    except ValueError:
        return  # pin_threads names the bad setting when the service starts
    for name in LIBRARY_VARIABLES:
        os.environ.setdefault(name, str(n))


def pin_threads(n: int | None = None) -> int:
    """Limit this process's math-library pools to n threads: those loaded already (threadpoolctl, OpenCV, torch)
    and, through the environment, those loaded later (open3d's OpenMP, torch's first use), but for a library
    variable the user set. Returns n."""
    n = n or stage_threads()
    for name in set(LIBRARY_VARIABLES) - USER_SET:
        os.environ[name] = str(n)
    from threadpoolctl import threadpool_limits
    threadpool_limits(n)
    import cv2
    cv2.setNumThreads(n)
    if "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(n)
    return n
