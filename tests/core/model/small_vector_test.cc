#include "core/model/small_vector.h"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <vector>

#include "core/model/stance_dynamics.h"
#include "core/model/sundials_handles.h"

// The project's N_Vector must give the serial vector's numbers to the bit (small_vector.h):
// every operation SUNDIALS can call is run on both, from the same data, and the results
// compared with memcmp -- no tolerance. The serial vector's fused and vector-array operations
// are off (its default), so the serial side computes what SUNDIALS's fallbacks do, which is
// what the integrators computed before the project vector existed.

namespace hopsweep::model {
namespace {

// A pair of vectors, one serial and one small, holding the same data.
struct Pair {
  UniqueVector serial;
  UniqueVector small;
};

class SmallVectorTest : public ::testing::TestWithParam<std::size_t> {
 protected:
  std::size_t n() const { return GetParam(); }

  // Values of mixed sign and magnitude, a zero when `with_zero` (for Inv/InvTest/MinQuotient).
  Pair Make(int seed, bool with_zero = false) {
    Pair p{UniqueVector(N_VNew_Serial(static_cast<sunindextype>(n()), context_.get())),
           UniqueVector(NewSmallVector(n(), context_.get()))};
    double* a = N_VGetArrayPointer(p.serial.get());
    double* b = N_VGetArrayPointer(p.small.get());
    for (std::size_t i = 0; i < n(); ++i) {
      const double v = (static_cast<double>((seed * 7919 + static_cast<int>(i) * 104729) % 2003) -
                        1001.0) / 97.0 * (i % 3 == 0 ? 1e-7 : 1.0 + 0.1 * seed);
      a[i] = b[i] = (with_zero && i == n() / 2) ? 0.0 : v;
    }
    return p;
  }

  static void ExpectSame(const Pair& p) {
    const sunindextype length = N_VGetLength(p.serial.get());
    ASSERT_EQ(length, N_VGetLength(p.small.get()));
    EXPECT_EQ(0, std::memcmp(N_VGetArrayPointer(p.serial.get()), N_VGetArrayPointer(p.small.get()),
                             sizeof(double) * static_cast<std::size_t>(length)));
  }
  static void ExpectSame(double a, double b) { EXPECT_EQ(0, std::memcmp(&a, &b, sizeof a)); }

  SundialsContext context_;
};

TEST_P(SmallVectorTest, LinearSumEveryCaseOfTheSerialVector) {
  // The serial vector's special cases: axpy (z aliasing x or y), sum, difference, Lin1, Lin2,
  // a (x + y) for a == b and a (x - y) for a == -b, and the general a x + b y.
  const double cases[][2] = {{1, 1},   {1, -1}, {-1, 1}, {-1, -1}, {2.5, 1},    {1, 0.3},
                             {-1, 0.7}, {3, -1}, {0.3, 0.3}, {0.3, -0.3}, {0.3, 0.7}, {0, 0}};
  for (const auto& c : cases) {
    for (int alias = 0; alias < 3; ++alias) {
      Pair x = Make(1), y = Make(2), z = Make(3);
      Pair& out = alias == 1 ? x : alias == 2 ? y : z;
      N_VLinearSum(c[0], x.serial.get(), c[1], y.serial.get(), out.serial.get());
      N_VLinearSum(c[0], x.small.get(), c[1], y.small.get(), out.small.get());
      ExpectSame(out);
    }
  }
}

TEST_P(SmallVectorTest, ElementwiseOperations) {
  for (double c : {1.0, -1.0, 0.37}) {
    Pair x = Make(1), z = Make(2);
    N_VScale(c, x.serial.get(), z.serial.get());
    N_VScale(c, x.small.get(), z.small.get());
    ExpectSame(z);
    N_VScale(c, x.serial.get(), x.serial.get());
    N_VScale(c, x.small.get(), x.small.get());
    ExpectSame(x);
  }
  using Binary = std::function<void(N_Vector, N_Vector, N_Vector)>;
  for (const Binary& op : {Binary(N_VProd), Binary(N_VDiv)}) {
    Pair x = Make(4), y = Make(5), z = Make(6);
    op(x.serial.get(), y.serial.get(), z.serial.get());
    op(x.small.get(), y.small.get(), z.small.get());
    ExpectSame(z);
  }
  using Unary = std::function<void(N_Vector, N_Vector)>;
  for (const Unary& op : {Unary(N_VAbs), Unary(N_VInv)}) {
    Pair x = Make(7), z = Make(8);
    op(x.serial.get(), z.serial.get());
    op(x.small.get(), z.small.get());
    ExpectSame(z);
  }
  Pair x = Make(9), z = Make(10);
  N_VAddConst(x.serial.get(), 0.125, z.serial.get());
  N_VAddConst(x.small.get(), 0.125, z.small.get());
  ExpectSame(z);
  N_VCompare(1.0, x.serial.get(), z.serial.get());
  N_VCompare(1.0, x.small.get(), z.small.get());
  ExpectSame(z);
  N_VConst(-2.5, z.serial.get());
  N_VConst(-2.5, z.small.get());
  ExpectSame(z);
  Pair with_zero = Make(11, true), inverse = Make(12);
  EXPECT_EQ(N_VInvTest(with_zero.serial.get(), inverse.serial.get()),
            N_VInvTest(with_zero.small.get(), inverse.small.get()));
  ExpectSame(inverse);
}

TEST_P(SmallVectorTest, Reductions) {
  Pair x = Make(1), w = Make(2), id = Make(3), zero = Make(4, true);
  ExpectSame(N_VDotProd(x.serial.get(), w.serial.get()), N_VDotProd(x.small.get(), w.small.get()));
  ExpectSame(N_VMaxNorm(x.serial.get()), N_VMaxNorm(x.small.get()));
  ExpectSame(N_VWrmsNorm(x.serial.get(), w.serial.get()), N_VWrmsNorm(x.small.get(), w.small.get()));
  ExpectSame(N_VWrmsNormMask(x.serial.get(), w.serial.get(), id.serial.get()),
             N_VWrmsNormMask(x.small.get(), w.small.get(), id.small.get()));
  ExpectSame(N_VMin(x.serial.get()), N_VMin(x.small.get()));
  ExpectSame(N_VWL2Norm(x.serial.get(), w.serial.get()), N_VWL2Norm(x.small.get(), w.small.get()));
  ExpectSame(N_VL1Norm(x.serial.get()), N_VL1Norm(x.small.get()));
  ExpectSame(N_VMinQuotient(x.serial.get(), zero.serial.get()),
             N_VMinQuotient(x.small.get(), zero.small.get()));
  Pair constraints = Make(5), mask = Make(6);
  double* cs = N_VGetArrayPointer(constraints.serial.get());
  double* cm = N_VGetArrayPointer(constraints.small.get());
  for (std::size_t i = 0; i < n(); ++i) cs[i] = cm[i] = static_cast<double>(i % 5) - 2.0;
  EXPECT_EQ(N_VConstrMask(constraints.serial.get(), x.serial.get(), mask.serial.get()),
            N_VConstrMask(constraints.small.get(), x.small.get(), mask.small.get()));
  ExpectSame(mask);
}

// The stage combinations of the ERK and Adams methods (up to 13 vectors), z among them or not,
// and past the 16 vectors the fused loop gathers on its stack.
TEST_P(SmallVectorTest, LinearCombinationAsTheFallbackComputesIt) {
  for (int nvec = 1; nvec <= 18; ++nvec) {
    for (int alias = -1; alias < nvec; ++alias) {
      std::vector<Pair> xs;
      for (int k = 0; k < nvec; ++k) xs.push_back(Make(k + 1));
      Pair z = Make(99);
      std::vector<double> c;
      std::vector<N_Vector> serial, small;
      for (int k = 0; k < nvec; ++k) {
        c.push_back(k == 0 && alias == 0 ? 1.0 : 0.1 * (k + 1) * (k % 2 ? -1.0 : 1.0));
        Pair& v = k == alias ? z : xs[static_cast<std::size_t>(k)];
        serial.push_back(v.serial.get());
        small.push_back(v.small.get());
      }
      N_VLinearCombination(nvec, c.data(), serial.data(), z.serial.get());
      N_VLinearCombination(nvec, c.data(), small.data(), z.small.get());
      ExpectSame(z);
    }
  }
}

TEST_P(SmallVectorTest, FusedAndVectorArrayOperations) {
  constexpr int kVectors = 3;
  std::vector<Pair> xs, ys, zs;
  for (int k = 0; k < kVectors; ++k) {
    xs.push_back(Make(k + 1));
    ys.push_back(Make(k + 11));
    zs.push_back(Make(k + 21));
  }
  auto side = [](std::vector<Pair>& v, bool small) {
    std::vector<N_Vector> out;
    for (Pair& p : v) out.push_back(small ? p.small.get() : p.serial.get());
    return out;
  };
  double a[kVectors] = {0.5, -1.0, 1.0};
  auto all_same = [&] {
    for (const Pair& z : zs) ExpectSame(z);
    for (const Pair& y : ys) ExpectSame(y);
  };
  for (bool small : {false, true}) {
    auto y = side(ys, small), z = side(zs, small);
    N_VScaleAddMulti(kVectors, a, small ? xs[0].small.get() : xs[0].serial.get(), y.data(),
                     z.data());
  }
  all_same();
  for (bool small : {false, true}) {  // in place: Y == Z
    auto y = side(ys, small);
    N_VScaleAddMulti(kVectors, a, small ? xs[1].small.get() : xs[1].serial.get(), y.data(),
                     y.data());
  }
  all_same();
  for (bool small : {false, true}) {
    auto x = side(xs, small), y = side(ys, small), z = side(zs, small);
    N_VLinearSumVectorArray(kVectors, 0.3, x.data(), 0.3, y.data(), z.data());
    N_VScaleVectorArray(kVectors, a, z.data(), z.data());
    double norms[kVectors];
    N_VWrmsNormVectorArray(kVectors, x.data(), y.data(), norms);
    N_VConst(norms[0] + norms[1] + norms[2], small ? zs[0].small.get() : zs[0].serial.get());
    double dots[kVectors];
    N_VDotProdMulti(kVectors, x[0], y.data(), dots);
    N_VConst(dots[0] - dots[1] + dots[2], small ? ys[0].small.get() : ys[0].serial.get());
  }
  all_same();
  for (bool small : {false, true}) {
    // Z[k] = sum_j a_j X[j][k], with the sums' terms from xs and zs and the results in ys.
    auto x = side(xs, small), z = side(zs, small), out = side(ys, small);
    N_Vector* terms[2] = {x.data(), z.data()};
    N_VLinearCombinationVectorArray(kVectors, 2, a, terms, out.data());
  }
  all_same();
}

TEST_P(SmallVectorTest, CloneKeepsLengthAndOperations) {
  UniqueVector v(NewSmallVector(n(), context_.get()));
  UniqueVector clone(N_VClone(v.get()));
  ASSERT_NE(clone, nullptr);
  EXPECT_EQ(N_VGetLength(clone.get()), static_cast<sunindextype>(n()));
  EXPECT_EQ(N_VGetVectorID(clone.get()), SUNDIALS_NVEC_CUSTOM);
  EXPECT_EQ(clone->ops->nvlinearcombination, v->ops->nvlinearcombination);
}

TEST(SmallVector, RefusesLengthsOutsideItsCapacity) {
  SundialsContext context;
  EXPECT_EQ(NewSmallVector(0, context.get()), nullptr);
  EXPECT_EQ(NewSmallVector(kSmallVectorCapacity + 1, context.get()), nullptr);
}

// An ensemble vector's weighted RMS norm is its largest member's own norm (small_vector.h), so
// an error test on it passes only when each member's would; the plain RMS over all entries,
// which a member with a large error hides behind seven small ones, is smaller.
TEST(SmallVector, AnEnsembleNormIsItsLargestMemberNorm) {
  SundialsContext context;
  UniqueVector x(NewSmallVector(kEnsembleSize, context.get()));
  UniqueVector w(NewSmallVector(kEnsembleSize, context.get()));
  UniqueVector mx(NewSmallVector(kStanceStateWithTangentSize, context.get()));
  UniqueVector mw(NewSmallVector(kStanceStateWithTangentSize, context.get()));
  double* xd = N_VGetArrayPointer(x.get());
  double* wd = N_VGetArrayPointer(w.get());
  for (std::size_t i = 0; i < kEnsembleSize; ++i) {
    const std::size_t member = i / kStanceStateWithTangentSize;
    xd[i] = (static_cast<double>((i * 104729) % 2003) - 1001.0) * (member == 5 ? 10.0 : 1.0);
    wd[i] = 1e-3 * static_cast<double>(1 + i % 7);
  }
  double largest = 0.0;
  double sum = 0.0;
  for (std::size_t m = 0; m < kEnsembleMembers; ++m) {
    std::memcpy(N_VGetArrayPointer(mx.get()), xd + m * kStanceStateWithTangentSize,
                sizeof(double) * kStanceStateWithTangentSize);
    std::memcpy(N_VGetArrayPointer(mw.get()), wd + m * kStanceStateWithTangentSize,
                sizeof(double) * kStanceStateWithTangentSize);
    const double norm = N_VWrmsNorm(mx.get(), mw.get());
    largest = std::max(largest, norm);
    sum += norm * norm;
  }
  EXPECT_EQ(N_VWrmsNorm(x.get(), w.get()), largest);  // the same sums in the same order
  EXPECT_LT(std::sqrt(sum / kEnsembleMembers), 0.5 * largest);
}

// 5, 10 and 17: the model's states (compiled loops); 3 and 32: the generic path.
INSTANTIATE_TEST_SUITE_P(Lengths, SmallVectorTest, ::testing::Values(5, 10, 17, 3, 32));

}  // namespace
}  // namespace hopsweep::model
