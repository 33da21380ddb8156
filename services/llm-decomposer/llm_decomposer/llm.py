"""LLM backends: OpenAI and any OpenAI-compatible chat server (vLLM, Ollama, llama.cpp server).

One request path for both: the versioned prompt (prompts/*.yaml) with its worked examples, the
answer constrained by a JSON schema, re-validated with pydantic whatever the server claims, then the
checks every decomposition passes (validation.py). A rejected answer is re-asked once with the
reason; a second rejection raises DecompositionRejected. Network failures, 429 and 5xx are retried
with exponential backoff; what is still failing raises LLMUnavailable. The API key never appears in
logs, errors or reprs (pydantic SecretStr).
"""
from __future__ import annotations

import base64
import json
import logging
import random
import threading
import time
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources

import httpx
import yaml
from pydantic import BaseModel, ConfigDict, Field, SecretStr, ValidationError

from ovalgrasp.knowledge import KnowledgeBase, load_knowledge_base
from ovalgrasp.types import Decomposition

from .core import ANALOGY_SIMILARITY, UnknownTask, validate_task
from .validation import DecompositionRejected, validate

log = logging.getLogger(__name__)

SCHEMA_MODES = ("json_schema", "json_object")
UNKNOWN_OBJECT = "unknown"
MAX_WAIT_S = 8.0  # longest pause between attempts, whatever Retry-After asks


class LLMUnavailable(RuntimeError):
    """The LLM server could not be reached or kept failing; says which server and why (never the key)."""


class LLMAnswer(BaseModel):
    model_config = ConfigDict(extra="forbid")
    object: str = Field(max_length=80)
    desirable: list[str] = Field(max_length=8)
    undesirable: list[str] = Field(max_length=8)


def answer_schema() -> dict:
    """The strict JSON schema (OpenAI structured outputs: every property required, no extras)."""
    names = {"type": "array", "items": {"type": "string"}}
    return {"type": "object", "additionalProperties": False, "required": ["object", "desirable", "undesirable"],
            "properties": {"object": {"type": "string"}, "desirable": names, "undesirable": names}}


@dataclass(frozen=True)
class Prompt:
    version: str
    system: str
    examples: tuple[tuple[str, dict], ...]
    retry: str

    def messages(self, task: str, image_png: bytes | None = None) -> list[dict]:
        out = [{"role": "system", "content": self.system}]
        for example_task, answer in self.examples:
            out.append({"role": "user", "content": f"Task: {example_task}"})
            out.append({"role": "assistant", "content": json.dumps(answer)})
        text = f"Task: {task}"
        if image_png is None:
            out.append({"role": "user", "content": text})
        else:  # vision-capable models see the scene too
            url = "data:image/png;base64," + base64.b64encode(image_png).decode()
            out.append({"role": "user", "content": [{"type": "text", "text": text},
                                                    {"type": "image_url", "image_url": {"url": url}}]})
        return out


@lru_cache(maxsize=4)
def load_prompt(version: str = "decompose-v1") -> Prompt:
    raw = yaml.safe_load(resources.files("llm_decomposer").joinpath(f"prompts/{version}.yaml").read_text())
    if raw["version"] != version:
        raise ValueError(f"prompt file {version}.yaml declares version {raw['version']!r}")
    examples = tuple((e["task"], LLMAnswer(**e["answer"]).model_dump()) for e in raw["examples"])
    return Prompt(raw["version"], raw["system"].strip(), examples, raw["retry"].strip())


@dataclass
class LLMConfig:
    base_url: str
    model: str
    api_key: SecretStr | None = None
    schema_mode: str = "json_schema"
    timeout_s: float = 30.0
    max_retries: int = 2
    backoff_s: float = 0.5
    temperature: float = 0.0
    max_tokens: int = 200
    prompt_version: str = "decompose-v1"
    extra_headers: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.schema_mode not in SCHEMA_MODES:
            raise ValueError(f"schema_mode must be one of {SCHEMA_MODES}, not {self.schema_mode!r}")
        if not self.base_url.startswith(("http://", "https://")):
            raise ValueError(f"base_url must be an http(s) URL, not {self.base_url!r}")
        if isinstance(self.api_key, str):
            self.api_key = SecretStr(self.api_key)


def response_format(mode: str) -> dict:
    # OpenAI and vLLM take the json_schema form; llama.cpp's server silently ignores it and needs this one.
    if mode == "json_schema":
        return {"type": "json_schema", "json_schema": {"name": "decomposition", "strict": True, "schema": answer_schema()}}
    return {"type": "json_object", "schema": answer_schema()}


def _retry_after(response: httpx.Response) -> float | None:
    try:
        return float(response.headers.get("retry-after", ""))
    except ValueError:
        return None


class ChatDecomposer:
    """Decomposition by an OpenAI-style /chat/completions endpoint."""

    name = "openai-compatible"

    def __init__(self, config: LLMConfig, kb: KnowledgeBase | None = None, transport: httpx.BaseTransport | None = None):
        self.config = config
        self.kb = kb or load_knowledge_base()
        self.prompt = load_prompt(config.prompt_version)
        self.prompt_version = self.prompt.version
        self.model = config.model
        headers = {"Content-Type": "application/json", **config.extra_headers}
        if config.api_key is not None and config.api_key.get_secret_value():
            headers["Authorization"] = f"Bearer {config.api_key.get_secret_value()}"
        self.client = httpx.Client(base_url=config.base_url.rstrip("/"), headers=headers,
                                   timeout=httpx.Timeout(config.timeout_s, connect=min(5.0, config.timeout_s)),
                                   transport=transport)
        self.attempts = 0  # chat calls made by the last decompose (1, or 2 after a re-ask)
        self._matcher = None  # the knowledge base's own decomposer, for analogies (loaded on first need) …
        self._matcher_lock = threading.Lock()  # … once, though the gRPC server calls from several threads

    def __repr__(self) -> str:
        return f"{type(self).__name__}(base_url={self.config.base_url!r}, model={self.model!r})"

    def close(self) -> None:
        self.client.close()

    def _post(self, body: dict) -> dict:
        last, wait = "", 0.0
        for attempt in range(self.config.max_retries + 1):
            time.sleep(wait)
            try:
                r = self.client.post("/chat/completions", json=body)
            except httpx.TimeoutException:
                last, wait = f"no answer within {self.config.timeout_s:g} s", self._backoff(attempt)
                continue
            except httpx.TransportError as exc:
                last, wait = f"cannot connect ({type(exc).__name__})", self._backoff(attempt)
                continue
            message = _error_message(r) if r.status_code >= 400 else ""
            if r.status_code >= 500 and "response_format" in message:
                # llama-cpp-python's server answers the json_schema form with a 500 validation error
                raise LLMUnavailable(f"LLM server {self.config.base_url} does not take response_format "
                                     f"{self.config.schema_mode!r}; for llama.cpp set "
                                     f"OVALGRASP_DECOMPOSER_SCHEMA_MODE=json_object ({message[:120]})")
            if r.status_code == 429 or r.status_code >= 500:
                last, wait = f"HTTP {r.status_code}", min(_retry_after(r) or self._backoff(attempt), MAX_WAIT_S)
                continue
            if r.status_code >= 400:  # a request the server will never accept: retrying cannot help
                raise LLMUnavailable(f"LLM server {self.config.base_url} refused the request: HTTP {r.status_code} "
                                     f"{message}")
            try:
                return r.json()
            except ValueError:
                raise LLMUnavailable(f"LLM server {self.config.base_url} answered with non-JSON") from None
        raise LLMUnavailable(f"LLM server {self.config.base_url} unavailable after "
                             f"{self.config.max_retries + 1} attempts: {last}")

    def _backoff(self, attempt: int) -> float:
        return min(MAX_WAIT_S, self.config.backoff_s * 2 ** attempt) * (0.5 + random.random() / 2)

    def chat(self, messages: list[dict]) -> str:
        body = {"model": self.model, "messages": messages, "temperature": self.config.temperature,
                "max_tokens": self.config.max_tokens, "response_format": response_format(self.config.schema_mode)}
        self.attempts += 1
        reply = self._post(body)
        try:
            return reply["choices"][0]["message"]["content"] or ""
        except (KeyError, IndexError, TypeError):
            raise LLMUnavailable(f"LLM server {self.config.base_url} answered without choices[0].message") from None

    def _check(self, content: str, task: str) -> Decomposition:
        try:
            answer = LLMAnswer.model_validate_json(content)
        except ValidationError as exc:
            first = exc.errors()[0]
            where = ".".join(str(p) for p in first["loc"]) or "answer"
            raise DecompositionRejected(f"the answer is not the requested JSON ({where}: {first['msg']})") from None
        if answer.object.strip().lower() == UNKNOWN_OBJECT:
            raise UnknownTask(f"the LLM found no graspable object in task {task!r}")
        d = validate(Decomposition(answer.object, tuple(answer.desirable), tuple(answer.undesirable)), task, self.kb)
        return self.liken(d, task)

    def liken(self, d: Decomposition, task: str) -> Decomposition:
        """An object the knowledge base does not hold gets its nearest known type as `analogy_of`, as the
        embedded backend does (never silent), so that segmenters working from the type's priors have its
        shape; below the analogy threshold, or without the embedding model, it stays as the LLM named it."""
        if d.object in self.kb.objects or d.analogy_of:
            return d
        from .core import KnowledgeBaseDecomposer
        from .embedding import EmbeddingsUnavailable
        with self._matcher_lock:
            if self._matcher is None:
                self._matcher = KnowledgeBaseDecomposer(self.kb)
        try:
            (name, similarity), = self._matcher.nearest_types(d.object, k=1)
        except EmbeddingsUnavailable as exc:
            log.info("no analogy for %r: %s", d.object, exc)
            return d
        if similarity < ANALOGY_SIMILARITY:
            return d
        return validate(Decomposition(d.object, d.desirable, d.undesirable, d.attributes, name, similarity), task,
                        self.kb)

    def decompose(self, task: str, image_png: bytes | None = None) -> Decomposition:
        task = validate_task(task)
        self.attempts = 0
        messages = self.prompt.messages(task, image_png)
        content = self.chat(messages)
        try:
            return self._check(content, task)
        except DecompositionRejected as first:
            log.info("decomposition rejected, asking again: %s", first)
            messages += [{"role": "assistant", "content": content},
                         {"role": "user", "content": self.prompt.retry.format(reason=first)}]
            content = self.chat(messages)
            try:
                return self._check(content, task)
            except DecompositionRejected as second:
                raise DecompositionRejected(f"no valid decomposition after a re-ask: {second}") from None


def _error_message(r: httpx.Response) -> str:
    try:
        return str(r.json().get("error", {}).get("message", ""))[:200]
    except (ValueError, AttributeError):
        return r.text[:200]


class OpenAIDecomposer(ChatDecomposer):
    name = "openai"


def make_openai_compatible(**kwargs) -> ChatDecomposer:
    return ChatDecomposer(LLMConfig(**kwargs))


def make_openai(**kwargs) -> ChatDecomposer:
    kwargs.setdefault("base_url", "https://api.openai.com/v1")
    kwargs.setdefault("model", "gpt-4o")
    return OpenAIDecomposer(LLMConfig(**kwargs))
