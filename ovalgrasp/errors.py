"""The domain errors every layer shares, and what each becomes at the edges (ARCHITECTURE §2)."""
from __future__ import annotations


class InvalidInput(ValueError):
    """Bad input, naming the offending field: becomes HTTP 422 / gRPC INVALID_ARGUMENT."""

    def __init__(self, field: str, problem: str):
        super().__init__(f"{field}: {problem}")
        self.field = field
        self.problem = problem


class NoSupportPlane(InvalidInput):
    """The depth holds no plane to take as the support: bad input on `depth` (422 / INVALID_ARGUMENT), named so
    over gRPC too ("depth: <why>")."""

    def __init__(self, problem: str):
        super().__init__("depth", problem)


class UnknownObject(InvalidInput):
    """The task names no object the decomposer knows or can liken to one (422 on `task`). candidates: the
    closest known types, with their similarity."""

    def __init__(self, field: str, problem: str, candidates: list[tuple[str, float]] | None = None):
        super().__init__(field, problem)
        self.candidates = candidates or []


class StageUnavailable(Exception):
    """A stage is down, past its deadline or failing: HTTP 503 naming `stage`.

    `why` is what a client may read; `detail` is what the transport said (it names addresses, ports, URLs): it is
    kept for logs and the local CLI, and never goes into an HTTP body (`public`)."""

    def __init__(self, stage: str, why: str, detail: str = ""):
        super().__init__(f"stage {stage} unavailable: {why}" + (f" ({detail})" if detail else ""))
        self.stage = stage
        self.public = f"stage {stage} unavailable: {why}"
