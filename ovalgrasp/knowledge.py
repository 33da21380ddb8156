"""The knowledge base of objects, parts and tasks (ovalgrasp/data/knowledge_base.yaml)."""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

import yaml


@dataclass(frozen=True)
class PartInfo:
    name: str
    synonyms: tuple[str, ...]
    rule: dict | str


@dataclass(frozen=True)
class Intent:
    name: str
    desirable: tuple[str, ...]
    undesirable: tuple[str, ...]
    keywords: tuple[str, ...]


@dataclass(frozen=True)
class ObjectInfo:
    name: str
    synonyms: tuple[str, ...]
    shape: str
    footprint_m: tuple[float, float]
    height_m: tuple[float, float]
    parts: dict[str, PartInfo]
    intents: dict[str, Intent]


@dataclass(frozen=True)
class KnowledgeBase:
    version: int
    objects: dict[str, ObjectInfo]
    handover_keywords: tuple[str, ...]

    def canonical_part(self, obj: str, name: str) -> str | None:
        """Map a part name or synonym (any case, plural) to the object's canonical part name."""
        info = self.objects.get(obj)
        if info is None:
            return None
        key = normalise(name)
        for part in info.parts.values():
            if key in (normalise(s) for s in (part.name, *part.synonyms)):
                return part.name
        return None


def normalise(text: str) -> str:
    """Lower case, single spaces, crude singular per word ('handles' → 'handle', 'blades' → 'blade')."""
    words = re.findall(r"[a-z0-9]+", re.sub(r"'s\b", "", text.lower()))
    out = []
    for w in words:
        if len(w) > 3 and w.endswith("ies"):
            w = w[:-3] + "y"
        elif len(w) > 3 and w.endswith("s") and not w.endswith(("ss", "us")):
            w = w[:-1]
        out.append(w)
    return " ".join(out)


@lru_cache(maxsize=1)
def load_knowledge_base() -> KnowledgeBase:
    raw = yaml.safe_load(resources.files("ovalgrasp").joinpath("data/knowledge_base.yaml").read_text())
    objects = {}
    for name, o in raw["objects"].items():
        parts = {p: PartInfo(p, tuple(v.get("synonyms", [p])), v.get("rule", "core")) for p, v in o["parts"].items()}
        intents = {k: Intent(k, tuple(v["desirable"]), tuple(v.get("undesirable", [])), tuple(v.get("keywords", [])))
                   for k, v in o["tasks"].items()}
        for intent in intents.values():
            unknown = set(intent.desirable + intent.undesirable) - set(parts)
            if unknown:
                raise ValueError(f"knowledge base: {name}.{intent.name} names unknown parts {sorted(unknown)}")
        objects[name] = ObjectInfo(name, tuple(o["synonyms"]), o["shape"], tuple(o["footprint_m"]),
                                   tuple(o["height_m"]), parts, intents)
    return KnowledgeBase(raw["version"], objects, tuple(raw["generic_intents"]["handover"]))
