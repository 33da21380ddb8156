"""Decomposer backends by name; an unknown name lists the valid ones."""
from __future__ import annotations

BACKENDS = {"knowledge-base": "llm_decomposer.core:KnowledgeBaseDecomposer"}


def make_decomposer(name: str, redis_url: str | None = None, cache_ttl_s: int = 86_400):
    """The named backend, behind a Redis cache when `redis_url` is given."""
    from ovalgrasp.registry import instantiate
    backend = instantiate("decomposer", BACKENDS, name)
    if redis_url:
        from .cache import CachedDecomposer, DecompositionCache
        return CachedDecomposer(backend, DecompositionCache(redis_url, cache_ttl_s))
    return backend
