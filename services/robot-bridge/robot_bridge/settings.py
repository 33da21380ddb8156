"""The robot bridge's settings (pydantic-settings, env prefix OVALGRASP_BRIDGE_), validated at start-up."""
from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from .core import SafetyLimits
from .loop import LoopConfig


class BridgeSettings(BaseSettings):
    """backend: `sim` (the MuJoCo camera and executor over `sim_scene`) or `fetch` (the ROS node's head camera
    and the MoveIt executor; needs the robot's ROS install)."""
    model_config = SettingsConfigDict(env_prefix="OVALGRASP_BRIDGE_")
    orchestrator_url: str = "http://127.0.0.1:8080"
    backend: Literal["sim", "fetch"] = "sim"
    sim_scene: str | None = None  # a scene folder of a suite (sim backend)
    sim_realtime: float = Field(1.0, ge=0)  # 1: the simulated arm takes wall-clock time; 0: as fast as it runs
    dry_run: bool = True  # nothing moves, even when armed, until this is set false
    max_attempts: int = Field(3, ge=1, le=10)
    top_k: int = Field(10, ge=1, le=100)  # candidates to fall back on when a retry skips failed ones
    pre_grasp_m: float = Field(0.10, ge=0.0, le=0.3)
    avoid_radius_m: float = Field(0.03, ge=0.0, le=0.5)
    min_finger_gap_m: float = Field(0.004, ge=0.0, le=0.1)
    workspace_min: tuple[float, float, float] = SafetyLimits.workspace_min
    workspace_max: tuple[float, float, float] = SafetyLimits.workspace_max
    shoulder: tuple[float, float, float] = SafetyLimits.shoulder
    max_reach_m: float = Field(SafetyLimits.max_reach_m, gt=0)
    max_approach_from_down_deg: float = Field(SafetyLimits.max_approach_from_down_deg, ge=0, le=180)

    @model_validator(mode="after")
    def _check(self):
        if self.backend == "sim" and not self.sim_scene:
            raise ValueError("backend sim needs OVALGRASP_BRIDGE_SIM_SCENE (a scene folder)")
        if any(lo >= hi for lo, hi in zip(self.workspace_min, self.workspace_max)):
            raise ValueError("workspace_min must be below workspace_max on every axis")
        return self

    def limits(self) -> SafetyLimits:
        return SafetyLimits(tuple(self.workspace_min), tuple(self.workspace_max), tuple(self.shoulder),
                            self.max_reach_m, self.max_approach_from_down_deg)

    def loop_config(self) -> LoopConfig:
        return LoopConfig(self.max_attempts, self.pre_grasp_m, self.avoid_radius_m, self.limits())
