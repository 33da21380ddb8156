"""Proposer backends by name."""
from __future__ import annotations

BACKENDS = {"antipodal": "grasp_proposer.antipodal:AntipodalSampler",
            "contact-graspnet": "grasp_proposer.contact_graspnet:ContactGraspNetProposer"}


def make_proposer(name: str, **kwargs):
    from ovalgrasp.registry import instantiate
    return instantiate("proposer", BACKENDS, name, **kwargs)
