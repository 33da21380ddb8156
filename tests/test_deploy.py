"""Deployment files are validated here (no container engine or cluster runs on this machine)."""
import importlib.util
import json
import re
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


def test_dashboard_queries_name_real_metrics():
    dashboard = json.loads((ROOT / "deploy/grafana/ovalgrasp.json").read_text())
    exprs = " ".join(t["expr"] for p in dashboard["panels"] for t in p["targets"])
    for metric in ("ovalgrasp_requests_total", "ovalgrasp_stage_duration_seconds_bucket", "ovalgrasp_stage_errors_total"):
        assert metric in exprs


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
                   "ovalgrasp/data/knowledge_base.yaml", "ovalgrasp/data/sample/rgb.png"):
        assert needed in names, needed
