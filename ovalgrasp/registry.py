"""Backends chosen by name; heavy modules are imported only when their backend is chosen."""
from __future__ import annotations

import importlib


class UnknownBackend(ValueError):
    pass


def instantiate(stage: str, backends: dict[str, str], name: str, **kwargs):
    if name not in backends:
        raise UnknownBackend(f"unknown {stage} backend {name!r}; valid: {', '.join(sorted(backends))}")
    module, cls = backends[name].split(":")
    return getattr(importlib.import_module(module), cls)(**kwargs)
