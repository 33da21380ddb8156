from ovalgrasp.v1 import common_pb2 as _common_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class ScoreRequest(_message.Message):
    __slots__ = ("request_id", "intrinsics", "depth", "object", "parts", "grasps", "top_k")
    REQUEST_ID_FIELD_NUMBER: _ClassVar[int]
    INTRINSICS_FIELD_NUMBER: _ClassVar[int]
    DEPTH_FIELD_NUMBER: _ClassVar[int]
    OBJECT_FIELD_NUMBER: _ClassVar[int]
    PARTS_FIELD_NUMBER: _ClassVar[int]
    GRASPS_FIELD_NUMBER: _ClassVar[int]
    TOP_K_FIELD_NUMBER: _ClassVar[int]
    request_id: str
    intrinsics: _common_pb2.Intrinsics
    depth: _common_pb2.Image
    object: _common_pb2.PartMask
    parts: _containers.RepeatedCompositeFieldContainer[_common_pb2.PartMask]
    grasps: _containers.RepeatedCompositeFieldContainer[_common_pb2.Grasp]
    top_k: int
    def __init__(self, request_id: _Optional[str] = ..., intrinsics: _Optional[_Union[_common_pb2.Intrinsics, _Mapping]] = ..., depth: _Optional[_Union[_common_pb2.Image, _Mapping]] = ..., object: _Optional[_Union[_common_pb2.PartMask, _Mapping]] = ..., parts: _Optional[_Iterable[_Union[_common_pb2.PartMask, _Mapping]]] = ..., grasps: _Optional[_Iterable[_Union[_common_pb2.Grasp, _Mapping]]] = ..., top_k: _Optional[int] = ...) -> None: ...

class ScoreResponse(_message.Message):
    __slots__ = ("grasps", "heatmap_png")
    GRASPS_FIELD_NUMBER: _ClassVar[int]
    HEATMAP_PNG_FIELD_NUMBER: _ClassVar[int]
    grasps: _containers.RepeatedCompositeFieldContainer[_common_pb2.Grasp]
    heatmap_png: bytes
    def __init__(self, grasps: _Optional[_Iterable[_Union[_common_pb2.Grasp, _Mapping]]] = ..., heatmap_png: _Optional[bytes] = ...) -> None: ...
