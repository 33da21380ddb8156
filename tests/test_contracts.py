"""Every backend a registry can build, and both ways of running the stages, keep the stage contracts
(ovalgrasp/contracts.py): the methods exist with the contract's parameters, in order and of the same kind."""
import inspect

import pytest

from ovalgrasp import contracts
from ovalgrasp.registry import resolve


def _methods(proto) -> dict[str, inspect.Signature]:
    own = {n for c in proto.__mro__ if c not in (object,) and c.__name__ != "Protocol" and c.__name__ != "Generic"
           for n, v in vars(c).items() if callable(v) and not n.startswith("_")}
    return {n: inspect.signature(getattr(proto, n)) for n in own}


def _shape(sig: inspect.Signature) -> list[tuple[str, inspect._ParameterKind]]:
    return [(p.name, p.kind) for p in sig.parameters.values() if p.name != "self"]


def assert_conforms(cls, proto):
    for name, sig in _methods(proto).items():
        assert hasattr(cls, name), f"{cls.__name__} has no {name}()"
        got = _shape(inspect.signature(getattr(cls, name)))
        assert got[:len(_shape(sig))] == _shape(sig), f"{cls.__name__}.{name}{inspect.signature(getattr(cls, name))}"
        assert all(p[1] in (inspect.Parameter.KEYWORD_ONLY, inspect.Parameter.VAR_KEYWORD)
                   or inspect.signature(getattr(cls, name)).parameters[p[0]].default is not inspect.Parameter.empty
                   for p in got[len(_shape(sig)):]), f"{cls.__name__}.{name} adds a required parameter"


def _classes(backends: dict[str, str]):
    out = []
    for name, target in backends.items():
        obj = resolve(target)
        if inspect.isclass(obj):
            out.append(pytest.param(obj, id=name))
    return out


from grasp_proposer.registry import BACKENDS as PROPOSERS  # noqa: E402
from llm_decomposer.registry import BACKENDS as DECOMPOSERS  # noqa: E402
from segmenter.registry import BACKENDS as SEGMENTERS  # noqa: E402


@pytest.mark.parametrize("cls", _classes(DECOMPOSERS))
def test_decomposer_backends_keep_the_contract(cls):
    assert_conforms(cls, contracts.Decomposer)


@pytest.mark.parametrize("cls", _classes(SEGMENTERS))
def test_segmenter_backends_keep_the_contract(cls):
    assert_conforms(cls, contracts.Segmenter)
    if hasattr(cls, "segment_batch"):
        assert_conforms(cls, contracts.BatchSegmenter)


@pytest.mark.parametrize("cls", _classes(PROPOSERS))
def test_proposer_backends_keep_the_contract(cls):
    assert_conforms(cls, contracts.Proposer)


def test_both_ways_of_running_the_stages_keep_the_contract():
    from orchestrator.stages import GrpcStages, LocalStages
    for cls in (LocalStages, GrpcStages):
        assert_conforms(cls, contracts.Stages)


def test_capabilities_are_recognised_by_the_contract_not_by_name():
    from llm_decomposer.cache import CachedDecomposer, DecompositionCache
    from llm_decomposer.core import KnowledgeBaseDecomposer
    from segmenter.geometric import GeometricSegmenter
    kb = KnowledgeBaseDecomposer(embeddings=False)
    assert isinstance(kb, contracts.Decomposer) and not isinstance(kb, contracts.DecomposerWithCache)
    cached = CachedDecomposer(kb, DecompositionCache("redis://127.0.0.1:6379/0"))
    assert isinstance(cached, contracts.DecomposerWithCache)
    geometric = GeometricSegmenter()
    assert isinstance(geometric, contracts.Segmenter) and not isinstance(geometric, contracts.BatchSegmenter)


def test_the_warm_up_frame_runs_through_the_embedded_segmenter_and_proposer():
    """What the services run before SERVING reaches the stages' real work: an object, its mask, grasps on it."""
    import numpy as np

    from grasp_proposer.antipodal import AntipodalSampler
    from segmenter.geometric import GeometricSegmenter
    frame = contracts.warm_up_frame()
    seg = GeometricSegmenter().segment(frame, "mug", ["handle"], ["rim"])
    assert seg.object.found and seg.object.mask[frame.depth < 0.79].mean() > 0.2
    grasps = AntipodalSampler().propose(frame.depth, frame.intrinsics, frame.T_world_cam)
    assert len(grasps) > 0
    # Contacts on the box: its top is 5 cm above the table, and it lies under the camera.
    assert (np.abs(grasps.contacts[:, :2]).max(axis=1) < 0.05).all()
    assert isinstance(GeometricSegmenter(), contracts.Warmable) and isinstance(AntipodalSampler(), contracts.Warmable)
