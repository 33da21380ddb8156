from ovalgrasp.v1 import common_pb2 as _common_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class SegmentRequest(_message.Message):
    __slots__ = ("request_id", "frame", "decomposition", "target", "has_target", "masks_as_bits")
    REQUEST_ID_FIELD_NUMBER: _ClassVar[int]
    FRAME_FIELD_NUMBER: _ClassVar[int]
    DECOMPOSITION_FIELD_NUMBER: _ClassVar[int]
    TARGET_FIELD_NUMBER: _ClassVar[int]
    HAS_TARGET_FIELD_NUMBER: _ClassVar[int]
    MASKS_AS_BITS_FIELD_NUMBER: _ClassVar[int]
    request_id: str
    frame: _common_pb2.Frame
    decomposition: _common_pb2.Decomposition
    target: _common_pb2.TargetHint
    has_target: bool
    masks_as_bits: bool
    def __init__(self, request_id: _Optional[str] = ..., frame: _Optional[_Union[_common_pb2.Frame, _Mapping]] = ..., decomposition: _Optional[_Union[_common_pb2.Decomposition, _Mapping]] = ..., target: _Optional[_Union[_common_pb2.TargetHint, _Mapping]] = ..., has_target: _Optional[bool] = ..., masks_as_bits: _Optional[bool] = ...) -> None: ...

class SegmentResponse(_message.Message):
    __slots__ = ("object", "parts", "backend", "ambiguous", "candidates")
    OBJECT_FIELD_NUMBER: _ClassVar[int]
    PARTS_FIELD_NUMBER: _ClassVar[int]
    BACKEND_FIELD_NUMBER: _ClassVar[int]
    AMBIGUOUS_FIELD_NUMBER: _ClassVar[int]
    CANDIDATES_FIELD_NUMBER: _ClassVar[int]
    object: _common_pb2.PartMask
    parts: _containers.RepeatedCompositeFieldContainer[_common_pb2.PartMask]
    backend: str
    ambiguous: bool
    candidates: _containers.RepeatedCompositeFieldContainer[_common_pb2.Candidate]
    def __init__(self, object: _Optional[_Union[_common_pb2.PartMask, _Mapping]] = ..., parts: _Optional[_Iterable[_Union[_common_pb2.PartMask, _Mapping]]] = ..., backend: _Optional[str] = ..., ambiguous: _Optional[bool] = ..., candidates: _Optional[_Iterable[_Union[_common_pb2.Candidate, _Mapping]]] = ...) -> None: ...
