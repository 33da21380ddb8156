from google.protobuf.internal import containers as _containers
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class Pose(_message.Message):
    __slots__ = ("position", "quaternion_xyzw")
    POSITION_FIELD_NUMBER: _ClassVar[int]
    QUATERNION_XYZW_FIELD_NUMBER: _ClassVar[int]
    position: _containers.RepeatedScalarFieldContainer[float]
    quaternion_xyzw: _containers.RepeatedScalarFieldContainer[float]
    def __init__(self, position: _Optional[_Iterable[float]] = ..., quaternion_xyzw: _Optional[_Iterable[float]] = ...) -> None: ...

class PlannedGrasp(_message.Message):
    __slots__ = ("rank", "grasp", "pre_grasp", "wrist_roll", "width_m", "total_score", "refusal")
    RANK_FIELD_NUMBER: _ClassVar[int]
    GRASP_FIELD_NUMBER: _ClassVar[int]
    PRE_GRASP_FIELD_NUMBER: _ClassVar[int]
    WRIST_ROLL_FIELD_NUMBER: _ClassVar[int]
    WIDTH_M_FIELD_NUMBER: _ClassVar[int]
    TOTAL_SCORE_FIELD_NUMBER: _ClassVar[int]
    REFUSAL_FIELD_NUMBER: _ClassVar[int]
    rank: int
    grasp: Pose
    pre_grasp: Pose
    wrist_roll: Pose
    width_m: float
    total_score: float
    refusal: str
    def __init__(self, rank: _Optional[int] = ..., grasp: _Optional[_Union[Pose, _Mapping]] = ..., pre_grasp: _Optional[_Union[Pose, _Mapping]] = ..., wrist_roll: _Optional[_Union[Pose, _Mapping]] = ..., width_m: _Optional[float] = ..., total_score: _Optional[float] = ..., refusal: _Optional[str] = ...) -> None: ...

class PlanRequest(_message.Message):
    __slots__ = ("task", "request_id")
    TASK_FIELD_NUMBER: _ClassVar[int]
    REQUEST_ID_FIELD_NUMBER: _ClassVar[int]
    task: str
    request_id: str
    def __init__(self, task: _Optional[str] = ..., request_id: _Optional[str] = ...) -> None: ...

class PlanResponse(_message.Message):
    __slots__ = ("frame_id", "orchestrator_request_id", "selected", "candidates", "reason", "base_frame")
    FRAME_ID_FIELD_NUMBER: _ClassVar[int]
    ORCHESTRATOR_REQUEST_ID_FIELD_NUMBER: _ClassVar[int]
    SELECTED_FIELD_NUMBER: _ClassVar[int]
    CANDIDATES_FIELD_NUMBER: _ClassVar[int]
    REASON_FIELD_NUMBER: _ClassVar[int]
    BASE_FRAME_FIELD_NUMBER: _ClassVar[int]
    frame_id: str
    orchestrator_request_id: str
    selected: PlannedGrasp
    candidates: _containers.RepeatedCompositeFieldContainer[PlannedGrasp]
    reason: str
    base_frame: str
    def __init__(self, frame_id: _Optional[str] = ..., orchestrator_request_id: _Optional[str] = ..., selected: _Optional[_Union[PlannedGrasp, _Mapping]] = ..., candidates: _Optional[_Iterable[_Union[PlannedGrasp, _Mapping]]] = ..., reason: _Optional[str] = ..., base_frame: _Optional[str] = ...) -> None: ...

class ArmRequest(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...

class ArmResponse(_message.Message):
    __slots__ = ("token",)
    TOKEN_FIELD_NUMBER: _ClassVar[int]
    token: str
    def __init__(self, token: _Optional[str] = ...) -> None: ...

class DisarmRequest(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...

class DisarmResponse(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...

class ExecuteRequest(_message.Message):
    __slots__ = ("task", "token", "max_attempts", "request_id")
    TASK_FIELD_NUMBER: _ClassVar[int]
    TOKEN_FIELD_NUMBER: _ClassVar[int]
    MAX_ATTEMPTS_FIELD_NUMBER: _ClassVar[int]
    REQUEST_ID_FIELD_NUMBER: _ClassVar[int]
    task: str
    token: str
    max_attempts: int
    request_id: str
    def __init__(self, task: _Optional[str] = ..., token: _Optional[str] = ..., max_attempts: _Optional[int] = ..., request_id: _Optional[str] = ...) -> None: ...

class Attempt(_message.Message):
    __slots__ = ("attempt", "frame_id", "task", "orchestrator_request_id", "outcome", "reason", "grasp", "finger_gap_m", "phase", "timings_s")
    class TimingsSEntry(_message.Message):
        __slots__ = ("key", "value")
        KEY_FIELD_NUMBER: _ClassVar[int]
        VALUE_FIELD_NUMBER: _ClassVar[int]
        key: str
        value: float
        def __init__(self, key: _Optional[str] = ..., value: _Optional[float] = ...) -> None: ...
    ATTEMPT_FIELD_NUMBER: _ClassVar[int]
    FRAME_ID_FIELD_NUMBER: _ClassVar[int]
    TASK_FIELD_NUMBER: _ClassVar[int]
    ORCHESTRATOR_REQUEST_ID_FIELD_NUMBER: _ClassVar[int]
    OUTCOME_FIELD_NUMBER: _ClassVar[int]
    REASON_FIELD_NUMBER: _ClassVar[int]
    GRASP_FIELD_NUMBER: _ClassVar[int]
    FINGER_GAP_M_FIELD_NUMBER: _ClassVar[int]
    PHASE_FIELD_NUMBER: _ClassVar[int]
    TIMINGS_S_FIELD_NUMBER: _ClassVar[int]
    attempt: int
    frame_id: str
    task: str
    orchestrator_request_id: str
    outcome: str
    reason: str
    grasp: PlannedGrasp
    finger_gap_m: float
    phase: str
    timings_s: _containers.ScalarMap[str, float]
    def __init__(self, attempt: _Optional[int] = ..., frame_id: _Optional[str] = ..., task: _Optional[str] = ..., orchestrator_request_id: _Optional[str] = ..., outcome: _Optional[str] = ..., reason: _Optional[str] = ..., grasp: _Optional[_Union[PlannedGrasp, _Mapping]] = ..., finger_gap_m: _Optional[float] = ..., phase: _Optional[str] = ..., timings_s: _Optional[_Mapping[str, float]] = ...) -> None: ...

class ExecuteResponse(_message.Message):
    __slots__ = ("success", "outcome", "attempts")
    SUCCESS_FIELD_NUMBER: _ClassVar[int]
    OUTCOME_FIELD_NUMBER: _ClassVar[int]
    ATTEMPTS_FIELD_NUMBER: _ClassVar[int]
    success: bool
    outcome: str
    attempts: _containers.RepeatedCompositeFieldContainer[Attempt]
    def __init__(self, success: _Optional[bool] = ..., outcome: _Optional[str] = ..., attempts: _Optional[_Iterable[_Union[Attempt, _Mapping]]] = ...) -> None: ...

class StopRequest(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...

class StopResponse(_message.Message):
    __slots__ = ("was_executing",)
    WAS_EXECUTING_FIELD_NUMBER: _ClassVar[int]
    was_executing: bool
    def __init__(self, was_executing: _Optional[bool] = ...) -> None: ...

class StatusRequest(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...

class BridgeStatus(_message.Message):
    __slots__ = ("state", "armed", "dry_run", "executor", "attempts")
    STATE_FIELD_NUMBER: _ClassVar[int]
    ARMED_FIELD_NUMBER: _ClassVar[int]
    DRY_RUN_FIELD_NUMBER: _ClassVar[int]
    EXECUTOR_FIELD_NUMBER: _ClassVar[int]
    ATTEMPTS_FIELD_NUMBER: _ClassVar[int]
    state: str
    armed: bool
    dry_run: bool
    executor: str
    attempts: _containers.RepeatedCompositeFieldContainer[Attempt]
    def __init__(self, state: _Optional[str] = ..., armed: _Optional[bool] = ..., dry_run: _Optional[bool] = ..., executor: _Optional[str] = ..., attempts: _Optional[_Iterable[_Union[Attempt, _Mapping]]] = ...) -> None: ...
