import os
import socket
import subprocess
import sys
import time

import httpx
import pytest

os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture(scope="session")
def suite_dir(tmp_path_factory):
    """The public suite, rendered once per test session."""
    from sim.suite import build_suite
    out = tmp_path_factory.mktemp("suite")
    build_suite(out, seed=0)
    return out


MUG_SCENE = "single-00-mug"  # the public suite's first scene


@pytest.fixture(scope="session")
def mug_scene_dir(tmp_path_factory):
    """The public suite's first scene (the mug), rendered as build_suite renders it (seed 0), alone."""
    from sim.suite import SINGLE_OBJECT_TYPES, TASKS, Task, _render_valid, single_scene, write_scene
    kind = SINGLE_OBJECT_TYPES[0]
    combined = Task("", kind, tuple(sorted({p for t in TASKS[kind] for p in t.desirable})), ())
    world, render, seed = _render_valid(single_scene, MUG_SCENE, kind, 0, combined, False)
    folder = tmp_path_factory.mktemp("scenes") / MUG_SCENE
    write_scene(folder, world, render, True, seed)
    world.close()
    return folder


@pytest.fixture(scope="session")
def orchestrator():
    """The orchestrator as one process over HTTP on loopback (its pipeline in-process: the bridge sees only HTTP)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = {**os.environ, "OVALGRASP_REQUEST_DEADLINE_S": "120"}
    p = subprocess.Popen([sys.executable, "-m", "orchestrator.app", "--port", str(port)], env=env,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    deadline = time.time() + 120
    while True:
        assert p.poll() is None and time.time() < deadline, "orchestrator did not start"
        try:
            if httpx.get(f"{url}/readyz", timeout=1.0).status_code == 200:
                break
        except httpx.HTTPError:
            pass
        time.sleep(0.2)
    yield url
    p.terminate()
    p.wait(10)
