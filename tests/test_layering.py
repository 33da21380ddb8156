"""The shared library is the bottom layer: it imports no service and no simulator, so services (and the
CLI, which lives with the orchestrator) build on it without cycles."""
import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
UPPER = {"sim", "llm_decomposer", "segmenter", "grasp_proposer", "scorer", "orchestrator"}


def _imports(path: Path) -> set[str]:
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.add(node.module.split(".")[0])
    return found


def test_the_shared_library_imports_no_service_and_no_simulator():
    offenders = {str(p.relative_to(ROOT)): sorted(_imports(p) & UPPER) for p in (ROOT / "ovalgrasp").rglob("*.py")}
    assert {p: i for p, i in offenders.items() if i} == {}


def test_services_import_no_other_service_and_no_simulator():
    """Each stage service talks to the others only over its proto; the orchestrator alone composes them."""
    stages = {"llm-decomposer": "llm_decomposer", "segmenter": "segmenter", "grasp-proposer": "grasp_proposer",
              "scorer": "scorer"}
    offenders = {}
    for folder, package in stages.items():
        for p in (ROOT / "services" / folder).rglob("*.py"):
            bad = _imports(p) & (UPPER - {package})
            if bad:
                offenders[str(p.relative_to(ROOT))] = sorted(bad)
    assert offenders == {}


def test_each_service_owns_its_settings():
    """A service's settings class lives in its own package, beside the registry that builds from it."""
    import importlib
    owners = {"llm_decomposer": "DecomposerSettings", "segmenter": "SegmenterSettings",
              "grasp_proposer": "ProposerSettings", "orchestrator": "OrchestratorSettings"}
    for package, name in owners.items():
        assert getattr(importlib.import_module(f"{package}.settings"), name).__module__ == f"{package}.settings"
    assert not (ROOT / "ovalgrasp" / "settings.py").exists()
