# hopsweep on Kubernetes with the workers as an Indexed Job (like a Slurm job array): each
# worker exits after 120 s without a job, so the Job completes when the sweeps are done.
#   kubectl apply -k deploy/k8s/batch
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: hopsweep
labels:
  - pairs:
      app.kubernetes.io/part-of: hopsweep
# The image built from deploy/container/Containerfile; point it at your registry with
#   kustomize edit set image hopsweep=REGISTRY/hopsweep:TAG
images:
  - name: hopsweep
    newName: localhost/hopsweep
    newTag: latest
resources:
  - ../base
  - workers-job.yaml
