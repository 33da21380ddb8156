# docker compose -f deploy/docker-compose.yml up --build   (build context: the repository root)
name: ovalgrasp
x-probe: &probe  # grpc.health.v1: SERVING only once models are loaded and warm
  interval: 10s
  timeout: 3s
  retries: 3
  start_period: 120s
x-stage: &stage
  restart: unless-stopped
  environment:
    PYTHONUNBUFFERED: "1"
services:
  llm-decomposer:
    <<: *stage
    build: {context: .., dockerfile: services/llm-decomposer/Dockerfile}
    image: ovalgrasp/llm-decomposer:0.1.0
    environment:
      PYTHONUNBUFFERED: "1"
      OVALGRASP_DECOMPOSER_REDIS_URL: redis://redis:6379/1  # the decomposition cache
    healthcheck:
      test: ["CMD", "python", "-m", "ovalgrasp.health_probe", "127.0.0.1:50051"]
      <<: *probe
  segmenter:
    <<: *stage
    build: {context: .., dockerfile: services/segmenter/Dockerfile}
    image: ovalgrasp/segmenter:0.1.0
    healthcheck:
      test: ["CMD", "python", "-m", "ovalgrasp.health_probe", "127.0.0.1:50052"]
      <<: *probe
    deploy:
      replicas: 2
      resources:
        reservations:
          devices: [{driver: nvidia, count: 1, capabilities: [gpu]}]
  grasp-proposer:
    <<: *stage
    build: {context: .., dockerfile: services/grasp-proposer/Dockerfile}
    image: ovalgrasp/grasp-proposer:0.1.0
    healthcheck:
      test: ["CMD", "python", "-m", "ovalgrasp.health_probe", "127.0.0.1:50053"]
      <<: *probe
    deploy:
      resources:
        reservations:
          devices: [{driver: nvidia, count: 1, capabilities: [gpu]}]
  scorer:
    <<: *stage
    build: {context: .., dockerfile: services/scorer/Dockerfile}
    image: ovalgrasp/scorer:0.1.0
    healthcheck:
      test: ["CMD", "python", "-m", "ovalgrasp.health_probe", "127.0.0.1:50054"]
      <<: *probe
  orchestrator:
    <<: *stage
    build: {context: .., dockerfile: services/orchestrator/Dockerfile}
    image: ovalgrasp/orchestrator:0.1.0
    command: ["python", "-m", "orchestrator.app", "--host", "0.0.0.0", "--port", "8080"]
    environment:
      # a name resolves to every replica of its service (segmenter: 2): the orchestrator balances round-robin
      OVALGRASP_DECOMPOSER_ADDR: llm-decomposer:50051
      OVALGRASP_SEGMENTER_ADDR: segmenter:50052
      OVALGRASP_PROPOSER_ADDR: grasp-proposer:50053
      OVALGRASP_SCORER_ADDR: scorer:50054
      OVALGRASP_JOBS_REDIS_URL: redis://redis:6379/0  # async jobs; the synchronous path needs no Redis
      OVALGRASP_API_KEYS: ${OVALGRASP_API_KEYS:-}  # key hashes (`ovalgrasp api-key`), comma-separated; empty = open
    ports: ["8080:8080"]
    depends_on:
      llm-decomposer: {condition: service_healthy}
      segmenter: {condition: service_healthy}
      grasp-proposer: {condition: service_healthy}
      scorer: {condition: service_healthy}
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8080/readyz', timeout=3)"]
      <<: *probe
  robot-bridge:  # beside the robot, on its ROS network: `docker compose --profile robot up`
    <<: *stage
    profiles: [robot]
    build: {context: .., dockerfile: services/robot-bridge/Dockerfile}
    image: ovalgrasp/robot-bridge:0.1.0
    environment:
      OVALGRASP_BRIDGE_ORCHESTRATOR_URL: http://orchestrator:8080
      OVALGRASP_BRIDGE_BACKEND: fetch
      OVALGRASP_BRIDGE_DRY_RUN: "true"  # nothing moves until this is false and the service is armed
      ROS_MASTER_URI: ${ROS_MASTER_URI:-http://fetch:11311}
    network_mode: host  # ROS1 peers connect back to the node's own address
    healthcheck:
      test: ["CMD", "python", "-m", "ovalgrasp.health_probe", "127.0.0.1:50060"]
      <<: *probe
  redis:  # the job queue (a stream; kept across restarts: append-only file) and the decomposer's cache
    image: redis:7.2.7-alpine
    command: ["redis-server", "--appendonly", "yes"]
    restart: unless-stopped
    volumes: ["redis-data:/data"]
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 10s
      timeout: 3s
      retries: 3
  prometheus:  # deploy/prometheus: the scrape config and alert rules (checked by promtool in tests/test_deploy.py)
    image: prom/prometheus:v3.1.0
    restart: unless-stopped
    volumes: ["./prometheus:/etc/prometheus:ro", "prometheus-data:/prometheus"]
    ports: ["9090:9090"]
  grafana:  # the OVAL-Grasp dashboard and its Prometheus datasource, provisioned at start
    image: grafana/grafana:11.4.0
    restart: unless-stopped
    volumes: ["./grafana/provisioning:/etc/grafana/provisioning:ro", "./grafana/dashboards:/var/lib/grafana/dashboards:ro"]
    ports: ["3000:3000"]
    depends_on: [prometheus]
volumes:
  redis-data:
  prometheus-data:
