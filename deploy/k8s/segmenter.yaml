apiVersion: apps/v1
kind: Deployment
metadata: {name: segmenter, labels: {app: segmenter}}
spec:
  replicas: 2
  selector: {matchLabels: {app: segmenter}}
  template:
    metadata: {labels: {app: segmenter}}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: segmenter
          image: ovalgrasp/segmenter:0.1.0
          args: ["python", "-m", "segmenter.server", "--host", "0.0.0.0", "--port", "50052", "--metrics-port", "9090"]
          ports: [{containerPort: 50052, name: grpc}, {containerPort: 9090, name: metrics}]
          readinessProbe: {grpc: {port: 50052}, periodSeconds: 5}
          livenessProbe: {grpc: {port: 50052}, initialDelaySeconds: 20, periodSeconds: 10}
          resources:
            requests: {cpu: 500m, memory: 1Gi}
            limits: {cpu: "2", memory: 4Gi, nvidia.com/gpu: "1"}
---
apiVersion: v1
kind: Service
metadata: {name: segmenter}
spec:
  # Headless: DNS answers every ready pod's address, and the orchestrator balances round-robin over them per call
  # (a ClusterIP would pin each long-lived gRPC connection, so all calls, to one pod).
  clusterIP: None
  selector: {app: segmenter}
  ports: [{name: grpc, port: 50052, targetPort: 50052}, {name: metrics, port: 9090, targetPort: 9090}]
