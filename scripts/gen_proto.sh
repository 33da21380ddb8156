#!/usr/bin/env bash
# Regenerate the Python stubs from proto/ (the only way they are made; never edit them by hand).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-.venv/bin/python}
"$PY" -m grpc_tools.protoc -Iproto --python_out=. --pyi_out=. --grpc_python_out=. proto/ovalgrasp/v1/*.proto
