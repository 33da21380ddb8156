apiVersion: apps/v1
kind: Deployment
metadata: {name: grasp-proposer, labels: {app: grasp-proposer}}
spec:
  replicas: 1
  selector: {matchLabels: {app: grasp-proposer}}
  template:
    metadata: {labels: {app: grasp-proposer}}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: grasp-proposer
          image: ovalgrasp/grasp-proposer:0.1.0
          args: ["python", "-m", "grasp_proposer.server", "--host", "0.0.0.0", "--port", "50053", "--metrics-port", "9090"]
          ports: [{containerPort: 50053, name: grpc}, {containerPort: 9090, name: metrics}]
          readinessProbe: {grpc: {port: 50053}, periodSeconds: 5}
          livenessProbe: {grpc: {port: 50053}, initialDelaySeconds: 20, periodSeconds: 10}
          resources:
            requests: {cpu: 500m, memory: 1Gi}
            limits: {cpu: "2", memory: 4Gi, nvidia.com/gpu: "1"}
---
apiVersion: v1
kind: Service
metadata: {name: grasp-proposer}
spec:
  # Headless: DNS answers every ready pod's address, and the orchestrator balances round-robin over them per call
  # (a ClusterIP would pin each long-lived gRPC connection, so all calls, to one pod).
  clusterIP: None
  selector: {app: grasp-proposer}
  ports: [{name: grpc, port: 50053, targetPort: 50053}, {name: metrics, port: 9090, targetPort: 9090}]
