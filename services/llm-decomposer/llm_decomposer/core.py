"""Task → {object, desirable parts, undesirable parts}. The knowledge-base backend (embedded default)."""
from __future__ import annotations

import re

from ovalgrasp.knowledge import KnowledgeBase, load_knowledge_base, normalise
from ovalgrasp.types import Decomposition

MAX_TASK_CHARS = 500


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
    """Matches the object by its names and the task to an intent by keywords (verbs weigh most early)."""

    name = "knowledge-base"
    model = "kb-v1"

    def __init__(self, kb: KnowledgeBase | None = None):
        self.kb = kb or load_knowledge_base()

    def _object_scores(self, text: str) -> dict[str, float]:
        scores: dict[str, float] = {}
        for obj in self.kb.objects.values():
            score = 0.0
            for syn in obj.synonyms:
                for pos in _phrase_hits(text, normalise(syn)):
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

    def decompose(self, task: str) -> Decomposition:
        text = normalise(validate_task(task))
        scores = self._object_scores(text)
        if not scores or max(scores.values()) < 0.75:  # a name, or two task words of one object
            raise UnknownTask(f"no known object in task {task!r}")
        obj = self.kb.objects[max(scores, key=scores.get)]
        best, best_score = obj.intents.get("use") or next(iter(obj.intents.values())), 0.0
        for intent in obj.intents.values():
            keywords = intent.keywords + (self.kb.handover_keywords if intent.name == "handover" else ())
            s = self._intent_score(text, keywords)
            if s > best_score:
                best, best_score = intent, s
        from .validation import validate  # the same checks every backend's answer passes
        return validate(Decomposition(obj.name, best.desirable, best.undesirable), task, self.kb)
