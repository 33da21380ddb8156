"""Decomposer backends by name; an unknown name lists the valid ones."""
from __future__ import annotations

BACKENDS = {"knowledge-base": "llm_decomposer.core:KnowledgeBaseDecomposer"}


def make_decomposer(name: str):
    from ovalgrasp.registry import instantiate
    return instantiate("decomposer", BACKENDS, name)
