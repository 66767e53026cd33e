#pragma once

#include <map>
#include <optional>

#include "core/model/gait_solver.h"

// Warm starts for gait solves along a line of one parameter (theta0, or h): remembers the
// x_dot0 of every solved gait and predicts the next by the cubic through the four nearest
// (fewer while fewer are known). x_dot0(theta0) is smooth: 0.5 deg apart, a cubic predicts to
// ~1e-8 relative where a line predicts to ~1e-4, close enough that the linearised Newton step
// ends the solve after its first integration. That step needs the residual's curvature, which
// a solve measures only when it takes two integrations: the guess carries the curvature of the
// nearest gait that measured one, if that gait is among the kCurvatureReach nearest, so about
// one solve in kCurvatureReach + 1 measures it afresh.

namespace hopsweep::model {

inline constexpr int kWarmStartPoints = 6;  // a quintic
inline constexpr int kCurvatureReach = 10;

class WarmStart {
 public:
  // measured_curvature: Sample::stats.measured_curvature (0: this solve did not measure it).
  void Remember(double key, double apex_speed_m_per_s, double measured_curvature = 0.0);
  std::optional<GaitGuess> Guess(double key) const;

 private:
  struct Solved {
    double apex_speed_m_per_s;
    double measured_curvature;
  };
  std::map<double, Solved> solved_;
};

}  // namespace hopsweep::model
