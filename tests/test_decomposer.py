import pytest

from llm_decomposer.core import KnowledgeBaseDecomposer, UnknownTask
from ovalgrasp.camera import InvalidInput
from sim.tasks import TASKS, VISUAL_TASKS


def test_knowledge_base_decomposes_every_suite_task():
    d = KnowledgeBaseDecomposer()
    tasks = [t for ts in TASKS.values() for t in ts] + VISUAL_TASKS
    correct = 0
    for t in tasks:
        r = d.decompose(t.text)
        correct += r.object == t.object and set(r.desirable) == set(t.desirable) and not set(r.undesirable) & set(t.desirable)
    assert correct / len(tasks) >= 0.95


@pytest.mark.parametrize("text,obj,desirable", [
    ("could you slice the tomato with that knife", "knife", {"handle"}),
    ("give the hammer to the carpenter", "hammer", {"head"}),
    ("sip some coffee", "mug", {"handle"}),
])
def test_unseen_phrasings(text, obj, desirable):
    r = KnowledgeBaseDecomposer().decompose(text)
    assert r.object == obj and set(r.desirable) == desirable


def test_unknown_object_is_unknown_not_a_guess():
    with pytest.raises(UnknownTask):
        KnowledgeBaseDecomposer().decompose("recalibrate the spectrometer")


@pytest.mark.parametrize("task", ["", "   ", "x" * 501])
def test_bad_task_names_the_field(task):
    with pytest.raises(InvalidInput) as e:
        KnowledgeBaseDecomposer().decompose(task)
    assert e.value.field == "task"
