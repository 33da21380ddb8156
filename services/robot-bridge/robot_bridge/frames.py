"""A captured RGB-D frame and the source interface (the ROS node's latest pair, or the simulated camera)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np


@dataclass
class Frame:
    rgb: np.ndarray  # (H,W,3) uint8 RGB
    depth: np.ndarray  # (H,W) float32 metres, 0 = no reading, registered to rgb
    intrinsics: dict  # fx, fy, cx, cy, width, height (pixels)
    T_base_cam: np.ndarray  # (4,4) optical camera → base_link (z up): sent to the orchestrator as T_world_cam
    frame_id: str  # unique per capture (e.g. the ROS stamp), recorded with each attempt
    stamp: float  # seconds
    camera_frame: str = "head_camera_rgb_optical_frame"


class FrameSource(Protocol):
    def capture(self) -> Frame:
        """A fresh frame taken after the call began (never one from before a failed attempt)."""
        ...
