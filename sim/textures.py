"""Procedural textures: real EAN-13 barcodes and printed label bands (PNG bytes for MuJoCo assets)."""
from __future__ import annotations

import cv2
import numpy as np

_L = ["0001101", "0011001", "0010011", "0111101", "0100011", "0110001", "0101111", "0111011", "0110111", "0001011"]
_G = ["0100111", "0110011", "0011011", "0100001", "0011101", "0111001", "0000101", "0010001", "0001001", "0010111"]
_R = ["1110010", "1100110", "1101100", "1000010", "1011100", "1001110", "1010000", "1000100", "1001000", "1110100"]
# Parity of the left half's six digits, chosen by the first (implicit) digit.
_PARITY = ["LLLLLL", "LLGLGG", "LLGGLG", "LLGGGL", "LGLLGG", "LGGLLG", "LGGGLL", "LGLGLG", "LGLGGL", "LGGLGL"]


def ean13_check_digit(first12: str) -> str:
    total = sum(int(d) * (3 if i % 2 else 1) for i, d in enumerate(first12))
    return str((10 - total % 10) % 10)


def random_ean13(rng: np.random.Generator) -> str:
    first12 = "".join(str(d) for d in rng.integers(0, 10, size=12))
    return first12 + ean13_check_digit(first12)


def ean13_modules(code: str) -> str:
    """The 95 black(1)/white(0) modules of an EAN-13 symbol."""
    if len(code) != 13 or not code.isdigit() or ean13_check_digit(code[:12]) != code[12]:
        raise ValueError(f"not a valid EAN-13 code: {code!r}")
    parity = _PARITY[int(code[0])]
    left = "".join((_L if p == "L" else _G)[int(d)] for p, d in zip(parity, code[1:7]))
    right = "".join(_R[int(d)] for d in code[7:])
    return "101" + left + "01010" + right + "101"


def barcode_image(code: str, module_px: int = 4, height_px: int = 160) -> np.ndarray:
    """RGB uint8 image of the symbol with quiet zones and the digits printed below it."""
    modules = ean13_modules(code)
    quiet = 11
    width = (len(modules) + 2 * quiet) * module_px
    img = np.full((height_px, width, 3), 255, np.uint8)
    bar_bottom = int(height_px * 0.8)
    for i, m in enumerate(modules):
        if m == "1":
            x0 = (quiet + i) * module_px
            img[int(height_px * 0.06):bar_bottom, x0:x0 + module_px] = 0
    cv2.putText(img, code, (quiet * module_px // 2, height_px - 6), cv2.FONT_HERSHEY_SIMPLEX,
                module_px * 0.35, (0, 0, 0), max(1, module_px // 3), cv2.LINE_AA)
    return img


def label_image(rng: np.random.Generator, base_rgb: tuple[float, float, float], width_px: int = 512,
                height_px: int = 128) -> np.ndarray:
    """A printed label: a coloured band with stripes and pseudo-text blocks (high texture)."""
    base = np.array(base_rgb) * 255
    img = np.empty((height_px, width_px, 3), np.uint8)
    img[:] = base.astype(np.uint8)
    accent = (255 - base).astype(np.uint8)
    img[: height_px // 10] = accent
    img[-height_px // 10:] = accent
    for _ in range(14):
        x = int(rng.integers(0, width_px - 60))
        y = int(rng.integers(height_px // 5, height_px - height_px // 4))
        w = int(rng.integers(20, 60))
        cv2.rectangle(img, (x, y), (x + w, y + 6), tuple(int(c) for c in accent), -1)
    return img
