"""The operators' dashboard in a real browser: headless Debian chromium, driven over the DevTools protocol, shows
/dashboard of a real cluster (every stage its own process, the segmenter as two replicas, jobs on the local
Redis) while requests run; the numbers it shows follow them, its gallery shows each request, a killed replica and
a killed stage show as down. Saves a screenshot (runs/dashboard.png; the README's docs/dashboard.png with OVALGRASP_SCREENSHOT)."""
import base64
import itertools
import json
import os
import shutil
import socket
import subprocess
import threading
import time
import uuid
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx
import jsonschema
import pytest
import redis
from websockets.sync.client import connect

from orchestrator.auth import hash_key, new_key
from orchestrator.dashboard import histogram_quantile
from ovalgrasp.launcher import start_cluster
from ovalgrasp.sample import sample_form

ROOT = Path(__file__).resolve().parents[1]
REDIS = "redis://127.0.0.1:6379/15"
# The README's picture is refreshed on request (OVALGRASP_SCREENSHOT=docs/dashboard.png); by default the screenshot
# goes under runs/, so that a test run leaves the tracked tree as it was.
SCREENSHOT = ROOT / os.environ.get("OVALGRASP_SCREENSHOT", "runs/dashboard.png")
STAGES = ("decompose", "segment", "propose", "score")
DATA, FILES = sample_form()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def cluster():
    prefix = f"test-dashboard:{uuid.uuid4().hex[:8]}:"
    c = start_cluster(replicas={"segmenter": 2}, startup_timeout=180,
                      env={"OVALGRASP_JOBS_REDIS_URL": REDIS, "OVALGRASP_JOBS_PREFIX": prefix,
                           "OVALGRASP_REQUEST_DEADLINE_S": "120"})
    yield c
    c.stop()
    r = redis.Redis.from_url(REDIS)
    for key in r.scan_iter(match=prefix + "*"):
        r.delete(key)
    r.close()


def _start_chromium(profile: Path, log) -> tuple[subprocess.Popen, str]:
    """Headless chromium showing about:blank → (its process, the page's DevTools websocket URL)."""
    binary = shutil.which("chromium")
    assert binary, "chromium is missing: scripts/setup.sh --test installs it"
    port = _free_port()
    # --no-sandbox: the tests may run as root, where chromium's sandbox refuses to start.
    proc = subprocess.Popen([binary, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                             "--no-first-run", "--hide-scrollbars", f"--user-data-dir={profile}",
                             f"--remote-debugging-port={port}", "--window-size=1400,1000", "about:blank"],
                            stdout=log, stderr=log)
    deadline = time.time() + 60
    while True:
        assert proc.poll() is None and time.time() < deadline, f"chromium did not start (see {log.name})"
        try:
            pages = [t for t in httpx.get(f"http://127.0.0.1:{port}/json/list").json() if t["type"] == "page"]
            if pages:
                return proc, pages[0]["webSocketDebuggerUrl"]
        except httpx.HTTPError:
            pass
        time.sleep(0.2)


class DevTools:
    """The DevTools protocol over a page's websocket: commands, and the page's uncaught exceptions."""

    def __init__(self, ws):
        self.ws = ws
        self.ids = itertools.count(1)
        self.exceptions: list[dict] = []  # Runtime.exceptionThrown: an error in the page's script

    def call(self, method: str, timeout: float = 60, **params):
        n = next(self.ids)
        self.ws.send(json.dumps({"id": n, "method": method, "params": params}))
        deadline = time.time() + timeout
        while True:
            message = json.loads(self.ws.recv(timeout=max(0.1, deadline - time.time())))
            if message.get("method") == "Runtime.exceptionThrown":
                self.exceptions.append(message["params"]["exceptionDetails"])
            if message.get("id") == n:
                assert "error" not in message, message["error"]
                return message["result"]

    def js(self, expression: str):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        assert "exceptionDetails" not in r, r["exceptionDetails"]
        return r["result"].get("value")

    def wait_for(self, expression: str, timeout: float = 30, what: str = ""):
        """The value of `expression` once it is truthy (evaluated in the page every 0.2 s)."""
        deadline = time.time() + timeout
        while True:
            value = self.js(expression)
            if value:
                return value
            assert time.time() < deadline, f"the page never showed {what or expression}; last: {value!r}"
            time.sleep(0.2)


@pytest.fixture
def browser(tmp_path):
    with (tmp_path / "chromium.log").open("wb") as log:
        proc, page = _start_chromium(tmp_path / "profile", log)
        try:
            with connect(page, max_size=None, open_timeout=30) as ws:
                b = DevTools(ws)
                b.call("Runtime.enable")
                b.call("Page.enable")
                yield b
        finally:
            proc.terminate()
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()


# What the page shows, read from its DOM: the text of each number and of each stage's row and gallery card.
READ = """(() => {
  const text = (sel) => { const e = document.querySelector(sel); return e ? e.textContent.trim() : null; };
  const m = {};
  for (const e of document.querySelectorAll("[data-metric]")) m[e.dataset.metric] = e.textContent.trim();
  const stages = {};
  for (const row of document.querySelectorAll("#stages tbody tr")) {
    const f = {};
    for (const td of row.querySelectorAll("td[data-field]")) f[td.dataset.field] = td.textContent.trim();
    f.replicas_down = row.querySelectorAll(".replica.down").length;
    f.replicas_up = row.querySelectorAll(".replica.up").length;
    stages[row.dataset.stage] = f;
  }
  const cards = [...document.querySelectorAll("#gallery .card")].map((c) => {
    const img = c.querySelector("img");
    return {id: c.dataset.requestId, status: c.dataset.status, text: c.textContent,
            selected: c.querySelector("[data-field=selected_part]")?.textContent ?? null,
            scores: c.querySelector("[data-field=scores]")?.textContent ?? null,
            image: img ? [img.complete, img.naturalWidth, img.naturalHeight] : null};
  });
  return {state: document.body.dataset.state, polls: Number(document.body.dataset.polls), overall: text("#overall"),
          metrics: m, stages, cards};
})()"""


def _next_render(browser, after: int) -> dict:
    """The page as it is once it has rendered a summary fetched after `after` polls."""
    browser.wait_for(f"Number(document.body.dataset.polls) > {after + 1}", what="a new summary")
    return browser.js(READ)


def _grasp(url: str, task: str = DATA["task"], headers: dict | None = None) -> httpx.Response:
    return httpx.post(f"{url}/v1/grasp", data={**DATA, "task": task}, files=FILES, headers=headers, timeout=180)


def test_the_dashboard_follows_requests_replicas_and_stages_in_a_real_browser(cluster, browser):
    url = cluster.url
    browser.call("Page.navigate", url=f"{url}/dashboard?poll_s=0.5")
    browser.wait_for("document.body?.dataset.state === 'live'", what="a first summary")
    browser.wait_for("document.querySelector('#overall').textContent === 'all stages serving'", timeout=20)
    before = _next_render(browser, 0)
    assert before["metrics"]["mode"] == "over gRPC"
    assert before["stages"]["segment"]["replicas_up"] == 2  # both replicas, each probed

    # While the page polls: three synchronous requests one after another, a bad one, and two jobs at once.
    seen = {"running": set(), "backlog": set()}
    done = threading.Event()
    with ThreadPoolExecutor(2) as pool:
        def load():
            try:
                sync = [_grasp(url) for _ in range(3)]
                bad = _grasp(url, task="")
                return sync, bad
            finally:
                done.set()
        sync_future = pool.submit(load)
        jobs = [httpx.post(f"{url}/v1/jobs", data=DATA, files=FILES, timeout=30) for _ in range(2)]
        while not done.is_set():
            now = browser.js(READ)["metrics"]
            seen["running"].add(now["running"])
            seen["backlog"].add(now["jobs-backlog"])
            time.sleep(0.2)
        sync, bad = sync_future.result()
    assert [r.status_code for r in sync] == [200] * 3 and bad.status_code == 422
    assert [j.status_code for j in jobs] == [202, 202]
    job_results = []
    for j in jobs:
        deadline = time.time() + 180
        while (state := httpx.get(f"{url}/v1/jobs/{j.json()['job_id']}").json())["status"] not in ("done", "failed"):
            assert time.time() < deadline, state
            time.sleep(0.3)
        assert state["status"] == "done", state
        job_results.append(state["result"])
    assert "1" in seen["running"], seen  # a request was shown holding the pipeline slot
    assert {"1", "2"} & seen["backlog"], seen  # and the job backlog while the jobs waited

    polls = browser.js("Number(document.body.dataset.polls)")
    after = _next_render(browser, polls)
    m0, m1 = before["metrics"], after["metrics"]
    assert int(m1["requests-total"]) == int(m0["requests-total"]) + 4  # 3 × 200 + 1 × 422 over HTTP
    assert int(m1["grasps-total"]) == int(m0["grasps-total"]) + 5  # and the two jobs
    assert float(m1["throughput"]) > 0 and m0["latency-p50"] == "–" and m1["latency-p50"] != "–"
    for stage in STAGES:
        s0, s1 = before["stages"][stage], after["stages"][stage]
        assert int(s1["calls_total"]) == int(s0["calls_total"]) + 5, stage
        assert s0["p50"] == "–" and s1["p50"].endswith("s"), (stage, s1)
        assert s1["health"] == "serving" and s1["errors"] == "0", (stage, s1)

    # The gallery: each request newest first, with its task, decomposition, selected part, scores and overlay.
    answers = [r.json() for r in sync] + job_results
    cards = {c["id"]: c for c in after["cards"]}
    for body in answers:
        card = cards[body["request_id"]]
        assert card["status"] == "200" and DATA["task"] in card["text"] and "kettle" in card["text"].lower()
        assert card["selected"] == "grasp on handle", card  # the sample's selected grasp holds the handle
        total = body["selected_grasp"]["total_score"]
        assert card["scores"].startswith(f"score {total:.1f} = contact"), (card["scores"], total)
    assert any(c["status"] == "422" and "task" in c["text"] for c in after["cards"])
    browser.wait_for("[...document.querySelectorAll('#gallery img')].every((i) => i.complete && i.naturalWidth)",
                     what="every overlay thumbnail loaded")
    shown = browser.js(READ)["cards"]
    assert all(c["image"][1:] == [640, 480] for c in shown if c["image"]), shown

    # The screenshot for the README: the whole page.
    height = browser.js("document.documentElement.scrollHeight")
    browser.call("Emulation.setDeviceMetricsOverride", width=1400, height=height, deviceScaleFactor=1, mobile=False)
    png = base64.b64decode(browser.call("Page.captureScreenshot", format="png", captureBeyondViewport=True)["data"])
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and int.from_bytes(png[16:20], "big") == 1400
    SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
    SCREENSHOT.write_bytes(png)

    # A segmenter replica killed: shown down, the stage still serving; the scorer killed: the stage down.
    cluster.kill_stage("segmenter-1")
    browser.wait_for("document.querySelectorAll('tr[data-stage=segment] .replica.down').length === 1",
                     timeout=15, what="one segmenter replica down")
    assert browser.js(READ)["stages"]["segment"]["health"] == "serving"
    cluster.kill_stage("scorer")
    browser.wait_for("document.querySelector('#overall').textContent === 'degraded: score down'", timeout=15)
    assert _grasp(url).status_code == 503
    polls = browser.js("Number(document.body.dataset.polls)")
    down = _next_render(browser, polls)
    assert down["stages"]["score"]["health"] == "down" and down["stages"]["score"]["errors"] == "1"
    assert down["metrics"]["errors"] == "1" and down["metrics"]["http-5xx"] == "1"
    metrics = httpx.get(f"{url}/metrics").text
    assert 'ovalgrasp_stage_up{stage="score"} 0.0' in metrics
    assert 'ovalgrasp_stage_replicas{stage="segment",state="not_serving"} 1.0' in metrics
    assert not browser.exceptions, browser.exceptions  # the page's script never threw


def _type_key(browser, key: str) -> None:
    """Type `key` into the page's key field, as a person would, and press Enter."""
    browser.js("document.querySelector('#api-key').focus()")
    browser.call("Input.insertText", text=key)
    browser.call("Input.dispatchKeyEvent", type="keyDown", key="Enter", code="Enter", windowsVirtualKeyCode=13,
                 text="\r")
    browser.call("Input.dispatchKeyEvent", type="keyUp", key="Enter", code="Enter", windowsVirtualKeyCode=13)


def test_with_api_keys_the_page_loads_without_one_and_asks_for_it(browser, tmp_path):
    # Its own small cluster (one replica a stage, no jobs), stopped at the end of this test, not of the module.
    key = new_key()
    log_path = tmp_path / "services.log"
    with log_path.open("w") as log_file:
        c = start_cluster(startup_timeout=180, log_to=log_file.fileno(),
                          env={"OVALGRASP_API_KEYS": f"{hash_key(key)} dashboard-test",
                               "OVALGRASP_REQUEST_DEADLINE_S": "120"})
        try:
            url = c.url
            for path in ("/dashboard", "/dashboard/static/dashboard.js", "/dashboard/static/dashboard.css"):
                assert httpx.get(f"{url}{path}").status_code == 200, path  # no data there: no key needed
            assert httpx.get(f"{url}/v1/dashboard/summary").status_code == 401

            browser.call("Page.navigate", url=f"{url}/dashboard?poll_s=0.5")
            browser.wait_for("document.body?.dataset.state === 'key'", what="the key prompt")
            assert browser.js("document.querySelector('#api-key').type") == "password"
            page = browser.js(READ)
            assert page["overall"] == "API key required" and page["metrics"]["requests-total"] == "–", page
            _type_key(browser, new_key())  # a key nobody configured: refused, asked again
            browser.wait_for("document.querySelector('#key-note').textContent === 'key refused'", what="a refusal")
            assert browser.js("document.body.dataset.state") == "key"

            _type_key(browser, key)
            browser.wait_for("document.body.dataset.state === 'live'", what="a summary fetched with the key")
            page = browser.js(READ)
            assert page["metrics"]["mode"] == "over gRPC" and page["metrics"]["requests-total"].isdigit(), page
            assert browser.js("document.querySelector('#key-form').hidden")
            assert browser.js("sessionStorage.getItem('ovalgrasp-api-key')") == key

            ok = _grasp(url, headers={"Authorization": f"Bearer {key}"})
            assert ok.status_code == 200, ok.text
            rid = ok.json()["request_id"]
            assert httpx.get(f"{url}/v1/requests/{rid}/overlay.png").status_code == 401  # the thumbnail needs it too
            loaded = f"document.querySelector('#gallery .card[data-request-id=\"{rid}\"] img')?.naturalWidth"
            browser.wait_for(loaded, what="the request's overlay thumbnail loaded")
            card = next(c for c in browser.js(READ)["cards"] if c["id"] == rid)
            assert card["image"] == [True, 640, 480] and card["selected"] == "grasp on handle", card
            src = browser.js(f"document.querySelector('#gallery .card[data-request-id=\"{rid}\"] img').src")
            assert src.startswith("blob:"), src  # fetched with the key, shown from an object URL
            assert int(browser.js(READ)["metrics"]["grasps-total"]) >= 1

            # Reloaded, the tab still has the key: no prompt.
            browser.call("Page.reload")
            browser.wait_for("document.body?.dataset.state === 'live'", what="a summary after a reload")
            assert browser.js("document.querySelector('#key-form').hidden")
            assert not browser.exceptions, browser.exceptions
        finally:
            c.stop()
    logged = log_path.read_text()
    assert "unknown API key" in logged and key not in logged  # the refusal is logged, the key never


def test_the_summary_is_what_its_openapi_model_declares(cluster):
    doc = httpx.get(f"{cluster.url}/openapi.json").json()
    page = doc["paths"]["/dashboard"]["get"]["responses"]["200"]["content"]
    assert set(page) == {"text/html"}
    ref = doc["paths"]["/v1/dashboard/summary"]["get"]["responses"]["200"]["content"]["application/json"]["schema"]
    assert ref == {"$ref": "#/components/schemas/DashboardSummary"}
    summary = httpx.get(f"{cluster.url}/v1/dashboard/summary").json()
    jsonschema.Draft202012Validator({**doc["components"]["schemas"]["DashboardSummary"],
                                     "components": doc["components"]}).validate(summary)
    assert [s["stage"] for s in summary["stages"]] == list(STAGES)
    assert httpx.get(f"{cluster.url}/dashboard/static/dashboard.js").headers["content-type"].startswith(
        "text/javascript")


def test_quantiles_are_interpolated_as_promql_does():
    # 3 observations in (0.25, 0.5], 1 in (0.5, 1]: the median is 2/3 into the first bucket.
    buckets = [(0.25, 0.0), (0.5, 3.0), (1.0, 4.0), (float("inf"), 4.0)]
    assert histogram_quantile(0.5, buckets) == pytest.approx(0.25 + 0.25 * 2 / 3)
    assert histogram_quantile(0.95, buckets) == pytest.approx(0.5 + 0.5 * (3.8 - 3) / 1)
    # Beyond the last finite bound: that bound (as PromQL answers); no observations: no answer.
    assert histogram_quantile(0.99, [(1.0, 1.0), (float("inf"), 5.0)]) == 1.0
    assert histogram_quantile(0.5, [(1.0, 0.0), (float("inf"), 0.0)]) is None
