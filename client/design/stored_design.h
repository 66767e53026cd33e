#pragma once

#include <string>

#include "client/design/design_search.h"
#include "core/store/results_store.h"

// A design stored in a results database (table designs), its search replayed on its stored
// evaluations only: the search is deterministic, so it asks for the same designs in the same
// order, and each is read back from its adaptive sweep (found by its exact spec text).

namespace hopsweep::design {

struct StoredDesign {
  store::DesignRow row;
  DesignSpec spec;
  DesignRun run;
};

// Throws std::runtime_error naming the design when it is not in the store, or when an evaluation
// its search needs is not stored (the design was interrupted: run it again to resume it).
StoredDesign LoadStoredDesign(store::ResultsStore& store, const std::string& id);

}  // namespace hopsweep::design
