# The coordinator: exactly one (two would schedule the same sweeps), with its SQLite database
# on a volume of its own. A restart on the same volume resumes every running sweep. Use a
# block-storage class (ReadWriteOnce), not NFS: SQLite needs working file locks.
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: hopsweep-coordinator
spec:
  serviceName: hopsweep-coordinator
  replicas: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: hopsweep-coordinator
  template:
    metadata:
      labels:
        app.kubernetes.io/name: hopsweep-coordinator
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        fsGroup: 10001
      # SIGTERM: it commits what it has received and exits.
      terminationGracePeriodSeconds: 30
      initContainers:
        - name: dds-profile
          image: hopsweep
          # Fails (and is retried) until the discovery Service resolves.
          command: ["sh", "-c", "/usr/local/share/hopsweep/k8s/render-udp-profile.sh \"$HOPSWEEP_DISCOVERY_HOST\" \"$HOPSWEEP_DISCOVERY_PORT\" > \"$HOPSWEEP_DDS_PROFILE\""]
          envFrom:
            - configMapRef:
                name: hopsweep-dds
          volumeMounts:
            - name: dds
              mountPath: /etc/hopsweep/dds
      containers:
        - name: coordinator
          image: hopsweep
          command: ["hopsweep-coordinator", "--db", "/var/lib/hopsweep/hopsweep.db"]
          envFrom:
            - configMapRef:
                name: hopsweep-dds
          volumeMounts:
            - name: dds
              mountPath: /etc/hopsweep/dds
              readOnly: true
            - name: data
              mountPath: /var/lib/hopsweep
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              memory: 4Gi
      volumes:
        - name: dds
          emptyDir: {}
  volumeClaimTemplates:
    - metadata:
        name: data
      spec:
        accessModes: ["ReadWriteOnce"]
        resources:
          requests:
            # ~281 bytes per stored sample today (docs/benchmarks.md): 20 GiB holds ~7e7.
            storage: 20Gi
---
# The StatefulSet's governing Service (stable pod name hopsweep-coordinator-0). Clients reach
# the coordinator over DDS, not through this Service, so it has no ports.
apiVersion: v1
kind: Service
metadata:
  name: hopsweep-coordinator
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: hopsweep-coordinator
