#include "client/analysis/fit_file.h"

#include <fstream>

#include "client/analysis/fits.h"
#include "core/model/analytic.h"
#include "core/model/units.h"
#include "core/model/validation_error.h"
#include "core/model/enum_names.h"

namespace hopsweep::analysis {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

const json& Field(const json& j, const char* key, json::value_t type, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw FitFileError(where + ": missing key \"" + key + "\"");
  const json& v = j.at(key);
  const bool number = type == json::value_t::number_float;
  if (number ? !v.is_number() : v.type() != type) {
    throw FitFileError(where + ": \"" + key + "\" has the wrong type (" + v.type_name() + ")");
  }
  return v;
}

double Number(const json& j, const char* key, const std::string& where) {
  return Field(j, key, json::value_t::number_float, where).get<double>();
}
std::string String(const json& j, const char* key, const std::string& where) {
  return Field(j, key, json::value_t::string, where).get<std::string>();
}
const json& Array(const json& j, const char* key, const std::string& where) {
  return Field(j, key, json::value_t::array, where);
}

FitFileSurface SurfaceFromJson(const json& s, const std::string& where) {
  FitFileSurface out;
  long nodes = 1;
  for (const json& a : Array(s, "axes", where)) {
    SurfaceAxis axis;
    axis.name = String(a, "name", where + ": surface axis");
    const auto it = std::find(kSurfaceAxisNames.begin(), kSurfaceAxisNames.end(), axis.name);
    if (it == kSurfaceAxisNames.end()) throw FitFileError(where + ": unknown surface axis \"" + axis.name + "\" (m|k|L|h|km|ge|r)");
    axis.index = static_cast<int>(it - kSurfaceAxisNames.begin());
    for (const json& v : Array(a, "nodes", where + ": axis " + axis.name)) {
      if (!v.is_number()) throw FitFileError(where + ": axis " + axis.name + " has a non-numeric node");
      axis.nodes.push_back(v.get<double>());
    }
    if (axis.nodes.size() < 2 || std::adjacent_find(axis.nodes.begin(), axis.nodes.end(), std::greater_equal<>()) != axis.nodes.end()) {
      throw FitFileError(where + ": axis " + axis.name + " needs at least 2 strictly increasing nodes");
    }
    nodes *= static_cast<long>(axis.nodes.size());
    out.surface.axes.push_back(std::move(axis));
  }
  for (const json& v : Array(s, "correction", where)) {
    if (!v.is_number()) throw FitFileError(where + ": non-numeric correction factor");
    out.surface.correction.push_back(v.get<double>());
  }
  if (static_cast<long>(out.surface.correction.size()) != nodes) {
    throw FitFileError(where + ": " + std::to_string(out.surface.correction.size()) + " correction factors for " +
                       std::to_string(nodes) + " nodes");
  }
  out.physics_model = String(s, "physics_model", where);
  out.lambda = Number(s, "lambda", where);
  out.lambda_chosen_by = String(s, "lambda_chosen_by", where);
  out.gcv_score = Number(s, "gcv_score", where);
  out.effective_dof = Number(s, "effective_dof", where);
  out.loo_rms_relative = Number(s, "loo_rms_relative", where);
  return out;
}

}  // namespace

ordered_json ToJson(const FitFile& f) {
  ordered_json j = {{"format", "hopsweep-fit"}, {"version", kFitFileVersion}, {"fit", std::string(Name(f.fit))},
                    {"sweep_id", f.sweep_id}, {"database", f.database}, {"solver", f.solver},
                    {"against", f.against}, {"cells", f.cells}};
  j["coefficients"] = ordered_json::array();
  for (const FitCoefficient& c : f.coefficients) {
    j["coefficients"].push_back({{"name", c.name}, {"value", c.value}, {"stderr", c.stderr_value}});
  }
  j["dropped_terms"] = f.dropped_terms;
  if (f.surface) {
    ordered_json axes = ordered_json::array();
    for (const SurfaceAxis& a : f.surface->surface.axes) axes.push_back({{"name", a.name}, {"nodes", a.nodes}});
    j["surface"] = {{"axes", axes}, {"physics_model", f.surface->physics_model},
                    {"correction", f.surface->surface.correction}, {"lambda", f.surface->lambda},
                    {"lambda_chosen_by", f.surface->lambda_chosen_by}, {"gcv_score", f.surface->gcv_score},
                    {"effective_dof", f.surface->effective_dof}, {"loo_rms_relative", f.surface->loo_rms_relative}};
  }
  j["residuals"] = ordered_json::array();
  for (const FitResidual& r : f.residuals) {
    j["residuals"].push_back({{"model", std::string(model::Name(r.model))}, {"m", r.m}, {"k", r.k}, {"L", r.L}, {"h", r.h},
                              {"theta_num_deg", r.theta_num_deg}, {"theta_fit_deg", r.theta_fit_deg},
                              {"relative", r.relative}});
  }
  j["rms_relative_residual"] = f.rms_relative_residual;
  j["max_abs_relative_residual"] = f.max_abs_relative_residual;
  return j;
}

namespace {
constexpr model::EnumNames<FitModel, 3> kFitModels = {{
    {FitModel::kGlobal, "global"},
    {FitModel::kPowerLaw, "powerlaw"},
    {FitModel::kSurface, "surface"},
}};
}  // namespace

std::string_view Name(FitModel model) { return model::NameIn(kFitModels, model); }
std::optional<FitModel> ParseFitModel(std::string_view name) { return model::ParseIn(kFitModels, name); }

FitFile FitFileFromJson(const json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("format") || j["format"] != "hopsweep-fit") {
    throw FitFileError(where + ": not a hopsweep fit file (\"format\" must be \"hopsweep-fit\")");
  }
  const double version = Number(j, "version", where);
  if (version != kFitFileVersion) {
    throw FitFileError(where + ": fit file version " + j["version"].dump() + ", this hopsweep reads version " +
                       std::to_string(kFitFileVersion));
  }
  FitFile f;
  const std::string fit = String(j, "fit", where);
  const std::optional<FitModel> model = ParseFitModel(fit);
  if (!model) throw FitFileError(where + ": unknown fit \"" + fit + "\" (global|powerlaw|surface)");
  f.fit = *model;
  f.against = String(j, "against", where);
  if (f.against != "prefactor_free") throw FitFileError(where + ": fit against \"" + f.against + "\", expected prefactor_free");
  f.sweep_id = String(j, "sweep_id", where);
  f.database = String(j, "database", where);
  f.solver = String(j, "solver", where);
  f.cells = static_cast<long>(Number(j, "cells", where));
  for (const json& c : Array(j, "coefficients", where)) {
    f.coefficients.push_back({String(c, "name", where + ": coefficient"), Number(c, "value", where + ": coefficient"),
                              Number(c, "stderr", where + ": coefficient")});
  }
  for (const json& d : Array(j, "dropped_terms", where)) f.dropped_terms.push_back(d.is_string() ? d.get<std::string>() : d.dump());
  if (f.fit == FitModel::kSurface) f.surface = SurfaceFromJson(Field(j, "surface", json::value_t::object, where), where + ": surface");
  if (f.fit != FitModel::kSurface && f.coefficients.empty()) throw FitFileError(where + ": a " + fit + " fit without coefficients");
  for (const FitCoefficient& c : f.coefficients) {
    const bool known = f.fit == FitModel::kGlobal ? c.name == "c"
                       : f.fit == FitModel::kPowerLaw && (c.name == "log_C" || c.name == "alpha_m" || c.name == "beta_k" ||
                                                 c.name == "gamma_h_d" || c.name == "delta_L" ||
                                                 c.name == "epsilon_km" || c.name == "zeta_ge" || c.name == "eta_r");
    if (!known) throw FitFileError(where + ": coefficient \"" + c.name + "\" does not belong to a " + fit + " fit");
  }
  for (const json& r : Array(j, "residuals", where)) {
    const std::string w = where + ": residual";
    const std::string physics = String(r, "model", w);
    const std::optional<model::ModelKind> kind = model::ParseModelKind(physics);
    if (!kind) throw FitFileError(w + ": unknown model \"" + physics + "\" (slip|full)");
    f.residuals.push_back({*kind, Number(r, "m", w), Number(r, "k", w), Number(r, "L", w), Number(r, "h", w),
                           Number(r, "theta_num_deg", w), Number(r, "theta_fit_deg", w), Number(r, "relative", w)});
  }
  f.rms_relative_residual = Number(j, "rms_relative_residual", where);
  f.max_abs_relative_residual = Number(j, "max_abs_relative_residual", where);
  return f;
}

void WriteFitFile(const std::string& path, const FitFile& file) {
  std::ofstream out(path);
  out << ToJson(file).dump(2) << "\n";
  out.close();
  if (!out) throw FitFileError("cannot write the fit file " + path);
}

FitFile ReadFitFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FitFileError("cannot read the fit file " + path);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw FitFileError(path + ": not valid JSON (" + e.what() + ")");
  }
  return FitFileFromJson(j, path);
}

Prediction Predict(const FitFile& f, const PredictInput& in) {
  model::RobotParams robot;
  robot.mass_kg = in.m_kg;
  robot.stiffness_N_per_m = in.k_N_per_m;
  robot.leg_length_m = in.L_m;
  robot.gravity_m_per_s2 = in.g_m_per_s2;
  const std::optional<double> prefactor_free = model::PrefactorFreeOptimum(robot, in.h_m);
  if (!prefactor_free) {  // none unless h_d = h - L > 0
    throw model::ValidationError("h", in.h_m, "> L = " + std::to_string(in.L_m) + " m (h_d = h - L must be positive)");
  }
  const double theta_an = *prefactor_free;
  const double h_d = in.h_m - in.L_m;
  double theta = 0;
  if (f.fit == FitModel::kSurface) {
    theta = Evaluate(f.surface->surface, {in.m_kg, in.k_N_per_m, in.L_m, in.h_m, in.km_Nm_per_A,
                                          in.ge_rad_per_m, in.r_ohm}) * theta_an;
  } else {
    Fit fit;
    for (const FitCoefficient& c : f.coefficients) {
      fit.names.push_back(c.name);
      fit.values.push_back(c.value);
    }
    theta = analysis::Predict(fit, {0.0, theta_an, in.m_kg, in.k_N_per_m, h_d, in.L_m, in.km_Nm_per_A,
                                    in.ge_rad_per_m, in.r_ohm});
  }
  return {theta / model::kDegToRad, theta_an / model::kDegToRad, theta / theta_an};
}

}  // namespace hopsweep::analysis
