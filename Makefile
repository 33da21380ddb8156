# The two commands a fresh machine needs: `make demo` (the main job) and `make test`.
# demo installs the runtime set only; test (and the developer targets proto, bench) adds the test set.
export MUJOCO_GL ?= egl
VENV := .venv/bin

.PHONY: setup setup-test demo test proto bench suite

setup:
	./scripts/setup.sh

setup-test:
	./scripts/setup.sh --test

demo: setup
	$(VENV)/ovalgrasp demo --out overlay.png

test: setup-test
	./scripts/start_redis.sh
	$(VENV)/python -m pytest -q

proto: setup-test
	./scripts/gen_proto.sh

bench: setup-test
	$(VENV)/python bench/bench_scoring.py
	$(VENV)/python bench/bench_latency.py

suite: setup
	$(VENV)/ovalgrasp sim build-suite --out runs/suite
