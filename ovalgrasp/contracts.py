"""Stage contracts: what a backend of each stage provides, and what each way of running the stages (in this
process: `orchestrator.stages.LocalStages`; over gRPC: `GrpcStages`) provides. Backends are chosen by name from
each service's registry; these Protocols are what the registries' products are checked against
(tests/test_contracts.py), and the optional capabilities (batching, a cache's hit status, a warm-up) are tested
with isinstance, not hasattr. Domain errors, shared by every layer: ovalgrasp.errors."""
from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

from .camera import Intrinsics
from .types import Decomposition, Frame, GraspSet, Heatmap, ScoredGrasps, Segmentation, SegmentRequest, TargetHint


@runtime_checkable
class Warmable(Protocol):
    def warm(self) -> None:
        """Load weights, compile kernels, run one pass: a service calls it before it reports SERVING."""


def warm(backend: object) -> None:
    """Warm a backend of any stage when it can be warmed."""
    if isinstance(backend, Warmable):
        backend.warm()


def warm_up_frame() -> Frame:
    """A small synthetic tabletop (320×240, looking straight down from 0.8 m at a 6 × 4 × 5 cm box) that a
    backend's warm-up runs through its stage: the first request then finds every library imported and every
    kernel compiled (a cold segmenter once took longer than its deadline on a loaded machine)."""
    H, W, f = 240, 320, 280.0
    intr = Intrinsics(f, f, W / 2, H / 2, W, H)
    depth = np.full((H, W), 0.8, np.float32)
    v, u = np.mgrid[0:H, 0:W]
    box = (np.abs(u - W / 2) < 0.03 * f / 0.75) & (np.abs(v - H / 2) < 0.02 * f / 0.75)
    depth[box] = 0.75
    rgb = np.full((H, W, 3), 180, np.uint8)
    rgb[box] = (200, 40, 40)
    T_world_cam = np.diag([1.0, -1.0, -1.0, 1.0])  # optical z (forward) is world −z: looking down
    T_world_cam[2, 3] = 0.8
    return Frame(rgb, depth, intr, T_world_cam)


@runtime_checkable
class Decomposer(Protocol):
    name: str
    model: str

    def decompose(self, task: str, image_png: bytes | None = None) -> Decomposition: ...


@runtime_checkable
class DecomposerWithCache(Decomposer, Protocol):
    def decompose_with_status(self, task: str, image_png: bytes | None = None) -> tuple[Decomposition, bool]:
        """The decomposition and whether it came from the cache."""


@runtime_checkable
class Segmenter(Protocol):
    name: str

    def segment(self, frame: Frame, object_name: str, desirable: list[str], undesirable: list[str],
                attributes: tuple[str, ...] = (), *, known_type: str = "", target: TargetHint | None = None
                ) -> Segmentation:
        """known_type: the knowledge-base type whose priors apply when `object_name` is an analogy."""


@runtime_checkable
class BatchSegmenter(Segmenter, Protocol):
    def segment_batch(self, requests: list[SegmentRequest]) -> list[Segmentation]:
        """One forward pass for several requests (GPU backends); the answers in request order."""


@runtime_checkable
class Proposer(Protocol):
    name: str

    def propose(self, depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray | None = None,
                object_mask: np.ndarray | None = None) -> GraspSet:
        """object_mask (H,W) bool: only grasps centred and making contact there."""


@runtime_checkable
class Stages(Protocol):
    """The pipeline's view of the four stages; `rid` is the request id every log line carries."""
    backends: dict[str, str]

    async def decompose(self, rid: str, task: str, frame: Frame | None = None) -> Decomposition: ...

    async def segment(self, rid: str, frame: Frame, d: Decomposition, target: TargetHint | None = None
                      ) -> Segmentation: ...

    async def propose(self, rid: str, frame: Frame, focus: np.ndarray | None = None) -> GraspSet:
        """focus (H,W) bool: only grasps centred and making contact there (the proposer's object_mask)."""

    async def score(self, rid: str, frame: Frame, seg: Segmentation, grasps: GraspSet
                    ) -> tuple[ScoredGrasps, Heatmap]: ...

    async def health(self) -> dict[str, bool]: ...

    async def close(self) -> None: ...
