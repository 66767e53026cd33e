#pragma once

#include <cmath>

namespace hopsweep::model {

// sin and cos of a leg angle, for the stance right-hand side: called ~400 times a sample, where
// the C library's sincos (its range reduction for any argument, its error handling) was 15 % of
// a warm sample's time. A stance's angle stays within (-pi/2, pi/2) (the fall guard stops it at
// cos = 0), so a reduction to [-pi/4, pi/4] by one subtraction of pi/2 (in two parts, so the
// reduced angle is exact to ~1e-32 rad) and Taylor series there suffice: the first dropped terms,
// x^19/19! and x^20/20! at pi/4, are below 1e-19, so the result is within ~2 ulp of the true
// value (the library's is within 1; an integration at rtol 1e-10 cannot tell them apart).
// Outside that range the library's functions are used.
struct SinCos {
  double sin;
  double cos;
};

namespace stance_trig_detail {

constexpr double kPiOver4 = 0.78539816339744830962;
constexpr double kPiOver2 = 1.57079632679489661923;
// pi/2 = kPiOver2High + kPiOver2Low to twice double precision (kPiOver2High is pi/2 rounded).
constexpr double kPiOver2High = 1.57079632679489655800e+00;
constexpr double kPiOver2Low = 6.12323399573676603587e-17;

// Taylor series in z = x^2, Estrin's scheme so the chain of dependent multiplications is short.
inline double SinSeries(double x) {
  const double z = x * x;
  const double z2 = z * z;
  const double z4 = z2 * z2;
  // Coefficients of x^(2k+1): (-1)^k / (2k+1)!, k = 1..8.
  constexpr double s1 = -1.0 / 6.0, s2 = 1.0 / 120.0, s3 = -1.0 / 5040.0, s4 = 1.0 / 362880.0,
                   s5 = -1.0 / 39916800.0, s6 = 1.0 / 6227020800.0, s7 = -1.0 / 1307674368000.0,
                   s8 = 1.0 / 355687428096000.0;
  const double low = (s1 + s2 * z) + z2 * (s3 + s4 * z);
  const double high = (s5 + s6 * z) + z2 * (s7 + s8 * z);
  return x + x * z * (low + z4 * high);
}

inline double CosSeries(double x) {
  const double z = x * x;
  const double z2 = z * z;
  const double z4 = z2 * z2;
  // Coefficients of x^(2k): (-1)^k / (2k)!, k = 2..9 (k = 1 is the -z/2 below).
  constexpr double c2 = 1.0 / 24.0, c3 = -1.0 / 720.0, c4 = 1.0 / 40320.0,
                   c5 = -1.0 / 3628800.0, c6 = 1.0 / 479001600.0, c7 = -1.0 / 87178291200.0,
                   c8 = 1.0 / 20922789888000.0, c9 = -1.0 / 6402373705728000.0;
  const double low = (c2 + c3 * z) + z2 * (c4 + c5 * z);
  const double high = (c6 + c7 * z) + z2 * (c8 + c9 * z);
  return (1.0 - 0.5 * z) + z2 * (low + z4 * high);
}

}  // namespace stance_trig_detail

inline SinCos StanceSinCos(double theta) {
  using namespace stance_trig_detail;
  if (std::fabs(theta) <= kPiOver4) return {SinSeries(theta), CosSeries(theta)};
  if (std::fabs(theta) < kPiOver2) {
    // theta = +-pi/2 - r: sin theta = +-cos r, cos theta = sin r.
    const double sign = theta > 0.0 ? 1.0 : -1.0;
    const double r = (sign * kPiOver2High - theta) + sign * kPiOver2Low;
    return {sign * CosSeries(r), sign * SinSeries(r)};
  }
  return {std::sin(theta), std::cos(theta)};
}

inline double StanceCos(double theta) {
  using namespace stance_trig_detail;
  if (std::fabs(theta) <= kPiOver4) return CosSeries(theta);
  if (std::fabs(theta) < kPiOver2) {
    const double sign = theta > 0.0 ? 1.0 : -1.0;
    return sign * SinSeries((sign * kPiOver2High - theta) + sign * kPiOver2Low);
  }
  return std::cos(theta);
}

}  // namespace hopsweep::model
