# hopsweep on one machine, or a few, without Slurm or Kubernetes (docs/deploy.md, "Compose"):
#   podman-compose -f deploy/compose.yaml up -d      (or docker-compose)
# The image: deploy/container/build-local.sh build localhost/hopsweep:latest, or HOPSWEEP_IMAGE.
# Every service uses the host's network (network_mode: host): compose's default would be a
# bridge network of its own, with private addresses in the machine's namespace. On one machine
# the image's default profile keeps DDS on 127.0.0.1 (UDP; containers share no /dev/shm); across
# machines each one's profile comes from render-peers-profile.sh into HOPSWEEP_CONFIG_DIR.
# The coordinator's service runs on one machine only (`podman-compose up -d coordinator`).
x-hopsweep: &hopsweep
  image: ${HOPSWEEP_IMAGE:-localhost/hopsweep:latest}
  network_mode: host
  restart: unless-stopped
  # podman's default ulimits need CAP_SYS_RESOURCE on some hosts; these are ample.
  ulimits:
    nofile: 16384
    nproc: 16384
  environment:
    HOPSWEEP_DOMAIN: ${HOPSWEEP_DOMAIN:-0}
    HOPSWEEP_DDS_PROFILE: ${HOPSWEEP_DDS_PROFILE:-/usr/local/share/hopsweep/dds/hopsweep-local.xml}
    # "none": unsecured; a secured domain names an identity folder under /etc/hopsweep.
    HOPSWEEP_IDENTITY: ${HOPSWEEP_IDENTITY:-none}
  volumes:
    # Profiles and identities (owned by uid 10001, the image's user), read-only.
    - ${HOPSWEEP_CONFIG_DIR:-/etc/hopsweep}:/etc/hopsweep:ro

services:
  coordinator:
    <<: *hopsweep
    command: ["hopsweep-coordinator", "--db", "/var/lib/hopsweep/hopsweep.db"]
    volumes:
      - ${HOPSWEEP_CONFIG_DIR:-/etc/hopsweep}:/etc/hopsweep:ro
      - hopsweep-db:/var/lib/hopsweep
  worker:
    <<: *hopsweep
    # One worker per machine with a thread per core; SIGTERM (`down`) drains it.
    command: ["hopsweep-worker", "--threads", "${HOPSWEEP_WORKER_THREADS:-2}"]
    stop_grace_period: 60s

volumes:
  hopsweep-db:
