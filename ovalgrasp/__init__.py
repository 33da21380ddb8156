"""OVAL-Grasp's shared library: types, wire conversions, geometry, the gripper model, service plumbing."""
from .memory import keep_freed_memory
from .threads import set_library_defaults

set_library_defaults()  # before numpy, OpenCV and open3d load: they read it once (bench/bench_latency.py)
keep_freed_memory()  # a request's buffers reused, not faulted in afresh (ovalgrasp.memory)
