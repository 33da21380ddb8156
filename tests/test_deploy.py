"""Deployment files are validated here (no container engine or cluster runs on this machine)."""
import importlib.util
import json
import re
import subprocess
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SERVICES = ["llm-decomposer", "segmenter", "grasp-proposer", "scorer", "orchestrator"]  # the request path
IMAGES = SERVICES + ["robot-bridge"]  # robot-bridge runs beside the robot: compose profile `robot`, not in k8s


def _canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


LOCKED = {_canonical(line.split("==")[0]) for line in (ROOT / "requirements.txt").read_text().splitlines()
          if "==" in line and not line.startswith("#")}


def _cmd_module(dockerfile: str) -> str:
    cmd = json.loads(re.search(r"^CMD (\[.*\])$", dockerfile, re.M).group(1))
    return cmd[cmd.index("-m") + 1]


def test_every_service_has_a_dockerfile_whose_command_exists():
    for name in IMAGES:
        text = (ROOT / "services" / name / "Dockerfile").read_text()
        assert re.search(r"^FROM python:3\.11\.\d+-slim-bookworm$", text, re.M), name  # pinned base
        assert "USER 10001" in text, f"{name} runs as root"
        assert importlib.util.find_spec(_cmd_module(text)) is not None, name
        for package in (ROOT / "services" / name / "requirements.in").read_text().split():
            assert _canonical(package) in LOCKED, f"{name} needs {package}, which the lock does not pin"


def test_compose_builds_every_service_and_reserves_gpus():
    compose = yaml.safe_load((ROOT / "deploy/docker-compose.yml").read_text())
    services = compose["services"]
    for name in SERVICES:
        assert (ROOT / "deploy" / services[name]["build"]["context"] / services[name]["build"]["dockerfile"]).exists()
    for gpu_stage in ("segmenter", "grasp-proposer"):
        devices = services[gpu_stage]["deploy"]["resources"]["reservations"]["devices"]
        assert devices[0]["capabilities"] == ["gpu"]
    env = services["orchestrator"]["environment"]
    assert {k for k in env if k.endswith("_ADDR")} == {f"OVALGRASP_{s}_ADDR" for s in ("DECOMPOSER", "SEGMENTER", "PROPOSER", "SCORER")}


def test_compose_runs_the_robot_bridge_only_in_its_profile():
    bridge = yaml.safe_load((ROOT / "deploy/docker-compose.yml").read_text())["services"]["robot-bridge"]
    assert bridge["profiles"] == ["robot"] and bridge["restart"] == "unless-stopped"
    assert (ROOT / "deploy" / bridge["build"]["context"] / bridge["build"]["dockerfile"]).exists()
    assert bridge["environment"]["OVALGRASP_BRIDGE_ORCHESTRATOR_URL"] == "http://orchestrator:8080"
    assert bridge["environment"]["OVALGRASP_BRIDGE_DRY_RUN"] == "true"  # moving is a deliberate change
    test = bridge["healthcheck"]["test"]
    assert test[:4] == ["CMD", "python", "-m", "ovalgrasp.health_probe"] and test[4] == "127.0.0.1:50060"


def test_compose_restarts_stages_and_probes_their_grpc_health():
    compose = yaml.safe_load((ROOT / "deploy/docker-compose.yml").read_text())
    services = compose["services"]
    dockerfile_port = {}
    for name in SERVICES:
        assert services[name]["restart"] == "unless-stopped", name
        if name == "orchestrator":
            continue
        cmd = json.loads(re.search(r"^CMD (\[.*\])$", (ROOT / "services" / name / "Dockerfile").read_text(),
                                   re.M).group(1))
        dockerfile_port[name] = cmd[cmd.index("--port") + 1]
        test = services[name]["healthcheck"]["test"]
        assert test[:4] == ["CMD", "python", "-m", "ovalgrasp.health_probe"], name
        assert test[4] == f"127.0.0.1:{dockerfile_port[name]}", name  # the port the stage listens on
    assert all(c["condition"] == "service_healthy" for c in services["orchestrator"]["depends_on"].values())
    assert set(services["orchestrator"]["depends_on"]) == set(dockerfile_port)


def test_kubernetes_manifests():
    docs = [d for f in sorted((ROOT / "deploy/k8s").glob("*.yaml")) for d in yaml.safe_load_all(f.read_text())]
    deployments = {d["metadata"]["name"]: d for d in docs if d["kind"] == "Deployment"}
    assert set(deployments) == set(SERVICES)
    for name, d in deployments.items():
        spec = d["spec"]["template"]["spec"]
        assert spec["securityContext"]["runAsNonRoot"] is True
        c = spec["containers"][0]
        assert "readinessProbe" in c and "livenessProbe" in c and "limits" in c["resources"]
        if name != "orchestrator":
            assert "grpc" in c["readinessProbe"], f"{name} should probe gRPC health"
    for gpu_stage in ("segmenter", "grasp-proposer"):
        assert deployments[gpu_stage]["spec"]["template"]["spec"]["containers"][0]["resources"]["limits"]["nvidia.com/gpu"] == "1"
    hpa = [d for d in docs if d["kind"] == "HorizontalPodAutoscaler"]
    assert hpa and hpa[0]["spec"]["scaleTargetRef"]["name"] == "segmenter"
    services = {d["metadata"]["name"] for d in docs if d["kind"] == "Service"}
    assert services == set(SERVICES)


def test_stages_are_headless_services_and_the_api_keys_come_from_the_environment():
    """Round-robin over a stage's replicas needs DNS to answer every pod (a headless Service); the orchestrator
    takes its key hashes from OVALGRASP_API_KEYS (a Secret in Kubernetes, the shell's variable in compose)."""
    docs = [d for f in sorted((ROOT / "deploy/k8s").glob("*.yaml")) for d in yaml.safe_load_all(f.read_text())]
    services = {d["metadata"]["name"]: d["spec"] for d in docs if d["kind"] == "Service"}
    for name in SERVICES:
        assert (services[name].get("clusterIP") == "None") == (name != "orchestrator"), name
    orchestrator = next(d for d in docs if d["kind"] == "Deployment" and d["metadata"]["name"] == "orchestrator")
    env = {e["name"]: e for e in orchestrator["spec"]["template"]["spec"]["containers"][0]["env"]}
    assert env["OVALGRASP_API_KEYS"]["valueFrom"]["secretKeyRef"]["optional"] is True  # no Secret: no keys
    compose = yaml.safe_load((ROOT / "deploy/docker-compose.yml").read_text())["services"]["orchestrator"]
    assert compose["environment"]["OVALGRASP_API_KEYS"] == "${OVALGRASP_API_KEYS:-}"


PROMETHEUS = ROOT / "deploy/prometheus"
GRAFANA = ROOT / "deploy/grafana"
STAGE_LABELS = ("decompose", "segment", "propose", "score")
PROMQL_WORDS = {"by", "without", "on", "ignoring", "group_left", "group_right", "and", "or", "unless", "bool",
                "offset"}


def _promtool(*args: str) -> str:
    """promtool's output; it must pass. No skip: scripts/setup.sh --test installs it (Debian `prometheus`)."""
    r = subprocess.run(["promtool", *args], cwd=PROMETHEUS, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def _panel_exprs() -> dict[str, str]:
    dashboard = json.loads((GRAFANA / "dashboards/ovalgrasp.json").read_text())
    return {f"{p['title']} [{t['refId']}]": t["expr"] for p in dashboard["panels"] for t in p.get("targets", [])}


def _rule_exprs() -> dict[str, str]:
    rules = yaml.safe_load((PROMETHEUS / "rules/ovalgrasp.yml").read_text())
    return {r.get("alert") or r["record"]: r["expr"] for g in rules["groups"] for r in g["rules"]}


def _metric_names(expr: str) -> set[str]:
    """The series names a PromQL expression selects: identifiers that are not functions, keywords or labels."""
    expr = re.sub(r'"(?:[^"\\]|\\.)*"', '""', expr)  # label values
    expr = re.sub(r"\{[^}]*\}", "", expr)  # label matchers
    expr = re.sub(r"\b(?:by|without|on|ignoring|group_left|group_right)\s*\([^)]*\)", "", expr)  # label lists
    expr = re.sub(r"\[[^\]]*\]", "", expr)  # range durations
    names = set()
    for m in re.finditer(r"[A-Za-z_:][A-Za-z0-9_:]*", expr):
        if m.group() not in PROMQL_WORDS and not expr[m.end():].lstrip().startswith("("):
            names.add(m.group())
    return names


def _exported() -> set[str]:
    """Every series name the scraped processes can export, from their registered collectors: the orchestrator
    (orchestrator.app imports its own metrics and ovalgrasp.service's stage metrics, which every stage server
    exports too) and the segmenter's batching; plus `up`, which Prometheus writes for each target."""
    import orchestrator.app  # noqa: F401
    import segmenter.batching  # noqa: F401
    from prometheus_client import REGISTRY
    suffixes = {"counter": ("_total",), "histogram": ("_bucket", "_sum", "_count"), "gauge": ("",)}
    return {"up"} | {m.name + s for m in REGISTRY.collect() for s in suffixes.get(m.type, ("",))}


def test_prometheus_config_and_alert_rules_pass_promtool():
    assert "SUCCESS: 1 rule files found" in _promtool("check", "config", "prometheus.yml")  # the rules it loads
    _promtool("check", "rules", "rules/ovalgrasp.yml")
    _promtool("test", "rules", "tests/ovalgrasp_test.yml")  # each alert fires on its case, after its `for`


def test_every_grafana_query_is_valid_promql(tmp_path):
    # promtool parses a recording rule's expression as Prometheus would: each panel query becomes one.
    rules = {"groups": [{"name": "grafana", "rules": [{"record": f"grafana:panel_{i}", "expr": e}
                                                      for i, e in enumerate(_panel_exprs().values())]}]}
    (tmp_path / "panels.yml").write_text(yaml.safe_dump(rules))
    _promtool("check", "rules", str(tmp_path / "panels.yml"))


def test_panels_and_rules_name_only_exported_metrics():
    exported = _exported()
    for source, exprs in (("panel", _panel_exprs()), ("rule", _rule_exprs())):
        for name, expr in exprs.items():
            names = _metric_names(expr)
            assert names, (source, name, expr)
            assert names <= exported, f"{source} {name!r} reads {sorted(names - exported)}, which nothing exports"


def test_grafana_has_latency_throughput_errors_and_health_for_every_stage():
    exprs = _panel_exprs().values()
    for stage in STAGE_LABELS:
        mine = [e for e in exprs if f'stage="{stage}"' in e]
        assert any("histogram_quantile" in e and "ovalgrasp_stage_duration_seconds_bucket" in e for e in mine), stage
        assert any("rate(ovalgrasp_stage_duration_seconds_count" in e for e in mine), stage
        assert any("ovalgrasp_stage_errors_total" in e for e in mine), stage
        assert any("ovalgrasp_stage_up" in e for e in mine) and any("ovalgrasp_stage_replicas" in e for e in mine)
    for overview in ("ovalgrasp_admission_requests", "ovalgrasp_jobs_backlog", "ovalgrasp_requests_total",
                     "ovalgrasp_request_duration_seconds_bucket"):
        assert any(overview in e for e in exprs), overview


def test_compose_provisions_grafana_and_prometheus_and_runs_redis():
    services = yaml.safe_load((ROOT / "deploy/docker-compose.yml").read_text())["services"]
    # Grafana: the provisioning folder where Grafana reads it, the dashboards where the provider looks.
    mounts = dict(v.split(":")[:2] for v in services["grafana"]["volumes"])
    assert mounts["./grafana/provisioning"] == "/etc/grafana/provisioning"
    provider = yaml.safe_load((GRAFANA / "provisioning/dashboards/ovalgrasp.yaml").read_text())["providers"][0]
    assert mounts["./grafana/dashboards"] == provider["options"]["path"]
    source = yaml.safe_load((GRAFANA / "provisioning/datasources/prometheus.yaml").read_text())["datasources"][0]
    assert source["type"] == "prometheus" and source["url"] == "http://prometheus:9090"
    dashboard = json.loads((GRAFANA / "dashboards/ovalgrasp.json").read_text())
    for panel in dashboard["panels"]:
        if panel["type"] != "row":
            assert panel["datasource"]["uid"] == source["uid"], panel["title"]
    # Prometheus: this folder at the image's config path; every target a compose service on its metrics port.
    mounts = dict(v.split(":")[:2] for v in services["prometheus"]["volumes"])
    assert mounts["./prometheus"] == "/etc/prometheus"
    config = yaml.safe_load((PROMETHEUS / "prometheus.yml").read_text())
    assert list(PROMETHEUS.glob(config["rule_files"][0]))
    ports = {"orchestrator": "8080"}
    for name in SERVICES[:-1]:
        ports[name] = re.search(r'"--metrics-port", "(\d+)"', (ROOT / "services" / name / "Dockerfile").read_text())[1]
    scraped = {}
    for job in config["scrape_configs"]:
        for sd in job["dns_sd_configs"]:
            scraped.update({n: str(sd["port"]) for n in sd["names"]})
    assert scraped == ports
    # Redis: the job queue the orchestrator is pointed at, probed, its data on a volume.
    redis = services["redis"]
    assert redis["healthcheck"]["test"] == ["CMD", "redis-cli", "ping"] and redis["restart"] == "unless-stopped"
    assert services["orchestrator"]["environment"]["OVALGRASP_JOBS_REDIS_URL"].startswith("redis://redis:6379/")
    assert any(v.endswith(":/data") for v in redis["volumes"]) and "--appendonly" in redis["command"]


DISTRIBUTIONS = {"grpc": "grpcio", "grpc_health": "grpcio-health-checking", "grpc_reflection": "grpcio-reflection",
                 "google": "protobuf", "yaml": "pyyaml", "cv2": "opencv-python-headless",
                 "prometheus_client": "prometheus-client", "pydantic_settings": "pydantic-settings"}
OURS = {"ovalgrasp", "sim", "llm_decomposer", "segmenter", "grasp_proposer", "scorer", "orchestrator", "robot_bridge"}
# Debian's ROS1 Python packages, which the robot-bridge image installs with apt (and the robot's own ROS provides).
ROS_MODULES = {"rospy", "tf2_ros", "sensor_msgs", "geometry_msgs", "visualization_msgs", "std_msgs", "std_srvs",
               "moveit_msgs", "control_msgs", "actionlib", "actionlib_msgs", "trajectory_msgs", "shape_msgs", "genpy",
               "rosgraph"}


def test_every_service_requirement_covers_its_imports():
    import sys
    for name in IMAGES:
        wanted = {_canonical(p) for p in (ROOT / "services" / name / "requirements.in").read_text().split()}
        for path in (ROOT / "services" / name).rglob("*.py"):
            for module in re.findall(r"^\s*(?:import|from) ([A-Za-z_][A-Za-z_0-9]*)", path.read_text(), re.M):
                if module in sys.stdlib_module_names or module in OURS or module == "__future__":
                    continue
                if name == "robot-bridge" and module in ROS_MODULES:
                    continue
                assert _canonical(DISTRIBUTIONS.get(module, module)) in wanted, \
                    f"{path.relative_to(ROOT)} imports {module}, missing from {name}/requirements.in"


def test_a_built_wheel_carries_the_data_files(tmp_path):
    import subprocess
    import sys
    import zipfile
    import shutil
    # Build from a copy of the checkout: an in-tree build/ would keep stale files and could hide a missing one.
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=ROOT, check=True,
                           capture_output=True, text=True).stdout.split()
    src = tmp_path / "src"
    for f in files:
        if (ROOT / f).is_file():
            (src / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / f, src / f)
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w",
                    str(tmp_path), str(src)], check=True, capture_output=True)
    names = set(zipfile.ZipFile(next(tmp_path.glob("ovalgrasp-*.whl"))).namelist())
    for needed in ("llm_decomposer/prompts/decompose-v1.yaml", "segmenter/data/geometric_calibration.json",
                   "ovalgrasp/data/knowledge_base.yaml", "ovalgrasp/data/sample/rgb.png",
                   "orchestrator/static/dashboard.html", "orchestrator/static/dashboard.js"):
        assert needed in names, needed
