"""Every rejection case of decomposition validation, and the normalisation."""
import pytest

from llm_decomposer.validation import DecompositionRejected, validate
from ovalgrasp.types import Decomposition


def D(obj, desirable, undesirable=()):
    return Decomposition(obj, tuple(desirable), tuple(undesirable))


def test_normalises_case_articles_plurals_and_synonyms():
    d = validate(D("Teakettle", ["The Grip"], ["its Spouts", "LID"]), "pour the tea from the teakettle")
    assert d == D("kettle", ["handle"], ["spout", "lid"])


@pytest.mark.parametrize("answer,task,reason", [
    (D("mug", []), "drink from the mug", "no desirable part"),
    (D("mug", ["", "  "]), "drink from the mug", "no desirable part"),
    (D("mug", ["handle"], ["Handles"]), "drink from the mug", "both desirable and undesirable"),
    (D("mug", ["the mug"]), "drink from the mug", "whole object"),
    (D("knife", ["cup"], []), "cut bread with the knife", None),  # an unknown part passes: segmenter says not found
    (D("hammer", ["handle"], ["head"]), "drink coffee from the mug", "about the mug, not the hammer"),
    (D("", ["handle"]), "drink", "object is empty"),
])
def test_rejections(answer, task, reason):
    if reason is None:
        assert validate(answer, task).desirable == ("cup",)
        return
    with pytest.raises(DecompositionRejected, match=reason):
        validate(answer, task)


def test_an_object_the_task_only_implies_is_accepted():
    assert validate(D("toothbrush", ["handle"], ["head"]), "brush my teeth").object == "toothbrush"
    assert validate(D("toothbrush", ["handle"]), "brush my teeth with the toothbrush in the mug").object == "toothbrush"
    assert validate(D("gizmo", ["knob"]), "turn the gizmo on").object == "gizmo"  # unknown to the KB: not judged


def test_a_part_named_like_its_object_is_still_a_part():
    # the cereal box's part "box", the knife's part "blade" (also names for the whole object)
    assert validate(D("cereal box", ["box"], ["barcode"]), "scan the cereal box").desirable == ("box",)
    assert validate(D("knife", ["blade"], ["handle"]), "hand the knife over").desirable == ("blade",)
