"""Conversion between protobuf messages and domain types: the only place frames cross the wire boundary."""
from __future__ import annotations

import threading
from collections import OrderedDict

import numpy as np

from .camera import Intrinsics
from .codecs import decode_depth, decode_mask, decode_rgb, encode_mask_png, encode_png, zero_invalid_depth
from .errors import InvalidInput
from .types import Candidate, Decomposition, Frame, GraspSet, Heatmap, PartMask, Segmentation, TargetHint
from .v1 import common_pb2 as pb


def transform_to_pb(T: np.ndarray) -> pb.Transform:
    return pb.Transform(m=[float(v) for v in np.asarray(T, float).reshape(16)])


def transform_from_pb(msg: pb.Transform, field: str) -> np.ndarray:
    if len(msg.m) != 16:
        raise InvalidInput(field, f"needs 16 values (row-major 4×4), got {len(msg.m)}")
    T = np.array(msg.m, float).reshape(4, 4)
    if not np.all(np.isfinite(T)):
        raise InvalidInput(field, "contains NaN or inf")
    return T


def validate_camera_pose(T: np.ndarray, field: str = "T_world_cam") -> np.ndarray:
    T = np.asarray(T, float)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        raise InvalidInput(field, "must be a finite 4×4 matrix")
    R = T[:3, :3]
    # A rotation's entries lie in [−1, 1]: checked first, so that huge ones never overflow the product.
    if np.abs(R).max() > 1.001 or not np.allclose(R.T @ R, np.eye(3), atol=1e-3) or np.linalg.det(R) <= 0:
        raise InvalidInput(field, "rotation part must be orthonormal and right-handed")
    if not np.allclose(T[3], [0, 0, 0, 1], atol=1e-6):
        raise InvalidInput(field, "last row must be [0, 0, 0, 1]")
    return T


def intrinsics_to_pb(i: Intrinsics) -> pb.Intrinsics:
    return pb.Intrinsics(fx=i.fx, fy=i.fy, cx=i.cx, cy=i.cy, width=i.width, height=i.height)


def intrinsics_from_pb(msg: pb.Intrinsics, field: str = "intrinsics") -> Intrinsics:
    return Intrinsics(msg.fx, msg.fy, msg.cx, msg.cy, msg.width, msg.height).validate(field)


def _raw_array(msg: pb.RawArray, field: str) -> np.ndarray:
    try:
        dtype = np.dtype(msg.dtype)
    except TypeError:
        raise InvalidInput(field, f"unknown dtype {msg.dtype!r}") from None
    shape = tuple(msg.shape)
    if not shape or int(np.prod(shape)) * dtype.itemsize != len(msg.data):
        raise InvalidInput(field, f"{len(msg.data)} bytes do not match dtype {dtype} and shape {shape}")
    return np.frombuffer(msg.data, dtype).reshape(shape).copy()


def _raw_to_pb(array: np.ndarray, into: pb.RawArray) -> None:
    """Fill a RawArray field in place with a C-order array (the twin of _raw_array)."""
    into.dtype = array.dtype.name
    into.shape[:] = array.shape
    into.data = array.tobytes()


def heatmap_to_pb(heatmap: Heatmap, into, as_raw: bool = False) -> None:
    """A ScoreResponse's heatmap: raw 8-bit for a caller on this host (a PNG costs 3 ms to encode at 1280×720),
    else as PNG."""
    if as_raw:
        _raw_to_pb(heatmap.gray, into.heatmap_raw)
    else:
        into.heatmap_png = heatmap.png


def heatmap_from_pb(msg, shape: tuple[int, int]) -> Heatmap:
    """The heatmap of a ScoreResponse, in the form it came in."""
    if msg.HasField("heatmap_raw"):
        gray = _raw_array(msg.heatmap_raw, "heatmap_raw")
        if gray.dtype != np.uint8 or gray.shape != tuple(shape):
            raise InvalidInput("heatmap_raw", f"must be uint8 {shape}, got {gray.dtype} {gray.shape}")
        return Heatmap(gray.astype(np.float32))
    return Heatmap(png=msg.heatmap_png)


def _shared_array(msg: pb.SharedArray, field: str) -> np.ndarray:
    from .host_share import shared_array
    return shared_array(msg.file, msg.dtype, tuple(msg.shape), msg.offset, f"{field}.shared")


def _shared_to_pb(shared, key: str, array: np.ndarray, into: pb.SharedArray) -> None:
    """`into` names `key` of a host_share.SharedFrame (written from `array`)."""
    into.file = shared.file
    into.dtype = array.dtype.name
    into.shape[:] = array.shape
    into.offset = shared.offsets[key]


def image_rgb_from_pb(msg: pb.Image, field: str = "rgb") -> np.ndarray:
    kind = msg.WhichOneof("data")
    if kind in ("raw", "shared"):
        arr = _raw_array(msg.raw, field) if kind == "raw" else _shared_array(msg.shared, field)
        if arr.dtype != np.uint8 or arr.ndim != 3 or arr.shape[2] != 3:
            raise InvalidInput(field, "raw RGB must be uint8 (H,W,3)")
        return arr
    return decode_rgb(msg.png, field)


def depth_from_pb(msg: pb.Image, field: str = "depth") -> np.ndarray:
    scale = msg.depth_scale or None
    if msg.WhichOneof("data") == "shared":
        depth = _shared_array(msg.shared, field)
        if depth.dtype != np.float32 or depth.ndim != 2 or scale not in (None, 1.0):
            raise InvalidInput(f"{field}.shared", "shared depth must be float32 metres (H,W)")
        with np.errstate(invalid="ignore"):
            if (depth >= 0).all() and (depth < np.inf).all():  # as its writer checked it: the mapping itself
                return depth
        return zero_invalid_depth(depth.copy())  # else cleaned, in a copy, as a raw one is
    if msg.WhichOneof("data") == "raw":
        arr = _raw_array(msg.raw, field)
        if arr.ndim != 2:
            raise InvalidInput(field, "raw depth must be 2-D (H,W)")
        factor = scale or (0.001 if arr.dtype == np.uint16 else 1.0)
        # `arr` is this call's own copy: metres as float32 already need no second and third one.
        depth = arr if arr.dtype == np.float32 and factor == 1.0 else arr.astype(np.float32) * np.float32(factor)
        return zero_invalid_depth(depth)
    return decode_depth(msg.png, field, scale)


def depth_to_pb(depth: np.ndarray, into: pb.Image | None = None, shared=None) -> pb.Image:
    """`into`: fill that field of a request in place (a message passed to a constructor or CopyFrom is copied
    whole: 3.7 MB at 1280×720, each time). `shared`: the frame's host_share.SharedFrame, named instead of the
    bytes (for a stage on this host)."""
    msg = pb.Image() if into is None else into
    depth = np.ascontiguousarray(depth, np.float32)
    if shared is not None:
        _shared_to_pb(shared, "depth", depth, msg.shared)
    else:
        _raw_to_pb(depth, msg.raw)
    return msg


def rgb_bytes(frame: Frame) -> bytes:
    """The frame's colour image as sent on: the client's bytes when it has them, else encoded once as PNG."""
    return frame.rgb_encoded if frame.rgb_encoded is not None else encode_png(frame.rgb)


def frame_to_pb(frame: Frame, rgb: str | None = "encoded", into: pb.Frame | None = None, shared=None) -> pb.Frame:
    """rgb: "encoded", the colour image as the client sent it (`rgb_bytes`: compressed, for a stage on another
    host); "raw", its pixels (for one on this host: copying 2.7 MB at 1280×720 costs a third of decoding the PNG
    again); None, depth, intrinsics and pose only (what the proposer reads). `into`: a request's frame field, filled
    in place (see depth_to_pb). `shared`: the frame's host_share.SharedFrame (its "depth" and "rgb"), named instead
    of the raw bytes."""
    if rgb not in ("encoded", "raw", None):
        raise ValueError(f"rgb must be 'encoded', 'raw' or None, not {rgb!r}")
    msg = pb.Frame() if into is None else into
    depth_to_pb(frame.depth, into=msg.depth, shared=shared)
    msg.intrinsics.CopyFrom(intrinsics_to_pb(frame.intrinsics))
    if rgb == "encoded":
        msg.rgb.png = rgb_bytes(frame)
    elif rgb == "raw" and shared is not None:
        _shared_to_pb(shared, "rgb", np.ascontiguousarray(frame.rgb, np.uint8), msg.rgb.shared)
    elif rgb == "raw":
        _raw_to_pb(np.ascontiguousarray(frame.rgb, np.uint8), msg.rgb.raw)
    if frame.T_world_cam is not None:
        msg.T_world_cam.CopyFrom(transform_to_pb(frame.T_world_cam))
        msg.has_T_world_cam = True
    return msg


def check_frame(frame: Frame) -> Frame:
    """Consistency of a frame, with the offending field named."""
    from .camera import valid_depth
    h, w = frame.depth.shape
    if frame.rgb.shape[:2] != (h, w):
        raise InvalidInput("depth", f"depth is {w}×{h} but rgb is {frame.rgb.shape[1]}×{frame.rgb.shape[0]}")
    if (frame.intrinsics.width, frame.intrinsics.height) != (w, h):
        raise InvalidInput("intrinsics", f"width×height {frame.intrinsics.width}×{frame.intrinsics.height} "
                                         f"does not match the image's {w}×{h}")
    if not valid_depth(frame.depth).any():
        raise InvalidInput("depth", "has no valid pixel (all 0, NaN or inf)")
    if frame.T_world_cam is not None:
        validate_camera_pose(frame.T_world_cam)
    return frame


class RecentDepths:
    """The last `size` depth images a stage decoded, by content: a stage asked twice about one frame (the proposer's
    call on the parts to grasp, after its first on the whole frame) gets the same array object back, and with it the
    tabletop analysis its process made the first time (`geometry.shared_tabletop` is keyed by the array). Arrays
    given out are read-only: callers share them."""

    def __init__(self, size: int = 2):
        self.size = size
        self.lock = threading.Lock()
        self.entries: OrderedDict[tuple, tuple[bytes, np.ndarray]] = OrderedDict()

    def decode(self, msg: pb.Image, field: str = "depth") -> np.ndarray:
        kind = msg.WhichOneof("data")
        if kind == "shared":  # a shared file's name stands for one content: a reused file is renamed
            payload = msg.shared.SerializeToString()
            key = (kind, payload)
        else:
            payload = msg.raw.data if kind == "raw" else msg.png
            key = (kind, msg.raw.dtype, tuple(msg.raw.shape), msg.depth_scale, len(payload), hash(payload))
        with self.lock:
            entry = self.entries.get(key)
            if entry is not None and entry[0] == payload:  # the bytes compared too: a hash is no proof
                self.entries.move_to_end(key)
                return entry[1]
        depth = depth_from_pb(msg, field)
        depth.flags.writeable = False
        with self.lock:
            self.entries[key] = (payload, depth)
            while len(self.entries) > self.size:
                self.entries.popitem(last=False)
        return depth


def frame_from_pb(msg: pb.Frame, need_rgb: bool = True, depths: RecentDepths | None = None) -> Frame:
    """depths: decode the depth through this memo (a stage that may be asked twice about one frame)."""
    depth = depths.decode(msg.depth, "frame.depth") if depths is not None else depth_from_pb(msg.depth, "frame.depth")
    rgb = image_rgb_from_pb(msg.rgb, "frame.rgb") if need_rgb else np.zeros((*depth.shape, 3), np.uint8)
    T = transform_from_pb(msg.T_world_cam, "frame.T_world_cam") if msg.has_T_world_cam else None
    return check_frame(Frame(rgb, depth, intrinsics_from_pb(msg.intrinsics, "frame.intrinsics"), T))


def decomposition_to_pb(d: Decomposition) -> pb.Decomposition:
    return pb.Decomposition(object=d.object, desirable=list(d.desirable), undesirable=list(d.undesirable),
                            attributes=list(d.attributes), analogy_of=d.analogy_of, similarity=d.similarity)


def decomposition_from_pb(msg: pb.Decomposition) -> Decomposition:
    if not msg.object:
        raise InvalidInput("decomposition.object", "is empty")
    return Decomposition(msg.object, tuple(msg.desirable), tuple(msg.undesirable), tuple(msg.attributes),
                         msg.analogy_of, float(msg.similarity))


def check_target(hint: TargetHint, shape: tuple[int, int], field: str = "target") -> TargetHint:
    """The hint, or InvalidInput when it lies outside the image or covers nothing."""
    H, W = shape
    if hint.point is not None:
        u, v = hint.point
        if not (np.isfinite(u) and np.isfinite(v) and 0 <= u < W and 0 <= v < H):
            raise InvalidInput(field, f"point ({u}, {v}) is outside the {W}×{H} image")
    if hint.box is not None:
        x0, y0, x1, y1 = hint.box
        if not all(np.isfinite(hint.box)) or not (0 <= x0 < x1 <= W and 0 <= y0 < y1 <= H):
            raise InvalidInput(field, f"box {list(hint.box)} must have 0 ≤ x0 < x1 ≤ {W} and 0 ≤ y0 < y1 ≤ {H}")
    if hint.mask is not None:
        if hint.mask.shape != (H, W):
            raise InvalidInput(field, f"mask is {hint.mask.shape[1]}×{hint.mask.shape[0]}, the image {W}×{H}")
        if not hint.mask.any():
            raise InvalidInput(field, "mask is empty")
    return hint


def target_from(values, mask_png: bytes | None, shape: tuple[int, int], field: str = "target",
                mask_field: str = "target_mask") -> TargetHint | None:
    """A checked hint from a point or box (2 or 4 numbers, pixels) or a full-size mask PNG (HTTP options, CLI);
    None when neither is given. InvalidInput names the field at fault."""
    if values is not None and mask_png:
        raise InvalidInput(field, f"give a point, a box or {mask_field}, not several")
    if mask_png:
        return check_target(TargetHint(mask=decode_mask(mask_png, shape, mask_field)), shape, mask_field)
    if values is None:
        return None
    if (not isinstance(values, (list, tuple)) or len(values) not in (2, 4)
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)):
        raise InvalidInput(field, "must be [u, v] (a pixel) or [x0, y0, x1, y1] (a box), in pixels")
    values = tuple(map(float, values))
    return check_target(TargetHint(point=values) if len(values) == 2 else TargetHint(box=values), shape, field)


def target_to_pb(hint: TargetHint) -> pb.TargetHint:
    if hint.point is not None:
        return pb.TargetHint(point=pb.Point(u=hint.point[0], v=hint.point[1]))
    if hint.box is not None:
        return pb.TargetHint(box=pb.Box(x0=hint.box[0], y0=hint.box[1], x1=hint.box[2], y1=hint.box[3]))
    return pb.TargetHint(mask_png=encode_mask_png(hint.mask))


def target_from_pb(msg: pb.TargetHint, shape: tuple[int, int], field: str = "target") -> TargetHint:
    which = msg.WhichOneof("hint")
    if which == "point":
        hint = TargetHint(point=(msg.point.u, msg.point.v))
    elif which == "box":
        hint = TargetHint(box=(msg.box.x0, msg.box.y0, msg.box.x1, msg.box.y1))
    elif which == "mask_png":
        hint = TargetHint(mask=decode_mask(msg.mask_png, shape, f"{field}.mask_png"))
    else:
        raise InvalidInput(field, "is set but holds no point, box or mask")
    return check_target(hint, shape, field)


def candidates_to_pb(candidates: list[Candidate]) -> list[pb.Candidate]:
    return [pb.Candidate(box=pb.Box(x0=c.box[0], y0=c.box[1], x1=c.box[2], y1=c.box[3]), cost=c.cost)
            for c in candidates]


def candidates_from_pb(msgs) -> list[Candidate]:
    return [Candidate((int(m.box.x0), int(m.box.y0), int(m.box.x1), int(m.box.y1)), float(m.cost)) for m in msgs]


def part_to_pb(p: PartMask, as_bits: bool = False) -> pb.PartMask:
    """as_bits: the mask as packed bits (for a process on this host: 0.03 ms, a PNG 1.8 ms to encode and 1.5 ms to
    decode at 1280×720), else as PNG (the bytes it came as, if it came as one)."""
    msg = pb.PartMask(name=p.name, role=p.role, found=p.found, confidence=float(p.confidence), edge_px=float(p.edge_px))
    if p.found and p.mask is not None:
        if as_bits:
            msg.mask_bits = np.packbits(p.mask).tobytes()
        else:
            msg.mask_png = p.mask_png
    return msg


def _mask_from_bits(data: bytes, shape: tuple[int, int], field: str) -> np.ndarray:
    size = shape[0] * shape[1]
    if len(data) != -(-size // 8):
        raise InvalidInput(field, f"must be {-(-size // 8)} bytes for a {shape[1]}×{shape[0]} mask, got {len(data)}")
    return np.unpackbits(np.frombuffer(data, np.uint8), count=size).reshape(shape).view(bool)


def part_from_pb(msg: pb.PartMask, shape: tuple[int, int], field: str = "part") -> PartMask:
    mask = None
    if msg.found:
        mask = (_mask_from_bits(msg.mask_bits, shape, f"{field}.mask_bits") if msg.mask_bits
                else decode_mask(msg.mask_png, shape, f"{field}.mask_png"))
    if not 0.0 <= msg.confidence <= 1.0:
        raise InvalidInput(f"{field}.confidence", f"must be in [0, 1], got {msg.confidence}")
    if not 0.0 <= msg.edge_px <= max(shape):  # also NaN
        raise InvalidInput(f"{field}.edge_px", f"must be in [0, {max(shape)}] pixels, got {msg.edge_px}")
    return PartMask(msg.name, msg.role, msg.found, float(msg.confidence), mask, msg.mask_png or None,
                    float(msg.edge_px))


def segmentation_from_pb(obj: pb.PartMask, parts, shape, ambiguous: bool = False, candidates=()) -> Segmentation:
    return Segmentation(part_from_pb(obj, shape, "object"),
                        [part_from_pb(p, shape, f"parts[{k}]") for k, p in enumerate(parts)],
                        ambiguous, candidates_from_pb(candidates))


def grasps_to_pb(g: GraspSet) -> pb.Grasps:
    return pb.Grasps(T_cam_grasp=np.asarray(g.poses, float).ravel().tolist(),
                     contact_m=np.asarray(g.contacts, float).ravel().tolist(),
                     width_m=np.asarray(g.widths, float).tolist(), proposer_score=np.asarray(g.scores, float).tolist(),
                     source=list(g.sources or ()))


def grasps_from_pb(msg: pb.Grasps, field: str = "grasps") -> GraspSet:
    widths = np.array(msg.width_m, float)
    n = len(widths)
    columns = {"T_cam_grasp": (np.array(msg.T_cam_grasp, float), 16), "contact_m": (np.array(msg.contact_m, float), 3),
               "width_m": (widths, 1), "proposer_score": (np.array(msg.proposer_score, float), 1)}
    for name, (values, per_grasp) in columns.items():
        if len(values) != per_grasp * n:
            raise InvalidInput(f"{field}.{name}", f"needs {per_grasp} values per grasp for {n} grasps, got {len(values)}")
        if not np.all(np.isfinite(values)):
            raise InvalidInput(f"{field}.{name}", "contains NaN or inf")
    if len(msg.source) not in (0, n):
        raise InvalidInput(f"{field}.source", f"needs one per grasp for {n} grasps, or none, got {len(msg.source)}")
    if n == 0:
        return GraspSet.empty()
    return GraspSet(columns["T_cam_grasp"][0].reshape(n, 4, 4), columns["contact_m"][0].reshape(n, 3), widths,
                    columns["proposer_score"][0], tuple(msg.source) or None)
