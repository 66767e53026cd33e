#pragma once

#include <functional>

#include "core/model/params.h"
#include "core/model/sample.h"
#include "core/model/sample_fields.h"
#include "core/model/warm_start.h"
#include "core/model/workspace.h"

// Samples along one theta0 line of a cell (all parameters but theta0), each gait solve
// warm-started from its solved neighbours: what the optimum searches (optimum.cc,
// stable_optimum.cc) evaluate.

namespace hopsweep::model {

class ThetaLine {
 public:
  ThetaLine(const HopperParams& params, double apex_height_m, Workspace& workspace,
            const std::function<void(double, const Sample&)>& observer)
      : params_(params),
        apex_height_m_(apex_height_m),
        workspace_(workspace),
        observer_(observer) {}

  Sample At(double theta0_rad) {
    const GaitParams gait{apex_height_m_, theta0_rad};
    Sample s = ComputeSample(params_, gait, workspace_, warm_.Guess(theta0_rad));
    ++count_;
    if (observer_) observer_(theta0_rad, s);
    if (HasGait(s)) warm_.Remember(theta0_rad, s.apex_speed_m_per_s, s.stats.measured_curvature);
    return s;
  }
  int count() const { return count_; }
  const HopperParams& params() const { return params_; }

 private:
  const HopperParams& params_;
  double apex_height_m_;
  Workspace& workspace_;
  const std::function<void(double, const Sample&)>& observer_;
  WarmStart warm_;
  int count_ = 0;
};

struct ScanPoint {
  double theta0_rad;
  Sample sample;
};

}  // namespace hopsweep::model
