#pragma once

#include <string>
#include <vector>

#include "client/analysis/cell_optima.h"
#include "client/report/report_data.h"

// The report's tables, each rendered from analysis structs: the sweep's summary, the per-cell
// optima (also optima.csv), the errors of the paper's formulas with their summaries (also
// errors.csv) and the correction-factor fits.

namespace hopsweep::client::report {

// The sweep's id, name, state and counts, and its spec.
std::string SummarySection(const ReportData& data);

// optima.csv: one row per cell, 10 significant digits.
std::string OptimaCsv(const std::vector<analysis::CellOptimum>& optima);
std::string OptimaSection(const std::vector<analysis::CellOptimum>& optima);

// The errors table and its summary of s (also by h when the cells have several heights);
// `csv` receives errors.csv (empty when the errors cannot be computed).
std::string ErrorsSection(const std::vector<analysis::CellOptimum>& optima, std::string& csv);

// The global factor and power-law fits, as `hopsweep fit` computes them.
std::string FitsSection(const std::vector<analysis::CellOptimum>& optima);

}  // namespace hopsweep::client::report
