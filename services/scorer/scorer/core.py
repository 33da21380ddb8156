"""The paper's task heatmap and contact + z-axis grasp scoring (ARCHITECTURE §3). Arrays in, arrays out."""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from ovalgrasp.camera import Intrinsics
from ovalgrasp.gripper import CLOSING_BOX_HALF, Z_SEGMENT  # the closing box the z-axis score reads
from ovalgrasp.types import ScoredGrasps


AVOID_SHARE = 0.1  # of a closing box's object points on undesirable parts: the fingers would close on one
# Among equal scores, the grasp whose two points lie farther (up to this, in pixels of a 640-wide image) from any
# undesirable pixel first: a part's edge is uncertain by a few pixels, and a grasp on it may close on the other part.
# Past the cap the proposer's order stands (it prefers grasps near the object's centre): 8 px pushed handle grasps
# away from the body, ground-truth masks 70.1 -> 65.7% on the public suite; 5 px 68.7%, 3 px lost the part fixes.
# A cap of a quarter of the desirable parts' length (session 12) fixed 6 part selections on unseen seeds 1-3 (tongs,
# teapot) and 1 on the frozen set, but cost ground-truth grasps 68.7 -> 65.7% (strict 52.2 -> 46.3%): not taken.
# Instead a segmenter that placed an edge by a length prior says how far off it may be (PartMask.edge_px), and the
# cap rises to that (session 13: ground-truth masks carry none, so their figures stand).
CLEARANCE_CAP_PX = 5.0
# Of the grasps level on every ranking key (score_grasps), the proposer's first few (its order ranks holds well
# centred and filled first) go fewest object points in the closing box first: such a grasp closes on a thin section,
# or round a part whose end lies within its fingers, where the others press a stretch of a larger surface that goes
# on past them (a cereal box's face, a pan's handle lengthwise) and slip. Counts within HOLD_MARGIN of the fewest
# are one tier (set beforehand, not tuned): 271 against 278 points is the view, and the fewest of three level
# mug-handle grasps closed on nothing. Executed, session 23 (public seeds 1-2 and unseen seed 1 to choose; public
# 3-4, unseen 2-3 and public seed 0 held out): grasps held 122 -> 142 of 211 chosen on, 172 -> 189 of 288 held
# out, 44 -> 45 of 67 on seed 0 (strict physics 91 -> 105, 108 -> 127, 33 -> 36); a shortlist of 6 gained less;
# every level grasp reordered (no shortlist) lost, 122 -> 111: it took grazes at the object's edge.
HOLD_SHORTLIST = 12
HOLD_MARGIN = 1.25
ORDERS = ("ours", "paper")
AVOID_POLICIES = ("rank-after", "veto", "off")


@dataclass(frozen=True)
class HeatmapConfig:
    object_weight: float = 1.0
    blur_kernel: int = 3  # odd; 0 or 1 disables the blur


@dataclass(frozen=True)
class ScoringConfig:
    """How grasps are ranked (scorer.settings.ScorerSettings builds it from OVALGRASP_SCORER_*).

    order: `ours` (grasps whose closing box holds an object point first, then the avoid policy, then S, then the
    clearance from undesirable pixels and the object's pixels outside the desirable parts, CLEARANCE_CAP_PX, then
    of the proposer's first HOLD_SHORTLIST level grasps the fewest object points held) or `paper` (S = S_c + S_z
    alone, as the paper ranks; the avoid policy does not apply).
    avoid: for a grasp whose closing box holds `avoid_share` of its object points on undesirable parts:
    `rank-after` (after every holding grasp that does not), `veto` (never selected: left out of the order) or `off`.
    """
    order: str = "ours"
    avoid: str = "rank-after"
    avoid_share: float = AVOID_SHARE
    heatmap: HeatmapConfig = HeatmapConfig()

    def __post_init__(self):
        if self.order not in ORDERS:
            raise ValueError(f"order must be one of {', '.join(ORDERS)}, got {self.order!r}")
        if self.avoid not in AVOID_POLICIES:
            raise ValueError(f"avoid must be one of {', '.join(AVOID_POLICIES)}, got {self.avoid!r}")


def build_heatmap(shape: tuple[int, int], object_mask: np.ndarray | None,
                  desirable: list[tuple[np.ndarray, float]], undesirable: list[tuple[np.ndarray, float]],
                  config: HeatmapConfig = HeatmapConfig()) -> np.ndarray:
    """H (H,W) float32 in [0,255]: + w_obj·M_object + Σ c_p·M_p − Σ c_u·M_u, min–max scaled, blurred."""
    H = np.zeros(shape, np.float32)
    if object_mask is not None:
        H += config.object_weight * object_mask.astype(np.float32)
    for mask, conf in desirable:
        H += float(conf) * mask.astype(np.float32)
    for mask, conf in undesirable:
        H -= float(conf) * mask.astype(np.float32)
    lo, hi = float(H.min()), float(H.max())
    H = (H - lo) * (255.0 / (hi - lo)) if hi > lo else np.zeros_like(H)
    if config.blur_kernel and config.blur_kernel > 1:
        H = cv2.GaussianBlur(H, (config.blur_kernel, config.blur_kernel), 0)
    return H.astype(np.float32)


def _lookup(heatmap: np.ndarray, intr: Intrinsics, points: np.ndarray) -> np.ndarray:
    pix, ok = intr.project(points)
    values = np.full(len(points), float(heatmap.min()), np.float32)
    values[ok] = heatmap[pix[ok, 1], pix[ok, 0]]
    return values


def score_grasps(heatmap: np.ndarray, intr: Intrinsics, poses: np.ndarray, contacts: np.ndarray,
                 object_points: np.ndarray, chunk: int = 256, holding_first: bool = True,
                 avoid: np.ndarray | None = None, avoid_policy: str = "rank-after",
                 avoid_share: float = AVOID_SHARE, clearance: np.ndarray | None = None,
                 reach: np.ndarray | None = None) -> ScoredGrasps:
    """Score grasps on the heatmap.

    holding_first: grasps whose closing box holds an object point rank before those that hold none (the z-axis
    fallback), whatever their scores: the fallback reads the heat of the nearest object point, so a grasp on a
    neighbouring object could otherwise win when the target has few candidates. False: the paper's order, S alone.
    avoid: (M,) bool, the object points on undesirable parts: with holding_first, a grasp whose closing box holds
    `avoid_share` of its object points on them (the fingers would close on a part to keep free) ranks after every
    holding grasp that does not, whatever its score (the heatmap reads two points; the fingers touch all of them);
    avoid_policy "veto" leaves such grasps out of the order instead, "off" ignores them.
    clearance: (H,W) pixels to the nearest pixel to keep clear of (capped; score_segmented: undesirable parts and
    the object outside the desirable ones): with holding_first, equal scores go to the grasp whose contact and
    z-axis point are clearer of them.
    reach: (H,W) pixels to the nearest desirable pixel: with holding_first, equal scores and clearances go to the
    grasp whose contact lies nearer a desirable part (where none can hold it, a fork's flat tines, the nearest
    grasp that can: the rest of the object stays as free as it can).
    With holding_first, the first HOLD_SHORTLIST grasps of that order which rank level with the first are reordered
    by the object points their closing boxes hold, fewest first (_fewest_held_first).

    heatmap (H,W) float; poses (N,4,4) camera-frame gripper poses (z approach, x closing);
    contacts (N,3) contact points, camera frame, metres; object_points (M,3) object mask ∩ valid
    depth, camera frame. Off-image or invalid projections score as the heatmap's minimum.
    """
    poses = np.asarray(poses, np.float64).reshape(-1, 4, 4)
    contacts = np.asarray(contacts, np.float64).reshape(-1, 3)
    n = len(poses)
    s_c = _lookup(heatmap, intr, contacts)
    z_pts = np.full((n, 3), np.nan)
    fallback = np.zeros(n, bool)
    touches_avoid = np.zeros(n, bool)
    held = np.zeros(n, np.int64)  # object points in each closing box
    P = np.asarray(object_points, np.float64).reshape(-1, 3)
    avoid = np.zeros(len(P), bool) if avoid is None else np.asarray(avoid, bool)
    if len(P) and n:
        for start in range(0, n, chunk):  # chunks bound memory at chunk × M floats
            T = poses[start:start + chunk]
            k = len(T)
            axes = T[:, :3, :3].transpose(0, 2, 1).reshape(3 * k, 3)  # rows: x, y, z axis of each grasp
            offset = np.einsum("kac,kc->ka", T[:, :3, :3].transpose(0, 2, 1), T[:, :3, 3]).reshape(3 * k, 1)
            local = (axes @ P.T - offset).reshape(k, 3, -1)  # (k,3,M) gripper-frame coordinates, one GEMM
            x, y, z = local[:, 0], local[:, 1], local[:, 2]
            zc = np.clip(z, *Z_SEGMENT)
            # Perpendicular distance to the palm→fingertip segment (clamped ends).
            dist2 = x ** 2 + y ** 2 + (z - zc) ** 2
            in_box = ((np.abs(x) <= CLOSING_BOX_HALF[0]) & (np.abs(y) <= CLOSING_BOX_HALF[1])
                      & (z >= Z_SEGMENT[0]) & (z <= Z_SEGMENT[1]))
            has_box = in_box.any(axis=1)
            best = np.where(has_box, np.where(in_box, dist2, np.inf).argmin(axis=1), dist2.argmin(axis=1))
            z_pts[start:start + chunk] = P[best]
            fallback[start:start + chunk] = ~has_box
            held[start:start + chunk] = in_box.sum(axis=1)
            if avoid.any() and avoid_policy != "off":
                on_avoid = (in_box & avoid).sum(axis=1)
                touches_avoid[start:start + chunk] = on_avoid >= avoid_share * np.maximum(held[start:start + chunk], 1)
        s_z = _lookup(heatmap, intr, z_pts)
    else:
        s_z = np.full(n, float(heatmap.min()), np.float32)
        fallback[:] = True
    total = s_c + s_z
    clear = np.zeros(n)
    if clearance is not None and n:
        clear = np.minimum(_lookup(clearance, intr, contacts), _lookup(clearance, intr, np.nan_to_num(z_pts)))
    near = np.zeros(n) if reach is None or not n else _lookup(reach, intr, contacts)
    if not holding_first:
        order = np.argsort(-total, kind="stable")
    else:
        keys = [near, -clear, -total, touches_avoid, fallback]  # np.lexsort's: the last is the first key
        order = np.lexsort(keys)
        if avoid_policy == "veto":
            order = order[~touches_avoid[order]]
        order = _fewest_held_first(order, keys, held)
    return ScoredGrasps(order, total, s_c, s_z, fallback, z_pts)


def _fewest_held_first(order: np.ndarray, keys: list[np.ndarray], held: np.ndarray,
                       shortlist: int = HOLD_SHORTLIST) -> np.ndarray:
    """`order` with its first `shortlist` grasps that rank level with the first on every one of `keys` (each sorted
    ascending in `order`) reordered by `held`, the object points in each closing box, fewest first in tiers of
    HOLD_MARGIN from the fewest (the proposer's order within a tier); the rest as they were."""
    if not len(order):
        return order
    head = order[:shortlist]
    level = np.ones(len(head), bool)
    for key in keys:
        level &= key[head] <= key[head[0]] + 1e-6
    group = head[level]
    counts = np.maximum(held[group], 1)
    # Tiers of HOLD_MARGIN from the fewest: a few points more or less is the view, not the hold.
    tier = np.floor(np.log(counts / counts.min()) / np.log(HOLD_MARGIN) + 1e-9)
    group = group[np.argsort(tier, kind="stable")]
    return np.concatenate([group, order[~np.isin(order, group)]])


def heatmap_from_segmentation(seg, shape: tuple[int, int], config: HeatmapConfig = HeatmapConfig()) -> np.ndarray:
    """The heatmap of a `Segmentation` (found parts only, each weighted by its confidence)."""
    obj = seg.object.mask if seg.object.found else None
    desirable = [(p.mask, p.confidence) for p in seg.parts if p.found and p.role == "desirable"]
    undesirable = [(p.mask, p.confidence) for p in seg.parts if p.found and p.role == "undesirable"]
    return build_heatmap(shape, obj, desirable, undesirable, config)


def _role_mask(seg, role: str, shape: tuple[int, int]) -> np.ndarray:
    """(H,W) bool: the union of the found parts of that role."""
    mask = np.zeros(shape, bool)
    for p in seg.parts:
        if p.found and p.role == role:
            mask |= p.mask
    return mask


def score_segmented(seg, grasps, depth: np.ndarray, intr: Intrinsics, config: ScoringConfig = ScoringConfig()
                    ) -> tuple[ScoredGrasps, np.ndarray]:
    """Heatmap from the segmentation, object cloud from mask ∩ valid depth, then score and rank every grasp as
    `config` says."""
    from ovalgrasp.camera import backproject
    heatmap = heatmap_from_segmentation(seg, depth.shape, config.heatmap)
    avoid = None
    if seg.object.found:
        points, pixels = backproject(depth, intr, seg.object.mask)
        undesirable = _role_mask(seg, "undesirable", depth.shape)
        avoid = undesirable[pixels[:, 1], pixels[:, 0]] if undesirable.any() else None
    else:
        points = np.zeros((0, 3))
        undesirable = np.zeros(depth.shape, bool)
    clearance = None
    desirable = _role_mask(seg, "desirable", depth.shape)
    # Pixels a finger should keep clear of: undesirable parts, and the object's pixels outside every desirable part
    # (a label round a body the task grasps: the pad is ~2 cm wide, its centre on the desirable part's edge
    # also presses the neighbour).
    keep_clear = undesirable.copy()
    if seg.object.found and desirable.any():
        keep_clear |= seg.object.mask & ~desirable
    if keep_clear.any():
        cap = max([CLEARANCE_CAP_PX * depth.shape[1] / 640] + [p.edge_px for p in seg.parts if p.found])
        clearance = np.minimum(cv2.distanceTransform((~keep_clear).astype(np.uint8), cv2.DIST_L2, 3), cap)
    reach = cv2.distanceTransform((~desirable).astype(np.uint8), cv2.DIST_L2, 3) if desirable.any() else None
    return score_grasps(heatmap, intr, grasps.poses, grasps.contacts, points, holding_first=config.order == "ours",
                        avoid=avoid, avoid_policy=config.avoid, avoid_share=config.avoid_share,
                        clearance=clearance, reach=reach), heatmap
