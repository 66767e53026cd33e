#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "client/analysis/cell_optima.h"

// The errors of the paper's formulas theta0,opt = c (m g h_d / (k L^2))^(1/4) against every
// cell's numeric optimum, as the paper's Table 1 gives them: s = 100 (theta_num - theta_formula)
// / theta_num, in %, with its mean, spread and largest |s| per formula over groups of cells.
// What `hopsweep errors` prints and the report shows.

namespace hopsweep::analysis {

struct ErrorFormula {
  std::string name;  // prefactor_free | eq40 | eq41 | consistent | fitted
  double factor;     // its prefactor c
};

struct FormulaError {
  double theta_deg;  // the formula's theta0,opt
  double s_percent;  // 100 (theta_num - theta_deg) / theta_num
};

// One cell: one FormulaError per formula, in ErrorTable::formulas order; none when the formulas
// do not apply (h <= L, or the motor holds the optimum at theta0,crit).
struct CellErrors {
  std::vector<FormulaError> formulas;
};

// s over a group's cells, %: its mean, spread (population standard deviation) and max |s|.
struct ErrorStatistics {
  double mean = 0, spread = 0, max_abs = 0;
};

struct ErrorGroup {
  std::string name;   // "all", or "COLUMN=VALUE" (the value as analysis::CellText gives it)
  std::size_t cells = 0;
  std::vector<ErrorStatistics> formulas;  // ErrorTable::formulas order
};

struct ErrorTable {
  // The paper's prefactor-free form, its Eq. (40) and Eq. (41), the consistent re-derivation,
  // and (with two cells or more) the global factor fitted to these cells.
  std::vector<ErrorFormula> formulas;
  std::vector<CellErrors> cells;     // one per optimum, in the optima's order
  std::vector<ErrorGroup> groups;    // cells the formulas apply to, ordered by group name
};

// The errors of every optimum; with a cell column `by`, one group per value of it, else (or for
// a name that is not a cell column) the one group "all". Throws FitError when the fitted factor
// cannot be determined.
ErrorTable ComputeErrors(const std::vector<CellOptimum>& optima, const std::string& by);

}  // namespace hopsweep::analysis
