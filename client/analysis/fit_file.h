#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include "client/analysis/surface_fit.h"
#include "core/model/params.h"
#include "core/model/user_error.h"

// The fit file ("format": "hopsweep-fit", version 1): what `hopsweep fit --out` writes and
// `predict`, `plot` and `report` read. One JSON object; the fit is always against the
// prefactor-free theta_an = (m g h_d / (k L^2))^(1/4), h_d = h - L. Residuals are relative,
// (theta_num - theta_fit) / theta_num (positive when the fit is low, like the paper's s).

namespace hopsweep::analysis {

// A missing, malformed or wrong-format fit file; the message names the file and what is wrong.
class FitFileError : public UserError {
 public:
  using UserError::UserError;
};

inline constexpr int kFitFileVersion = 1;

struct FitCoefficient {
  std::string name;
  double value = 0;
  double stderr_value = 0;
};

struct FitResidual {
  model::ModelKind model = model::ModelKind::kFull;  // the cell's physics (named in the file)
  double m = 0, k = 0, L = 0, h = 0;  // kg, N/m, m, m
  double theta_num_deg = 0, theta_fit_deg = 0, relative = 0;
};

struct FitFileSurface {
  CorrectionSurface surface;
  std::string physics_model;
  double lambda = 0;
  std::string lambda_chosen_by;  // gcv | given
  double gcv_score = 0, effective_dof = 0, loo_rms_relative = 0;
};

enum class FitModel { kGlobal, kPowerLaw, kSurface };
std::string_view Name(FitModel model);  // global | powerlaw | surface
std::optional<FitModel> ParseFitModel(std::string_view name);

struct FitFile {
  FitModel fit = FitModel::kGlobal;
  std::string sweep_id, database, solver = "spqr", against = "prefactor_free";
  long cells = 0;
  std::vector<FitCoefficient> coefficients;  // global: c; powerlaw: log_C, alpha_m, ...
  std::vector<std::string> dropped_terms;
  std::optional<FitFileSurface> surface;     // only for "surface"
  std::vector<FitResidual> residuals;
  double rms_relative_residual = 0, max_abs_relative_residual = 0;
};

nlohmann::ordered_json ToJson(const FitFile& file);
FitFile FitFileFromJson(const nlohmann::json& json, const std::string& origin);  // throws FitFileError
void WriteFitFile(const std::string& path, const FitFile& file);                  // throws FitFileError
FitFile ReadFitFile(const std::string& path);                                     // throws FitFileError

struct PredictInput {
  double m_kg = 10.0, k_N_per_m = 10000.0, L_m = 0.5, h_m = 0.57, g_m_per_s2 = 9.81;
  double km_Nm_per_A = 0.04, ge_rad_per_m = 50.0, r_ohm = 4.0;  // used by power laws with motor terms
};

struct Prediction {
  double theta0_deg = 0;     // fitted optimum
  double theta_an_deg = 0;   // prefactor-free
  double factor = 0;         // theta0 / theta_an
};

// The fit's theta0,opt at a point. Throws model::ValidationError for h <= L, or (surface) a
// coordinate outside its axis' node range, naming the field, the value and the range.
Prediction Predict(const FitFile& file, const PredictInput& input);

}  // namespace hopsweep::analysis
