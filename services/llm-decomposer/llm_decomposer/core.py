"""Task → {object, desirable parts, undesirable parts}. The knowledge-base backend (embedded default).

The object, in this order: a known type named in the task (its synonyms); a known type two of whose own task
keywords occur ("sip my coffee" → mug); a type the whole task is close to (all-MiniLM-L6-v2 against one
prototype sentence per type and intent); an object word of the task that is not a known type, mapped to the
nearest known type by analogy (its name and description), never silently: the answer carries `analogy_of` and
the similarity. Below the thresholds the answer is to abstain (UnknownTask, with the closest types), not a guess.
The parts come from the task's intent (keywords; the object's own intents refine the shared ones) resolved onto
the type's parts by part kind.
"""
from __future__ import annotations

import re
import threading

import numpy as np

from ovalgrasp.knowledge import Intent, KnowledgeBase, ObjectInfo, fold_accents, load_knowledge_base, normalise
from ovalgrasp.types import Decomposition

MAX_TASK_CHARS = 500

# Cosine similarities, tuned on bench/data/decomposer_dev_v2.yaml (a grid; the suite's tasks and paraphrases kept
# at 100%), never on the test set. The keyword-relaxed threshold was the main source of false accepts.
ACCEPT_SIMILARITY = 0.55  # task ↔ a type's prototype sentence, to accept a type the task does not name …
ACCEPT_SIMILARITY_WITH_KEYWORD = 0.45  # … or when one of the type's own task keywords also occurs
ANALOGY_SIMILARITY = 0.55  # object word ↔ a known type's names and description, to map one to the other
ANALOGY_MARGIN = 0.05  # an object word close to a type is named as an analogy unless the whole task is clearly closer
INTENT_MARGIN = 0.05  # over the default intent, when no intent keyword occurs
KEYWORD_BONUS = 0.1  # ranking tie-break in favour of objects whose keywords occur
CANDIDATES_LISTED = 3

# Words that are never the object of a task (for finding the object word of an unknown type).
FUNCTION_WORDS = set("""
a an the this that these those my your his her its our their some any one me us him them it i you we they he she
to of in on at by for with from into onto off out up down over under near next behind above below around through
and or but so then please could would can will should may might must shall do does did is are was were be been
being have has had let lets let's now just also too very really quite here there where what which who how when why
some something anything thing stuff bit piece kind sort want need like get got go going make give take hand pass
hold grab pick put use using used bring fetch carry move lift set place help while without safely carefully gently
quickly little big small large new old other another same right left front back top bottom side end first last
""".split())
# Words that describe an object without making it another kind ("the sharp knife", "a plastic bottle").
DESCRIPTIVE_WORDS = set("""
hot cold warm cool sharp blunt dull dirty clean empty full heavy light long short tall wide narrow thin thick
broken wet dry sticky open closed spare favourite favorite nice good best tiny huge whole half same usual
plastic metal metallic steel wooden wood glass paper ceramic rubber silver golden leather cardboard stainless
electric manual cordless kitchen quick
""".split())


# A clause after the verb is what it acts on ("measure how wide the window is").
CLAUSE_WORDS = {"how", "what", "whether", "if", "where", "which"}
DETERMINERS = {"a", "an", "the", "my", "your", "his", "her", "our", "their", "this", "that", "these", "those", "some"}
# "can" after a subject or before one is the modal verb ("so they can hold it", "can you pass …"), not a tin can.
MODAL_NAMES = {"can"}
SUBJECTS = {"i", "you", "we", "they", "he", "she", "it", "who", "that", "which", "one", "someone", "everyone", "so"}
# A name after these is where something goes ("empty the dustpan into the bin"), not what is grasped.
DESTINATIONS = {"into", "onto", "to"}
# A name after these is the tool the task is done with …
TOOL_WORDS = {"with", "using"}
# … and an unknown object word after these the instrument or the source of the task (what gets grasped) …
INSTRUMENT_WORDS = TOOL_WORDS | {"from"}
# … and after these a place (likened to a type only when nothing else is).
PLACE_WORDS = DESTINATIONS | {"on", "in", "at", "over"}
# Said before the verb of a request ("could you", "help me", "I need to"): the verb follows.
REQUEST_PREFIX = re.compile(r"^(?:(?:please|kindly|could you|can you|would you|will you|help me|i need to|i want to|"
                            r"i would like to|i d like to|let us|let|now|just)\s+)*")
# Score of a tool named by the imperative verb ("shovel the soil", "ladle the broth"): above a plain or source name,
# below an instrument named after "with"/"using".
TOOL_VERB_SCORE = 4.25
# Where the robot is told to hold the object: an imperative grasp verb with "by its handle", or "the handle of the
# pan" (normalised text; the phrase must name one of its parts). Not "hang it by its handle", "so I can hold it by".
GRASP_VERB = r"^(?:please |could you |can you |would you )?(?:hold|grab|grasp|take hold of|pick up|lift|carry)\b"
HOLD_BY = re.compile(GRASP_VERB + r"[a-z ]*? by (?:the|its|their) ((?:[a-z]+ ){0,2}?[a-z]+)(?= (?:and|to|so|then|while|"
                     r"please|with|on|in|into|onto|from|for|when|because)\b|$)")
HOLD_PART_OF = re.compile(GRASP_VERB + r" (?:the|its) ((?:[a-z]+ )?[a-z]+) of (?:the|that|this|my|your|its)\b")
NAMED_PART_BONUS = 1.0  # an intent that would grasp the part the task names, over one that only shares a verb
WORKING_ENDS = ("blade", "tip", "head", "bristles", "bowl", "nozzle", "spout")
# Things no hand lifts: as what a move verb acts on, the task has no graspable object ("lift the kitchen floor").
FIXTURES = set("""
floor wall ceiling roof room house home building ground earth world stair stairs staircase garden yard street road
sky sun moon star cloud wind air rain weather sunset sunrise ocean sea river lake mountain hill
""".split())


class UnknownTask(ValueError):
    """No graspable object the backend knows or can liken to a known type: abstain rather than guess.
    candidates: the closest known types, (name, similarity), best first."""

    def __init__(self, message: str, candidates: list[tuple[str, float]] | None = None):
        super().__init__(message)
        self.candidates = candidates or []


def validate_task(task: str) -> str:
    from ovalgrasp.errors import InvalidInput
    if not isinstance(task, str) or not task.strip():
        raise InvalidInput("task", "must be a non-empty sentence")
    if len(task) > MAX_TASK_CHARS:
        raise InvalidInput("task", f"is {len(task)} characters; at most {MAX_TASK_CHARS} are accepted")
    return task.strip()


def _phrase_hits(text: str, phrase: str) -> list[int]:
    """Word positions where `phrase` (normalised) starts in `text` (normalised)."""
    words = text.split()
    target = phrase.split()
    return [i for i in range(len(words) - len(target) + 1) if words[i:i + len(target)] == target]


def _verb_stems(name: str) -> set[str]:
    """Verbs an implement's name is made from: its agent noun ("peeler" → peel, "grater" → grate, "cutter" → cut)
    or its gerund ("watering can" → water, "measuring tape" → measure). Over-generated stems match no verb."""
    words = name.split()
    out = set()
    for w in words[-1:] if len(words) == 1 else words[:1]:
        suffix = "er" if len(words) == 1 else "ing"
        if len(w) > len(suffix) + 2 and w.endswith(suffix):
            stem = w[:-len(suffix)]
            out |= {stem, stem + "e"} | ({stem[:-1]} if len(stem) > 2 and stem[-1] == stem[-2] else set())
    return out


def stop_words(kb: KnowledgeBase) -> set[str]:
    """Words that never name the object of a task: function words, intent keywords, part-kind names."""
    stop = set(FUNCTION_WORDS)
    for intent in kb.intents.values():
        stop |= {normalise(k) for k in intent.keywords if " " not in k}
    for kind in kb.kinds.values():
        stop |= {normalise(s) for s in (kind.name, *kind.synonyms)}
    return stop


def object_words(task: str, stop: set[str]) -> list[str]:
    """Candidate object phrases of a task: runs of up to three words that are not `stop` words (`stop_words`) or
    colours, each run and its endings (English puts the head noun last: "watering can", "can")."""
    from ovalgrasp.colours import colour_words
    words = re.findall(r"[a-z][a-z'-]*", fold_accents(task).lower())
    runs, run = [], []
    for i, w in enumerate(words):
        imperative = i == 0 and len(words) > 1 and words[1] in DETERMINERS  # "book a flight": a verb
        if imperative or normalise(w) in stop or colour_words(w):
            if run:
                runs.append(run)
            run = []
        else:
            run.append(w.strip("'"))
    if run:
        runs.append(run)
    out = []
    for r in runs:
        r = r[-3:]
        out += [" ".join(r[i:]) for i in range(len(r))]
    return list(dict.fromkeys(out))


class KnowledgeBaseDecomposer:
    """Matches the object by its names, the task to an intent by keywords (verbs weigh most early), and
    falls back to sentence embeddings (all-MiniLM-L6-v2) for unnamed objects and unknown object words."""

    name = "knowledge-base"

    def __init__(self, kb: KnowledgeBase | None = None, embeddings: bool = True):
        self.kb = kb or load_knowledge_base()
        self.embeddings = embeddings
        self.model = f"kb-v{self.kb.version}" + ("+all-minilm-l6-v2" if embeddings else "")
        self._tables = None
        self._lock = threading.Lock()
        self._verbs = {normalise(k) for i in self.kb.intents.values() for k in i.keywords if " " not in k}
        # Per type, normalised once: its names, its own task keywords (each occurrence counts), and the words that
        # keep it what it is before one of its names ("soup tin", "tea kettle").
        self._stop = stop_words(self.kb)
        self._names = [normalise(s) for o in self.kb.objects.values() for s in o.synonyms]
        self._type_of = {normalise(s): o.name for o in self.kb.objects.values() for s in o.synonyms}
        self._single_names = {n for n in self._names if " " not in n}
        # Implements: a handle and a working end (a book's spine is a handle-kind part, yet "book a flight" is no tool)
        self._tools = {o.name for o in self.kb.objects.values() if o.parts_of_kind("handle") and any(
            o.parts_of_kind(k) for k in WORKING_ENDS)}
        self._carry_words = {normalise(k) for i in ("move", "handover") for k in self.kb.intents[i].keywords}
        # verb → the types it names most strongly: 3 a type's own name is made from it ("peeler", "watering can"), 2
        # another of its names' agent noun ("slicer" of a bread knife) or an implement's own single-word task verb
        # where at most two share it ("snip", not "turn"), 1 another name's gerund ("peeling knife"); never the verbs
        # of the shared intents other than use ("open" names no bottle opener, "pour" no jug)
        generic = {normalise(k) for n, i in self.kb.intents.items() if n != "use" for k in i.keywords} | FUNCTION_WORDS
        strength: dict[str, dict[str, int]] = {}

        def names(verb, type_name, k):
            strength.setdefault(verb, {})[type_name] = max(k, strength.get(verb, {}).get(type_name, 0))
        keyword_of: dict[str, set[str]] = {}
        for o in self.kb.objects.values():
            for syn in map(normalise, o.synonyms):
                for v in _verb_stems(syn):
                    names(v, o.name, 3 if syn == normalise(o.name) else 2 if " " not in syn else 1)
            if o.name in self._tools or o.parts_of_kind("handle"):
                for v in {normalise(k) for i in o.intents.values() for k in i.keywords if " " not in k}:
                    keyword_of.setdefault(v, set()).add(o.name)
        for v, types in keyword_of.items():
            if len(types) <= 2:
                for t in types:
                    names(v, t, 2)
        # "peel": the peeler; "slice": a knife or a bread knife (the task's wording decides)
        self._tools_of_verb = {v: {t for t, k in by.items() if k == max(by.values())}
                               for v, by in strength.items() if v not in generic}
        self._lexicon = {}
        for o in self.kb.objects.values():
            synonyms = [normalise(s) for s in o.synonyms]
            # once each: "battery" and "batteries" are one keyword, not two hits
            keywords = list(dict.fromkeys(normalise(k) for i in o.intents.values() for k in i.keywords))
            own = {w for s in synonyms for w in s.split()} | {
                normalise(k) for i in self.kb.intent_names(o.name) for k in self.kb.keywords(o.name, i)}
            self._lexicon[o.name] = (synonyms, keywords, own)

    def warm(self) -> None:
        """Load the encoder and embed the prototypes now rather than on the first unnamed object."""
        if self.embeddings:
            self._embedding_tables()

    def _embedding_tables(self):
        """(encoder, prototype keys, prototype vectors, type names, name vectors, description vectors)."""
        with self._lock:
            if self._tables is None:
                from .embedding import shared_encoder
                encoder = shared_encoder()
                keys, sentences = [], []
                for obj in self.kb.objects.values():
                    for intent in obj.intents.values():
                        words = intent.keywords or self.kb.intents["handover"].keywords
                        keys.append((obj.name, intent.name))
                        sentences.append(f"{' '.join(words[:4])} the {obj.name}")
                    keys.append((obj.name, ""))
                    sentences.append(f"the {obj.name}, {obj.description}")
                names = list(self.kb.objects)
                name_vectors = encoder.encode([", ".join(self.kb.objects[n].synonyms[:3]) for n in names])
                description_vectors = encoder.encode([f"{n}: {self.kb.objects[n].description}" for n in names])
                self._tables = (encoder, keys, encoder.encode(sentences), names, name_vectors, description_vectors)
            return self._tables

    def _similarities(self, task: str) -> dict[tuple[str, str], float]:
        encoder, keys, table, *_ = self._embedding_tables()
        return dict(zip(keys, (table @ encoder.encode([task])[0]).tolist()))

    def _implied_object(self, task: str, keyword_scores: dict[str, float]) -> tuple[str | None, float, dict]:
        """The type the whole task is closest to, if close enough (else None), its similarity and all of them."""
        sims = self._similarities(task)
        per_object = self._per_object(sims)
        best = max(per_object, key=lambda o: per_object[o] + KEYWORD_BONUS * (o in keyword_scores))
        s = per_object[best]
        ok = s >= ACCEPT_SIMILARITY or (best in keyword_scores and s >= ACCEPT_SIMILARITY_WITH_KEYWORD)
        return (best if ok else None), s, sims

    @staticmethod
    def _per_object(sims: dict[tuple[str, str], float]) -> dict[str, float]:
        """Each known type's closeness to the task: the best of its intents'."""
        per_object: dict[str, float] = {}
        for (obj, _), s in sims.items():
            per_object[obj] = max(per_object.get(obj, -1.0), s)
        return per_object

    def _nearest_to_task(self, sims: dict[tuple[str, str], float], k: int = CANDIDATES_LISTED) -> list[tuple[str, float]]:
        """The k known types the whole task is closest to, best first."""
        return sorted(self._per_object(sims).items(), key=lambda kv: -kv[1])[:k]

    def _type_similarities(self, phrase: str) -> tuple[list[str], np.ndarray]:
        """Every known type's closeness to an object phrase: mean of the similarity to its names and to its
        description. (type names, (T,) cosines)"""
        encoder, _, _, names, name_vectors, description_vectors = self._embedding_tables()
        v = encoder.encode([phrase])[0]
        return names, 0.5 * (name_vectors @ v) + 0.5 * (description_vectors @ v)

    def nearest_types(self, phrase: str, k: int = CANDIDATES_LISTED) -> list[tuple[str, float]]:
        """The k known types closest to an object phrase, best first."""
        names, s = self._type_similarities(phrase)
        return [(names[i], float(s[i])) for i in s.argsort()[::-1][:k]]

    def _similarity_to(self, phrase: str, type_name: str) -> float:
        names, s = self._type_similarities(phrase)
        return float(s[names.index(type_name)])

    def _analogy(self, task: str) -> tuple[str, str, float, list[tuple[str, float]]]:
        """(object word, nearest type, similarity, closest types) over the task's candidate object words. As for
        named objects, an instrument or source ("with the …", "from the …") that likens to a type is what gets
        grasped, before any other word; a place ("on the …", "into the …") comes last."""
        words = [w.strip("'") for w in re.findall(r"[a-z][a-z'-]*", fold_accents(task).lower())]  # as object_words
        best, best_rank = ("", "", -1.0, []), (-1, -1.0)
        for phrase in object_words(task, self._stop):
            near = self.nearest_types(phrase)
            if not near:
                continue
            at = _phrase_hits(" ".join(words), phrase)  # the phrase's first place as whole words
            before = words[max(0, at[0] - 3):at[0]] if at else []
            role = (2 if INSTRUMENT_WORDS & set(before[-2:]) else 0 if PLACE_WORDS & set(before) else 1)
            rank = (role if near[0][1] >= ANALOGY_SIMILARITY else -1, near[0][1])
            if rank > best_rank:
                best, best_rank = (phrase, near[0][0], near[0][1], near), rank
        return best

    def _object_scores(self, text: str, raw: list[str] | None = None
                       ) -> tuple[dict[str, float], dict[str, str], set[str]]:
        """Name hits score 2 per word (+2.5 after 'with'/'using', +1 after 'from'; a tool named by the imperative
        verb TOOL_VERB_SCORE); each of the type's own task keywords 0.4. Also, per type, the compound the task names
        when an unknown modifier stands before one of its names ("hedge shears", "carving knife"): another kind of
        object, named as an analogy; and the types named only as a destination ("into the bin").
        raw: the task's words as written, aligned with `text`'s."""
        scores: dict[str, float] = {}
        compounds: dict[str, str] = {}
        destinations: set[str] = set()
        names = self._names
        words = text.split()
        raw = raw if raw is not None and len(raw) == len(words) else words
        # "file my nails", "brush my teeth": the verb and a later noun make a tool's name ("nail file")
        verb_compound = {self._type_of.get(f"{w} {words[0]}") for w in words[1:]} - {None} if words else set()
        for name in verb_compound:
            scores[name] = TOOL_VERB_SCORE
        for obj in self.kb.objects.values():
            score, away = scores.get(obj.name, 0.0), 0.0
            synonyms, keywords, own_words = self._lexicon[obj.name]
            for syn in synonyms:
                for pos in _phrase_hits(text, syn):
                    following = " ".join(words[pos + len(syn.split()):])
                    if any((following == n or following.startswith(n + " "))
                           and not self.kb.canonical_part(obj.name, n) for n in names):
                        continue  # a modifier of the next name ("hammer drill"), not of its own part ("scissors blades")
                    if (pos == 0 and len(syn.split()) == 1 and syn not in self._verbs and obj.name in self._tools
                            and not verb_compound):
                        score = max(score, TOOL_VERB_SCORE)  # "ladle the broth": the verb names the tool it takes
                        continue
                    if pos == 0 and len(syn.split()) == 1 and (syn in self._verbs or (
                            len(words) > 1 and words[1] in DETERMINERS)):
                        continue  # the imperative verb ("brush my teeth", "book a flight"), not the brush or book
                    if syn in MODAL_NAMES and ((pos > 0 and words[pos - 1] in SUBJECTS) or (
                            pos + 1 < len(words) and (words[pos + 1] in SUBJECTS or words[pos + 1] in self._verbs))):
                        continue  # "… so the camera can read it": the modal before a verb
                    s = 2.0 * len(syn.split())
                    modifier = words[pos - 1] if pos > 0 else ""
                    if modifier and self._is_modifier(modifier) and modifier not in own_words and not any(
                            _phrase_hits(text, n) for n in names if modifier in n.split() and n != syn):
                        compounds[obj.name] = " ".join(raw[pos - 1:pos + len(syn.split())])
                    before = set(words[max(0, pos - 2):pos])
                    if TOOL_WORDS & before:
                        s += 2.5  # the instrument of the task is what gets grasped, however short its name
                    elif "from" in before:
                        s += 1.0  # … and the source of what is poured or taken
                    elif DESTINATIONS & set(words[max(0, pos - 3):pos]):
                        away = max(away, s)
                        continue
                    score = max(score, s)
            if not score and away:
                score = away
                destinations.add(obj.name)
            score += 0.4 * sum(1 for k in keywords if _phrase_hits(text, k))
            if score > 0:
                scores[obj.name] = score
        return scores, compounds, destinations

    def _part_to_hold(self, obj: str, text: str) -> str | None:
        """A part the task says to hold it by: "by its handle", "hold the handle of the pan"; else None."""
        for m in (*HOLD_BY.finditer(text), *HOLD_PART_OF.finditer(text)):  # at most one each
            phrase = m.group(1).split()
            for i in range(len(phrase)):  # "the long handle": the longest ending that names a part
                part = self.kb.canonical_part(obj, " ".join(phrase[i:]))
                if part:
                    return part
        return None

    def _part_of_earlier(self, obj: str, named: dict[str, float], text: str) -> bool:
        """Every name of `obj` in the task also names a part of a type named before it ("the scissors, blades
        first": blades of the scissors, not a knife)."""
        def first(o):
            return min((p for n in self._lexicon[o][0] for p in _phrase_hits(text, n)), default=None)
        hits = [n for n in self._lexicon[obj][0] if _phrase_hits(text, n)]
        start = first(obj)
        return bool(hits) and start is not None and any(
            o != obj and (first(o) is not None and first(o) < start)
            and all(self.kb.canonical_part(o, n) in self.kb.objects[o].parts and any(
                normalise(x) == n for p in self.kb.objects[o].parts.values() for x in (p.name, *p.synonyms))
                for n in hits) for o in named)

    def _named_as_instrument(self, obj: str, text: str) -> bool:
        """One of the type's names follows "with" or "using" (normalised text)."""
        words = text.split()
        return any(TOOL_WORDS & set(words[max(0, pos - 2):pos])
                   for n in self._lexicon[obj][0] for pos in _phrase_hits(text, n))

    def _verb_tools(self, text: str) -> list[str]:
        """Tools the request's verb names (normalised text, no object named): one whose name is the verb's agent
        noun or gerund ("peel" → peeler, "water" → watering can, "measure" → measuring tape) or whose own task
        keyword it is ("snip" → scissors)."""
        words = REQUEST_PREFIX.sub("", text).split()
        # the verb acts on something ("peel these carrots", "measure how wide it is"), not "turn around"
        acts_on = len(words) > 1 and (words[1] in DETERMINERS | CLAUSE_WORDS or words[1] not in FUNCTION_WORDS)
        tools = self._tools_of_verb.get(words[0], set()) if acts_on else set()
        # an implement does what the verb says ("unlock" → the key, not the padlock it opens)
        return sorted(tools & self._tools or tools)

    def _measure_word(self, word: str) -> str:
        """'spoonful' → 'spoon': a measure named after a known object names that object."""
        stem = word[:-3] if word.endswith("ful") else ""
        return stem if stem in self._single_names else word

    def _moves_a_fixture(self, task: str) -> bool:
        """A move or hand-over verb whose every candidate object is a fixture or scenery ("lift the floor")."""
        text = normalise(task)
        if not any(_phrase_hits(text, k) for k in self._carry_words):
            return False
        heads = {p.split()[-1] for p in object_words(task, self._stop)}
        return bool(heads) and all(normalise(h) in FIXTURES for h in heads)

    def _is_modifier(self, word: str) -> bool:
        """A word before an object's name that makes it another kind of object: not a function, descriptive,
        intent-verb or colour word."""
        from ovalgrasp.colours import colour_words
        return not (word in FUNCTION_WORDS or word in DESCRIPTIVE_WORDS or word in self._verbs
                    or colour_words(word) or word.isdigit())

    def _intent_score(self, text: str, keywords) -> float:
        score = 0.0
        for k in keywords:
            phrase = normalise(k)
            for pos in _phrase_hits(text, phrase):
                score += (1.0 + 0.5 * (len(phrase.split()) - 1)) * (1.5 if pos < 2 else 1.0)
        return score

    def _named_parts(self, obj: ObjectInfo, text: str) -> set[str]:
        """The object's parts that the task names, canonical."""
        return {part.name for part in obj.parts.values()
                if any(_phrase_hits(text, normalise(n)) for n in (part.name, *part.synonyms))}

    def _choose_intent(self, obj: ObjectInfo, text: str, task: str, sims: dict | None) -> str:
        """The intent whose keywords the task uses most (the object's own win ties); 'use' when none occurs."""
        own = set(obj.intents)
        for n in sorted(self._lexicon[obj.name][0], key=len, reverse=True):  # its name says which object, not what to do
            text = re.sub(rf"\b{re.escape(n)}\b", lambda m: " ".join("_" * len(m.group().split())), text)
        named_parts = self._named_parts(obj, text)
        best, best_score = "use", 0.0
        for name in self.kb.intent_names(obj.name):
            s = self._intent_score(text, self.kb.keywords(obj.name, name))
            # "flip open the cap": the part the task names is the one this intent grasps
            s += NAMED_PART_BONUS * (s > 0 and bool(set(self.kb.resolve(obj.name, name).desirable[:1]) & named_parts))
            s += 0.01 * (s > 0 and name in own)
            if s > best_score:
                best, best_score = name, s
        if best_score == 0 and self.embeddings and own:  # no keyword: another own intent only if clearly closer
            sims = sims or self._similarities(task)
            default = "use" if "use" in own else next(iter(own))
            closest = max(own, key=lambda i: sims.get((obj.name, i), -1.0))
            if sims.get((obj.name, closest), -1.0) - sims.get((obj.name, default), -1.0) >= INTENT_MARGIN:
                best = closest
        return best

    def decompose(self, task: str, image_png: bytes | None = None) -> Decomposition:
        """`image_png` is accepted for interface parity with vision LLMs; the knowledge base does not look."""
        task = validate_task(task)
        words = normalise(task).split()
        text = " ".join(self._measure_word(w) for w in words)
        measures = {self._type_of[w] for w in set(text.split()) - set(words)}
        scores, compounds, destinations = self._object_scores(
            text, re.findall(r"[a-z0-9]+", re.sub(r"'s\b", "", fold_accents(task).lower())))
        named = {o: s for o, s in scores.items() if s >= 2.0}
        # what is moved or used, before where it goes ("into the bin") or a measure of it ("a cupful of rice")
        named = ({o: s for o, s in named.items() if o not in destinations | measures}
                 or {o: s for o, s in named.items() if o not in destinations} or named)
        named = {o: s for o, s in named.items() if not self._part_of_earlier(o, named, text)} or named
        sims, word, similarity = None, "", 0.0
        if named:
            obj = self.kb.objects[max(named, key=named.get)]
            if obj.name in compounds:  # "hedge shears": another kind of shears
                word = compounds[obj.name]
                similarity = self._similarity_to(word, obj.name) if self.embeddings else 0.0
        elif scores and max(scores.values()) >= 0.75:  # two task words of one object
            obj = self.kb.objects[max(scores, key=scores.get)]
        elif tools := self._verb_tools(text):  # "peel these carrots": the verb names the tool it takes
            sims = self._similarities(task) if self.embeddings and len(tools) > 1 else None
            per_object = self._per_object(sims) if sims else {}
            obj = self.kb.objects[max(tools, key=lambda o: (per_object.get(o, 0.0), scores.get(o, 0.0)))]
        elif self._moves_a_fixture(task):
            raise UnknownTask(f"no graspable object in task {task!r}: what it moves is part of the surroundings")
        elif self.embeddings:
            implied, implied_s, sims = self._implied_object(task, scores)
            word, analogy, similarity, near = self._analogy(task)
            if implied is not None and (implied_s >= similarity + ANALOGY_MARGIN or similarity < ANALOGY_SIMILARITY):
                obj, word = self.kb.objects[implied], ""
            elif similarity >= ANALOGY_SIMILARITY:
                obj = self.kb.objects[analogy]
            else:
                closest = near or self._nearest_to_task(sims)  # no object word at all ("🇺🇸"): the whole task's
                listed = ", ".join(f"{n} ({s:.2f})" for n, s in closest)
                raise UnknownTask(f"no known object in task {task!r}; closest known types: {listed}", closest)
        else:
            raise UnknownTask(f"no known object in task {task!r}")
        intent_name = self._choose_intent(obj, text, task, sims)
        if intent_name not in obj.intents and self._named_as_instrument(obj.name, text):
            intent_name = "use"  # "open the envelope with the letter opener": the verb is what the tool is used for
        intent = self.kb.resolve(obj.name, intent_name)
        held = self._part_to_hold(obj.name, text)
        if held and intent.name == "open" and obj.parts[held].kind == "lid" and obj.parts_of_kind("knob"):
            held = None  # "lift the lid of the teapot": opened by its knob, as the open intent grasps it
        if held:  # the task says where to hold it: that part, whatever the intent would grasp
            intent = Intent(intent.name, (held,), tuple(p for p in intent.undesirable if p != held), intent.keywords)
        from .validation import validate  # the same checks every backend's answer passes
        answer = Decomposition(word or obj.name, intent.desirable, intent.undesirable,
                               analogy_of=obj.name if word else "", similarity=similarity if word else 0.0)
        return validate(answer, task, self.kb)
