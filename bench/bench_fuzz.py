"""Schema-driven fuzz (schemathesis) of POST /v1/grasp against the real app, in-process, embedded stages.

Cases come from the OpenAPI document only: half schema-valid (positive), half schema-violating (negative), both
bodies (multipart and JSON). Every answer is checked against the document: a status it declares, its content
type, headers and body schema, and no server error.

Run: .venv/bin/python bench/bench_fuzz.py [--cases 1000] [--seed 0]
Prints the count per (media type, status), server errors, undocumented statuses, other contract failures and wall
time; exits 1 when any of those is non-zero.
"""
from __future__ import annotations

import argparse
import logging
import time
from collections import Counter
from dataclasses import dataclass, field

OPERATION = ("/v1/grasp", "POST")


@dataclass
class Report:
    statuses: Counter = field(default_factory=Counter)  # (generation mode, media type, status) → cases
    server_errors: int = 0  # 5xx other than the documented 503 (a stage down)
    undocumented: int = 0  # statuses the document does not declare
    fields: Counter = field(default_factory=Counter)  # detail[0].field of 4xx answers: how deep cases got
    failures: Counter = field(default_factory=Counter)  # schemathesis check → failing cases
    examples: list[str] = field(default_factory=list)  # the first few failures, for the assertion message
    wall_s: float = 0.0

    @property
    def cases(self) -> int:
        return sum(self.statuses.values())

    @property
    def ok(self) -> bool:
        return not (self.server_errors or self.undocumented or self.failures)


def fuzz(app, cases: int, seed: int = 0) -> Report:
    """Run `cases` generated requests (half positive, half negative) against `app` (an ASGI app; its lifespan is
    started by schemathesis)."""
    import schemathesis
    from hypothesis import HealthCheck, Phase, given, settings
    from hypothesis import seed as hypothesis_seed
    from schemathesis import GenerationMode
    from schemathesis.checks import (content_type_conformance, not_a_server_error, response_headers_conformance,
                                     response_schema_conformance, status_code_conformance)

    checks = [not_a_server_error, status_code_conformance, content_type_conformance, response_headers_conformance,
              response_schema_conformance]
    schema = schemathesis.openapi.from_asgi("/openapi.json", app)
    path, method = OPERATION
    operation = schema[path][method]
    documented = {int(s) for s in app.openapi()["paths"][path][method.lower()]["responses"]}
    report = Report()
    start = time.perf_counter()

    def one(case, mode: GenerationMode) -> None:
        response = case.call()
        status = response.status_code
        report.statuses[(mode.value, case.media_type, status)] += 1
        report.server_errors += status >= 500 and status != 503
        report.undocumented += status not in documented
        if 400 <= status < 500:
            try:
                report.fields[response.json()["detail"][0]["field"]] += 1
            except (ValueError, KeyError, IndexError, TypeError):
                report.fields["(unnamed)"] += 1
        try:
            case.validate_response(response, checks=checks)
        except Exception as exc:  # a FailureGroup naming every failed check
            names = [type(f).__name__ for f in getattr(exc, "exceptions", [exc])]
            report.failures.update(names)
            if len(report.examples) < 3:
                report.examples.append(f"{status} {case.media_type}: {str(exc)[:600]}")

    # Hypothesis may stop a round early (a small search space); rounds go on until `cases` are in.
    for k, mode in enumerate((GenerationMode.POSITIVE, GenerationMode.NEGATIVE)):
        goal = cases // 2 if k == 0 else cases
        attempt = 0
        while report.cases < goal:
            @hypothesis_seed(seed * 1000 + 10 * k + attempt)
            @settings(max_examples=goal - report.cases, deadline=None, database=None, phases=[Phase.generate],
                      suppress_health_check=list(HealthCheck))
            @given(case=operation.as_strategy(generation_mode=mode))
            def round_(case):
                one(case, mode)

            round_()
            attempt += 1
    report.wall_s = time.perf_counter() - start
    return report


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    from orchestrator.app import create_app
    from orchestrator.stages import LocalStages
    logging.getLogger("python_multipart").setLevel(logging.ERROR)  # it warns on every malformed part header
    report = fuzz(create_app(LocalStages()), args.cases, args.seed)
    print(f"POST /v1/grasp: {report.cases} schema-driven cases in {report.wall_s:.1f} s "
          f"({1000 * report.wall_s / max(report.cases, 1):.1f} ms/case)")
    for (mode, media, status), n in sorted(report.statuses.items()):
        print(f"  {mode:8s} {media:20s} {status}: {n}")
    by_status = Counter()
    for (_, _, status), n in report.statuses.items():
        by_status[status] += n
    print("per status: " + ", ".join(f"{s}: {n}" for s, n in sorted(by_status.items())))
    print("4xx by field: " + ", ".join(f"{f}: {n}" for f, n in report.fields.most_common()))
    print(f"server errors: {report.server_errors}; undocumented statuses: {report.undocumented}; "
          f"other contract failures: {sum(report.failures.values())} {dict(report.failures) or ''}")
    for example in report.examples:
        print("  e.g. " + example)
    return 0 if report.ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
