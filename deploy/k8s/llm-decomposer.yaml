apiVersion: apps/v1
kind: Deployment
metadata: {name: llm-decomposer, labels: {app: llm-decomposer}}
spec:
  replicas: 1
  selector: {matchLabels: {app: llm-decomposer}}
  template:
    metadata: {labels: {app: llm-decomposer}}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: llm-decomposer
          image: ovalgrasp/llm-decomposer:0.1.0
          args: ["python", "-m", "llm_decomposer.server", "--host", "0.0.0.0", "--port", "50051", "--metrics-port", "9090"]
          ports: [{containerPort: 50051, name: grpc}, {containerPort: 9090, name: metrics}]
          readinessProbe: {grpc: {port: 50051}, periodSeconds: 5}
          livenessProbe: {grpc: {port: 50051}, initialDelaySeconds: 20, periodSeconds: 10}
          resources:
            requests: {cpu: 500m, memory: 1Gi}
            limits: {cpu: "2", memory: 4Gi}
---
apiVersion: v1
kind: Service
metadata: {name: llm-decomposer}
spec:
  # Headless: DNS answers every ready pod's address, and the orchestrator balances round-robin over them per call
  # (a ClusterIP would pin each long-lived gRPC connection, so all calls, to one pod).
  clusterIP: None
  selector: {app: llm-decomposer}
  ports: [{name: grpc, port: 50051, targetPort: 50051}, {name: metrics, port: 9090, targetPort: 9090}]
