"""Segmenter backends by name. The ground-truth segmenter (sim only) is never a default."""
from __future__ import annotations

BACKENDS = {"geometric": "segmenter.geometric:GeometricSegmenter"}


def make_segmenter(name: str):
    from ovalgrasp.registry import instantiate
    return instantiate("segmenter", BACKENDS, name)
