"""Domain types shared by the stages (numpy arrays, camera frame, metres)."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .camera import Intrinsics


@dataclass
class Frame:
    rgb: np.ndarray  # (H,W,3) uint8
    depth: np.ndarray  # (H,W) float32 metres, 0 = no reading
    intrinsics: Intrinsics
    T_world_cam: np.ndarray | None = None  # (4,4) optical camera → gravity-aligned world (z up)


@dataclass(frozen=True)
class Decomposition:
    object: str
    desirable: tuple[str, ...]
    undesirable: tuple[str, ...]
    attributes: tuple[str, ...] = ()  # colour words for the object ("red"), from the task

    def as_dict(self) -> dict:
        out = {"object": self.object, "desirable": list(self.desirable), "undesirable": list(self.undesirable)}
        if self.attributes:
            out["attributes"] = list(self.attributes)
        return out


@dataclass
class PartMask:
    name: str
    role: str  # object | desirable | undesirable
    found: bool
    confidence: float  # [0,1]; 0 when not found
    mask: np.ndarray | None  # (H,W) bool, full image size; None when not found


@dataclass
class Segmentation:
    object: PartMask
    parts: list[PartMask] = field(default_factory=list)


@dataclass
class GraspSet:
    """Grasp candidates in the camera frame (Contact-GraspNet convention, ARCHITECTURE §2)."""
    poses: np.ndarray  # (N,4,4) T_cam_grasp
    contacts: np.ndarray  # (N,3) contact point on one finger, metres
    widths: np.ndarray  # (N,) opening width, metres
    scores: np.ndarray  # (N,) proposer confidence [0,1]

    def __len__(self) -> int:
        return len(self.poses)

    @staticmethod
    def empty() -> "GraspSet":
        return GraspSet(np.zeros((0, 4, 4)), np.zeros((0, 3)), np.zeros(0), np.zeros(0))
