#include "client/design/stored_design.h"

#include <stdexcept>

#include "client/design/stored_evaluation.h"

namespace hopsweep::design {

StoredDesign LoadStoredDesign(store::ResultsStore& store, const std::string& id) {
  std::optional<store::DesignRow> row = store.Design(id);
  if (!row) throw std::runtime_error("design " + id + ": not in " + store.path() + " (hopsweep design SPEC --db FILE makes one)");
  StoredDesign d{*row, ParseDesignSpec(row->spec_text, id), {}};
  d.run = SearchDesign(d.spec, [&](const std::vector<std::vector<double>>& designs) {
    std::vector<Evaluation> batch;
    for (const std::vector<double>& x : designs) {
      const std::optional<std::string> sweep = StoredEvaluationSweep(d.spec, store, x);
      if (!sweep) {
        throw std::runtime_error("design " + id + " is not finished: an evaluation it needs is not stored; "
                                 "run `hopsweep design SPEC --db " + store.path() + "` again to resume it");
      }
      batch.push_back(StoredEvaluation(d.spec, store, *sweep, x));
    }
    return batch;
  });
  return d;
}

}  // namespace hopsweep::design
