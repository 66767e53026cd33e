# The Fast DDS discovery server: every hopsweep participant is its client (no multicast).
# Clients find it through the headless Service's DNS name, resolved to the pod's address when
# they start; if this pod is replaced (new address), restart the coordinator and workers:
#   kubectl -n hopsweep rollout restart statefulset/hopsweep-coordinator deployment/hopsweep-worker
apiVersion: apps/v1
kind: Deployment
metadata:
  name: hopsweep-discovery
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: hopsweep-discovery
  template:
    metadata:
      labels:
        app.kubernetes.io/name: hopsweep-discovery
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: discovery
          image: hopsweep
          # Server id 0: the GUID prefix that deploy/dds/hopsweep-discovery-client.xml.in names.
          command: ["fast-discovery-server"]
          args: ["-i", "0", "-l", "$(POD_IP)", "-p", "$(HOPSWEEP_DISCOVERY_PORT)"]
          env:
            - name: POD_IP
              valueFrom:
                fieldRef:
                  fieldPath: status.podIP
          envFrom:
            - configMapRef:
                name: hopsweep-dds
          ports:
            - name: discovery
              containerPort: 11811
              protocol: UDP
          resources:
            requests:
              cpu: 250m
              memory: 128Mi
            limits:
              memory: 512Mi
---
apiVersion: v1
kind: Service
metadata:
  name: hopsweep-discovery
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: hopsweep-discovery
  ports:
    - name: discovery
      port: 11811
      protocol: UDP
