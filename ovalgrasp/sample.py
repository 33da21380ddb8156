"""The bundled sample scene (ovalgrasp/data/sample) as a client posts it: tests, benchmarks and the demo share it."""
from __future__ import annotations

import json
from importlib import resources
from pathlib import Path

SAMPLE_DIR = Path(str(resources.files("ovalgrasp").joinpath("data/sample")))


def sample_form() -> tuple[dict, dict]:
    """(data, files) of a multipart POST /v1/grasp (or /v1/jobs) with the bundled scene, its pose and its task."""
    meta = json.loads((SAMPLE_DIR / "task.json").read_text())
    files = {"rgb": ("rgb.png", (SAMPLE_DIR / "rgb.png").read_bytes(), "image/png"),
             "depth": ("depth.png", (SAMPLE_DIR / "depth.png").read_bytes(), "image/png")}
    data = {"intrinsics": (SAMPLE_DIR / "intrinsics.json").read_text(), "task": meta["task"],
            "T_world_cam": json.dumps(json.loads((SAMPLE_DIR / "camera_pose.json").read_text())["T_world_cam"])}
    return data, files
