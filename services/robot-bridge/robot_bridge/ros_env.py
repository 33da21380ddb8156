"""Makes Debian's ROS1 Python packages (rospy, tf2_ros, the message modules) importable from the project's venv.

Debian installs them for the system Python (/usr/lib/python3/dist-packages, the same 3.11 minor as the venv).
The folder is appended to the END of sys.path, and only when the ROS node is imported, so the venv's own
packages (numpy, yaml, ...) keep winning and nothing else in the project sees ROS. On the robot (ROS Noetic)
ROS_DISTRO / PYTHONPATH already point at /opt/ros/noetic, which is left alone."""
from __future__ import annotations

import os
import sys

DEBIAN_DIST_PACKAGES = "/usr/lib/python3/dist-packages"


def setup() -> None:
    extra = os.environ.get("OVALGRASP_ROS_PYTHONPATH", DEBIAN_DIST_PACKAGES)
    for path in extra.split(os.pathsep):
        if path and os.path.isdir(path) and path not in sys.path:
            sys.path.append(path)
    try:
        import rospy  # noqa: F401
    except ImportError as exc:
        raise ImportError(f"robot_bridge's ROS node needs rospy ({exc}): on Debian `apt-get install ros-core "
                          "python3-rospy python3-tf2-ros python3-sensor-msgs python3-geometry-msgs "
                          "python3-visualization-msgs python3-std-msgs` (scripts/setup.sh --test does), on the robot "
                          "source /opt/ros/noetic/setup.bash") from exc
