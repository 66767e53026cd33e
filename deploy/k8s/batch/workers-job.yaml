# Workers as an Indexed Job: `parallelism` pods at once, each one worker with as many threads
# as its CPU limit, each exiting 0 after --exit-when-idle seconds without a job (counted once
# it has met the coordinator; 120 s is more than the coordinator's 30 s lease, so a job
# re-issued at the end of a sweep still finds workers). The Job completes when all have.
apiVersion: batch/v1
kind: Job
metadata:
  name: hopsweep-worker
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 8
  template:
    metadata:
      labels:
        app.kubernetes.io/name: hopsweep-worker
    spec:
      restartPolicy: OnFailure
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
          args: ["--threads", "$(HOPSWEEP_WORKER_THREADS)", "--id", "$(HOSTNAME)-job$(JOB_COMPLETION_INDEX)",
                 "--exit-when-idle", "120"]
          env:
            - name: HOPSWEEP_WORKER_THREADS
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
