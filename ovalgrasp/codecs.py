"""Wire formats for images, depth and masks (ARCHITECTURE §2), with errors that name the field."""
from __future__ import annotations

import io
import struct

import cv2
import numpy as np

from .errors import InvalidInput

MAX_IMAGE_SIDE = 4096
MIN_IMAGE_SIDE = 16


def _check_size(field: str, shape) -> None:
    h, w = shape[:2]
    if min(h, w) < MIN_IMAGE_SIDE or max(h, w) > MAX_IMAGE_SIDE:
        raise InvalidInput(field, f"image size {w}×{h} outside the accepted {MIN_IMAGE_SIDE}–{MAX_IMAGE_SIDE} px per side")


PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
JPEG_SOF = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}  # frame headers: size


def image_size(data: bytes) -> tuple[int, int] | None:
    """(width, height) read from a PNG's IHDR or a JPEG's frame header, without decoding; None for neither."""
    if data[:8] == PNG_SIGNATURE and data[12:16] == b"IHDR" and len(data) >= 24:
        return struct.unpack(">II", data[16:24])
    if data[:2] != b"\xff\xd8":
        return None
    i = 2
    while i + 4 <= len(data) and data[i] == 0xFF:
        marker = data[i + 1]
        if marker == 0xFF:  # fill byte
            i += 1
            continue
        if marker == 0x01 or 0xD0 <= marker <= 0xD8:  # markers without a length
            i += 2
            continue
        (length,) = struct.unpack(">H", data[i + 2:i + 4])
        if marker in JPEG_SOF and i + 9 <= len(data):
            height, width = struct.unpack(">HH", data[i + 5:i + 9])
            return width, height
        i += 2 + length
    return None


def _check_header(field: str, data: bytes, what: str) -> None:
    """Refuse an image too large before decoding it: a small compressed file can claim 20000×20000 pixels."""
    size = image_size(data)
    if size is None:
        raise InvalidInput(field, f"could not be decoded as {what}")
    _check_size(field, (size[1], size[0]))


def _check_npy_header(data: bytes, field: str) -> None:
    """A .npy header's shape and dtype, checked (and against the data's length) before anything is allocated."""
    f = io.BytesIO(data)
    try:
        version = np.lib.format.read_magic(f)
        read = {(1, 0): np.lib.format.read_array_header_1_0, (2, 0): np.lib.format.read_array_header_2_0}.get(version)
        if read is None:
            raise ValueError(f"unsupported .npy version {version[0]}.{version[1]}")
        shape, fortran_order, dtype = read(f)
    except (ValueError, OSError, SyntaxError) as exc:
        raise InvalidInput(field, f"not a readable .npy array ({exc})") from None
    if len(shape) != 2:
        raise InvalidInput(field, f".npy depth must be 2-D (H,W), got shape {shape}")
    _check_size(field, shape)
    if dtype.hasobject or len(data) - f.tell() < shape[0] * shape[1] * dtype.itemsize:
        raise InvalidInput(field, f".npy data shorter than its header's {shape} {dtype} (or holds objects)")


def encode_png(array: np.ndarray) -> bytes:
    """uint8 RGB (H,W,3), uint8/uint16 single channel (H,W) → PNG bytes."""
    if array.ndim == 3:
        array = cv2.cvtColor(array, cv2.COLOR_RGB2BGR)
    ok, buf = cv2.imencode(".png", array)
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def decode_rgb(data: bytes, field: str = "rgb") -> np.ndarray:
    """PNG or JPEG bytes → (H,W,3) uint8 RGB."""
    if not data:
        raise InvalidInput(field, "is empty")
    _check_header(field, data, "PNG or JPEG")
    img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise InvalidInput(field, "could not be decoded as PNG or JPEG")
    if img.dtype != np.uint8:
        img = (img / 257).astype(np.uint8) if img.dtype == np.uint16 else img.astype(np.uint8)
    if img.ndim == 2:
        img = cv2.cvtColor(img, cv2.COLOR_GRAY2RGB)
    elif img.shape[2] == 4:
        img = cv2.cvtColor(img, cv2.COLOR_BGRA2RGB)
    else:
        img = cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
    return img


def encode_depth_png(depth_m: np.ndarray) -> bytes:
    """float32 metres → 16-bit PNG in millimetres (0 = no reading)."""
    d = np.nan_to_num(depth_m.astype(np.float64), nan=0.0, posinf=0.0, neginf=0.0)
    mm = np.clip(np.round(d * 1000.0), 0, 65535).astype(np.uint16)
    return encode_png(mm)


def decode_depth(data: bytes, field: str = "depth", depth_scale: float | None = None) -> np.ndarray:
    """16-bit PNG (mm, or `depth_scale` metres per unit) or float32 `.npy` (metres) → (H,W) float32 m.

    Invalid readings (0, NaN, inf, negative) become 0.
    """
    if not data:
        raise InvalidInput(field, "is empty")
    if data[:6] == b"\x93NUMPY":
        _check_npy_header(data, field)  # 2-D, sides within bounds
        try:
            arr = np.load(io.BytesIO(data), allow_pickle=False)
        except (ValueError, OSError) as exc:
            raise InvalidInput(field, f"not a readable .npy array ({exc})") from None
        if arr.dtype == np.uint16:
            depth = arr.astype(np.float32) * (depth_scale or 0.001)
        elif arr.dtype.kind == "f":
            depth = arr.astype(np.float32) * (depth_scale or 1.0)
        else:
            raise InvalidInput(field, f".npy depth must be float32 metres or uint16 millimetres, got {arr.dtype}")
    else:
        _check_header(field, data, "a 16-bit PNG or a .npy array")
        img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
        if img is None:
            raise InvalidInput(field, "could not be decoded as a 16-bit PNG or a .npy array")
        if img.ndim != 2 or img.dtype != np.uint16:
            raise InvalidInput(field, "PNG depth must be single-channel 16-bit (millimetres)")
        depth = img.astype(np.float32) * (depth_scale or 0.001)
    return zero_invalid_depth(depth)


def zero_invalid_depth(depth: np.ndarray) -> np.ndarray:
    """`depth` (float metres) with every pixel that has no reading (NaN, inf, negative) set to 0, in place."""
    depth[~np.isfinite(depth) | (depth < 0)] = 0.0
    return depth


def encode_mask_png(mask: np.ndarray) -> bytes:
    """A 1-bit PNG (0 / 255 when read back): half the time of an 8-bit one each way, and smaller on the wire."""
    ok, buf = cv2.imencode(".png", mask.astype(np.uint8) * 255, [cv2.IMWRITE_PNG_BILEVEL, 1])
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def decode_mask(data: bytes, shape: tuple[int, int], field: str = "mask") -> np.ndarray:
    size = image_size(data)
    if size is None:
        raise InvalidInput(field, "could not be decoded as a PNG mask")
    if size != (shape[1], shape[0]):
        raise InvalidInput(field, f"mask is {size[0]}×{size[1]}, image is {shape[1]}×{shape[0]}")
    img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise InvalidInput(field, "could not be decoded as a PNG mask")
    if img.ndim == 3:
        img = img[..., 0]
    return img > 0


def decode_png_gray(data: bytes) -> np.ndarray:
    img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise ValueError("not a PNG image")
    return img if img.ndim == 2 else img[..., 0]
