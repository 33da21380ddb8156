"""One request end to end: decompose → segment in parallel with propose, then score (ARCHITECTURE §1); when few
candidates hold the parts to grasp, propose again on those parts and score the union."""
from __future__ import annotations

import asyncio
import time
import uuid
from dataclasses import dataclass, field

import numpy as np

from ovalgrasp.camera import Intrinsics
from ovalgrasp.types import Decomposition, Frame, GraspSet, Heatmap, ScoredGrasps, Segmentation, TargetHint

# Fewer candidates than this with their contact on the parts to grasp, and the proposer is asked again, there only:
# it spreads its samples over whole objects, so a small part (a teapot's knob: 1 of 273 candidates) may get none
# that holds it alone. Unseen seeds 1-3: +4 part selections, none lost; public suite unchanged (session 14).
MIN_DESIRABLE_SUPPORT = 8


def sparse_desirable(seg: Segmentation, grasps: GraspSet, intr: Intrinsics,
                     min_support: int = MIN_DESIRABLE_SUPPORT) -> np.ndarray | None:
    """The found desirable parts' mask (H,W) when fewer than `min_support` grasps have their contact on it; else
    None (enough support, or nothing to grasp by: no object, no desirable part found, look-alikes)."""
    masks = [p.mask for p in seg.parts if p.found and p.role == "desirable"]
    if seg.ambiguous or not seg.object.found or not masks:
        return None
    region = np.any(masks, axis=0)
    pixels, ok = intr.project(grasps.contacts)
    support = int(region[pixels[ok, 1], pixels[ok, 0]].sum())
    return region if support < min_support else None


@dataclass
class GraspResult:
    request_id: str
    task: str
    decomposition: Decomposition
    segmentation: Segmentation
    grasps: GraspSet
    ranked: ScoredGrasps
    heatmap: Heatmap
    timings: dict[str, float]
    backends: dict[str, str]
    frame: Frame = field(repr=False)
    target: TargetHint | None = None

    @property
    def ambiguous(self) -> bool:
        """Several objects fit and nothing told them apart: no grasp is selected (send a target hint)."""
        return self.segmentation.ambiguous

    @property
    def no_grasp_reason(self) -> str | None:
        """Why no grasp is selected, or None when one is. The best-ranked grasp must close on the object: one whose
        closing box holds no point of it (the z-axis fallback; holding grasps rank first) would grasp air or a
        neighbour, so the answer is no grasp rather than a confident wrong one."""
        if self.ambiguous:
            return "ambiguous"
        if not self.segmentation.object.found:
            return "object_not_found"
        if not len(self.grasps):
            return "no_candidates"
        if not len(self.ranked.order):  # the scorer's avoid policy vetoed every candidate
            return "all_touch_avoided_parts"
        if self.ranked.z_fallback[self.ranked.order[0]]:
            return "none_holds_the_object"
        return None

    @property
    def selected(self) -> int | None:
        return int(self.ranked.order[0]) if self.no_grasp_reason is None else None

    def grasp_json(self, i: int) -> dict:
        from scipy.spatial.transform import Rotation
        T = self.grasps.poses[i]
        return {"T_cam_grasp": T.round(6).tolist(), "position": T[:3, 3].round(6).tolist(),
                "quaternion_xyzw": Rotation.from_matrix(T[:3, :3]).as_quat().round(6).tolist(),
                "width_m": round(float(self.grasps.widths[i]), 5),
                "contact_m": self.grasps.contacts[i].round(6).tolist(),
                "proposer_score": round(float(self.grasps.scores[i]), 5),
                "source": self.grasps.sources[i] if self.grasps.sources else self.backends.get("propose", ""),
                "total_score": round(float(self.ranked.total[i]), 4),
                "contact_score": round(float(self.ranked.contact[i]), 4),
                "z_axis_score": round(float(self.ranked.z_axis[i]), 4),
                "z_axis_fallback": bool(self.ranked.z_fallback[i])}

    def as_json(self, top_k: int = 5, masks: bool = False) -> dict:
        """The response body; `masks` adds each found part's full-size mask as base64 PNG."""
        import base64
        parts = []
        for p in [self.segmentation.object, *self.segmentation.parts]:
            entry = {"name": p.name, "role": p.role, "found": p.found, "confidence": round(p.confidence, 4),
                     "pixels": int(p.mask.sum()) if p.found else 0, "edge_px": round(float(p.edge_px), 1)}
            if masks and p.found:
                entry["mask_png_b64"] = base64.b64encode(p.mask_png).decode()
            parts.append(entry)
        top = [] if self.ambiguous else [self.grasp_json(int(i)) for i in self.ranked.order[:top_k]]
        return {"request_id": self.request_id, "task": self.task, "decomposition": self.decomposition.as_dict(),
                "parts": parts, "grasps": top, "selected_grasp": top[0] if self.selected is not None else None,
                "no_grasp_reason": self.no_grasp_reason, "ambiguous": self.ambiguous,
                "ambiguous_objects": [{"box": list(c.box), "cost": c.cost} for c in self.segmentation.candidates],
                "target": self.target.as_dict() if self.target is not None else None,
                "candidates": len(self.grasps), "timings_s": {k: round(v, 4) for k, v in self.timings.items()},
                "backends": self.backends}


async def run_pipeline(stages, frame: Frame, task: str, request_id: str | None = None,
                       parallel: bool = True, target: TargetHint | None = None) -> GraspResult:
    """target: which object is meant (an operator's click, a detector's box or mask); without one, look-alikes
    that nothing in the task tells apart make the answer ambiguous (no grasp selected)."""
    rid = request_id or uuid.uuid4().hex[:16]
    timings: dict[str, float] = {}
    t0 = time.perf_counter()

    async def timed(name, coro):
        start = time.perf_counter()
        out = await coro
        timings[name] = time.perf_counter() - start
        return out

    async def decompose_then_segment():
        d = await timed("decompose", stages.decompose(rid, task, frame))
        s = await timed("segment", stages.segment(rid, frame, d, target))
        return d, s

    if parallel:
        branch = asyncio.ensure_future(decompose_then_segment())
        proposal = asyncio.ensure_future(timed("propose", stages.propose(rid, frame)))
        try:
            (decomposition, seg), grasps = await asyncio.gather(branch, proposal)
        except BaseException:
            for f in (branch, proposal):
                f.cancel()
            raise
    else:
        decomposition, seg = await decompose_then_segment()
        grasps = await timed("propose", stages.propose(rid, frame))
    focus = sparse_desirable(seg, grasps, frame.intrinsics)
    if focus is not None:
        extra = await timed("propose_focus", stages.propose(rid, frame, focus))
        grasps = grasps.joined(extra) if len(extra) else grasps
    ranked, heatmap = await timed("score", stages.score(rid, frame, seg, grasps))
    timings["total"] = time.perf_counter() - t0
    return GraspResult(rid, task, decomposition, seg, grasps, ranked, heatmap, timings, dict(stages.backends), frame,
                       target)
