#pragma once

#include <string>
#include <string_view>

#include "idl/identity.h"

// On a secured domain a worker is who its certificate says: the worker id it declares in its
// messages must be its identity's name, or begin with that name and a '/' (several processes of
// one identity, e.g. a Slurm array: "worker-b/node17-4242-1a2b"; hopsweep-worker picks such an
// id by default). So the scheduler's worker ids, which every holder check, adoption and lease
// uses, are ids of authenticated subjects: a worker cannot speak for another's jobs.
// (docs/security.md, "Workers are their certificates".)

namespace hopsweep::coordinator {

inline bool WorkerIdBelongsTo(std::string_view worker_id, const dds::PeerIdentity& sender) {
  const std::string_view name = sender.name;
  if (name.empty() || !worker_id.starts_with(name)) return false;
  return worker_id.size() == name.size() || worker_id[name.size()] == '/';
}

}  // namespace hopsweep::coordinator
