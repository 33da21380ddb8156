from google.protobuf.internal import containers as _containers
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class Image(_message.Message):
    __slots__ = ("png", "raw", "shared", "depth_scale")
    PNG_FIELD_NUMBER: _ClassVar[int]
    RAW_FIELD_NUMBER: _ClassVar[int]
    SHARED_FIELD_NUMBER: _ClassVar[int]
    DEPTH_SCALE_FIELD_NUMBER: _ClassVar[int]
    png: bytes
    raw: RawArray
    shared: SharedArray
    depth_scale: float
    def __init__(self, png: _Optional[bytes] = ..., raw: _Optional[_Union[RawArray, _Mapping]] = ..., shared: _Optional[_Union[SharedArray, _Mapping]] = ..., depth_scale: _Optional[float] = ...) -> None: ...

class SharedArray(_message.Message):
    __slots__ = ("file", "dtype", "shape", "offset")
    FILE_FIELD_NUMBER: _ClassVar[int]
    DTYPE_FIELD_NUMBER: _ClassVar[int]
    SHAPE_FIELD_NUMBER: _ClassVar[int]
    OFFSET_FIELD_NUMBER: _ClassVar[int]
    file: str
    dtype: str
    shape: _containers.RepeatedScalarFieldContainer[int]
    offset: int
    def __init__(self, file: _Optional[str] = ..., dtype: _Optional[str] = ..., shape: _Optional[_Iterable[int]] = ..., offset: _Optional[int] = ...) -> None: ...

class RawArray(_message.Message):
    __slots__ = ("dtype", "shape", "data")
    DTYPE_FIELD_NUMBER: _ClassVar[int]
    SHAPE_FIELD_NUMBER: _ClassVar[int]
    DATA_FIELD_NUMBER: _ClassVar[int]
    dtype: str
    shape: _containers.RepeatedScalarFieldContainer[int]
    data: bytes
    def __init__(self, dtype: _Optional[str] = ..., shape: _Optional[_Iterable[int]] = ..., data: _Optional[bytes] = ...) -> None: ...

class Intrinsics(_message.Message):
    __slots__ = ("fx", "fy", "cx", "cy", "width", "height")
    FX_FIELD_NUMBER: _ClassVar[int]
    FY_FIELD_NUMBER: _ClassVar[int]
    CX_FIELD_NUMBER: _ClassVar[int]
    CY_FIELD_NUMBER: _ClassVar[int]
    WIDTH_FIELD_NUMBER: _ClassVar[int]
    HEIGHT_FIELD_NUMBER: _ClassVar[int]
    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int
    def __init__(self, fx: _Optional[float] = ..., fy: _Optional[float] = ..., cx: _Optional[float] = ..., cy: _Optional[float] = ..., width: _Optional[int] = ..., height: _Optional[int] = ...) -> None: ...

class Transform(_message.Message):
    __slots__ = ("m",)
    M_FIELD_NUMBER: _ClassVar[int]
    m: _containers.RepeatedScalarFieldContainer[float]
    def __init__(self, m: _Optional[_Iterable[float]] = ...) -> None: ...

class Frame(_message.Message):
    __slots__ = ("rgb", "depth", "intrinsics", "T_world_cam", "has_T_world_cam")
    RGB_FIELD_NUMBER: _ClassVar[int]
    DEPTH_FIELD_NUMBER: _ClassVar[int]
    INTRINSICS_FIELD_NUMBER: _ClassVar[int]
    T_WORLD_CAM_FIELD_NUMBER: _ClassVar[int]
    HAS_T_WORLD_CAM_FIELD_NUMBER: _ClassVar[int]
    rgb: Image
    depth: Image
    intrinsics: Intrinsics
    T_world_cam: Transform
    has_T_world_cam: bool
    def __init__(self, rgb: _Optional[_Union[Image, _Mapping]] = ..., depth: _Optional[_Union[Image, _Mapping]] = ..., intrinsics: _Optional[_Union[Intrinsics, _Mapping]] = ..., T_world_cam: _Optional[_Union[Transform, _Mapping]] = ..., has_T_world_cam: _Optional[bool] = ...) -> None: ...

class Decomposition(_message.Message):
    __slots__ = ("object", "desirable", "undesirable", "attributes", "analogy_of", "similarity")
    OBJECT_FIELD_NUMBER: _ClassVar[int]
    DESIRABLE_FIELD_NUMBER: _ClassVar[int]
    UNDESIRABLE_FIELD_NUMBER: _ClassVar[int]
    ATTRIBUTES_FIELD_NUMBER: _ClassVar[int]
    ANALOGY_OF_FIELD_NUMBER: _ClassVar[int]
    SIMILARITY_FIELD_NUMBER: _ClassVar[int]
    object: str
    desirable: _containers.RepeatedScalarFieldContainer[str]
    undesirable: _containers.RepeatedScalarFieldContainer[str]
    attributes: _containers.RepeatedScalarFieldContainer[str]
    analogy_of: str
    similarity: float
    def __init__(self, object: _Optional[str] = ..., desirable: _Optional[_Iterable[str]] = ..., undesirable: _Optional[_Iterable[str]] = ..., attributes: _Optional[_Iterable[str]] = ..., analogy_of: _Optional[str] = ..., similarity: _Optional[float] = ...) -> None: ...

class TargetHint(_message.Message):
    __slots__ = ("point", "box", "mask_png")
    POINT_FIELD_NUMBER: _ClassVar[int]
    BOX_FIELD_NUMBER: _ClassVar[int]
    MASK_PNG_FIELD_NUMBER: _ClassVar[int]
    point: Point
    box: Box
    mask_png: bytes
    def __init__(self, point: _Optional[_Union[Point, _Mapping]] = ..., box: _Optional[_Union[Box, _Mapping]] = ..., mask_png: _Optional[bytes] = ...) -> None: ...

class Point(_message.Message):
    __slots__ = ("u", "v")
    U_FIELD_NUMBER: _ClassVar[int]
    V_FIELD_NUMBER: _ClassVar[int]
    u: float
    v: float
    def __init__(self, u: _Optional[float] = ..., v: _Optional[float] = ...) -> None: ...

class Box(_message.Message):
    __slots__ = ("x0", "y0", "x1", "y1")
    X0_FIELD_NUMBER: _ClassVar[int]
    Y0_FIELD_NUMBER: _ClassVar[int]
    X1_FIELD_NUMBER: _ClassVar[int]
    Y1_FIELD_NUMBER: _ClassVar[int]
    x0: float
    y0: float
    x1: float
    y1: float
    def __init__(self, x0: _Optional[float] = ..., y0: _Optional[float] = ..., x1: _Optional[float] = ..., y1: _Optional[float] = ...) -> None: ...

class Candidate(_message.Message):
    __slots__ = ("box", "cost")
    BOX_FIELD_NUMBER: _ClassVar[int]
    COST_FIELD_NUMBER: _ClassVar[int]
    box: Box
    cost: float
    def __init__(self, box: _Optional[_Union[Box, _Mapping]] = ..., cost: _Optional[float] = ...) -> None: ...

class PartMask(_message.Message):
    __slots__ = ("name", "role", "found", "confidence", "mask_png", "edge_px", "mask_bits")
    NAME_FIELD_NUMBER: _ClassVar[int]
    ROLE_FIELD_NUMBER: _ClassVar[int]
    FOUND_FIELD_NUMBER: _ClassVar[int]
    CONFIDENCE_FIELD_NUMBER: _ClassVar[int]
    MASK_PNG_FIELD_NUMBER: _ClassVar[int]
    EDGE_PX_FIELD_NUMBER: _ClassVar[int]
    MASK_BITS_FIELD_NUMBER: _ClassVar[int]
    name: str
    role: str
    found: bool
    confidence: float
    mask_png: bytes
    edge_px: float
    mask_bits: bytes
    def __init__(self, name: _Optional[str] = ..., role: _Optional[str] = ..., found: _Optional[bool] = ..., confidence: _Optional[float] = ..., mask_png: _Optional[bytes] = ..., edge_px: _Optional[float] = ..., mask_bits: _Optional[bytes] = ...) -> None: ...

class Grasps(_message.Message):
    __slots__ = ("T_cam_grasp", "contact_m", "width_m", "proposer_score", "source")
    T_CAM_GRASP_FIELD_NUMBER: _ClassVar[int]
    CONTACT_M_FIELD_NUMBER: _ClassVar[int]
    WIDTH_M_FIELD_NUMBER: _ClassVar[int]
    PROPOSER_SCORE_FIELD_NUMBER: _ClassVar[int]
    SOURCE_FIELD_NUMBER: _ClassVar[int]
    T_cam_grasp: _containers.RepeatedScalarFieldContainer[float]
    contact_m: _containers.RepeatedScalarFieldContainer[float]
    width_m: _containers.RepeatedScalarFieldContainer[float]
    proposer_score: _containers.RepeatedScalarFieldContainer[float]
    source: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, T_cam_grasp: _Optional[_Iterable[float]] = ..., contact_m: _Optional[_Iterable[float]] = ..., width_m: _Optional[_Iterable[float]] = ..., proposer_score: _Optional[_Iterable[float]] = ..., source: _Optional[_Iterable[str]] = ...) -> None: ...

class StageTiming(_message.Message):
    __slots__ = ("stage", "seconds")
    STAGE_FIELD_NUMBER: _ClassVar[int]
    SECONDS_FIELD_NUMBER: _ClassVar[int]
    stage: str
    seconds: float
    def __init__(self, stage: _Optional[str] = ..., seconds: _Optional[float] = ...) -> None: ...

class ErrorDetail(_message.Message):
    __slots__ = ("field", "problem", "stage")
    FIELD_FIELD_NUMBER: _ClassVar[int]
    PROBLEM_FIELD_NUMBER: _ClassVar[int]
    STAGE_FIELD_NUMBER: _ClassVar[int]
    field: str
    problem: str
    stage: str
    def __init__(self, field: _Optional[str] = ..., problem: _Optional[str] = ..., stage: _Optional[str] = ...) -> None: ...
