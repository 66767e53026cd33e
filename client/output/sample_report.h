#pragma once

#include "client/output/report.h"
#include "core/model/params.h"
#include "core/model/sample.h"

// The fields of one sample as `hopsweep sample` prints them. JSON keys are SI, angles in
// degrees; they are also the column names of sweep query results.

namespace hopsweep::client {

void AddInputs(Report& report, const model::HopperParams& params, double apex_height_m,
               std::optional<double> theta0_deg);
void AddSample(Report& report, const model::HopperParams& params, const model::Sample& sample);

}  // namespace hopsweep::client
