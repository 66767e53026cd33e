# Workers as a Deployment: a standing fleet, scaled with
#   kubectl -n hopsweep scale deployment/hopsweep-worker --replicas=N
# Each pod runs one worker with as many threads as its CPU limit. On SIGTERM (scale down, node
# drain, rollout) it stops asking for work, finishes the jobs it holds (~0.1-1 s each),
# publishes them and exits; the grace period leaves room for that. Anything lost even so is
# re-issued by the coordinator, and each point is stored once.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: hopsweep-worker
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: hopsweep-worker
  template:
    metadata:
      labels:
        app.kubernetes.io/name: hopsweep-worker
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      terminationGracePeriodSeconds: 60
      initContainers:
        - name: dds-profile
          image: hopsweep
          command: ["sh", "-c", "/usr/local/share/hopsweep/k8s/render-udp-profile.sh \"$HOPSWEEP_DISCOVERY_HOST\" \"$HOPSWEEP_DISCOVERY_PORT\" > \"$HOPSWEEP_DDS_PROFILE\""]
          envFrom:
            - configMapRef:
                name: hopsweep-dds
          volumeMounts:
            - name: dds
              mountPath: /etc/hopsweep/dds
      containers:
        - name: worker
          image: hopsweep
          command: ["hopsweep-worker"]
          # --id: the pod's name (its hostname), kept while the pod lives, so a worker restarted in
          # the same pod reports the job it crashed on (docs/architecture.md); no node name in it.
          args: ["--threads", "$(HOPSWEEP_WORKER_THREADS)", "--id", "$(HOSTNAME)"]
          env:
            - name: HOPSWEEP_WORKER_THREADS  # the CPU limit, rounded up to whole cores
              valueFrom:
                resourceFieldRef:
                  containerName: worker
                  resource: limits.cpu
                  divisor: "1"
          envFrom:
            - configMapRef:
                name: hopsweep-dds
          volumeMounts:
            - name: dds
              mountPath: /etc/hopsweep/dds
              readOnly: true
          resources:
            requests:
              cpu: "4"
              memory: 512Mi
            limits:
              cpu: "4"
              memory: 2Gi
      volumes:
        - name: dds
          emptyDir: {}
