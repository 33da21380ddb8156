"""The real `ovalgrasp` command as a subprocess: bad input exits 2, an unavailable stage exits 3, each with one
`error: ...` line on stderr that names the field or the stage, and never a traceback."""
import json
import os
import re
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

CLI = Path(sys.executable).parent / "ovalgrasp"
SAMPLE = Path(__file__).resolve().parents[1] / "ovalgrasp" / "data" / "sample"
UNKNOWN_TASK = "recalibrate the spectrometer"


def closed_port() -> int:
    with socket.socket() as s:  # a port with nothing listening once the socket closes
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run_cli(*args, env: dict | None = None, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True, timeout=180, cwd=cwd,
                          env={**os.environ, **(env or {})})


def assert_fails(proc: subprocess.CompletedProcess, code: int, *names: str) -> str:
    """Exit `code`, stderr exactly one `error:` line naming each of `names`, nothing on stdout."""
    assert "Traceback" not in proc.stderr, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == code, (proc.returncode, proc.stderr)
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    for name in names:
        assert name in lines[0], (name, lines[0])
    assert proc.stdout == ""
    return lines[0]


def frame_args(tmp_path: Path, **intrinsics) -> list:
    path = tmp_path / "intrinsics.json"
    path.write_text(json.dumps({**json.loads((SAMPLE / "intrinsics.json").read_text()), **intrinsics}))
    return ["--rgb", SAMPLE / "rgb.png", "--depth", SAMPLE / "depth.png", "--intrinsics", path,
            "--camera-pose", SAMPLE / "camera_pose.json", "--out", tmp_path / "overlay.png"]


def test_an_invalid_field_exits_2_naming_it(tmp_path):
    proc = run_cli("grasp", *frame_args(tmp_path, fx=-1), "--task", "pour the tea from the kettle")
    assert_fails(proc, 2, "intrinsics.fx")
    assert not (tmp_path / "overlay.png").exists()


@pytest.mark.parametrize("option", ["--rgb", "--intrinsics"])
def test_a_missing_file_exits_2_naming_the_option(tmp_path, option):
    args = frame_args(tmp_path)
    args[args.index(option) + 1] = tmp_path / "no-such-file"
    proc = run_cli("grasp", *args, "--task", "pour the tea from the kettle")
    assert_fails(proc, 2, option, "no-such-file", "No such file")


def test_a_file_that_is_not_json_exits_2_naming_the_option(tmp_path):
    args = frame_args(tmp_path)
    (tmp_path / "intrinsics.json").write_text("fx: 554")
    proc = run_cli("grasp", *args, "--task", "pour the tea from the kettle")
    assert_fails(proc, 2, "--intrinsics", "not valid JSON")


def test_a_task_naming_no_known_object_exits_2_naming_the_task(tmp_path):
    env = {"OVALGRASP_DECOMPOSER_EMBEDDINGS": "false"}  # keywords only: MiniLM over every type takes a minute here
    assert_fails(run_cli("grasp", *frame_args(tmp_path), "--task", UNKNOWN_TASK, env=env), 2, "task:", "spectrometer")
    assert_fails(run_cli("decompose", "--task", UNKNOWN_TASK, env=env), 2, "task:", "spectrometer")


def test_an_unknown_backend_exits_2_listing_the_valid_ones():
    assert_fails(run_cli("decompose", "--backend", "gpt-17", "--task", "pour the tea"), 2, "gpt-17", "knowledge-base")


def test_an_unreachable_llm_server_is_the_decompose_stage_unavailable():
    env = {"OVALGRASP_DECOMPOSER_BASE_URL": f"http://127.0.0.1:{closed_port()}/v1",
           "OVALGRASP_DECOMPOSER_MAX_RETRIES": "0", "OVALGRASP_DECOMPOSER_TIMEOUT_S": "5"}
    proc = run_cli("decompose", "--backend", "openai-compatible", "--task", "pour the tea", env=env)
    assert_fails(proc, 3, "stage decompose unavailable")


def test_url_with_nothing_listening_exits_3_naming_the_api(tmp_path):
    url = f"http://127.0.0.1:{closed_port()}"
    proc = run_cli("grasp", *frame_args(tmp_path), "--task", "pour the tea from the kettle", "--url", url)
    assert_fails(proc, 3, f"API at {url}", "unavailable")


def test_url_without_a_scheme_is_bad_input(tmp_path):
    proc = run_cli("grasp", *frame_args(tmp_path), "--task", "pour the tea", "--url", f"127.0.0.1:{closed_port()}")
    assert_fails(proc, 2, "--url")


@pytest.fixture(scope="module")
def api_with_stages_down():
    """The real orchestrator over HTTP whose four gRPC stages point at ports with nothing listening."""
    port = closed_port()
    env = {**os.environ, **{f"OVALGRASP_{stage}_ADDR": f"127.0.0.1:{closed_port()}"
                            for stage in ("DECOMPOSER", "SEGMENTER", "PROPOSER", "SCORER")},
           "OVALGRASP_DEADLINE_DECOMPOSE_S": "2", "OVALGRASP_DEADLINE_SEGMENT_S": "2",
           "OVALGRASP_DEADLINE_PROPOSE_S": "2", "OVALGRASP_DEADLINE_SCORE_S": "2"}
    proc = subprocess.Popen([sys.executable, "-m", "orchestrator.app", "--port", str(port)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 60
        while True:
            assert proc.poll() is None, "the orchestrator exited during start-up"
            try:
                if httpx.get(f"{url}/healthz", timeout=1).status_code == 200:
                    break
            except httpx.TransportError:
                pass
            assert time.monotonic() < deadline, "the orchestrator did not start within 60 s"
            time.sleep(0.2)
        yield url
    finally:
        proc.terminate()
        proc.wait(timeout=10)


@pytest.mark.slow
def test_http_503_exits_3_naming_the_stage(api_with_stages_down, tmp_path):
    proc = run_cli("grasp", *frame_args(tmp_path), "--task", "pour the tea from the kettle",
                   "--url", api_with_stages_down)
    line = assert_fails(proc, 3, "HTTP 503")
    assert re.search(r"stage (decompose|segment|propose|score) unavailable", line), line


@pytest.mark.slow
def test_http_422_exits_2_naming_the_field(api_with_stages_down, tmp_path):
    proc = run_cli("grasp", *frame_args(tmp_path, fy=0), "--task", "pour the tea from the kettle",
                   "--url", api_with_stages_down)
    assert_fails(proc, 2, "intrinsics.fy", "HTTP 422")
