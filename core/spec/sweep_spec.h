#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/params.h"

// A sweep spec: a named grid of hopper parameters, read from a TOML file (docs/sweep-spec.md).
// The grid is never materialised: each axis keeps its own values and a point is decoded from
// its index in mixed radix, theta0 fastest, so consecutive indices walk one theta0 line of a
// cell (which lets a worker warm-start its gait solves along the line).

namespace hopsweep::spec {

// One parameter a point can vary; the axis order below is also the decoding order
// (first = slowest).
enum class AxisParam {
  kModel, kTouchdown, kRow, kMotor,  // categorical / set axes
  kMass, kStiffness, kLegLength, kBodyInertia, kLegInertia, kDamping, kGravity, kApexHeight,
  kTheta0,
};

// A set axis value: several parameters at once (a Table 1 row, a motor).
struct ParamSet {
  std::vector<std::pair<AxisParam, double>> numbers;    // robot values for kRow
  model::MotorParams motor;                             // for kMotor
};

struct Axis {
  AxisParam param;
  std::string name;            // spec key, e.g. "robot.h", "model", "motor"
  std::vector<double> values;  // numeric axes (theta0 in degrees, as written)
  std::vector<std::string> labels;   // kModel / kTouchdown values
  std::vector<ParamSet> sets;        // kRow / kMotor values
  std::size_t size() const;
};

// `theta0 = "optimize"`: each cell is one point, whose optimum a worker searches for directly
// (a coarse scan, then Brent; the motor constraint respected), storing every sample it took.
struct AdaptiveTheta0 {
  double from_deg = 5.0;        // search range
  double to_deg = 35.0;
  double tol_deg = 0.01;        // theta0,opt to about this
  double scan_step_deg = 7.5;   // the bracketing scan (tests/bench/adaptive_bench: 3x fewer samples than a grid)
  // Also locate the self-stable set and the cheapest stable gait ([solver] stability must be on):
  // the search's extra samples near |lambda| = 1 are stored with the others.
  bool stable = false;
};

struct SweepSpec {
  std::string name;
  std::string source;       // file name for messages
  std::string text;         // the TOML as given: what is sent to workers and stored
  model::HopperParams base;      // values of every parameter that is not on an axis
  model::GaitParams base_gait;   // idem (theta0 in radians)
  std::vector<Axis> axes;        // only the axes with more than one value... or any given
  std::optional<AdaptiveTheta0> optimize;  // set: no theta0 axis, one point per cell
  // [verify] fraction: the share of jobs computed a second time by another worker and compared
  // bit for bit (0 to 1; 0, the default, verifies none). Which jobs: spec::IsVerifiedJob.
  double verify_fraction = 0.0;
  std::uint64_t total_points = 0;
};

struct Point {
  model::HopperParams params;
  model::GaitParams gait;
  std::uint64_t cell = 0;  // index of the theta0 line the point lies on
};

// The largest grid any limit may allow: the coordinator's bookkeeping is sized for it (16 bytes
// per ~2048-point job) and the store for it (~100 bytes per point: 10^9 points is ~100 GB).
inline constexpr std::uint64_t kMaxPointsEver = 1'000'000'000;

// The largest spec text anyone accepts, in bytes: the coordinator at submit, the CLI before it
// sends, and every worker before it parses an assignment (one constant, so a spec the
// coordinator takes is never one its workers refuse). A grid of every axis at its cap still
// fits: a spec is parameters and ranges, not data.
inline constexpr std::size_t kMaxSpecBytes = std::size_t{1} << 20;

struct SpecLimits {
  // A spec whose grid has more points than this is rejected (plan/run/submit --max-points).
  std::uint64_t max_points = kMaxPointsEver;
  // No single axis may list more values than this (each axis is kept in memory).
  std::uint64_t max_axis_values = 1'000'000;
  // Accept a [design] table (core/design reads it; the sweep parser leaves it alone). Off, a
  // spec with one is refused: a design is run by `hopsweep design`, not as one sweep.
  bool design_section = false;
};

// Parses and validates; throws SpecError naming file, line, key, value and reason.
SweepSpec ParseSpec(const std::string& text, const std::string& source, const SpecLimits& limits);
SweepSpec LoadSpecFile(const std::string& path, const SpecLimits& limits);

// Decodes point `index` (0 <= index < total_points).
Point PointAt(const SweepSpec& spec, std::uint64_t index);

// Number of theta0 values per cell (the innermost radix); 1 when theta0 is fixed.
std::uint64_t Theta0Count(const SweepSpec& spec);

// Moves `point`, a point of cell index / Theta0Count(spec), to point `index` of the same cell:
// only theta0 changes. Needs Theta0Count(spec) > 1.
void MoveAlongLine(const SweepSpec& spec, std::uint64_t index, Point& point);

}  // namespace hopsweep::spec
