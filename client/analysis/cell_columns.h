#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/param_fields.h"
#include "core/model/params.h"

// The parameter columns of a cell (a theta0 line: every parameter but theta0), read from the
// one parameter table (core/model/param_fields.h), and a cell's values in them as the outputs
// show them.

namespace hopsweep::analysis {

// A cell's parameters: everything but theta0 (the apex height h is the gait's).
struct CellParams {
  model::HopperParams params;
  double apex_height_m = 0;  // h, m
};

// Every per-cell field of model::ParamFields(), in its order.
const std::vector<const model::ParamField*>& CellFields();
// Their names.
const std::vector<std::string>& CellColumns();
// The cell field named `name`, or nullptr (theta0_deg and outputs are not cell columns).
const model::ParamField* FindCellField(std::string_view name);

// The columns that describe a cell's robot: every cell column but the touchdown mode and the
// solver's settings (those are in `hopsweep query`'s rows). What the optimum table lists and
// `optimum --by` may group by.
std::vector<std::string> RobotColumns();

// The motor's columns (k_m, g_e, r, V_max): a robot with another motor is the same robot.
bool IsMotorColumn(std::string_view name);

model::ParamValue CellValue(const CellParams& cell, const model::ParamField& field);

// A cell value as the tables, legends and --by groups print it: numbers with 10 significant
// digits (%.10g), names as they are, "" for none (an unlimited motor's V_max).
std::string CellText(const CellParams& cell, const model::ParamField& field);
std::string CellText(const CellParams& cell, std::string_view column);  // a cell column's name

// A numeric cell column's number as CellText prints it (rounded to 10 significant digits), for
// the JSON and CSV rows that have always carried that number; nullopt for none or text.
std::optional<double> ShownNumber(const CellParams& cell, std::string_view column);

// A numeric cell column's stored value; nullopt for none or text.
std::optional<double> CellNumber(const CellParams& cell, std::string_view column);

// What orders cells in every table and figure: their CellText in CellColumns() order, each
// followed by '|' (so "10|" sorts after "10.5|"). Only an order: cells are identified by the
// store's cell id, never by their text.
std::string ListingKey(const CellParams& cell);

}  // namespace hopsweep::analysis
