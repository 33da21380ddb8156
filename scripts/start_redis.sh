#!/usr/bin/env bash
# The tests talk to a real Redis on 127.0.0.1:6379. The machine image runs one; start it if it stopped
# (installing Debian's redis-server where it is missing).
set -euo pipefail
ping() { redis-cli -h 127.0.0.1 -p 6379 ping >/dev/null 2>&1; }
command -v redis-server >/dev/null || { SUDO=$([ "$(id -u)" = 0 ] || echo sudo); $SUDO apt-get update -qq; $SUDO apt-get install -y -qq redis-server; }
ping && exit 0
redis-server --daemonize yes --bind 127.0.0.1 -::1 --port 6379 --save "" --appendonly no --dir /tmp \
  --logfile /tmp/ovalgrasp-redis.log
for _ in $(seq 50); do ping && exit 0; sleep 0.1; done
echo "redis did not start (see /tmp/ovalgrasp-redis.log)" >&2
exit 1
