"""The OpenAPI document is the contract: both bodies of POST /v1/grasp and every status are declared, real
answers match the declared models, the client follows them, and a schema-driven fuzz (schemathesis) of the real
app meets only declared statuses and no server error."""
import base64
import json
import sys
from pathlib import Path

import jsonschema
import pytest
from fastapi.testclient import TestClient
from prometheus_client import CONTENT_TYPE_LATEST

from orchestrator.app import FIELDS, MAX_PAYLOAD_BYTES, OPTIONS, create_app
from orchestrator.stages import LocalStages
from ovalgrasp.client import GraspOut, GraspResponse, InvalidRequest, OvalGraspClient
from ovalgrasp.sample import SAMPLE_DIR as SAMPLE

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bench"))
from bench_fuzz import fuzz  # noqa: E402



@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(LocalStages())) as c:
        yield c


@pytest.fixture(scope="module")
def doc(client):
    return client.get("/openapi.json").json()


def _resolve(doc, schema):
    while "$ref" in schema:
        schema = doc["components"]["schemas"][schema["$ref"].rsplit("/", 1)[1]]
    return schema


def _validator(doc, name):
    """A validator for one component schema, its $refs resolved within the document."""
    return jsonschema.Draft202012Validator({**doc["components"]["schemas"][name], "components": doc["components"]})


def test_grasp_documents_both_bodies_and_every_status(doc):
    op = doc["paths"]["/v1/grasp"]["post"]
    bodies = op["requestBody"]["content"]
    assert op["requestBody"]["required"] and set(bodies) == {"multipart/form-data", "application/json"}
    form = _resolve(doc, bodies["multipart/form-data"]["schema"])
    assert set(form["properties"]) == set(FIELDS) and set(form["required"]) == {"rgb", "depth", "intrinsics", "task"}
    assert all(form["properties"][f]["format"] == "binary" for f in ("rgb", "depth", "target_mask"))
    body = _resolve(doc, bodies["application/json"]["schema"])
    assert set(body["properties"]) == {"rgb_b64", "depth_b64", "target_mask_b64", "intrinsics", "task", "T_world_cam",
                                       "options"}
    assert set(body["required"]) == {"rgb_b64", "depth_b64", "intrinsics", "task"}
    assert body["additionalProperties"] is False  # an unknown field is a 422 naming it

    responses = op["responses"]
    assert set(responses) == {"200", "413", "415", "422", "429", "503"}
    schema = {s: _resolve(doc, r["content"]["application/json"]["schema"]) for s, r in responses.items()}
    assert schema["200"]["title"] == "GraspResponse" and "X-Request-ID" in responses["200"]["headers"]
    assert {"request_id", "decomposition", "parts", "grasps", "selected_grasp", "no_grasp_reason", "ambiguous",
            "ambiguous_objects", "target", "timings_s", "backends"} <= set(schema["200"]["required"])
    for s in ("413", "415", "422"):
        problem = _resolve(doc, schema[s]["properties"]["detail"]["items"])
        assert "field" in problem["required"], s
    assert "stage" in schema["503"]["required"]
    assert "retry_after_s" in schema["429"]["required"] and "Retry-After" in responses["429"]["headers"]


def test_options_are_documented_as_parsed(doc):
    options = doc["components"]["schemas"]["GraspOptions"]
    assert set(options["properties"]) == set(OPTIONS) and options["additionalProperties"] is False
    for name, (kind, lo, hi) in OPTIONS.items():
        if lo is not None:
            p = options["properties"][name]
            assert (p["minimum"], p["maximum"]) == (lo, hi), name


def test_other_routes_declare_their_real_responses(doc):
    for name in ("heatmap", "overlay"):
        responses = doc["paths"][f"/v1/requests/{{request_id}}/{name}.png"]["get"]["responses"]
        assert set(responses["200"]["content"]) == {"image/png"}  # not JSON
        assert _resolve(doc, responses["404"]["content"]["application/json"]["schema"])["title"] == "NotFound"
    ready = doc["paths"]["/readyz"]["get"]["responses"]
    assert {"200", "503"} <= set(ready) and _resolve(doc, ready["503"]["content"]["application/json"]["schema"])[
        "title"] == "Readiness"
    assert _resolve(doc, doc["paths"]["/healthz"]["get"]["responses"]["200"]["content"]["application/json"][
        "schema"])["title"] == "Health"
    assert set(doc["paths"]["/metrics"]["get"]["responses"]["200"]["content"]) == {CONTENT_TYPE_LATEST}


def test_real_answers_match_the_declared_models(client, doc):
    """The bundled scene over JSON with masks and a target box; errors of each kind; artifacts."""
    meta = json.loads((SAMPLE / "task.json").read_text())
    body = {"rgb_b64": base64.b64encode((SAMPLE / "rgb.png").read_bytes()).decode(),
            "depth_b64": base64.b64encode((SAMPLE / "depth.png").read_bytes()).decode(),
            "intrinsics": json.loads((SAMPLE / "intrinsics.json").read_text()), "task": meta["task"],
            "T_world_cam": json.loads((SAMPLE / "camera_pose.json").read_text())["T_world_cam"],
            "options": {"top_k": 2, "return_masks": True, "target": [0, 0, 639, 479]}}
    _validator(doc, "GraspJSONRequest").validate(body)
    r = client.post("/v1/grasp", json=body)
    assert r.status_code == 200, r.text
    _validator(doc, "GraspResponse").validate(r.json())
    typed = GraspResponse.model_validate(r.json())
    assert typed.request_id == r.headers["X-Request-ID"] and typed.selected_grasp == typed.grasps[0]
    assert typed.target.box == [0, 0, 639, 479] and any(p.mask_png_b64 for p in typed.parts)
    # Every key the server sends is declared (pydantic ignores undeclared keys, so compare them).
    assert set(r.json()) == set(GraspResponse.model_fields)
    assert set(r.json()["selected_grasp"]) == set(GraspOut.model_fields)
    for name in ("heatmap", "overlay"):
        png = client.get(f"/v1/requests/{typed.request_id}/{name}.png")
        assert png.status_code == 200 and png.headers["content-type"] == "image/png" and png.content[:4] == b"\x89PNG"

    errors = {422: client.post("/v1/grasp", json={**body, "options": {"speed": 3}}),
              413: client.post("/v1/grasp", content=b"0" * (MAX_PAYLOAD_BYTES + 1),
                               headers={"content-type": "application/json"}),
              415: client.post("/v1/grasp", content=b"x", headers={"content-type": "text/plain"})}
    for status, r in errors.items():
        assert r.status_code == status, r.text
        _validator(doc, "FieldError").validate(r.json())
    assert errors[422].json()["detail"][0]["field"] == "options.speed"
    missing = client.get("/v1/requests/nope/overlay.png")
    assert missing.status_code == 404
    _validator(doc, "NotFound").validate(missing.json())
    _validator(doc, "Readiness").validate(client.get("/readyz").json())


def test_the_client_follows_the_models(client):
    api = OvalGraspClient("http://testserver")
    api.http = client  # the TestClient is an httpx.Client: the real app, in-process
    intr = json.loads((SAMPLE / "intrinsics.json").read_text())
    rgb, depth = (SAMPLE / "rgb.png").read_bytes(), (SAMPLE / "depth.png").read_bytes()
    result = api.grasp_result(rgb, depth, intr, "pour the tea from the kettle", options={"top_k": 1})
    assert isinstance(result, GraspResponse) and len(result.grasps) == 1
    assert api.artifact(result.request_id, "heatmap.png")[:4] == b"\x89PNG"
    with pytest.raises(InvalidRequest) as bad:
        api.grasp(rgb, depth, intr, "pour the tea from the kettle", options={"speed": 3})
    assert bad.value.status == 422 and bad.value.field == "options.speed" and "unknown option" in bad.value.problem
    with pytest.raises(InvalidRequest) as bad:
        api.grasp(rgb, depth, intr, "pour the tea from the kettle", target=(5000, 10))
    assert bad.value.field == "options.target"


def test_schema_driven_fuzz_meets_only_documented_statuses():
    # An app of its own: schemathesis runs the app's lifespan in its own event loop, and two lifespans of one app at
    # once (the module client's and this one) once left the client's shutdown waiting forever in CI.
    report = fuzz(create_app(LocalStages()), cases=120, seed=1, frame_cases=30)  # and 30 on a real frame: 200s
    assert report.cases >= 150 and report.statuses_of(200) > 0
    assert report.ok, (report.server_errors, report.undocumented, dict(report.failures), report.examples)
