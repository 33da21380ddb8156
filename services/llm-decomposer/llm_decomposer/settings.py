"""The decomposer's settings (pydantic-settings, env prefix OVALGRASP_DECOMPOSER_), validated at start-up."""
from __future__ import annotations

import os

from pydantic import Field, SecretStr, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict


class DecomposerSettings(BaseSettings):
    """LLM options apply to the openai and openai-compatible backends."""
    model_config = SettingsConfigDict(env_prefix="OVALGRASP_DECOMPOSER_")
    backend: str = "knowledge-base"
    redis_url: str | None = None  # e.g. redis://127.0.0.1:6379/0; unset = no cache
    cache_ttl_s: int = Field(86_400, gt=0)
    embeddings: bool = True  # knowledge base: all-MiniLM-L6-v2 for phrasings the keywords miss
    base_url: str | None = None  # openai-compatible: required (e.g. http://127.0.0.1:8080/v1)
    model: str | None = None  # openai: gpt-4o
    api_key: SecretStr | None = None  # openai: falls back to OPENAI_API_KEY
    schema_mode: str = Field("json_schema", pattern=r"^(json_schema|json_object)$")  # llama.cpp: json_object
    timeout_s: float = Field(30.0, gt=0)
    max_retries: int = Field(2, ge=0, le=10)

    @model_validator(mode="after")
    def llm_needs(self):
        if self.backend == "openai-compatible" and not self.base_url:
            raise ValueError("backend openai-compatible needs OVALGRASP_DECOMPOSER_BASE_URL")
        return self

    def backend_kwargs(self) -> dict:
        if self.backend == "knowledge-base":
            return {"embeddings": self.embeddings}
        if self.backend not in ("openai", "openai-compatible"):
            return {}
        key = self.api_key
        if key is None and self.backend == "openai" and os.environ.get("OPENAI_API_KEY"):
            key = SecretStr(os.environ["OPENAI_API_KEY"])
        kwargs = {"api_key": key, "schema_mode": self.schema_mode, "timeout_s": self.timeout_s,
                  "max_retries": self.max_retries}
        if self.base_url:
            kwargs["base_url"] = self.base_url
        kwargs["model"] = self.model or ("gpt-4o" if self.backend == "openai" else "local")
        return kwargs
