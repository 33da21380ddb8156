"""The segmenter's settings (pydantic-settings, env prefix OVALGRASP_SEGMENTER_), validated at start-up."""
from __future__ import annotations

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict


class SegmenterSettings(BaseSettings):
    """Model options apply to the transformers backends; models are ids or local folders."""
    model_config = SettingsConfigDict(env_prefix="OVALGRASP_SEGMENTER_")
    backend: str = "geometric"
    device: str = Field("cpu", pattern=r"^(cpu|cuda(:\d+)?)$")
    detector: str | None = None  # owlv2-sam: google/owlv2-base-patch16-ensemble; grounding-dino-sam: IDEA-Research/grounding-dino-tiny
    sam: str = "facebook/sam-vit-base"
    clipseg: str = "CIDAS/clipseg-rd64-refined"
    threshold: float | None = Field(None, ge=0, le=1)  # per-backend default when unset
    half: bool | None = None  # default: on CUDA only
    allow_download: bool = False  # fetch weights from the hub at start-up
    max_batch: int = Field(8, ge=1, le=64)
    max_wait_ms: float = Field(10.0, ge=0, le=1000)
    max_queue: int = Field(64, ge=1, le=10_000)

    def backend_kwargs(self) -> dict:
        common = {"device": self.device, "half": self.half, "allow_download": self.allow_download}
        if self.threshold is not None:
            common["threshold"] = self.threshold
        if self.backend == "owlv2-sam":
            return {"detector": self.detector or "google/owlv2-base-patch16-ensemble", "sam": self.sam, **common}
        if self.backend == "grounding-dino-sam":
            return {"detector": self.detector or "IDEA-Research/grounding-dino-tiny", "sam": self.sam, **common}
        if self.backend == "clipseg":
            return {"model": self.clipseg, **common}
        if self.backend in ("partglee", "vlpart"):
            return common
        return {}
