"""Segmenter backends by name. The ground-truth segmenter (sim only) is never a default."""
from __future__ import annotations

BACKENDS = {"geometric": "segmenter.geometric:GeometricSegmenter",
            "owlv2-sam": "segmenter.open_vocab:Owlv2SamSegmenter",
            "grounding-dino-sam": "segmenter.open_vocab:GroundingDinoSamSegmenter",
            "clipseg": "segmenter.open_vocab:ClipSegSegmenter",
            "partglee": "segmenter.plugins:make_partglee",
            "vlpart": "segmenter.plugins:make_vlpart"}


def make_segmenter(name: str, **kwargs):
    from ovalgrasp.registry import instantiate
    return instantiate("segmenter", BACKENDS, name, **kwargs)


def segmenter_from_settings(settings):
    """The backend `SegmenterSettings` (OVALGRASP_SEGMENTER_*) describe: service and in-process stages."""
    return make_segmenter(settings.backend, **settings.backend_kwargs())
