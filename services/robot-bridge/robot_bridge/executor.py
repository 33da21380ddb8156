"""The one interface every executor implements, and what an execution reports."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np


@dataclass
class ExecutionResult:
    """What the robot itself can tell about an execution (no ground truth).

    success: the executor ran every phase and the gripper ended holding something (finger gap above the
    threshold after the lift); finger_gap_m: the distance between the finger pads at the end (−1 unknown);
    phase: the last phase reached (pre-grasp, approach, close, lift, hold, done); reason: '' on success."""
    success: bool
    finger_gap_m: float
    phase: str
    reason: str
    aborted: bool = False  # stopped by stop() (e-stop)


class Executor(Protocol):
    """Moves the arm: pre-grasp → approach → close → lift, checking its stop flag every control cycle."""

    name: str

    def execute(self, T_base_gl: np.ndarray, width_m: float, pre_grasp_m: float) -> ExecutionResult:
        """`T_base_gl` (4,4) the Fetch gripper_link grasp pose in base_link (approach +x, fingers ±y); `width_m`
        the expected opening. Blocks until done, failed or stopped."""
        ...

    def stop(self) -> None:
        """E-stop: abort the running execution at the next control cycle (safe to call from any thread)."""
        ...

    def reset_stop(self) -> None:
        """Clear the e-stop latch (an explicit operator action, e.g. Arm)."""
        ...
