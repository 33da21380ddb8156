from ovalgrasp.v1 import common_pb2 as _common_pb2
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class ProposeRequest(_message.Message):
    __slots__ = ("request_id", "frame", "object_mask_png")
    REQUEST_ID_FIELD_NUMBER: _ClassVar[int]
    FRAME_FIELD_NUMBER: _ClassVar[int]
    OBJECT_MASK_PNG_FIELD_NUMBER: _ClassVar[int]
    request_id: str
    frame: _common_pb2.Frame
    object_mask_png: bytes
    def __init__(self, request_id: _Optional[str] = ..., frame: _Optional[_Union[_common_pb2.Frame, _Mapping]] = ..., object_mask_png: _Optional[bytes] = ...) -> None: ...

class ProposeResponse(_message.Message):
    __slots__ = ("backend", "grasps")
    BACKEND_FIELD_NUMBER: _ClassVar[int]
    GRASPS_FIELD_NUMBER: _ClassVar[int]
    backend: str
    grasps: _common_pb2.Grasps
    def __init__(self, backend: _Optional[str] = ..., grasps: _Optional[_Union[_common_pb2.Grasps, _Mapping]] = ...) -> None: ...
