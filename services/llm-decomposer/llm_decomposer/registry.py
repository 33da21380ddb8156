"""Decomposer backends by name; an unknown name lists the valid ones."""
from __future__ import annotations

BACKENDS = {"knowledge-base": "llm_decomposer.core:KnowledgeBaseDecomposer",
            "openai": "llm_decomposer.llm:make_openai",
            "openai-compatible": "llm_decomposer.llm:make_openai_compatible"}


def make_decomposer(name: str, redis_url: str | None = None, cache_ttl_s: int = 86_400, **backend_kwargs):
    """The named backend, behind a Redis cache when `redis_url` is given."""
    from ovalgrasp.registry import instantiate
    backend = instantiate("decomposer", BACKENDS, name, **backend_kwargs)
    if redis_url:
        from .cache import CachedDecomposer, DecompositionCache
        return CachedDecomposer(backend, DecompositionCache(redis_url, cache_ttl_s))
    return backend


def decomposer_from_settings(settings=None):
    """The backend `DecomposerSettings` (OVALGRASP_DECOMPOSER_*) describe: service, CLI and in-process stages."""
    if settings is None:
        from .settings import DecomposerSettings
        settings = DecomposerSettings()
    return make_decomposer(settings.backend, redis_url=settings.redis_url, cache_ttl_s=settings.cache_ttl_s,
                           **settings.backend_kwargs())
