# Alerts on the metrics the orchestrator and the stages export (tests/test_deploy.py checks every name against
# them; deploy/prometheus/tests/ovalgrasp_test.yml checks that each alert fires when it should).
groups:
  - name: ovalgrasp
    rules:
      - alert: OvalGraspStageDown
        expr: ovalgrasp_stage_up == 0
        for: 1m
        labels: {severity: critical}
        annotations:
          summary: "No replica of {{ $labels.stage }} is SERVING"
          description: "{{ $labels.instance }} finds no replica of {{ $labels.stage }} answering SERVING on grpc.health.v1: its requests are 503 naming {{ $labels.stage }}."
      - alert: OvalGraspReplicaDown
        expr: ovalgrasp_stage_replicas{state="not_serving"} > 0
        for: 2m
        labels: {severity: warning}
        annotations:
          summary: "{{ $value }} replica(s) of {{ $labels.stage }} not SERVING"
          description: "The stage still answers on its other replicas; a replica that stays down reduces its capacity."
      - alert: OvalGraspTargetDown
        expr: up{job=~"orchestrator|stages"} == 0
        for: 2m
        labels: {severity: warning}
        annotations:
          summary: "Prometheus cannot scrape {{ $labels.job }} {{ $labels.instance }}"
          description: "Its /metrics has not answered for 2 minutes: the process is down or its metrics port is closed."
      - alert: OvalGraspServerErrors
        expr: sum(rate(ovalgrasp_requests_total{status=~"5.."}[5m])) / sum(rate(ovalgrasp_requests_total[5m])) > 0.05
        for: 5m
        labels: {severity: critical}
        annotations:
          summary: "{{ $value | humanizePercentage }} of grasp requests answered 5xx"
          description: "A stage is down or past its deadline (the 503 bodies name it; see ovalgrasp_stage_errors_total)."
      - alert: OvalGraspShedding
        expr: sum(rate(ovalgrasp_requests_total{status="429"}[5m])) / sum(rate(ovalgrasp_requests_total[5m])) > 0.25
        for: 10m
        labels: {severity: warning}
        annotations:
          summary: "{{ $value | humanizePercentage }} of grasp requests refused at capacity (429)"
          description: "The admission queue is full most of the time: add orchestrator or stage replicas."
      - alert: OvalGraspStageSlow
        expr: histogram_quantile(0.95, sum by (le, stage) (rate(ovalgrasp_stage_duration_seconds_bucket{job="orchestrator"}[5m]))) > 5
        for: 10m
        labels: {severity: warning}
        annotations:
          summary: "{{ $labels.stage }} p95 is {{ $value | humanizeDuration }}"
          description: "Its calls take over 5 s at p95 as the orchestrator sees them: requests near their deadline."
      - alert: OvalGraspJobBacklogHigh
        expr: max(ovalgrasp_jobs_backlog) > 0.8 * max(ovalgrasp_jobs_backlog_limit)
        for: 10m
        labels: {severity: warning}
        annotations:
          summary: "Job backlog at {{ $value }}"
          description: "Over 80% of the backlog limit for 10 minutes: POST /v1/jobs is about to answer 429; add workers."
      - alert: OvalGraspJobQueueUnreachable
        expr: ovalgrasp_jobs_backlog != ovalgrasp_jobs_backlog  # NaN: the orchestrator cannot reach Redis
        for: 2m
        labels: {severity: critical}
        annotations:
          summary: "{{ $labels.instance }} cannot reach the job queue (Redis)"
          description: "POST /v1/jobs and GET /v1/jobs answer 503; synchronous requests are unaffected."
