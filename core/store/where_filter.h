#pragma once

#include <string>
#include <vector>

#include "core/store/results_store.h"

#include "core/model/user_error.h"

// The --where filter of `hopsweep query`: a small boolean language over result columns,
//   ehat < 6 and (model = 'full' or theta0_deg >= 20) and not status = 'falls'
// compiled to SQL with every literal bound as a parameter and every name checked against the
// known columns, so a filter can never inject SQL. Throws FilterError naming the offending
// token and what was expected.

namespace hopsweep::store {

class FilterError : public UserError {
 public:
  using UserError::UserError;
};

// A filter is at most this long and nests at most this deep ('not' and '(' each a level): far
// beyond any filter a person writes, and a bound on what a remote query can cost to compile.
inline constexpr std::size_t kMaxFilterLength = 4096;
inline constexpr int kMaxFilterNesting = 64;
// Each comparison is a bound value and a few parser and VDBE steps: far beyond any real filter,
// and small enough that every accepted filter prepares and runs.
inline constexpr int kMaxFilterComparisons = 256;

// columns: the names a filter may use (ResultsStore::QueryColumns()).
SqlFilter CompileFilter(const std::string& expression, const std::vector<std::string>& columns);

}  // namespace hopsweep::store
