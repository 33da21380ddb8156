"""Segmenters from other projects (PartGLEE, VLPart) as plugins, loaded only where installed.

A plugin is a package exposing an entry point in the group `ovalgrasp.segmenters`
(`partglee = my_adapter:make`), whose factory takes the backend settings and returns an object
with `segment(frame, object_name, desirable, undesirable, attributes, *, known_type, target) -> Segmentation`
(the signature of every backend: see segmenter.geometric.GeometricSegmenter.segment). Both projects build on
detectron2, which needs torchvision, so neither can be installed beside this repository's torch pin.
"""
from __future__ import annotations

from importlib.metadata import entry_points

GROUP = "ovalgrasp.segmenters"
PROJECTS = {"partglee": "PartGLEE (https://github.com/ProNeverFake/PartGLEE)",
            "vlpart": "VLPart (https://github.com/facebookresearch/VLPart)"}


class PluginUnavailable(RuntimeError):
    pass


def part_vocabulary(object_name: str, parts: list[str], style: str = "colon") -> list[str]:
    """The per-request vocabulary these models take: the object and "object:part" (VLPart, PartGLEE)."""
    joiner = ":" if style == "colon" else " "
    return [object_name] + [f"{object_name}{joiner}{p}" for p in parts]


def load_plugin(name: str, **settings):
    found = [ep for ep in entry_points(group=GROUP) if ep.name == name]
    if not found:
        raise PluginUnavailable(f"segmenter plugin {name!r} is not installed: install {PROJECTS.get(name, name)} and "
                                f"an adapter registering the entry point {GROUP}:{name}")
    return found[0].load()(**settings)


def make_partglee(**settings):
    return load_plugin("partglee", **settings)


def make_vlpart(**settings):
    return load_plugin("vlpart", **settings)
