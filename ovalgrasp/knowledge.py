"""The knowledge base: part kinds, intents shared by every object, object types and their parts.

Data in ovalgrasp/data/knowledge_base.yaml (kinds, intents, the core types) and knowledge_objects.yaml (more
types), validated at load: an unknown key, a part of no known kind, a duplicate object synonym, an intent that
names a part the object lacks, or a malformed rule raises KnowledgeBaseError naming the entry.
"""
from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, replace
from functools import lru_cache
from importlib import resources

import yaml

SHAPES = ("upright", "elongated", "box")
RULE_KINDS = ("core", "top", "bump", "arch", "bottom", "narrow_end", "band", "section", "protrusion", "end", "inside",
              "texture")
END_BY = ("wider", "narrower", "taller", "shorter", "bigger", "far", "near")  # which end an `end` rule takes
END_CUTS = ("colour", "width")  # an end's cut moves to a colour change near it (default), or stays at the width step
FILES = ("data/knowledge_base.yaml", "data/knowledge_objects.yaml")


class KnowledgeBaseError(ValueError):
    """The knowledge-base data is malformed; the message names the entry."""


@dataclass(frozen=True)
class PartKind:
    name: str
    synonyms: tuple[str, ...]
    rules: dict  # shape → default segmenter rule


@dataclass(frozen=True)
class PartInfo:
    name: str
    kind: str
    synonyms: tuple[str, ...]
    rule: dict | str


@dataclass(frozen=True)
class Intent:
    """desirable / undesirable: part names for an object's own intent, part kinds for a shared one."""
    name: str
    desirable: tuple[str, ...]
    undesirable: tuple[str, ...]
    keywords: tuple[str, ...]


@dataclass(frozen=True)
class ObjectInfo:
    name: str
    synonyms: tuple[str, ...]
    description: str
    shape: str
    footprint_m: tuple[float, float]
    height_m: tuple[float, float]
    parts: dict[str, PartInfo]
    intents: dict[str, Intent]  # the object's own, refining the shared ones
    suite_tuned: bool = False  # a core type (knowledge_base.yaml), its priors tuned on the simulated suite

    def parts_of_kind(self, kind: str) -> list[str]:
        return [p.name for p in self.parts.values() if p.kind == kind]


@dataclass(frozen=True)
class KnowledgeBase:
    version: int
    kinds: dict[str, PartKind]
    intents: dict[str, Intent]  # shared, by part kind
    objects: dict[str, ObjectInfo]

    def canonical_part(self, obj: str, name: str) -> str | None:
        """Map a part name or synonym (any case, plural) to the object's canonical part name; a word that names a
        part kind ("grip" for handle) maps to the object's first part of that kind."""
        info = self.objects.get(obj)
        if info is None:
            return None
        key = normalise(name)
        for part in info.parts.values():
            if key in (normalise(s) for s in (part.name, *part.synonyms)):
                return part.name
        for kind in self.kinds.values():
            if key in (normalise(s) for s in (kind.name, *kind.synonyms)):
                of_kind = info.parts_of_kind(kind.name)
                if of_kind:
                    return of_kind[0]
        return None

    def type_named(self, name: str) -> str | None:
        """The type one of whose names this is (case, plurals, spaces and hyphens aside), else None."""
        key = normalise(name.replace("-", " "))
        for obj in self.objects.values():
            if key in (normalise(s.replace("-", " ")) for s in obj.synonyms):
                return obj.name
        return None

    def intent_names(self, obj: str) -> list[str]:
        """The intents a task about `obj` can have: its own, then the shared ones it does not refine."""
        own = list(self.objects[obj].intents)
        return own + [i for i in self.intents if i not in own]

    def keywords(self, obj: str, intent: str) -> tuple[str, ...]:
        """Keywords of an intent for this object: its own plus the shared intent's of the same name, without the
        object's own names ("hammer" names the object in "pass the hammer", it does not ask to hammer)."""
        own = self.objects[obj].intents.get(intent)
        shared = self.intents.get(intent)
        names = {normalise(s) for s in self.objects[obj].synonyms}
        words = (own.keywords if own else ()) + (shared.keywords if shared else ())
        return tuple(k for k in dict.fromkeys(words) if normalise(k) not in names)

    def resolve(self, obj: str, intent: str) -> Intent:
        """The intent with part names of `obj`: the object's own when it has one, else the shared intent's kinds
        mapped onto its parts (desirable: the first preferred kind it has, else its core part)."""
        info = self.objects[obj]
        if intent in info.intents:
            return info.intents[intent]
        shared = self.intents[intent]
        desirable: list[str] = []
        for kind in shared.desirable:
            desirable = info.parts_of_kind(kind)
            if desirable:
                break
        if not desirable:
            desirable = [p.name for p in info.parts.values() if p.rule == "core"][:1]
        undesirable = [p.name for p in info.parts.values() if p.kind in shared.undesirable and p.name not in desirable]
        return Intent(intent, tuple(desirable), tuple(undesirable), shared.keywords)


def fold_accents(text: str) -> str:
    """'cafetière' → 'cafetiere': accented letters as their plain ones (dropped as word breaks otherwise)."""
    return unicodedata.normalize("NFKD", text).encode("ascii", "ignore").decode()


def normalise(text: str) -> str:
    """Lower case, accents folded, single spaces, crude singular per word ('handles' → 'handle')."""
    words = re.findall(r"[a-z0-9]+", re.sub(r"'s\b", "", fold_accents(text).lower()))
    out = []
    for w in words:
        if len(w) > 3 and w.endswith("ies"):
            w = w[:-3] + "y"
        elif len(w) > 3 and w.endswith("s") and not w.endswith(("ss", "us")):
            w = w[:-1]
        out.append(w)
    return " ".join(out)


def _keys(where: str, entry, allowed: set[str], required: set[str] = frozenset()) -> dict:
    if not isinstance(entry, dict):
        raise KnowledgeBaseError(f"{where}: expected a mapping, got {type(entry).__name__}")
    unknown = set(entry) - allowed
    if unknown:
        raise KnowledgeBaseError(f"{where}: unknown keys {sorted(unknown)} (allowed: {sorted(allowed)})")
    missing = required - set(entry)
    if missing:
        raise KnowledgeBaseError(f"{where}: missing keys {sorted(missing)}")
    return entry


def _check_rule(where: str, rule) -> None:
    kind = rule if isinstance(rule, str) else (next(iter(rule)) if isinstance(rule, dict) and rule else None)
    if kind not in RULE_KINDS:
        raise KnowledgeBaseError(f"{where}: rule {rule!r} is not one of {', '.join(RULE_KINDS)}")
    if isinstance(rule, dict) and "cut" in rule and (kind != "end" or rule["cut"] not in END_CUTS):
        raise KnowledgeBaseError(f"{where}: cut: is for end rules only, one of {' | '.join(END_CUTS)}; got {rule!r}")
    if kind == "end":
        value = rule["end"]
        if (not isinstance(value, (list, tuple)) or len(value) != 2 or value[0] not in END_BY
                or not isinstance(value[1], (int, float)) or not 0 < value[1] < 1):
            raise KnowledgeBaseError(f"{where}: rule end expects [{' | '.join(END_BY)}, share of the length in (0, 1)],"
                                     f" got {value!r}")
    if kind == "inside":
        value = rule["inside"]
        if (not isinstance(value, (list, tuple)) or len(value) != 2 or not isinstance(value[0], str)
                or not isinstance(value[1], (int, float)) or not 0 < value[1] < 1):
            raise KnowledgeBaseError(f"{where}: rule inside expects [a part listed before it, share of its depth in "
                                     f"(0, 1)], got {value!r}")


def _range(where: str, value) -> tuple[float, float]:
    if (not isinstance(value, (list, tuple)) or len(value) != 2 or not all(isinstance(v, (int, float)) for v in value)
            or not 0 < value[0] < value[1]):
        raise KnowledgeBaseError(f"{where}: expected [lo, hi] with 0 < lo < hi, got {value!r}")
    return float(value[0]), float(value[1])


def _intent(where: str, name: str, raw) -> Intent:
    raw = _keys(where, raw, {"desirable", "undesirable", "keywords"}, {"desirable"})
    return Intent(name, tuple(raw["desirable"]), tuple(raw.get("undesirable", [])), tuple(raw.get("keywords", [])))


def _object(name: str, raw, kinds: dict[str, PartKind]) -> ObjectInfo:
    where = f"object {name!r}"
    raw = _keys(where, raw, {"synonyms", "description", "shape", "footprint_m", "height_m", "parts", "tasks"},
                {"synonyms", "description", "shape", "footprint_m", "height_m", "parts"})
    if raw["shape"] not in SHAPES:
        raise KnowledgeBaseError(f"{where}: shape {raw['shape']!r} is not one of {', '.join(SHAPES)}")
    synonyms = tuple(str(s).lower() for s in raw["synonyms"])
    if not synonyms or synonyms[0] != name:
        raise KnowledgeBaseError(f"{where}: the first synonym must be the name itself")
    parts = {}
    for pname, p in (raw["parts"] or {}).items():
        pwhere = f"{where} part {pname!r}"
        p = _keys(pwhere, p, {"kind", "synonyms", "rule"}, {"kind"})
        if p["kind"] not in kinds:
            raise KnowledgeBaseError(f"{pwhere}: kind {p['kind']!r} is not a part kind ({', '.join(sorted(kinds))})")
        rule = p.get("rule", kinds[p["kind"]].rules[raw["shape"]])
        _check_rule(pwhere, rule)
        if isinstance(rule, dict) and "inside" in rule and rule["inside"][0] not in parts:
            raise KnowledgeBaseError(f"{pwhere}: rule inside names {rule['inside'][0]!r}, not a part listed before it")
        parts[pname] = PartInfo(pname, p["kind"], tuple(p.get("synonyms", [pname])), rule)
    if not parts:
        raise KnowledgeBaseError(f"{where}: no parts")
    if not any(p.rule == "core" for p in parts.values()):  # the body (else the handle, else the last part) is core
        core = next((p for k in ("body", "handle") for p in parts.values() if p.kind == k), list(parts.values())[-1])
        parts[core.name] = PartInfo(core.name, core.kind, core.synonyms, "core")
    intents = {}
    for iname, i in (raw.get("tasks") or {}).items():
        intent = _intent(f"{where} task {iname!r}", iname, i)
        unknown = set(intent.desirable + intent.undesirable) - set(parts)
        if unknown:
            raise KnowledgeBaseError(f"{where} task {iname!r}: names unknown parts {sorted(unknown)}")
        intents[iname] = intent
    return ObjectInfo(name, synonyms, str(raw["description"]), raw["shape"], _range(f"{where} footprint_m",
                      raw["footprint_m"]), _range(f"{where} height_m", raw["height_m"]), parts, intents)


def build_knowledge_base(documents: list[dict]) -> KnowledgeBase:
    """A validated knowledge base from parsed YAML documents: the first holds version, part_kinds and intents;
    each may hold objects."""
    head = _keys("knowledge base", documents[0], {"version", "part_kinds", "intents", "objects"},
                 {"version", "part_kinds", "intents"})
    kinds = {}
    for name, k in head["part_kinds"].items():
        k = _keys(f"part kind {name!r}", k, {"synonyms", "rules"}, {"rules"})
        rules = _keys(f"part kind {name!r} rules", k["rules"], set(SHAPES), set(SHAPES))
        for shape, rule in rules.items():
            _check_rule(f"part kind {name!r} rule for {shape}", rule)
        kinds[name] = PartKind(name, tuple(k.get("synonyms", [name])), rules)
    intents = {}
    for name, i in head["intents"].items():
        intent = _intent(f"intent {name!r}", name, i)
        unknown = set(intent.desirable + intent.undesirable) - set(kinds)
        if unknown:
            raise KnowledgeBaseError(f"intent {name!r}: names unknown part kinds {sorted(unknown)}")
        intents[name] = intent
    if "use" not in intents:
        raise KnowledgeBaseError("intents: the default intent 'use' is missing")
    objects: dict[str, ObjectInfo] = {}
    owner: dict[str, str] = {}
    for n, doc in enumerate(documents):
        if n:
            _keys(f"knowledge base document {n}", doc, {"objects"})
        for name, raw in (doc.get("objects") or {}).items():
            if name in objects:
                raise KnowledgeBaseError(f"object {name!r} is defined twice")
            info = _object(name, raw, kinds)
            if n == 0:
                info = replace(info, suite_tuned=True)
            for s in info.synonyms:
                key = normalise(s)
                if key in owner:
                    raise KnowledgeBaseError(f"synonym {s!r} of {name!r} is already a name of {owner[key]!r}")
                owner[key] = name
            objects[name] = info
    return KnowledgeBase(int(head["version"]), kinds, intents, objects)


@lru_cache(maxsize=1)
def load_knowledge_base() -> KnowledgeBase:
    root = resources.files("ovalgrasp")
    documents = [yaml.safe_load(root.joinpath(f).read_text()) for f in FILES if root.joinpath(f).is_file()]
    return build_knowledge_base(documents)
