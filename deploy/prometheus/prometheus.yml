# Prometheus for `docker compose -f deploy/docker-compose.yml up` (mounted at /etc/prometheus). Checked by
# `promtool check config` (tests/test_deploy.py). A service's name resolves to every replica it has (compose DNS,
# or a Kubernetes headless Service), so each replica is its own target.
global:
  scrape_interval: 10s
  evaluation_interval: 10s
rule_files: [rules/*.yml]  # relative to this file; unit-tested by `promtool test rules tests/*.yml`
scrape_configs:
  - job_name: orchestrator  # the HTTP API's /metrics: requests, the pipeline as it sees it, queue, stage health
    metrics_path: /metrics
    dns_sd_configs: [{names: [orchestrator], type: A, port: 8080}]
  - job_name: stages  # each stage replica's own /metrics (--metrics-port 9090 in its Dockerfile)
    dns_sd_configs:
      - {names: [llm-decomposer, segmenter, grasp-proposer, scorer], type: A, port: 9090}
    relabel_configs:
      - {source_labels: [__meta_dns_name], target_label: service}
