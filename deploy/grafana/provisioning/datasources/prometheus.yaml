# Grafana reads this at start (mounted at /etc/grafana/provisioning/datasources): the compose Prometheus, with the
# uid every panel of dashboards/ovalgrasp.json names.
apiVersion: 1
datasources:
  - name: Prometheus
    uid: prometheus
    type: prometheus
    access: proxy
    url: http://prometheus:9090
    isDefault: true
    editable: false
