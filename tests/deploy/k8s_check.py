#!/usr/bin/env python3
"""Checks rendered Kubernetes manifests of deploy/k8s: every resource parses and every
reference resolves (ConfigMaps, volumes, $(VAR)s, Service selectors and ports, the
StatefulSet's Service), and every hopsweep container gets the rendered UDP-only DDS profile.

  k8s_check.py rendered.yaml            check what `kubectl kustomize DIR` printed
  k8s_check.py --render DIR [OUT]       render DIR first (and write the documents to OUT) with a small built-in subset of
                                        kustomize (resources, namespace, labels, images,
                                        configMapGenerator envs), where no kubectl exists

Prints one line per finding and exits 1 if there is any.
"""
import os
import re
import sys

import yaml

NAMESPACED = {"ConfigMap", "Secret", "Service", "Deployment", "StatefulSet", "Job",
              "PersistentVolumeClaim", "ServiceAccount", "NetworkPolicy"}
WORKLOADS = {"Deployment", "StatefulSet", "Job"}
PROFILE_RENDERER = "render-udp-profile.sh"


def render(directory):
    """The subset of kustomize that deploy/k8s uses (no name hashes)."""
    with open(os.path.join(directory, "kustomization.yaml")) as f:
        k = yaml.safe_load(f)
    docs = []
    for entry in k.get("resources", []):
        path = os.path.join(directory, entry)
        if os.path.isdir(path):
            docs += render(path)
        else:
            with open(path) as f:
                docs += [d for d in yaml.safe_load_all(f) if d]
    for gen in k.get("configMapGenerator", []):
        data = {}
        for env in gen.get("envs", []):
            with open(os.path.join(directory, env)) as f:
                for line in f:
                    line = line.strip()
                    if line and not line.startswith("#"):
                        key, _, value = line.partition("=")
                        data[key] = value
        docs.append({"apiVersion": "v1", "kind": "ConfigMap",
                     "metadata": {"name": gen["name"]}, "data": data})
    for d in docs:
        meta = d.setdefault("metadata", {})
        if "namespace" in k and d.get("kind") in NAMESPACED:
            meta["namespace"] = k["namespace"]
        for group in k.get("labels", []):
            meta.setdefault("labels", {}).update(group.get("pairs", {}))
        for image in k.get("images", []):
            for c in containers(d):
                if c.get("image") == image["name"]:
                    c["image"] = image.get("newName", image["name"]) + ":" + image.get("newTag", "latest")
    return docs


def pod_spec(doc):
    return doc.get("spec", {}).get("template", {}).get("spec", {}) if doc.get("kind") in WORKLOADS else {}


def containers(doc):
    spec = pod_spec(doc)
    return spec.get("initContainers", []) + spec.get("containers", [])


def check(docs):
    problems = []
    where = lambda d: "%s/%s" % (d.get("kind"), d.get("metadata", {}).get("name"))
    seen = set()
    for d in docs:
        if not d.get("apiVersion") or not d.get("kind") or not d.get("metadata", {}).get("name"):
            problems.append("a resource lacks apiVersion, kind or metadata.name: %r" % d)
            continue
        if (d["kind"], d["metadata"]["name"]) in seen:
            problems.append("%s is defined twice" % where(d))
        seen.add((d["kind"], d["metadata"]["name"]))
        if d["kind"] in NAMESPACED and not d["metadata"].get("namespace"):
            problems.append("%s has no namespace" % where(d))
    configmaps = {d["metadata"]["name"]: d.get("data", {}) for d in docs if d.get("kind") == "ConfigMap"}
    services = {d["metadata"]["name"]: d for d in docs if d.get("kind") == "Service"}
    workloads = [d for d in docs if d.get("kind") in WORKLOADS]
    images = {c.get("image") for d in workloads for c in containers(d)}
    if len(images) != 1 or None in images:
        problems.append("containers should all run one image, found %s" % sorted(map(str, images)))
    for d in workloads:
        problems += check_workload(d, where(d), configmaps)
    for name, s in services.items():
        problems += check_service(s, "Service/" + name, workloads)
    for d in workloads:
        if d["kind"] == "StatefulSet":
            svc = services.get(d["spec"].get("serviceName"))
            if not svc or svc["spec"].get("clusterIP") != "None":
                problems.append("%s: serviceName %r is not a headless Service" % (where(d), d["spec"].get("serviceName")))
    if not workloads:
        problems.append("no workloads rendered")
    return problems


def check_workload(d, at, configmaps):
    problems = []
    spec = pod_spec(d)
    labels = d["spec"]["template"].get("metadata", {}).get("labels", {})
    if d["kind"] != "Job":
        wanted = d["spec"].get("selector", {}).get("matchLabels", {})
        if not wanted or any(labels.get(k) != v for k, v in wanted.items()):
            problems.append("%s: selector %r does not match its pods' labels %r" % (at, wanted, labels))
    volumes = {v["name"]: v for v in spec.get("volumes", [])}
    volumes.update({t["metadata"]["name"]: {"pvc": True} for t in d["spec"].get("volumeClaimTemplates", [])})
    for v in volumes.values():
        if "configMap" in v and v["configMap"]["name"] not in configmaps:
            problems.append("%s: volume from unknown ConfigMap %s" % (at, v["configMap"]["name"]))
    names = {c["name"] for c in containers(d)}
    profile_rendered_into = set()
    for c in containers(d):
        cat = "%s container %s" % (at, c["name"])
        env = {e["name"] for e in c.get("env", [])}
        for e in c.get("envFrom", []):
            ref = e.get("configMapRef", {}).get("name")
            if ref is not None and ref not in configmaps:
                problems.append("%s: envFrom unknown ConfigMap %s" % (cat, ref))
            env |= set(configmaps.get(ref, {}))
        for e in c.get("env", []):
            field = e.get("valueFrom", {}).get("resourceFieldRef")
            if field and field.get("containerName", c["name"]) not in names:
                problems.append("%s: resourceFieldRef names unknown container %s" % (cat, field["containerName"]))
            ref = e.get("valueFrom", {}).get("configMapKeyRef")
            if ref and ref.get("key") not in configmaps.get(ref.get("name"), {}):
                problems.append("%s: configMapKeyRef %s/%s does not exist" % (cat, ref.get("name"), ref.get("key")))
        # Kubernetes leaves an undefined $(VAR) as it is, silently: every one must be defined.
        implicit = {"HOSTNAME", "JOB_COMPLETION_INDEX"} if d["kind"] == "Job" else {"HOSTNAME"}
        for word in c.get("command", []) + c.get("args", []):
            for var in re.findall(r"\$\(([A-Za-z_][A-Za-z0-9_]*)\)", word):
                if var not in env and var not in implicit:
                    problems.append("%s: $(%s) is not defined" % (cat, var))
        mounts = {m["mountPath"]: m["name"] for m in c.get("volumeMounts", [])}
        for name in mounts.values():
            if name not in volumes:
                problems.append("%s: mounts unknown volume %s" % (cat, name))
        program = " ".join(c.get("command", []))
        if PROFILE_RENDERER in program:
            profile_rendered_into.add(volume_of(mounts, profile_path(c, configmaps)))
        if re.search(r"\bhopsweep(-coordinator|-worker)?\b", program) and PROFILE_RENDERER not in program:
            path = profile_path(c, configmaps)
            if not path:
                problems.append("%s: runs hopsweep without HOPSWEEP_DDS_PROFILE (Fast DDS defaults send multicast)" % cat)
            elif volume_of(mounts, path) not in profile_rendered_into or volume_of(mounts, path) is None:
                problems.append("%s: its profile %s is not on a volume that an init container renders" % (cat, path))
    return problems


def profile_path(c, configmaps):
    for e in c.get("env", []):
        if e["name"] == "HOPSWEEP_DDS_PROFILE":
            return e.get("value")
    for e in c.get("envFrom", []):
        data = configmaps.get(e.get("configMapRef", {}).get("name"), {})
        if "HOPSWEEP_DDS_PROFILE" in data:
            return data["HOPSWEEP_DDS_PROFILE"]
    return None


def volume_of(mounts, path):
    for mount, name in mounts.items():
        if path and path.startswith(mount.rstrip("/") + "/"):
            return name
    return None


def check_service(s, at, workloads):
    selector = s.get("spec", {}).get("selector", {})
    pods = [d for d in workloads
            if selector and all(d["spec"]["template"].get("metadata", {}).get("labels", {}).get(k) == v
                                for k, v in selector.items())]
    if not pods:
        return ["%s: selector %r matches no pods" % (at, selector)]
    ports = {(p.get("containerPort"), p.get("protocol", "TCP"))
             for d in pods for c in containers(d) for p in c.get("ports", [])}
    return ["%s: port %s/%s is no container's port" % (at, p.get("targetPort", p["port"]), p.get("protocol", "TCP"))
            for p in s["spec"].get("ports", [])
            if (p.get("targetPort", p["port"]), p.get("protocol", "TCP")) not in ports]


def main(argv):
    if len(argv) in (3, 4) and argv[1] == "--render":
        docs = render(argv[2])
        if len(argv) == 4:  # the rendered documents, as kubectl kustomize would print them
            with open(argv[3], "w") as f:
                yaml.safe_dump_all(docs, f)
    elif len(argv) == 2:
        with open(argv[1]) as f:
            docs = [d for d in yaml.safe_load_all(f) if d]
    else:
        print(__doc__, file=sys.stderr)
        return 2
    problems = check(docs)
    for p in problems:
        print("k8s_check: " + p)
    kinds = sorted("%s/%s" % (d.get("kind"), d.get("metadata", {}).get("name")) for d in docs)
    print("k8s_check: %d resources (%s): %s" % (len(docs), ", ".join(kinds), "ok" if not problems else "%d problems" % len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
