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
      OVALGRASP_DECOMPOSER_ADDR: llm-decomposer:50051
      OVALGRASP_SEGMENTER_ADDR: segmenter:50052
      OVALGRASP_PROPOSER_ADDR: grasp-proposer:50053
      OVALGRASP_SCORER_ADDR: scorer:50054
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
  prometheus:
    image: prom/prometheus:v3.1.0
    volumes: ["./prometheus.yml:/etc/prometheus/prometheus.yml:ro"]
    ports: ["9090:9090"]
  grafana:
    image: grafana/grafana:11.4.0
    volumes: ["./grafana:/var/lib/grafana/dashboards:ro"]
    ports: ["3000:3000"]
