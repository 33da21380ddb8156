"""Ground-truth segmenter, for simulated scenes only (never a default backend).

Reads the scene's rendered part labels, optionally degraded with seeded noise (dropped parts,
eroded or dilated masks, confidence noise). It holds segmentation fixed so the decomposer, proposer
and scorer can be measured alone, and shows how grasp success degrades with segmentation quality.
"""
from __future__ import annotations

import zlib
from dataclasses import dataclass

import cv2
import numpy as np

from ovalgrasp.knowledge import load_knowledge_base
from ovalgrasp.types import Frame, PartMask, Segmentation

from .suite import SceneOnDisk


@dataclass(frozen=True)
class GroundTruthNoise:
    drop_part: float = 0.0  # probability that a visible part is reported "not found"
    morph_px: int = 0  # > 0 dilates, < 0 erodes every mask by this many pixels
    confidence_sigma: float = 0.0  # Gaussian noise on the confidence (clipped to [0.05, 1])
    seed: int = 0

    @classmethod
    def parse(cls, text: str) -> "GroundTruthNoise":
        """'drop=0.2,morph=-2,conf=0.1,seed=3' → noise settings."""
        keys = {"drop": "drop_part", "morph": "morph_px", "conf": "confidence_sigma", "seed": "seed"}
        values = {}
        for item in filter(None, (t.strip() for t in text.split(","))):
            k, _, v = item.partition("=")
            if k not in keys:
                raise ValueError(f"unknown ground-truth noise {k!r}; valid: {', '.join(keys)}")
            values[keys[k]] = int(v) if k in ("morph", "seed") else float(v)
        return cls(**values)


class GroundTruthSegmenter:
    name = "ground-truth-sim"

    def __init__(self, scene: SceneOnDisk, noise: GroundTruthNoise = GroundTruthNoise()):
        self.scene = scene
        self.noise = noise
        self.kb = load_knowledge_base()

    def _degrade(self, mask: np.ndarray, rng) -> np.ndarray:
        k = abs(self.noise.morph_px)
        if k == 0:
            return mask
        kernel = np.ones((2 * k + 1, 2 * k + 1), np.uint8)
        op = cv2.dilate if self.noise.morph_px > 0 else cv2.erode
        return op(mask.astype(np.uint8), kernel) > 0

    def _confidence(self, rng) -> float:
        return float(np.clip(1.0 + rng.normal(0, self.noise.confidence_sigma), 0.05, 1.0)) if self.noise.confidence_sigma else 1.0

    def segment(self, frame: Frame, object_name: str, desirable: list[str], undesirable: list[str],
                attributes: tuple[str, ...] = (), *, known_type: str = "", target=None) -> Segmentation:
        # The target is known from the scene: attributes and hints are not needed.
        # Seeded per scene, so noise differs between trials yet repeats run to run.
        rng = np.random.default_rng([self.noise.seed, zlib.crc32(self.scene.meta["scene_id"].encode())])
        requested = [(p, "desirable") for p in desirable] + [(p, "undesirable") for p in undesirable]
        instances = [i for i, p in enumerate(self.scene.meta["placements"]) if p["type"] == object_name]
        if not instances:
            return Segmentation(PartMask(object_name, "object", False, 0.0, None),
                                [PartMask(p, r, False, 0.0, None) for p, r in requested])
        target = max(instances, key=lambda i: int(self.scene.object_mask(i).sum()))
        obj = PartMask(object_name, "object", True, 1.0, self._degrade(self.scene.object_mask(target), rng))
        parts = []
        for name, role in requested:
            canonical = self.kb.canonical_part(object_name, name) or name
            mask = self.scene.part_mask(target, canonical)
            if mask.sum() == 0 or rng.random() < self.noise.drop_part:
                parts.append(PartMask(name, role, False, 0.0, None))
                continue
            parts.append(PartMask(name, role, True, self._confidence(rng), self._degrade(mask, rng)))
        return Segmentation(obj, parts)
