"""Domain types shared by the stages (numpy arrays, camera frame, metres)."""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from .camera import Intrinsics


@dataclass
class Frame:
    rgb: np.ndarray  # (H,W,3) uint8
    depth: np.ndarray  # (H,W) float32 metres, 0 = no reading
    intrinsics: Intrinsics
    T_world_cam: np.ndarray | None = None  # (4,4) optical camera → gravity-aligned world (z up)
    # The colour image as the client sent it (PNG or JPEG bytes that decode to `rgb`): forwarded to the stages
    # unchanged instead of being encoded again.
    rgb_encoded: bytes | None = field(default=None, repr=False)


@dataclass(frozen=True)
class Decomposition:
    object: str
    desirable: tuple[str, ...]
    undesirable: tuple[str, ...]
    attributes: tuple[str, ...] = ()  # colour words for the object ("red"), from the task
    # The object word is not a known type: its parts and priors are those of the nearest known type, this close
    # (cosine similarity of sentence embeddings, [0, 1]).
    analogy_of: str = ""
    similarity: float = 0.0

    @property
    def known_type(self) -> str:
        """The knowledge-base type whose parts and priors apply."""
        return self.analogy_of or self.object

    def as_dict(self) -> dict:
        out = {"object": self.object, "desirable": list(self.desirable), "undesirable": list(self.undesirable)}
        if self.attributes:
            out["attributes"] = list(self.attributes)
        if self.analogy_of:
            out["analogy_of"] = self.analogy_of
            out["similarity"] = round(self.similarity, 4)
        return out

    @staticmethod
    def from_dict(d: dict) -> "Decomposition":
        return Decomposition(d["object"], tuple(d["desirable"]), tuple(d["undesirable"]), tuple(d.get("attributes", ())),
                             d.get("analogy_of", ""), float(d.get("similarity", 0.0)))


@dataclass(frozen=True)
class TargetHint:
    """Which object is meant, from an operator's click or an upstream detector: a pixel point (u, v), a box
    (x0, y0, x1, y1) in pixels, or a full-size object mask. With a hint only the parts are inferred."""
    point: tuple[float, float] | None = None
    box: tuple[float, float, float, float] | None = None
    mask: np.ndarray | None = None  # (H,W) bool

    def region(self, shape: tuple[int, int]) -> np.ndarray:
        """(H,W) bool: the pixels the hint covers (one pixel for a point)."""
        H, W = shape
        out = np.zeros((H, W), bool)
        if self.mask is not None:
            out |= self.mask.astype(bool)
        if self.box is not None:
            x0, y0, x1, y1 = self.box
            out[max(0, int(y0)):min(H, int(np.ceil(y1)) + 1), max(0, int(x0)):min(W, int(np.ceil(x1)) + 1)] = True
        if self.point is not None:
            u, v = self.point
            out[min(H - 1, max(0, int(round(v)))), min(W - 1, max(0, int(round(u))))] = True
        return out

    def as_dict(self) -> dict:
        if self.point is not None:
            return {"point": [float(x) for x in self.point]}
        if self.box is not None:
            return {"box": [float(x) for x in self.box]}
        return {"mask_pixels": int(self.mask.sum()) if self.mask is not None else 0}


@dataclass(frozen=True)
class Candidate:
    """An object the request could mean: its image box (x0, y0, x1, y1) and how badly it fits (lower is better)."""
    box: tuple[int, int, int, int]
    cost: float


MIN_PART_PIXELS = 12  # a part mask smaller than this is "not found", whichever backend made it


@dataclass
class PartMask:
    name: str
    role: str  # object | desirable | undesirable
    found: bool
    confidence: float  # [0,1]; 0 when not found
    mask: np.ndarray | None  # (H,W) bool, full image size; None when not found
    png: bytes | None = field(default=None, repr=False)  # `mask` as it came off the wire: forwarded as is
    edge_px: float = 0.0  # how far (pixels) the mask's edge may lie from where it is drawn: a cut by a length prior

    @property
    def mask_png(self) -> bytes:
        """The mask as PNG: the bytes it arrived as, else encoded now."""
        from .codecs import encode_mask_png
        return self.png if self.png is not None else encode_mask_png(self.mask)


@dataclass
class Segmentation:
    object: PartMask
    parts: list[PartMask] = field(default_factory=list)
    # Several objects fit the request about equally and nothing in it tells them apart: `object` is the best of
    # them, but no grasp should be chosen without a hint. candidates: best first.
    ambiguous: bool = False
    candidates: list[Candidate] = field(default_factory=list)


@dataclass
class GraspSet:
    """Grasp candidates in the camera frame (Contact-GraspNet convention, ARCHITECTURE §2)."""
    poses: np.ndarray  # (N,4,4) T_cam_grasp
    contacts: np.ndarray  # (N,3) contact point on one finger, metres
    widths: np.ndarray  # (N,) opening width, metres
    scores: np.ndarray  # (N,) proposer confidence [0,1], on its source's own scale
    sources: tuple[str, ...] | None = None  # (N,) the proposer each came from (the fused backend); None: one source

    def __len__(self) -> int:
        return len(self.poses)

    def joined(self, other: "GraspSet") -> "GraspSet":
        """Both sets, this one's grasps first (sources kept where both carry them: one proposer made both)."""
        sources = self.sources + other.sources if self.sources is not None and other.sources is not None else None
        return GraspSet(np.concatenate([self.poses, other.poses]), np.concatenate([self.contacts, other.contacts]),
                        np.concatenate([self.widths, other.widths]), np.concatenate([self.scores, other.scores]),
                        sources)

    @staticmethod
    def empty() -> "GraspSet":
        return GraspSet(np.zeros((0, 4, 4)), np.zeros((0, 3)), np.zeros(0), np.zeros(0))


@dataclass(frozen=True)
class SegmentRequest:
    frame: Frame
    object_name: str
    desirable: tuple[str, ...]
    undesirable: tuple[str, ...]
    attributes: tuple[str, ...] = ()
    known_type: str = ""  # the knowledge-base type whose priors apply (geometric backend)
    target: TargetHint | None = None  # which object is meant

    def hint_box(self) -> np.ndarray | None:
        """(4,) x0, y0, x1, y1 pixels: the hint as a SAM box prompt (a click as a 64-px box around it)."""
        t = self.target
        if t is None:
            return None
        if t.box is not None:
            return np.array(t.box, float)
        if t.mask is not None:
            ys, xs = np.nonzero(t.mask)
            return np.array([xs.min(), ys.min(), xs.max(), ys.max()], float)
        u, v = t.point
        return np.array([u - 32, v - 32, u + 32, v + 32], float)

    def phrases(self) -> list[str]:
        """The object ("red mug"), then each part qualified by its object (detectors ground 'mug handle' better)."""
        described = " ".join((*self.attributes, self.object_name))
        return [described] + [f"{self.object_name} {p}" for p in (*self.desirable, *self.undesirable)]

    def roles(self) -> list[tuple[str, str]]:
        return [(p, "desirable") for p in self.desirable] + [(p, "undesirable") for p in self.undesirable]


@dataclass
class ScoredGrasps:
    """The scorer's answer: scores in proposer order, and the ranking (best first)."""
    order: np.ndarray  # (N,) indices into the input grasps, best first
    total: np.ndarray  # (N,) S = S_c + S_z, input order
    contact: np.ndarray  # (N,) S_c
    z_axis: np.ndarray  # (N,) S_z
    z_fallback: np.ndarray  # (N,) bool: no object point in the closing box, nearest overall used
    z_points: np.ndarray | None = None  # (N,3) the object point that gave S_z (camera frame), NaN when none;
    # None where the scores came over gRPC (the scorer sends scores, not points)


class Heatmap:
    """The task heatmap (H,W) in [0, 255], held in the form it was made in (an array in process, PNG bytes off the
    wire) and converted at most once, when the other form is asked for."""

    def __init__(self, array: np.ndarray | None = None, png: bytes | None = None):
        if (array is None) == (png is None):
            raise ValueError("a heatmap is made from an array or from PNG bytes")
        if array is not None:
            self.array = array
        else:
            self.png = png

    @cached_property
    def array(self) -> np.ndarray:
        """float32 (H,W)."""
        from .codecs import decode_png_gray
        return decode_png_gray(self.png).astype(np.float32)

    @property
    def gray(self) -> np.ndarray:
        """uint8 (H,W): the array as the PNG holds it."""
        return np.clip(self.array, 0, 255).astype(np.uint8)

    @cached_property
    def png(self) -> bytes:
        """8-bit gray PNG."""
        from .codecs import encode_png
        return encode_png(self.gray)
