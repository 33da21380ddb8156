from ovalgrasp.v1 import common_pb2 as _common_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class SegmentRequest(_message.Message):
    __slots__ = ("request_id", "frame", "decomposition")
    REQUEST_ID_FIELD_NUMBER: _ClassVar[int]
    FRAME_FIELD_NUMBER: _ClassVar[int]
    DECOMPOSITION_FIELD_NUMBER: _ClassVar[int]
    request_id: str
    frame: _common_pb2.Frame
    decomposition: _common_pb2.Decomposition
    def __init__(self, request_id: _Optional[str] = ..., frame: _Optional[_Union[_common_pb2.Frame, _Mapping]] = ..., decomposition: _Optional[_Union[_common_pb2.Decomposition, _Mapping]] = ...) -> None: ...

class SegmentResponse(_message.Message):
    __slots__ = ("object", "parts", "backend")
    OBJECT_FIELD_NUMBER: _ClassVar[int]
    PARTS_FIELD_NUMBER: _ClassVar[int]
    BACKEND_FIELD_NUMBER: _ClassVar[int]
    object: _common_pb2.PartMask
    parts: _containers.RepeatedCompositeFieldContainer[_common_pb2.PartMask]
    backend: str
    def __init__(self, object: _Optional[_Union[_common_pb2.PartMask, _Mapping]] = ..., parts: _Optional[_Iterable[_Union[_common_pb2.PartMask, _Mapping]]] = ..., backend: _Optional[str] = ...) -> None: ...
