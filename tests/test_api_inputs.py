"""The HTTP API on odd input, in-process (same app as served): a 4xx naming a field, never a 500.
Too large is 413, a content type other than multipart or JSON 415, every other problem 422."""
import base64
import io
import json

import numpy as np
import pytest
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from orchestrator.app import MAX_PAYLOAD_BYTES, create_app
from orchestrator.stages import LocalStages
from ovalgrasp.codecs import encode_depth_png, encode_png


@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(LocalStages())) as c:
        yield c


def _npy(arr):
    buf = io.BytesIO()
    np.save(buf, arr)
    return buf.getvalue()


RGB = encode_png(np.full((48, 64, 3), 120, np.uint8))
DEPTH = encode_depth_png(np.full((48, 64), 0.8, np.float32))
INTR = json.dumps({"fx": 60, "fy": 60, "cx": 32, "cy": 24, "width": 64, "height": 48})

junk = st.one_of(st.binary(max_size=64), st.just(b""), st.just(_npy(np.zeros((3, 3, 3)))),
                 st.just(_npy(np.array(["a"]))), st.just(encode_png(np.zeros((20, 20), np.uint8))),
                 st.just(encode_png(np.zeros((8, 8, 3), np.uint8))), st.just(RGB), st.just(DEPTH))
json_junk = st.one_of(st.just(INTR), st.just("[]"), st.just("{"), st.just('{"fx": "a"}'), st.just("null"),
                      st.just(json.dumps({"fx": 1e309})), st.just(json.dumps([[1, 2], [3]])),
                      st.text(max_size=20))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(rgb=junk, depth=junk, intr=json_junk, pose=st.one_of(st.none(), json_junk),
       options=st.one_of(st.none(), st.just('{"top_k": 0}'), st.just('{"top_k": true}'), st.just("[1]"), json_junk),
       task=st.one_of(st.just("drink from the mug"), st.text(max_size=30)))
def test_odd_multipart_input_is_never_a_500(client, rgb, depth, intr, pose, options, task):
    data = {"intrinsics": intr, "task": task}
    if pose is not None:
        data["T_world_cam"] = pose
    if options is not None:
        data["options"] = options
    r = client.post("/v1/grasp", data=data, files={"rgb": ("a", rgb), "depth": ("b", depth)})
    assert r.status_code in (200, 422), r.text
    if r.status_code == 422:
        assert r.json()["detail"][0]["field"]


B64 = {"rgb_b64": base64.b64encode(RGB).decode(), "depth_b64": base64.b64encode(DEPTH).decode(),
       "intrinsics": json.loads(INTR), "task": "drink from the mug"}


@pytest.mark.parametrize("body,field", [
    ({"rgb_b64": 5}, "rgb_b64"), ({"rgb_b64": "!!"}, "rgb_b64"), ({"rgb_b64": "é"}, "rgb_b64"), ([1, 2], "body"),
    ({"rgb_b64": "", "depth_b64": ""}, "rgb"), ({"colour": 1}, "colour"), ({"rgb": "x"}, "rgb"),
    # Python's JSON reads Infinity and any integer: out of range numbers must name their field, not crash.
    ({**B64, "options": {"top_k": float("inf")}}, "options.top_k"),
    ({**B64, "options": {"depth_scale": 10 ** 400}}, "options.depth_scale"),
    ({**B64, "intrinsics": {**json.loads(INTR), "width": float("inf")}}, "intrinsics.width"),
    ({**B64, "T_world_cam": [[10 ** 400] * 4] * 4}, "T_world_cam"),
    ({**B64, "options": {"target": [10 ** 400, 1]}}, "options.target"),
    ({**B64, "task": 7}, "task"),
])
def test_odd_json_input(client, body, field):
    r = client.post("/v1/grasp", content=json.dumps(body), headers={"content-type": "application/json"})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == field, r.text


@pytest.mark.parametrize("content", [b"\xff\xfe{", b"[" * 100_000, b"{"])
def test_unreadable_json_is_422_on_body(client, content):
    r = client.post("/v1/grasp", content=content, headers={"content-type": "application/json"})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "body"


def test_odd_multipart_framing_is_422(client):
    r = client.post("/v1/grasp", content=b"--x\r\ngarbage", headers={"content-type": "multipart/form-data"})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "body"
    # text fields sent as files, images as text fields: read as what they are
    r = client.post("/v1/grasp", data={"rgb": "not a png"},
                    files={"task": ("t", b"\xff\xfe"), "depth": ("b", DEPTH), "intrinsics": ("i", INTR.encode())})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "task"
    r = client.post("/v1/grasp", data={"rgb": "not a png", "intrinsics": INTR, "task": "drink from the mug"},
                    files={"depth": ("b", DEPTH)})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "rgb"


@pytest.mark.parametrize("ctype", ["text/plain", "", "application/x-www-form-urlencoded", "image/png"])
def test_other_content_types_are_415(client, ctype):
    r = client.post("/v1/grasp", content=b"x", headers={"content-type": ctype})
    assert r.status_code == 415 and r.json()["detail"][0]["field"] == "content-type"


def test_too_large_is_413_with_or_without_a_length(client):
    big = b"0" * (MAX_PAYLOAD_BYTES + 1)
    r = client.post("/v1/grasp", content=big, headers={"content-type": "application/json"})
    assert r.status_code == 413 and r.json()["detail"][0]["field"] == "body"
    chunks = (big[i:i + (1 << 20)] for i in range(0, len(big), 1 << 20))  # chunked: no content-length
    r = client.post("/v1/grasp", content=chunks, headers={"content-type": "application/json"})
    assert r.status_code == 413 and r.json()["detail"][0]["field"] == "body"


def test_unknown_request_artifacts_are_404(client):
    assert client.get("/v1/requests/nope/heatmap.png").status_code == 404


@pytest.mark.parametrize("size,ok", [(640, True), (640.0, True), (640.5, False), ("640", False), (True, False),
                                     (float("nan"), False)])
def test_image_sizes_in_intrinsics_are_whole_pixels(size, ok):
    from ovalgrasp.camera import Intrinsics
    from ovalgrasp.errors import InvalidInput
    data = {"fx": 500, "fy": 500, "cx": 320, "cy": 240, "width": size, "height": 480}
    if ok:
        assert Intrinsics.from_dict(data).width == 640
    else:
        with pytest.raises(InvalidInput, match="intrinsics.width"):
            Intrinsics.from_dict(data)
    with pytest.raises(InvalidInput, match="finite"):
        Intrinsics.from_dict({**data, "width": 640, "fx": 10 ** 400})


def _png_claiming(width, height):
    """A valid PNG header that claims width × height, with a tiny body: decoding it would allocate them all."""
    import struct
    import zlib

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\x00" * 64)) + chunk(b"IEND", b""))


def _npy_claiming(shape, payload=b""):
    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(buf, {"descr": "<f4", "fortran_order": False, "shape": shape})
    return buf.getvalue() + payload


@pytest.mark.parametrize("name, files, data, field", [
    ("a 20000² PNG", {"rgb": _png_claiming(20000, 20000)}, {}, "rgb"),
    ("a depth PNG claiming 10⁶ × 10", {"depth": _png_claiming(1_000_000, 10)}, {}, "depth"),
    (".npy header (10⁷, 10⁷)", {"depth": _npy_claiming((10**7, 10**7))}, {}, "depth"),
    (".npy shorter than its header", {"depth": _npy_claiming((48, 64), b"\x00" * 100)}, {}, "depth"),
    ("top_k 1e400", {}, {"options": '{"top_k": 1e400}'}, "options.top_k"),
    ("top_k 2.7", {}, {"options": '{"top_k": 2.7}'}, "options.top_k"),
    ("fx 1e308", {}, {"intrinsics": json.dumps({**json.loads(INTR), "fx": 1e308})}, "intrinsics.fx"),
    ("cx far outside", {}, {"intrinsics": json.dumps({**json.loads(INTR), "cx": 1e6})}, "intrinsics.cx"),
    ("rgb as a text field", {"rgb": None}, {"rgb": "not an image"}, "rgb"),
    ("task as a file with invalid UTF-8", {"task": b"\xff\xfe pour"}, {"task": None}, "task"),
])
def test_hostile_input_is_refused_before_it_costs_anything(client, name, files, data, field):
    parts = {"rgb": RGB, "depth": DEPTH, **files}
    fields = {"intrinsics": INTR, "task": "drink from the mug", **data}
    r = client.post("/v1/grasp", files={k: (k, v) for k, v in parts.items() if v is not None},
                    data={k: v for k, v in fields.items() if v is not None})
    assert r.status_code == 422, (name, r.text)
    assert r.json()["detail"][0]["field"] == field, (name, r.text)


def test_image_sizes_are_read_from_the_headers():
    import cv2

    from ovalgrasp.codecs import image_size
    img = np.zeros((37, 53, 3), np.uint8)
    for ext in (".png", ".jpg"):
        assert image_size(cv2.imencode(ext, img)[1].tobytes()) == (53, 37), ext
    progressive = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_PROGRESSIVE, 1])[1].tobytes()
    assert image_size(progressive) == (53, 37)
    assert image_size(b"GIF89a....") is None and image_size(b"\xff\xd8\xff") is None
