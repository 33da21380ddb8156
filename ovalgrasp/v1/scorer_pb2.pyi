from ovalgrasp.v1 import common_pb2 as _common_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class ScoreRequest(_message.Message):
    __slots__ = ("request_id", "intrinsics", "depth", "object", "parts", "top_k", "grasps", "heatmap_as_raw")
    REQUEST_ID_FIELD_NUMBER: _ClassVar[int]
    INTRINSICS_FIELD_NUMBER: _ClassVar[int]
    DEPTH_FIELD_NUMBER: _ClassVar[int]
    OBJECT_FIELD_NUMBER: _ClassVar[int]
    PARTS_FIELD_NUMBER: _ClassVar[int]
    TOP_K_FIELD_NUMBER: _ClassVar[int]
    GRASPS_FIELD_NUMBER: _ClassVar[int]
    HEATMAP_AS_RAW_FIELD_NUMBER: _ClassVar[int]
    request_id: str
    intrinsics: _common_pb2.Intrinsics
    depth: _common_pb2.Image
    object: _common_pb2.PartMask
    parts: _containers.RepeatedCompositeFieldContainer[_common_pb2.PartMask]
    top_k: int
    grasps: _common_pb2.Grasps
    heatmap_as_raw: bool
    def __init__(self, request_id: _Optional[str] = ..., intrinsics: _Optional[_Union[_common_pb2.Intrinsics, _Mapping]] = ..., depth: _Optional[_Union[_common_pb2.Image, _Mapping]] = ..., object: _Optional[_Union[_common_pb2.PartMask, _Mapping]] = ..., parts: _Optional[_Iterable[_Union[_common_pb2.PartMask, _Mapping]]] = ..., top_k: _Optional[int] = ..., grasps: _Optional[_Union[_common_pb2.Grasps, _Mapping]] = ..., heatmap_as_raw: _Optional[bool] = ...) -> None: ...

class ScoreResponse(_message.Message):
    __slots__ = ("heatmap_png", "order", "total_score", "contact_score", "z_axis_score", "z_axis_fallback", "heatmap_raw")
    HEATMAP_PNG_FIELD_NUMBER: _ClassVar[int]
    ORDER_FIELD_NUMBER: _ClassVar[int]
    TOTAL_SCORE_FIELD_NUMBER: _ClassVar[int]
    CONTACT_SCORE_FIELD_NUMBER: _ClassVar[int]
    Z_AXIS_SCORE_FIELD_NUMBER: _ClassVar[int]
    Z_AXIS_FALLBACK_FIELD_NUMBER: _ClassVar[int]
    HEATMAP_RAW_FIELD_NUMBER: _ClassVar[int]
    heatmap_png: bytes
    order: _containers.RepeatedScalarFieldContainer[int]
    total_score: _containers.RepeatedScalarFieldContainer[float]
    contact_score: _containers.RepeatedScalarFieldContainer[float]
    z_axis_score: _containers.RepeatedScalarFieldContainer[float]
    z_axis_fallback: _containers.RepeatedScalarFieldContainer[bool]
    heatmap_raw: _common_pb2.RawArray
    def __init__(self, heatmap_png: _Optional[bytes] = ..., order: _Optional[_Iterable[int]] = ..., total_score: _Optional[_Iterable[float]] = ..., contact_score: _Optional[_Iterable[float]] = ..., z_axis_score: _Optional[_Iterable[float]] = ..., z_axis_fallback: _Optional[_Iterable[bool]] = ..., heatmap_raw: _Optional[_Union[_common_pb2.RawArray, _Mapping]] = ...) -> None: ...
