"""A small Python client for the HTTP API."""
from __future__ import annotations

import json

import httpx


class OvalGraspClient:
    def __init__(self, url: str, timeout: float = 60.0):
        self.url = url.rstrip("/")
        self.http = httpx.Client(timeout=timeout)

    def grasp(self, rgb: bytes, depth: bytes, intrinsics: dict, task: str, T_world_cam=None,
              options: dict | None = None, target=None) -> dict:
        """POST /v1/grasp; raises httpx.HTTPStatusError with the server's detail on 4xx/5xx.
        target: which object is meant: (u, v) pixel, (x0, y0, x1, y1) box, or a mask as PNG bytes or an (H,W)
        array."""
        data = {"intrinsics": json.dumps(intrinsics), "task": task}
        mask_png = None
        if target is not None:
            if isinstance(target, (bytes, bytearray)):
                mask_png = bytes(target)
            elif getattr(target, "ndim", 1) == 2:
                from .codecs import encode_mask_png
                mask_png = encode_mask_png(target.astype(bool))
            else:
                options = {**(options or {}), "target": [float(v) for v in target]}
        if T_world_cam is not None:
            data["T_world_cam"] = json.dumps([list(map(float, row)) for row in T_world_cam])
        if options:
            data["options"] = json.dumps(options)
        files = {"rgb": ("rgb.png", rgb, "image/png"), "depth": ("depth.png", depth, "application/octet-stream")}
        if mask_png is not None:
            files["target_mask"] = ("target_mask.png", mask_png, "image/png")
        r = self.http.post(f"{self.url}/v1/grasp", data=data, files=files)
        r.raise_for_status()
        return r.json()

    def artifact(self, request_id: str, name: str = "overlay.png") -> bytes:
        r = self.http.get(f"{self.url}/v1/requests/{request_id}/{name}")
        r.raise_for_status()
        return r.content

    def close(self) -> None:
        self.http.close()
