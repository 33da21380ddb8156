"""Colour words: which ones a task uses, and how much of an image region has that colour (HSV ranges)."""
from __future__ import annotations

import re

import cv2
import numpy as np

# hue ranges in OpenCV units (0–180); None = judged by saturation/value alone
COLOURS: dict[str, tuple] = {
    "red": ((0, 8), (170, 180)), "orange": ((8, 20),), "yellow": ((20, 34),), "green": ((34, 85),),
    "blue": ((85, 130),), "purple": ((130, 155),), "pink": ((155, 170),), "brown": None, "black": None,
    "white": None, "grey": None,
}
ALIASES = {"gray": "grey", "violet": "purple", "silver": "grey", "golden": "yellow", "gold": "yellow"}


def colour_words(text: str) -> tuple[str, ...]:
    words = re.findall(r"[a-z]+", text.lower())
    out = []
    for w in words:
        c = ALIASES.get(w, w)
        if c in COLOURS and c not in out:
            out.append(c)
    return tuple(out)


def colour_share(rgb: np.ndarray, mask: np.ndarray, colour: str) -> float:
    """Share of the masked pixels that look `colour`."""
    pixels = rgb[mask]
    if len(pixels) == 0:
        return 0.0
    hsv = cv2.cvtColor(pixels.reshape(-1, 1, 3).astype(np.uint8), cv2.COLOR_RGB2HSV).reshape(-1, 3).astype(int)
    h, s, v = hsv[:, 0], hsv[:, 1], hsv[:, 2]
    chromatic = (s >= 80) & (v >= 60)
    if colour == "black":
        hit = v < 50
    elif colour == "white":
        hit = (s < 40) & (v >= 190)
    elif colour == "grey":
        hit = (s < 40) & (v >= 50) & (v < 190)
    elif colour == "brown":
        hit = (h >= 5) & (h < 25) & (s >= 80) & (v >= 40) & (v < 150)
    else:
        hit = chromatic & np.any([(h >= lo) & (h < hi) for lo, hi in COLOURS[colour]], axis=0)
    return float(hit.mean())
