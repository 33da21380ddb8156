"""Open world: the knowledge base's schema, analogy and abstention in the decomposer, look-alikes answered as
ambiguous, and a target hint that picks the object (segmenter, pipeline and HTTP API)."""
import copy
import json

import numpy as np
import pytest
import yaml

from ovalgrasp.knowledge import KnowledgeBaseError, build_knowledge_base, load_knowledge_base
from ovalgrasp.types import Frame, TargetHint


def _documents():
    from importlib import resources
    root = resources.files("ovalgrasp")
    return [yaml.safe_load(root.joinpath(f).read_text()) for f in ("data/knowledge_base.yaml",)]


@pytest.mark.parametrize("corrupt,message", [
    (lambda d: d["objects"]["mug"].update(colour="red"), "unknown keys"),
    (lambda d: d["objects"]["mug"]["parts"]["handle"].update(kind="loop"), "is not a part kind"),
    (lambda d: d["objects"]["kettle"]["synonyms"].append("cup"), "already a name of 'mug'"),
    (lambda d: d["objects"]["mug"]["tasks"]["use"].update(desirable=["lid"]), "unknown parts"),
    (lambda d: d["intents"]["pour"].update(desirable=["wing"]), "unknown part kinds"),
    (lambda d: d["objects"]["mug"].update(shape="round"), "shape"),
    (lambda d: d["objects"]["mug"].update(height_m=[0.2, 0.1]), "height_m"),
    (lambda d: d["objects"]["mug"]["parts"]["body"].update(rule={"squash": 1}), "rule"),
    (lambda d: d["objects"]["knife"]["parts"]["handle"].update(rule={"end": ["widest", 0.4]}), "rule end expects"),
    (lambda d: d["objects"]["mug"]["parts"]["body"].update(rule={"inside": ["handle", 1.5]}), "rule inside expects"),
    (lambda d: d["objects"]["mug"]["parts"]["handle"].update(rule={"inside": ["body", 0.2]}), "not a part listed before"),
    (lambda d: d["objects"]["knife"]["parts"]["handle"].update(rule={"end": ["wider", 0.4], "cut": "shape"}), "cut:"),
    (lambda d: d["objects"]["mug"]["parts"]["handle"].update(rule={"protrusion": "largest", "cut": "width"}), "cut:"),
])
def test_malformed_knowledge_fails_loudly_naming_the_entry(corrupt, message):
    docs = copy.deepcopy(_documents())
    build_knowledge_base(docs)  # the shipped data is valid
    corrupt(docs[0])
    with pytest.raises(KnowledgeBaseError, match=message):
        build_knowledge_base(docs)


def test_knowledge_base_covers_part_kinds_and_intents_for_every_type():
    kb = load_knowledge_base()
    assert len(kb.objects) >= 150
    for obj in kb.objects.values():
        assert any(p.rule == "core" for p in obj.parts.values()), obj.name
        for intent in kb.intent_names(obj.name):
            resolved = kb.resolve(obj.name, intent)
            assert resolved.desirable and set(resolved.desirable) <= set(obj.parts), (obj.name, intent)
            assert not set(resolved.desirable) & set(resolved.undesirable)
    # a type with no intents of its own still gets its parts by kind
    plain = next(o for o in kb.objects.values() if not o.intents and o.parts_of_kind("handle") and o.parts_of_kind("blade"))
    assert kb.resolve(plain.name, "use").desirable == tuple(plain.parts_of_kind("handle"))
    assert set(plain.parts_of_kind("blade")) <= set(kb.resolve(plain.name, "use").undesirable)
    assert kb.resolve(plain.name, "handover").desirable == tuple(plain.parts_of_kind("blade"))


@pytest.fixture(scope="module")
def core_decomposer():
    """The decomposer over the core types only, so that common words are surely outside its knowledge."""
    from llm_decomposer.core import KnowledgeBaseDecomposer
    d = KnowledgeBaseDecomposer(build_knowledge_base(_documents()))
    d.warm()
    return d


def test_an_unknown_object_word_maps_by_analogy_never_silently(core_decomposer):
    d = core_decomposer.decompose("stir the soup with the soup spoon")  # "soup spoon" ⊃ "spoon": named
    assert d.object == "spoon" and not d.analogy_of
    d = core_decomposer.decompose("hand me the teapot")
    assert d.object == "teapot" and d.analogy_of == "kettle" and 0.45 <= d.similarity <= 1
    assert d.desirable == ("body",) and d.undesirable == ("handle",)  # the kettle's hand-over
    assert d.as_dict()["analogy_of"] == "kettle"


def test_no_graspable_object_abstains_with_the_closest_types(core_decomposer):
    from llm_decomposer.core import UnknownTask
    with pytest.raises(UnknownTask) as info:
        core_decomposer.decompose("tell me a joke about the weather")
    assert len(info.value.candidates) == 3 and all(0 <= s < 0.5 for _, s in info.value.candidates)
    # No object word at all (the fuzzer's "🇺🇸" once listed `None`): the types nearest the whole task.
    with pytest.raises(UnknownTask) as info:
        core_decomposer.decompose("\U0001f1fa\U0001f1f8")
    assert len(info.value.candidates) == 3
    assert all(name in core_decomposer.kb.objects for name, _ in info.value.candidates)


def test_open_opens_the_cap_and_shared_intents_reach_types_without_their_own():
    from llm_decomposer.core import KnowledgeBaseDecomposer
    d = KnowledgeBaseDecomposer(embeddings=False)
    assert d.decompose("open the bottle").desirable == ("cap",)
    assert d.decompose("pass the hammer to the carpenter").desirable == ("head",)


def test_a_handover_holds_a_racket_by_its_frame_and_throat_and_a_hairbrush_by_its_paddle_not_its_pins():
    from llm_decomposer.core import KnowledgeBaseDecomposer
    d = KnowledgeBaseDecomposer(embeddings=False)
    racket = d.decompose("pass the tennis racket to the player")
    assert set(racket.desirable) == {"head", "throat"} and racket.undesirable == ("handle",)
    brush = d.decompose("pass her the hairbrush")
    assert brush.desirable == ("head",) and set(brush.undesirable) == {"handle", "bristles"}
    assert d.decompose("brush out the tangles with the hairbrush").desirable == ("handle",)


def _two_mugs():
    from sim.world import Placement, SceneSpec, World
    w = World(SceneSpec("two-mugs", [Placement("mug", 3, 0.85, -0.12, 1.5), Placement("mug", 3, 0.85, 0.12, 1.5)]))
    w.settle()
    r = w.render()
    masks = [np.isin(r.labels, [n + 1 for n, (inst, _) in enumerate(w.part_labels) if inst == i]) for i in (0, 1)]
    w.close()
    return Frame(r.rgb, r.depth, r.intrinsics, r.T_world_cam), masks


@pytest.fixture(scope="module")
def two_mugs():
    return _two_mugs()


def test_look_alikes_are_ambiguous_and_a_hint_chooses(two_mugs):
    from segmenter.geometric import GeometricSegmenter
    frame, masks = two_mugs
    g = GeometricSegmenter()
    seg = g.segment(frame, "mug", ["handle"], ["body"])
    assert seg.ambiguous and len(seg.candidates) == 2
    for i, mask in enumerate(masks):
        ys, xs = np.nonzero(mask)
        inside = [c for c in seg.candidates if c.box[0] <= xs.mean() <= c.box[2] and c.box[1] <= ys.mean() <= c.box[3]]
        assert len(inside) == 1
        for hint in (TargetHint(point=(float(np.median(xs)), float(np.median(ys)))),
                     TargetHint(box=(xs.min(), ys.min(), xs.max(), ys.max())), TargetHint(mask=mask)):
            chosen = g.segment(frame, "mug", ["handle"], ["body"], target=hint)
            assert not chosen.ambiguous and chosen.object.found
            iou = (chosen.object.mask & mask).sum() / (chosen.object.mask | mask).sum()
            assert iou > 0.7, (i, hint.as_dict())
            assert chosen.parts[0].found  # the parts are still inferred


def test_a_twin_seen_in_part_is_a_look_alike_and_a_worse_fit_must_look_closer():
    from segmenter.geometric import look_alike
    whisk = np.array([0.25, 0.045, 0.055])
    seen_in_part = whisk * np.array([0.75, 0.7, 0.8])  # 36% narrower: a wire whisk's far side unseen
    assert look_alike(0.0, whisk, whisk * 0.9)
    assert look_alike(0.0, whisk, seen_in_part)  # fits the priors as well, so alike
    assert not look_alike(0.0, whisk, whisk * np.array([0.6, 0.5, 0.8]))  # half as wide: another object
    assert not look_alike(0.15, whisk, seen_in_part)  # as far off and a worse fit
    assert look_alike(0.15, whisk, whisk * 0.9)
    assert not look_alike(0.25, whisk, whisk)  # twins in shape, but a much worse fit to the priors


@pytest.mark.parametrize("rival", ["soda can", "soup can"])
def test_a_type_known_by_its_label_is_not_confused_with_a_plain_can(rival):
    """A plain drink can fits a soup can's size as well as a second soup can does: the label tells them apart."""
    from segmenter.geometric import GeometricSegmenter
    from sim.world import Placement, SceneSpec, World
    w = World(SceneSpec("cans", [Placement("soup can", 3, 0.85, -0.1, 0.0), Placement(rival, 4, 0.85, 0.1, 0.0)]))
    w.settle()
    r = w.render()
    soup = np.isin(r.labels, [n + 1 for n, (inst, _) in enumerate(w.part_labels) if inst == 0])
    w.close()
    seg = GeometricSegmenter().segment(Frame(r.rgb, r.depth, r.intrinsics, r.T_world_cam), "soup can", ["body"],
                                       ["label"])
    assert seg.ambiguous == (rival == "soup can")
    if rival == "soda can":
        assert (seg.object.mask & soup).sum() / (seg.object.mask | soup).sum() > 0.7


def test_twins_that_fit_the_priors_badly_are_look_alikes_too(two_mugs):
    from segmenter.geometric import GeometricSegmenter, choose_target
    from ovalgrasp.geometry import cluster_objects, flat_floor, shared_tabletop
    from ovalgrasp.knowledge import load_knowledge_base
    frame, _ = two_mugs
    info = load_knowledge_base().objects["scissors"]  # two mugs are poor scissors, and equally poor
    top = shared_tabletop(frame.depth, frame.intrinsics, frame.T_world_cam)
    labels = cluster_objects(top.points_world, top.height, min_height=flat_floor(top.height))
    choice = choose_target(info, labels, np.c_[top.points_world[:, :2], top.height], frame.rgb, top.pixels)
    assert choice.rivals[0][0] > 1.0  # a poor fit
    seg = GeometricSegmenter().segment(frame, "scissors", ["finger loops"], ["blades"])
    assert seg.ambiguous and len(seg.candidates) == 2


def test_http_ambiguity_has_no_selected_grasp_and_the_target_option_is_checked(two_mugs):
    from fastapi.testclient import TestClient

    from ovalgrasp.codecs import encode_depth_png, encode_png
    from orchestrator.app import create_app
    from orchestrator.stages import LocalStages
    frame, masks = two_mugs
    i = frame.intrinsics
    files = {"rgb": ("rgb.png", encode_png(frame.rgb), "image/png"),
             "depth": ("depth.png", encode_depth_png(frame.depth), "image/png")}
    base = {"intrinsics": json.dumps({"fx": i.fx, "fy": i.fy, "cx": i.cx, "cy": i.cy, "width": i.width,
                                      "height": i.height}),
            "T_world_cam": json.dumps(frame.T_world_cam.tolist()), "task": "drink coffee from the mug"}
    with TestClient(create_app(LocalStages())) as client:
        r = client.post("/v1/grasp", files=files, data=base)
        assert r.status_code == 200 and r.json()["ambiguous"] and r.json()["selected_grasp"] is None
        assert len(r.json()["ambiguous_objects"]) == 2
        ys, xs = np.nonzero(masks[1])
        r = client.post("/v1/grasp", files=files, data={**base, "options": json.dumps({"target": [int(xs.mean()), int(ys.mean())]})})
        assert r.status_code == 200 and not r.json()["ambiguous"] and r.json()["selected_grasp"] is not None
        contact = np.array(r.json()["selected_grasp"]["contact_m"])
        px = int(round(i.fx * contact[0] / contact[2] + i.cx))
        assert abs(px - xs.mean()) < abs(px - np.nonzero(masks[0])[1].mean())  # on the hinted mug
        for bad, why in (([1, 2, 3], "must be"), ([5000, 10], "outside"), ([10, 10, 5, 5], "x0 < x1"), ("here", "must be")):
            r = client.post("/v1/grasp", files=files, data={**base, "options": json.dumps({"target": bad})})
            assert r.status_code == 422 and r.json()["detail"][0]["field"] == "options.target", bad
            assert why in r.json()["detail"][0]["msg"]
        r = client.post("/v1/grasp", files=files, data={**base, "task": "tell me a joke about the weather"})
        assert r.status_code == 422 and r.json()["detail"][0]["field"] == "task"
        assert len(r.json()["detail"][0]["closest_known_types"]) == 3


def test_cli_takes_a_target_and_names_a_bad_one(tmp_path, capsys, two_mugs):
    from orchestrator.cli import main
    from ovalgrasp.codecs import encode_depth_png, encode_mask_png, encode_png
    frame, masks = two_mugs
    i = frame.intrinsics
    (tmp_path / "rgb.png").write_bytes(encode_png(frame.rgb))
    (tmp_path / "depth.png").write_bytes(encode_depth_png(frame.depth))
    (tmp_path / "intr.json").write_text(json.dumps({"fx": i.fx, "fy": i.fy, "cx": i.cx, "cy": i.cy,
                                                    "width": i.width, "height": i.height}))
    (tmp_path / "pose.json").write_text(json.dumps(frame.T_world_cam.tolist()))
    (tmp_path / "mask.png").write_bytes(encode_mask_png(masks[0]))
    common = ["grasp", "--rgb", str(tmp_path / "rgb.png"), "--depth", str(tmp_path / "depth.png"), "--intrinsics",
              str(tmp_path / "intr.json"), "--camera-pose", str(tmp_path / "pose.json"), "--task", "drink from the mug",
              "--out", str(tmp_path / "o.png")]
    assert main(common + ["--target", "1", "2", "3"]) == 2
    assert "--target" in capsys.readouterr().err
    assert main(common + ["--target-mask", str(tmp_path / "mask.png")]) == 0
    body = json.loads(capsys.readouterr().out)
    assert body["target"] == {"mask_pixels": int(masks[0].sum())} and body["selected_grasp"] is not None
    assert main(common[:-4] + ["--task", "tell me a joke about the weather", "--out", str(tmp_path / "o.png")]) == 2
    assert "closest known types" in capsys.readouterr().err
