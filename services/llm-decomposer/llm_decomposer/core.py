"""Task → {object, desirable parts, undesirable parts}. The knowledge-base backend (embedded default).

Lexical first: an object named in the task (its synonyms), the intent by keywords. When the task
names no known object, all-MiniLM-L6-v2 compares the task with one prototype sentence per (object,
intent) built from the knowledge base, so unseen phrasings and objects close to known ones still
decompose; below the similarity threshold the answer is "unknown" (UnknownTask), never a guess.
"""
from __future__ import annotations

import re
import threading


from ovalgrasp.knowledge import KnowledgeBase, load_knowledge_base, normalise
from ovalgrasp.types import Decomposition

MAX_TASK_CHARS = 500

# Task-to-prototype cosine needed to accept an object the task does not name (tuned on sim.paraphrases.DEV):
# alone, or when one of the object's task keywords also occurs in the task.
ACCEPT_SIMILARITY = 0.45
ACCEPT_SIMILARITY_WITH_KEYWORD = 0.33
INTENT_MARGIN = 0.05  # over the default intent, when no intent keyword occurs
KEYWORD_BONUS = 0.1  # ranking tie-break in favour of objects whose keywords occur


class UnknownTask(ValueError):
    """The task names no object the backend knows: answer 'unknown' rather than guess."""


def validate_task(task: str) -> str:
    from ovalgrasp.camera import InvalidInput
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


class KnowledgeBaseDecomposer:
    """Matches the object by its names and the task to an intent by keywords (verbs weigh most early),
    falling back to sentence embeddings when no object is named."""

    name = "knowledge-base"

    def __init__(self, kb: KnowledgeBase | None = None, embeddings: bool = True):
        self.kb = kb or load_knowledge_base()
        self.embeddings = embeddings
        self.model = f"kb-v{self.kb.version}" + ("+all-minilm-l6-v2" if embeddings else "")
        self._prototypes = None
        self._lock = threading.Lock()

    def warm(self) -> None:
        """Load the encoder and embed the prototypes now rather than on the first unnamed object."""
        if self.embeddings:
            self._prototype_table()

    def _prototype_table(self):
        with self._lock:
            if self._prototypes is None:
                from .embedding import shared_encoder
                encoder = shared_encoder()
                keys, sentences = [], []
                for obj in self.kb.objects.values():
                    for intent in obj.intents.values():
                        words = intent.keywords or self.kb.handover_keywords
                        keys.append((obj.name, intent.name))
                        sentences.append(f"{' '.join(words[:4])} the {obj.name}")
                self._prototypes = (encoder, keys, encoder.encode(sentences))
            return self._prototypes

    def _similarities(self, task: str) -> dict[tuple[str, str], float]:
        encoder, keys, table = self._prototype_table()
        return dict(zip(keys, (table @ encoder.encode([task])[0]).tolist()))

    def _object_by_embedding(self, task: str, keyword_scores: dict[str, float]) -> tuple[str, dict]:
        sims = self._similarities(task)
        per_object: dict[str, float] = {}
        for (obj, _), s in sims.items():
            per_object[obj] = max(per_object.get(obj, -1.0), s)
        best = max(per_object, key=lambda o: per_object[o] + KEYWORD_BONUS * (o in keyword_scores))
        s = per_object[best]
        if s < ACCEPT_SIMILARITY and not (best in keyword_scores and s >= ACCEPT_SIMILARITY_WITH_KEYWORD):
            raise UnknownTask(f"no known object in task {task!r} (closest: {best}, similarity {s:.2f})")
        return best, sims

    def _object_scores(self, text: str) -> dict[str, float]:
        """Name hits score 2 per word (+1 after 'with'/'using'); each task keyword 0.4."""
        scores: dict[str, float] = {}
        names = [normalise(s) for o in self.kb.objects.values() for s in o.synonyms]
        words = text.split()
        for obj in self.kb.objects.values():
            score = 0.0
            for syn in obj.synonyms:
                for pos in _phrase_hits(text, normalise(syn)):
                    following = " ".join(words[pos + len(syn.split()):])
                    if any(following == n or following.startswith(n + " ") for n in names):
                        continue  # a modifier of the next name ("hammer drill"): the head noun is the object
                    s = 2.0 * len(syn.split())
                    before = " ".join(text.split()[max(0, pos - 2):pos])
                    if re.search(r"\b(with|using)\b", before):
                        s += 1.0  # the instrument of the task is what gets grasped
                    score = max(score, s)
            for intent in obj.intents.values():
                score += 0.4 * sum(1 for k in intent.keywords if _phrase_hits(text, normalise(k)))
            if score > 0:
                scores[obj.name] = score
        return scores

    def _intent_score(self, text: str, keywords) -> float:
        score = 0.0
        for k in keywords:
            phrase = normalise(k)
            for pos in _phrase_hits(text, phrase):
                score += (1.0 + 0.5 * (len(phrase.split()) - 1)) * (1.5 if pos < 2 else 1.0)
        return score

    def decompose(self, task: str, image_png: bytes | None = None) -> Decomposition:
        """`image_png` is accepted for interface parity with vision LLMs; the knowledge base does not look."""
        task = validate_task(task)
        text = normalise(task)
        scores = self._object_scores(text)
        named = {o: s for o, s in scores.items() if s >= 2.0}
        sims = None
        if named:
            obj = self.kb.objects[max(named, key=named.get)]
        elif scores and max(scores.values()) >= 0.75:  # two task words of one object
            obj = self.kb.objects[max(scores, key=scores.get)]
        elif self.embeddings:
            name, sims = self._object_by_embedding(task, scores)
            obj = self.kb.objects[name]
        else:
            raise UnknownTask(f"no known object in task {task!r}")
        best, best_score = obj.intents.get("use") or next(iter(obj.intents.values())), 0.0
        for intent in obj.intents.values():
            keywords = intent.keywords + (self.kb.handover_keywords if intent.name == "handover" else ())
            s = self._intent_score(text, keywords)
            if s > best_score:
                best, best_score = intent, s
        if best_score == 0 and self.embeddings:  # no keyword: another intent only if clearly closer
            sims = sims or self._similarities(task)
            closest = max(obj.intents, key=lambda i: sims[(obj.name, i)])
            if sims[(obj.name, closest)] - sims[(obj.name, best.name)] >= INTENT_MARGIN:
                best = obj.intents[closest]
        from .validation import validate  # the same checks every backend's answer passes
        return validate(Decomposition(obj.name, best.desirable, best.undesirable), task, self.kb)
