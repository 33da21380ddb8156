apiVersion: apps/v1
kind: Deployment
metadata: {name: scorer, labels: {app: scorer}}
spec:
  replicas: 1
  selector: {matchLabels: {app: scorer}}
  template:
    metadata: {labels: {app: scorer}}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: scorer
          image: ovalgrasp/scorer:0.1.0
          args: ["python", "-m", "scorer.server", "--host", "0.0.0.0", "--port", "50054", "--metrics-port", "9090"]
          ports: [{containerPort: 50054, name: grpc}, {containerPort: 9090, name: metrics}]
          readinessProbe: {grpc: {port: 50054}, periodSeconds: 5}
          livenessProbe: {grpc: {port: 50054}, initialDelaySeconds: 20, periodSeconds: 10}
          resources:
            requests: {cpu: 500m, memory: 1Gi}
            limits: {cpu: "2", memory: 4Gi}
---
apiVersion: v1
kind: Service
metadata: {name: scorer}
spec:
  # Headless: DNS answers every ready pod's address, and the orchestrator balances round-robin over them per call
  # (a ClusterIP would pin each long-lived gRPC connection, so all calls, to one pod).
  clusterIP: None
  selector: {app: scorer}
  ports: [{name: grpc, port: 50054, targetPort: 50054}, {name: metrics, port: 9090, targetPort: 9090}]
