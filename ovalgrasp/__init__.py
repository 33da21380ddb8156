"""OVAL-Grasp's shared library: types, wire conversions, geometry, the gripper model, service plumbing."""
from .threads import set_library_defaults

set_library_defaults()  # before numpy, OpenCV and open3d load: they read it once (bench/bench_latency.py)
