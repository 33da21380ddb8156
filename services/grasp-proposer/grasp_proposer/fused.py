"""Fused proposals: the analytic sampler's candidates and Contact-GraspNet's, merged and de-duplicated.

The sampler's come first (it checks palm, fingers and approach against the assumed hidden volume; the network
does not): a network grasp within FUSED_SAME_M of a sampler grasp's grip point and FUSED_SAME_DEG of its
orientation (the closing direction's sign aside, the two fingers being alike) is the same grasp and is dropped.
What the network adds is kept after, in its own order. Each candidate keeps its source and its own score
(`GraspSet.sources`): the scores of the two are not on one scale, so the merged order is by source, not score.
A member that fails (its device gone, its model broken) is logged and left out: the others' candidates still
answer; only when every member fails does the request fail.
"""
from __future__ import annotations

import logging
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ovalgrasp.camera import Intrinsics
from ovalgrasp.gripper import CONTACT_Z
from ovalgrasp.types import GraspSet

FUSED_SAME_M = 0.015  # grip points this close …
FUSED_SAME_DEG = 20.0  # … and orientations this close are one grasp

log = logging.getLogger(__name__)


def _grip_points(poses: np.ndarray) -> np.ndarray:
    return poses[:, :3, 3] + CONTACT_Z * poses[:, :3, 2]


def duplicates_of(kept: np.ndarray, added: np.ndarray) -> np.ndarray:
    """(len(added),) bool: which `added` poses (N,4,4) repeat one of `kept` (M,4,4): grip points within
    FUSED_SAME_M, approach axes within FUSED_SAME_DEG, closing axes within it up to sign."""
    if not len(kept) or not len(added):
        return np.zeros(len(added), bool)
    near = np.linalg.norm(_grip_points(added)[:, None] - _grip_points(kept)[None], axis=2) <= FUSED_SAME_M
    cos = np.cos(np.radians(FUSED_SAME_DEG))
    approach = np.einsum("ai,ki->ak", added[:, :3, 2], kept[:, :3, 2]) >= cos
    closing = np.abs(np.einsum("ai,ki->ak", added[:, :3, 0], kept[:, :3, 0])) >= cos
    return (near & approach & closing).any(axis=1)


class FusedProposer:
    """`members`: proposers in priority order (default: the analytic sampler, then Contact-GraspNet), run side by
    side (PyTorch releases the interpreter while the network runs)."""
    name = "fused"

    def __init__(self, members=None):
        if members is None:
            from .antipodal import AntipodalSampler
            from .contact_graspnet import ContactGraspNetProposer
            members = (AntipodalSampler(), ContactGraspNetProposer())
        self.members = tuple(members)

    def warm(self) -> None:
        from ovalgrasp.contracts import warm
        for m in self.members:
            warm(m)

    def propose(self, depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray | None = None,
                object_mask: np.ndarray | None = None) -> GraspSet:
        with ThreadPoolExecutor(len(self.members)) as pool:
            futures = [pool.submit(m.propose, depth, intr, T_world_cam, object_mask) for m in self.members]
        answered = []
        for member, future in zip(self.members, futures):
            if (error := future.exception()) is None:
                answered.append((member, future.result()))
            else:
                log.warning("fused proposer: %s failed, left out: %r", member.name, error)
        if not answered:
            futures[0].result()  # every member failed: the first one's error is the request's
        poses, contacts, widths, scores, sources = [], [], [], [], []
        kept = np.zeros((0, 4, 4))
        for member, got in answered:
            new = ~duplicates_of(kept, got.poses)
            poses.append(got.poses[new])
            contacts.append(got.contacts[new])
            widths.append(got.widths[new])
            scores.append(got.scores[new])
            sources += [member.name] * int(new.sum())
            kept = np.concatenate([kept, got.poses[new]])
        if not sources:
            return GraspSet.empty()
        return GraspSet(np.concatenate(poses), np.concatenate(contacts), np.concatenate(widths),
                        np.concatenate(scores), tuple(sources))
