"""Backends chosen by name; heavy modules are imported only when their backend is chosen."""
from __future__ import annotations

import importlib


class UnknownBackend(ValueError):
    pass


def resolve(target: str):
    """The class or factory a "module:name" entry names."""
    module, name = target.split(":")
    return getattr(importlib.import_module(module), name)


def instantiate(stage: str, backends: dict[str, str], name: str, **kwargs):
    if name not in backends:
        raise UnknownBackend(f"unknown {stage} backend {name!r}; valid: {', '.join(sorted(backends))}")
    return resolve(backends[name])(**kwargs)
