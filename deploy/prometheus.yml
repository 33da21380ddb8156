global:
  scrape_interval: 10s
scrape_configs:
  - job_name: orchestrator
    metrics_path: /metrics
    static_configs: [{targets: ["orchestrator:8080"]}]
  - job_name: stages
    static_configs:
      - targets: ["llm-decomposer:9090", "segmenter:9090", "grasp-proposer:9090", "scorer:9090"]
