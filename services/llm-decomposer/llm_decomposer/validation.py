"""Checks every decomposition answer passes before it is used, whatever produced it.

An answer is normalised (lower case, articles dropped, singular, knowledge-base synonyms → canonical
part names) and rejected, with the reason, when: no desirable part; a part in both lists; a part that
names the object itself ("the mug" as a part of a mug); or an object that the task does not plausibly
mean (the task names another known object and nothing ties it to this one), or a substance or action
of a known task rather than an object ("tea" for "pour the tea"). A backend re-asks once
with the reason; a second rejection is an error, never passed on.
"""
from __future__ import annotations

import re

from ovalgrasp.knowledge import KnowledgeBase, load_knowledge_base, normalise
from ovalgrasp.types import Decomposition

ARTICLES = re.compile(r"^(the|a|an|its|their|his|her)\s+")


class DecompositionRejected(ValueError):
    pass


def _clean(name: str) -> str:
    return ARTICLES.sub("", normalise(name)).strip()


def _object_names(kb: KnowledgeBase, obj: str) -> set[str]:
    info = kb.objects.get(obj)
    return {normalise(obj), *(normalise(s) for s in (info.synonyms if info else ()))}


def _mentions(text: str, phrase: str) -> bool:
    return re.search(rf"\b{re.escape(phrase)}\b", text) is not None


def canonical_object(kb: KnowledgeBase, name: str) -> str:
    key = _clean(name)
    for obj in kb.objects.values():
        if key in _object_names(kb, obj.name):
            return obj.name
    return key


def validate(answer: Decomposition, task: str, kb: KnowledgeBase | None = None) -> Decomposition:
    """The normalised decomposition, or DecompositionRejected naming what is wrong."""
    kb = kb or load_knowledge_base()
    analogy = canonical_object(kb, answer.analogy_of) if answer.analogy_of else ""
    if analogy and analogy not in kb.objects:
        raise DecompositionRejected(f"analogy_of {answer.analogy_of!r} is not a known type")
    # An unknown object word is kept as the task said it (singular or not): open-vocabulary segmenters read it.
    obj = ARTICLES.sub("", " ".join(answer.object.lower().split())) if analogy else canonical_object(kb, answer.object)
    if not obj:
        raise DecompositionRejected("the object is empty")
    known = analogy or obj  # whose parts the names refer to

    def parts(names):
        out = []
        for n in names:
            p = _clean(n)
            if not p:
                continue
            p = kb.canonical_part(known, p) or p
            if p not in out:
                out.append(p)
        return out
    desirable, undesirable = parts(answer.desirable), parts(answer.undesirable)
    if not desirable:
        raise DecompositionRejected("no desirable part: name the part of the object to grasp")
    both = sorted(set(desirable) & set(undesirable))
    if both:
        raise DecompositionRejected(f"{', '.join(both)} listed as both desirable and undesirable")
    names = _object_names(kb, obj) | {normalise(obj)}
    own_parts = set(kb.objects[known].parts) if known in kb.objects else set()
    whole = [p for p in desirable + undesirable if p in names and p not in own_parts]  # a part name wins
    if whole:
        raise DecompositionRejected(f"{whole[0]!r} is the whole object, not a part of it: name parts such as "
                                    f"{', '.join(kb.objects[known].parts) if known in kb.objects else 'handle, body'}")
    text = normalise(task)
    if known not in kb.objects:
        holders = sorted(o.name for o in kb.objects.values()
                         if any(normalise(k) == obj for i in o.intents.values() for k in i.keywords))
        if holders:  # "tea", "coffee", "paint": what the task is about, not what the robot holds
            raise DecompositionRejected(f"{obj!r} is what the task acts on, not an object to grasp: name the "
                                        f"object the robot picks up, e.g. {' or '.join(holders[:2])}")
    if obj in kb.objects and not any(_mentions(text, n) for n in names):
        tied = any(_mentions(text, normalise(k)) for i in kb.objects[obj].intents.values() for k in i.keywords)
        named_other = [o for o in kb.objects if o != obj and any(_mentions(text, n) for n in _object_names(kb, o))]
        if named_other and not tied:
            raise DecompositionRejected(f"the task is about the {named_other[0]}, not the {obj}")
    return Decomposition(obj, tuple(desirable), tuple(undesirable), _object_colours(text, names),
                         analogy, answer.similarity if analogy else 0.0)


def _object_colours(text: str, names: set[str]) -> tuple[str, ...]:
    """Colour words right before a name of the object ("the red mug", "the dark blue kettle"), not elsewhere
    ("put the mug on the red shelf")."""
    from ovalgrasp.colours import colour_words
    words = text.split()
    found = []
    for i in range(len(words)):
        if any(" ".join(words[i:i + len(n.split())]) == n for n in names):
            found += [c for c in colour_words(" ".join(words[max(0, i - 2):i])) if c not in found]
    return tuple(found)
