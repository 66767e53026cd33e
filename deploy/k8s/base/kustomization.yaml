# hopsweep on Kubernetes, without workers: the Fast DDS discovery server and the coordinator
# with its database volume. ../ adds workers as a Deployment, ../batch as an Indexed Job.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: hopsweep
resources:
  - namespace.yaml
  - discovery.yaml
  - coordinator.yaml
configMapGenerator:
  - name: hopsweep-dds
    envs:
      - hopsweep.env
# The image (`image: hopsweep`) and common labels are set by the kustomizations that add the
# workers (../ and ../batch), so they cover the workers too.
# IDENTITIES: placeholder, nothing here yet. When DDS-Security lands (the trust issue), each
# program's certificate and key, the CA, and the signed governance and permissions documents
# come from Secrets (a secretGenerator here), mounted read-only at /etc/hopsweep/identity and
# named by the rendered profile's <propertiesPolicy>. Until then the DDS traffic is neither
# authenticated nor encrypted: keep the namespace's network closed (a NetworkPolicy) and the
# cluster trusted. No secret, real or fake, is defined here.
