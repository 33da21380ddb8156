# Loads every dashboard JSON under the folder compose mounts deploy/grafana/dashboards at.
apiVersion: 1
providers:
  - name: ovalgrasp
    folder: OVAL-Grasp
    type: file
    disableDeletion: true
    allowUiUpdates: false
    options:
      path: /var/lib/grafana/dashboards
