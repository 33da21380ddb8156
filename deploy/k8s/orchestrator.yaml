apiVersion: apps/v1
kind: Deployment
metadata: {name: orchestrator, labels: {app: orchestrator}}
spec:
  replicas: 2
  selector: {matchLabels: {app: orchestrator}}
  template:
    metadata: {labels: {app: orchestrator}}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: orchestrator
          image: ovalgrasp/orchestrator:0.1.0
          args: ["python", "-m", "orchestrator.app", "--host", "0.0.0.0", "--port", "8080"]
          env:
            - {name: OVALGRASP_DECOMPOSER_ADDR, value: "llm-decomposer:50051"}
            - {name: OVALGRASP_SEGMENTER_ADDR, value: "segmenter:50052"}
            - {name: OVALGRASP_PROPOSER_ADDR, value: "grasp-proposer:50053"}
            - {name: OVALGRASP_SCORER_ADDR, value: "scorer:50054"}
            # API keys, as hashes (`ovalgrasp api-key`): kubectl create secret generic ovalgrasp-api-keys
            #   --from-literal=entries='sha256:<hex> robot-1,sha256:<hex> eval'; absent = no authentication
            - name: OVALGRASP_API_KEYS
              valueFrom: {secretKeyRef: {name: ovalgrasp-api-keys, key: entries, optional: true}}
          ports: [{containerPort: 8080, name: http}]
          readinessProbe: {httpGet: {path: /readyz, port: 8080}, periodSeconds: 5}
          livenessProbe: {httpGet: {path: /healthz, port: 8080}, periodSeconds: 10}
          resources:
            requests: {cpu: 500m, memory: 1Gi}
            limits: {cpu: "2", memory: 4Gi}
---
apiVersion: v1
kind: Service
metadata: {name: orchestrator}
spec:
  selector: {app: orchestrator}
  ports: [{name: http, port: 8080, targetPort: 8080}]
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata: {name: segmenter}
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: segmenter}
  minReplicas: 1
  maxReplicas: 8
  metrics:
    - type: Resource
      resource: {name: cpu, target: {type: Utilization, averageUtilization: 70}}
