#include "core/model/params.h"

#include <cmath>
#include <string>

#include "core/model/enum_names.h"
#include "core/model/validation_error.h"

namespace hopsweep::model {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr double kMinTolerance = 1e-14;
constexpr double kMaxTolerance = 1e-3;

void RequirePositive(const char* field, double value, const char* unit) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw ValidationError(field, value, std::string("a finite value > 0 ") + unit);
  }
}

void RequireNonNegative(const char* field, double value, const char* unit) {
  if (!std::isfinite(value) || value < 0.0) {
    throw ValidationError(field, value, std::string("a finite value >= 0 ") + unit);
  }
}

void RequireTolerance(const char* field, double value) {
  if (!std::isfinite(value) || value < kMinTolerance || value > kMaxTolerance) {
    throw ValidationError(field, value, "a value in [1e-14, 1e-3]");
  }
}

}  // namespace

void Validate(const HopperParams& params) {
  const RobotParams& robot = params.robot;
  RequirePositive("m", robot.mass_kg, "kg");
  RequirePositive("k", robot.stiffness_N_per_m, "N/m");
  RequirePositive("L", robot.leg_length_m, "m");
  RequirePositive("Ib", robot.body_inertia_kg_m2, "kg m^2");
  RequirePositive("Il", robot.leg_inertia_kg_m2, "kg m^2");
  RequireNonNegative("b", robot.damping_N_s_per_m, "N s/m");
  RequirePositive("g", robot.gravity_m_per_s2, "m/s^2");

  const MotorParams& motor = params.motor;
  RequirePositive("km", motor.torque_constant_Nm_per_A, "N m/A");
  RequirePositive("ge", motor.transmission_rad_per_m, "rad/m");
  RequireNonNegative("r", motor.resistance_ohm, "ohm");
  if (motor.max_voltage_V) RequirePositive("vmax", *motor.max_voltage_V, "V");

  RequireTolerance("rtol", params.solver.rtol);
  RequireTolerance("gait_tol", params.solver.gait_tol_rad);
}

void Validate(const HopperParams& params, const GaitParams& gait) {
  Validate(params);
  const double theta0 = gait.touchdown_angle_rad;
  if (!std::isfinite(theta0) || theta0 <= 0.0 || theta0 >= kMaxTouchdownAngleRad) {
    throw ValidationError("theta0", theta0 * kRadToDeg, "a value in (0, 80) deg");
  }
  const double touchdown_height_m = params.robot.leg_length_m * std::cos(theta0);
  const double h = gait.apex_height_m;
  if (!std::isfinite(h) || h <= touchdown_height_m) {
    throw ValidationError("h", h,
                          "a value > L cos(theta0) = " + std::to_string(touchdown_height_m) +
                              " m (no flight phase otherwise)");
  }
}

void ValidateApexHeight(const HopperParams& params, double apex_height_m) {
  Validate(params);
  const double lowest_m = params.robot.leg_length_m * std::cos(kMaxTouchdownAngleRad);
  if (!std::isfinite(apex_height_m) || apex_height_m <= lowest_m) {
    throw ValidationError("h", apex_height_m,
                          "a value > L cos(80 deg) = " + std::to_string(lowest_m) +
                              " m (no flight phase for any theta0 otherwise)");
  }
}

namespace {

constexpr EnumNames<ModelKind, 2> kModelKinds = {{{ModelKind::kSlip, "slip"}, {ModelKind::kFull, "full"}}};
constexpr EnumNames<TouchdownKind, 2> kTouchdownKinds = {{{TouchdownKind::kMatched, "matched"},
                                                          {TouchdownKind::kAtRest, "at_rest"}}};
constexpr EnumNames<IntegratorKind, 2> kIntegratorKinds = {{{IntegratorKind::kArkodeErk, "arkode_erk"},
                                                            {IntegratorKind::kCvodeAdams, "cvode_adams"}}};
constexpr EnumNames<GaitMethod, 2> kGaitMethods = {{{GaitMethod::kNewton, "newton"},
                                                    {GaitMethod::kBracketing, "bracketing"}}};

}  // namespace

std::string_view Name(ModelKind kind) { return NameIn(kModelKinds, kind); }
std::string_view Name(TouchdownKind kind) { return NameIn(kTouchdownKinds, kind); }
std::string_view Name(IntegratorKind kind) { return NameIn(kIntegratorKinds, kind); }
std::string_view Name(GaitMethod method) { return NameIn(kGaitMethods, method); }

std::optional<ModelKind> ParseModelKind(std::string_view name) { return ParseIn(kModelKinds, name); }
std::optional<TouchdownKind> ParseTouchdownKind(std::string_view name) { return ParseIn(kTouchdownKinds, name); }
std::optional<IntegratorKind> ParseIntegratorKind(std::string_view name) { return ParseIn(kIntegratorKinds, name); }
std::optional<GaitMethod> ParseGaitMethod(std::string_view name) { return ParseIn(kGaitMethods, name); }

}  // namespace hopsweep::model
