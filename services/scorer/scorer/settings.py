"""The scorer's settings (pydantic-settings, env prefix OVALGRASP_SCORER_), validated at start-up."""
from __future__ import annotations

from typing import Literal

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from .core import AVOID_POLICIES, AVOID_SHARE, ORDERS, ScoringConfig


class ScorerSettings(BaseSettings):
    """order: ours | paper (the paper's S = S_c + S_z alone); avoid: rank-after | veto | off (ScoringConfig)."""
    model_config = SettingsConfigDict(env_prefix="OVALGRASP_SCORER_")
    order: Literal[ORDERS] = "ours"
    avoid: Literal[AVOID_POLICIES] = "rank-after"
    avoid_share: float = Field(AVOID_SHARE, gt=0, le=1)

    def config(self) -> ScoringConfig:
        return ScoringConfig(order=self.order, avoid=self.avoid, avoid_share=self.avoid_share)
