# The two commands a fresh machine needs: `make demo` (the main job) and `make test`.
export MUJOCO_GL ?= egl
VENV := .venv/bin

.PHONY: setup demo test proto bench suite

setup:
	./scripts/setup.sh

demo: setup
	$(VENV)/ovalgrasp demo --out overlay.png

test: setup
	./scripts/start_redis.sh
	$(VENV)/python -m pytest -q

proto: setup
	./scripts/gen_proto.sh

bench: setup
	$(VENV)/python bench/bench_scoring.py
	$(VENV)/python bench/bench_latency.py

suite: setup
	$(VENV)/ovalgrasp sim build-suite --out runs/suite
