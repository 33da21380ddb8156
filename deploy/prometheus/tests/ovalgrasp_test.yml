# `promtool test rules deploy/prometheus/tests/ovalgrasp_test.yml` (tests/test_deploy.py): each alert fires on the
# series that should raise it, after its `for`, and not before or on healthy series.
rule_files: [../rules/ovalgrasp.yml]
evaluation_interval: 15s
tests:
  - interval: 15s
    input_series:
      - {series: 'ovalgrasp_stage_up{job="orchestrator",instance="orchestrator:8080",stage="score"}', values: '1 1 0x20'}
      - {series: 'ovalgrasp_stage_up{job="orchestrator",instance="orchestrator:8080",stage="segment"}', values: '1x22'}
      - {series: 'ovalgrasp_stage_replicas{job="orchestrator",instance="orchestrator:8080",stage="segment",state="not_serving"}', values: '0 1x20'}
      - {series: 'up{job="stages",instance="10.0.0.7:9090",service="segmenter"}', values: '1 0x20'}
      - {series: 'up{job="stages",instance="10.0.0.8:9090",service="segmenter"}', values: '1x22'}
    alert_rule_test:
      - {eval_time: 1m, alertname: OvalGraspStageDown, exp_alerts: []}  # pending: down for 30 s
      - eval_time: 2m
        alertname: OvalGraspStageDown
        exp_alerts:
          - exp_labels: {severity: critical, job: orchestrator, instance: "orchestrator:8080", stage: score}
            exp_annotations:
              summary: "No replica of score is SERVING"
              description: "orchestrator:8080 finds no replica of score answering SERVING on grpc.health.v1: its requests are 503 naming score."
      - {eval_time: 1m30s, alertname: OvalGraspReplicaDown, exp_alerts: []}
      - eval_time: 3m
        alertname: OvalGraspReplicaDown
        exp_alerts:
          - exp_labels: {severity: warning, job: orchestrator, instance: "orchestrator:8080", stage: segment, state: not_serving}
            exp_annotations:
              summary: "1 replica(s) of segment not SERVING"
              description: "The stage still answers on its other replicas; a replica that stays down reduces its capacity."
      - eval_time: 3m
        alertname: OvalGraspTargetDown
        exp_alerts:
          - exp_labels: {severity: warning, job: stages, instance: "10.0.0.7:9090", service: segmenter}
            exp_annotations:
              summary: "Prometheus cannot scrape stages 10.0.0.7:9090"
              description: "Its /metrics has not answered for 2 minutes: the process is down or its metrics port is closed."

  - interval: 1m
    input_series:  # 10 answers a second, one in eleven 503; a tenth refused 429 (below the 25% of shedding)
      - {series: 'ovalgrasp_requests_total{job="orchestrator",instance="o:8080",status="200"}', values: '0+600x30'}
      - {series: 'ovalgrasp_requests_total{job="orchestrator",instance="o:8080",status="503"}', values: '0+66x30'}
      - {series: 'ovalgrasp_requests_total{job="orchestrator",instance="o:8080",status="429"}', values: '0+74x30'}
      - {series: 'ovalgrasp_stage_duration_seconds_bucket{job="orchestrator",instance="o:8080",stage="segment",le="5"}', values: '0+1x30'}
      - {series: 'ovalgrasp_stage_duration_seconds_bucket{job="orchestrator",instance="o:8080",stage="segment",le="10"}', values: '0+20x30'}
      - {series: 'ovalgrasp_stage_duration_seconds_bucket{job="orchestrator",instance="o:8080",stage="segment",le="+Inf"}', values: '0+20x30'}
      - {series: 'ovalgrasp_stage_duration_seconds_bucket{job="orchestrator",instance="o:8080",stage="score",le="5"}', values: '0+20x30'}
      - {series: 'ovalgrasp_stage_duration_seconds_bucket{job="orchestrator",instance="o:8080",stage="score",le="+Inf"}', values: '0+20x30'}
    alert_rule_test:
      - {eval_time: 4m, alertname: OvalGraspServerErrors, exp_alerts: []}
      - eval_time: 15m
        alertname: OvalGraspServerErrors
        exp_alerts:
          - exp_labels: {severity: critical}
            exp_annotations:
              summary: "8.919% of grasp requests answered 5xx"
              description: "A stage is down or past its deadline (the 503 bodies name it; see ovalgrasp_stage_errors_total)."
      - {eval_time: 20m, alertname: OvalGraspShedding, exp_alerts: []}
      - eval_time: 20m
        alertname: OvalGraspStageSlow
        exp_alerts:
          - exp_labels: {severity: warning, stage: segment}
            exp_annotations:
              summary: "segment p95 is 9.737s"
              description: "Its calls take over 5 s at p95 as the orchestrator sees them: requests near their deadline."

  - interval: 1m
    input_series:
      - {series: 'ovalgrasp_jobs_backlog{job="orchestrator",instance="o:8080"}', values: '10 90x20 NaN NaN NaN NaN NaN NaN NaN NaN NaN NaN'}
      - {series: 'ovalgrasp_jobs_backlog_limit{job="orchestrator",instance="o:8080"}', values: '100x31'}
    alert_rule_test:
      - {eval_time: 5m, alertname: OvalGraspJobBacklogHigh, exp_alerts: []}
      - eval_time: 15m
        alertname: OvalGraspJobBacklogHigh
        exp_alerts:
          - exp_labels: {severity: warning}
            exp_annotations:
              summary: "Job backlog at 90"
              description: "Over 80% of the backlog limit for 10 minutes: POST /v1/jobs is about to answer 429; add workers."
      - {eval_time: 15m, alertname: OvalGraspJobQueueUnreachable, exp_alerts: []}
      - eval_time: 25m
        alertname: OvalGraspJobQueueUnreachable
        exp_alerts:
          - exp_labels: {severity: critical, job: orchestrator, instance: "o:8080"}
            exp_annotations:
              summary: "o:8080 cannot reach the job queue (Redis)"
              description: "POST /v1/jobs and GET /v1/jobs answer 503; synchronous requests are unaffected."
