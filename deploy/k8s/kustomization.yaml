# hopsweep on Kubernetes: discovery server, coordinator (base/) and a Deployment of workers.
#   kubectl apply -k deploy/k8s          (render only: kubectl kustomize deploy/k8s)
# For a fleet that ends when the work does, use deploy/k8s/batch instead (an Indexed Job).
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
  - base
  - workers.yaml
