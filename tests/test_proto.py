import filecmp
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_generated_stubs_are_fresh(tmp_path):
    protos = sorted(str(p.relative_to(ROOT / "proto")) for p in (ROOT / "proto/ovalgrasp/v1").glob("*.proto"))
    subprocess.run([sys.executable, "-m", "grpc_tools.protoc", "-Iproto", f"--python_out={tmp_path}",
                    f"--pyi_out={tmp_path}", f"--grpc_python_out={tmp_path}", *protos], cwd=ROOT, check=True)
    generated = sorted(p.name for p in (tmp_path / "ovalgrasp/v1").iterdir())
    assert generated, "protoc produced nothing"
    stale = [n for n in generated if not filecmp.cmp(tmp_path / "ovalgrasp/v1" / n, ROOT / "ovalgrasp/v1" / n, shallow=False)]
    assert not stale, f"stale generated code (run scripts/gen_proto.sh): {stale}"
