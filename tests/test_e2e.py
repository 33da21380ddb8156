"""Every service a separate process on loopback; real frames from the simulated suite over HTTP."""
import asyncio
import io
import json
from pathlib import Path

import httpx
import numpy as np
import pytest

from ovalgrasp.codecs import encode_png
from ovalgrasp.launcher import start_cluster
from sim.suite import load_scene

SCENE = "single-00-mug"


@pytest.fixture(scope="module")
def cluster():
    c = start_cluster()
    yield c
    c.stop()


def _post(url, scene, task, **overrides):
    folder = scene.folder
    files = {"rgb": ("rgb.png", (folder / "rgb.png").read_bytes(), "image/png"),
             "depth": ("depth.png", (folder / "depth.png").read_bytes(), "image/png")}
    data = {"intrinsics": json.dumps(scene.intrinsics.as_dict()), "task": task,
            "T_world_cam": json.dumps(scene.T_world_cam.tolist())}
    for k, v in overrides.items():
        if k in ("rgb", "depth"):
            files[k] = (k, v, "application/octet-stream")
        elif v is None:
            data.pop(k, None)
        else:
            data[k] = v
    return httpx.post(f"{url}/v1/grasp", data=data, files=files, timeout=60)


def test_grasp_over_http_matches_in_process(cluster, suite_dir):
    from orchestrator.pipeline import run_pipeline
    from orchestrator.stages import LocalStages
    from ovalgrasp.types import Frame
    scene = load_scene(suite_dir / "scenes" / SCENE)
    r = _post(cluster.url, scene, "drink coffee from the mug")
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["decomposition"] == {"object": "mug", "desirable": ["handle"], "undesirable": ["body"]}
    assert set(body["timings_s"]) >= {"decompose", "segment", "propose", "score", "total"}
    assert body["backends"]["segment"] == "geometric"
    sel = body["selected_grasp"]
    assert sel is not None
    # The judge is the simulated world: the grasp lifts the mug (its contact may lie on the hidden side).
    outcome = scene.world().execute_grasp(np.array(sel["T_cam_grasp"]), 0, min(sel["width_m"], 0.1))
    assert outcome.lifted and not outcome.touched_other_objects, outcome
    local = asyncio.run(run_pipeline(LocalStages(), Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam),
                                     "drink coffee from the mug")).as_json(1)["selected_grasp"]
    np.testing.assert_allclose(local["T_cam_grasp"], sel["T_cam_grasp"], atol=1e-5)
    heat = httpx.get(f"{cluster.url}/v1/requests/{body['request_id']}/heatmap.png")
    overlay = httpx.get(f"{cluster.url}/v1/requests/{body['request_id']}/overlay.png")
    assert heat.status_code == overlay.status_code == 200 and overlay.content[:4] == b"\x89PNG"


def test_health_metrics_docs(cluster):
    assert httpx.get(f"{cluster.url}/healthz").json() == {"status": "ok"}
    ready = httpx.get(f"{cluster.url}/readyz").json()
    assert ready["ready"] and all(ready["stages"].values())
    assert "ovalgrasp_requests_total" in httpx.get(f"{cluster.url}/metrics").text
    assert httpx.get(f"{cluster.url}/openapi.json").status_code == 200


def _npy(arr):
    buf = io.BytesIO()
    np.save(buf, arr)
    return buf.getvalue()


def _sparse_depth():
    depth = np.zeros((480, 640), np.float32)
    depth[240, 300:305] = 0.8  # five readings: valid, but no plane to find
    return depth


@pytest.mark.parametrize("case,field", [
    ("mismatched", "depth"), ("no_valid_depth", "depth"), ("bad_fx", "intrinsics.fx"), ("no_intrinsics", "intrinsics"),
    ("empty_task", "task"), ("long_task", "task"), ("bad_image", "rgb"), ("unknown_option", "options.speed"),
    ("bad_pose", "T_world_cam"), ("unknown_object", "task"), ("sparse_depth", "depth"),
])
def test_bad_input_is_422_naming_the_field(cluster, suite_dir, case, field):
    scene = load_scene(suite_dir / "scenes" / SCENE)
    intr = scene.intrinsics.as_dict()
    overrides = {
        "mismatched": {"depth": _npy(np.ones((240, 320), np.float32))},
        "no_valid_depth": {"depth": _npy(np.zeros((480, 640), np.float32))},
        "bad_fx": {"intrinsics": json.dumps({**intr, "fx": -1})},
        "no_intrinsics": {"intrinsics": None},
        "empty_task": {"task": " "},
        "long_task": {"task": "pour " * 101},
        "bad_image": {"rgb": b"not an image"},
        "unknown_option": {"options": json.dumps({"speed": 3})},
        "bad_pose": {"T_world_cam": json.dumps(np.diag([2.0, 1, 1, 1]).tolist())},
        "unknown_object": {"task": "recalibrate the spectrometer"},
        "sparse_depth": {"depth": _npy(_sparse_depth())},  # a stage finds no support plane: still `depth`
    }[case]
    task = overrides.pop("task", "drink coffee from the mug")
    r = _post(cluster.url, scene, task, **overrides)
    assert r.status_code == 422, r.text
    assert r.json()["detail"][0]["field"] == field


def test_oversized_payload_is_refused(cluster):
    r = httpx.post(f"{cluster.url}/v1/grasp", content=b"0" * (33 * 1024 * 1024),
                   headers={"content-type": "application/json"}, timeout=60)
    assert r.status_code == 413 and r.json()["detail"][0]["field"] == "body"


def test_json_form(cluster, suite_dir):
    import base64
    scene = load_scene(suite_dir / "scenes" / SCENE)
    body = {"rgb_b64": base64.b64encode(encode_png(scene.rgb)).decode(),
            "depth_b64": base64.b64encode((scene.folder / "depth.png").read_bytes()).decode(),
            "intrinsics": scene.intrinsics.as_dict(), "task": "hang the mug on a hook", "options": {"top_k": 2}}
    r = httpx.post(f"{cluster.url}/v1/grasp", json=body, timeout=60)
    assert r.status_code == 200, r.text
    assert len(r.json()["grasps"]) <= 2 and r.json()["decomposition"]["desirable"] == ["body"]


def test_a_stage_down_is_503_naming_it(suite_dir):
    c = start_cluster()
    try:
        c.kill_stage("segmenter")
        scene = load_scene(suite_dir / "scenes" / SCENE)
        r = _post(c.url, scene, "drink coffee from the mug")
        assert r.status_code == 503 and r.json()["stage"] == "segment"
        ready = httpx.get(f"{c.url}/readyz")
        assert ready.status_code == 503 and ready.json()["stages"]["segment"] is False
    finally:
        c.stop()


def _lifts(metrics_address: str) -> dict[str, float]:
    text = httpx.get(f"http://{metrics_address}/metrics").text
    return {how: sum(float(line.split()[-1]) for line in text.splitlines()
                     if line.startswith(f'ovalgrasp_tabletop_lifts_total{{how="{how}"}}')) for how in ("lifted", "mapped")}


def test_the_segmenter_and_the_proposer_on_one_host_lift_a_frame_once(cluster, suite_dir):
    scene = load_scene(suite_dir / "scenes" / SCENE)
    depth = scene.depth.copy()
    depth[0, 0] += np.float32(0.001)  # a frame not sent before (the share keeps the last lifts)
    before = {s: _lifts(cluster.metrics[s]) for s in ("segmenter", "proposer")}
    assert _post(cluster.url, scene, "drink coffee from the mug", depth=_npy(depth)).status_code == 200
    after = {s: _lifts(cluster.metrics[s]) for s in ("segmenter", "proposer")}
    lifted = sum(after[s]["lifted"] - before[s]["lifted"] for s in after)
    mapped = sum(after[s]["mapped"] - before[s]["mapped"] for s in after)
    assert (lifted, mapped) == (1, 1), (before, after)  # one lifted it, the other mapped that lift
    assert list(Path(cluster.tabletop_share).glob("*.top"))
    assert list(Path(cluster.tabletop_share).glob("*.frame"))  # the orchestrator named its frames, not sent them


def test_a_clusters_tabletop_folder_goes_with_it():
    c = start_cluster()
    folder = Path(c.tabletop_share)
    assert folder.is_dir() and list(folder.glob("*.top"))  # the stages' warm-up frame
    c.stop()
    assert not folder.exists()
