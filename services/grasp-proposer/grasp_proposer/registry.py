"""Proposer backends by name, and the one built from the settings (OVALGRASP_PROPOSER_*)."""
from __future__ import annotations

BACKENDS = {"antipodal": "grasp_proposer.antipodal:AntipodalSampler",
            "contact-graspnet": "grasp_proposer.contact_graspnet:ContactGraspNetProposer",
            "fused": "grasp_proposer.fused:FusedProposer"}


def make_proposer(name: str, **kwargs):
    from ovalgrasp.registry import instantiate
    return instantiate("proposer", BACKENDS, name, **kwargs)


def proposer_from_settings(settings=None):
    """The backend `ProposerSettings` describe: the service and the in-process stages alike."""
    if settings is None:
        from .settings import ProposerSettings
        settings = ProposerSettings()
    if settings.backend not in ("contact-graspnet", "fused"):
        return make_proposer(settings.backend)
    from .contact_graspnet import CGNConfig
    config = CGNConfig(checkpoint=settings.checkpoint, device=settings.device, passes=settings.passes,
                       threshold=settings.threshold, max_width=settings.max_width_m)
    if settings.backend == "fused":
        from .antipodal import AntipodalSampler
        return make_proposer("fused", members=(AntipodalSampler(), make_proposer("contact-graspnet", config=config)))
    return make_proposer(settings.backend, config=config)
