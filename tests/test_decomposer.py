import pytest

from llm_decomposer.core import KnowledgeBaseDecomposer, UnknownTask
from ovalgrasp.errors import InvalidInput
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


@pytest.mark.parametrize("embeddings", [True, False])
def test_unknown_object_is_unknown_not_a_guess(embeddings):
    for task in ("recalibrate the spectrometer", "tell me a joke", "book a flight to paris"):
        with pytest.raises(UnknownTask):
            KnowledgeBaseDecomposer(embeddings=embeddings).decompose(task)


@pytest.fixture(scope="module")
def with_embeddings():
    d = KnowledgeBaseDecomposer(embeddings=True)
    d.warm()
    return d


@pytest.mark.parametrize("text,obj,desirable", [
    ("I'd like a hot drink", "mug", {"handle"}),
])
def test_embeddings_decompose_what_keywords_miss(with_embeddings, text, obj, desirable):
    with pytest.raises(UnknownTask):
        KnowledgeBaseDecomposer(embeddings=False).decompose(text)
    r = with_embeddings.decompose(text)
    assert r.object == obj and set(r.desirable) == desirable


def test_an_object_close_to_a_known_type_is_named_as_an_analogy(with_embeddings):
    r = with_embeddings.decompose("hug the stuffed rabbit")
    assert (r.object, r.analogy_of, r.desirable) == ("stuffed rabbit", "teddy bear", ("body",))


def test_compound_name_takes_the_head_noun():
    r = KnowledgeBaseDecomposer(embeddings=False).decompose("make holes in the brick with the hammer drill")
    assert r.object == "power drill"


@pytest.mark.parametrize("text,obj", [
    ("pass the teapot across so they can hold it", "teapot"),
    ("can you hand me the knife", "knife"),
    ("open the can", "soup can"),
    ("pour the soup from the can", "soup can"),
])
def test_the_modal_can_is_not_a_tin_can(text, obj):
    assert KnowledgeBaseDecomposer(embeddings=False).decompose(text).object == obj


def test_encoder_loads_offline_from_the_package(monkeypatch):
    from llm_decomposer.embedding import MiniLMEncoder, model_dir
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    e = MiniLMEncoder(model_dir())
    v = e.encode(["pour the tea", "pour some tea", "tighten the bolt"])
    assert v.shape == (3, 384) and abs(float(v[0] @ v[0]) - 1) < 1e-5
    assert v[0] @ v[1] > v[0] @ v[2] + 0.2


@pytest.mark.parametrize("task", ["", "   ", "x" * 501])
def test_bad_task_names_the_field(task):
    with pytest.raises(InvalidInput) as e:
        KnowledgeBaseDecomposer().decompose(task)
    assert e.value.field == "task"


@pytest.mark.parametrize("text,obj", [
    ("throw the sponge into the bucket", "sponge"),  # where it goes is not what is grasped
    ("tip the dustpan into the trash can", "dustpan"),
    ("ladle the soup into the bowls", "ladle"),  # the verb names the tool
    ("shovel the sand into the flower pot", "shovel"),
    ("file my nails", "nail file"),  # verb + noun make the tool's name
    ("stir a spoonful of honey into the porridge", "spoon"),  # a measure names its object
    ("give me the scissors, blades first", "scissors"),  # "blades" is a part here, not a knife
    ("undo the screw behind the battery cover", "screwdriver"),  # "battery"/"batteries" count once
])
def test_grammar_picks_the_grasped_object(text, obj):
    assert KnowledgeBaseDecomposer(embeddings=False).decompose(text).object == obj


@pytest.mark.parametrize("text,part", [
    ("pick up the mug by its body", "body"),
    ("hold the knife by the blade", "blade"),
    ("grab the lid of the cooking pot", "lid"),
])
def test_the_part_to_hold_when_the_task_says_it(text, part):
    assert KnowledgeBaseDecomposer(embeddings=False).decompose(text).desirable == (part,)


def test_hanging_by_the_handle_keeps_the_handle_free():
    assert "handle" not in KnowledgeBaseDecomposer(embeddings=False).decompose(
        "hang the mug on a hook by its handle").desirable


def test_moving_a_fixture_is_no_grasp(with_embeddings):
    for task in ("carry the kitchen wall", "lift the ceiling"):
        with pytest.raises(UnknownTask):
            with_embeddings.decompose(task)


@pytest.mark.parametrize("text,obj,desirable", [
    ("flip open the cap of the ketchup bottle", "ketchup bottle", {"cap"}),  # the part named decides the verb's intent
    ("squeeze the ketchup bottle over the fries", "ketchup bottle", {"body"}),  # the object's name is no intent
    ("lift the lid of the teapot to add more leaves", "teapot", {"knob"}),  # a lid is lifted by its knob
    ("grab the lid of the cooking pot", "cooking pot", {"lid"}),  # … but held where the task says
])
def test_the_part_named_and_the_objects_name_in_choosing_the_intent(text, obj, desirable):
    r = KnowledgeBaseDecomposer(embeddings=False).decompose(text)
    assert r.object == obj and set(r.desirable) == desirable


@pytest.mark.parametrize("text,obj", [
    ("peel the cucumber", "peeler"),  # the verb's agent noun names the tool (before a "peeling knife")
    ("please water the roses", "watering can"),  # … or its gerund, after a request's opening words
    ("snip the thread", "scissors"),  # an implement's own task verb
])
def test_the_verb_names_the_tool_when_no_object_is_named(text, obj):
    assert KnowledgeBaseDecomposer(embeddings=False).decompose(text).object == obj


@pytest.mark.parametrize("text", ["turn around and dance", "open the window"])
def test_a_verb_with_no_object_or_a_generic_verb_names_no_tool(text):
    with pytest.raises(UnknownTask):
        KnowledgeBaseDecomposer(embeddings=False).decompose(text)


def test_accented_names_match():
    # 'cafetière' is one word (not 'cafeti re'): a name of the french press
    assert KnowledgeBaseDecomposer(embeddings=False).decompose("pour the coffee from the cafetière").object == "french press"


def test_an_unknown_source_is_likened_before_the_drink(with_embeddings):
    # neither word names a known type: the drink ("juice", close to a juice box) is not what gets grasped
    r = with_embeddings.decompose("drink the juice from the chalice")
    assert (r.analogy_of or r.object) == "drinking glass", r


def test_can_before_a_verb_is_the_modal_not_a_tin():
    r = KnowledgeBaseDecomposer(embeddings=False).decompose("hold the parcel so the camera can read the QR code")
    assert r.object == "cardboard box", r


def test_a_verb_shared_by_a_tool_and_what_it_works_on_names_the_tool():
    # "unlock" is a keyword of the key and of the padlock: the key is the implement that unlocks
    assert KnowledgeBaseDecomposer(embeddings=False).decompose("unlock the front door for me").object == "key"


def test_an_instrument_is_used_whatever_the_verb_does_to_the_other_object():
    # "open" is the envelope's intent; the letter opener is held by its handle to do it
    r = KnowledgeBaseDecomposer(embeddings=False).decompose("open this envelope with the letter opener")
    assert (r.object, r.desirable, r.undesirable) == ("letter opener", ("handle",), ("blade",)), r
    # named without "with"/"using", the shared intent stands: handed over by its working end
    r = KnowledgeBaseDecomposer(embeddings=False).decompose("pass me the letter opener")
    assert (r.desirable, r.undesirable) == (("blade",), ("handle",)), r
