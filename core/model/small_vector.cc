#include "core/model/small_vector.h"

#include <algorithm>
#include <cmath>
#include <new>

#include "core/model/stance_dynamics.h"

namespace hopsweep::model {
namespace {

struct Content {
  sunindextype length;
  double data[kSmallVectorCapacity];
};

Content* ContentOf(N_Vector v) { return static_cast<Content*>(v->content); }
double* Data(N_Vector v) { return ContentOf(v)->data; }

// The fused operations gather their vectors' data pointers on the stack; SUNDIALS's ERK and
// Adams methods combine at most a dozen vectors (more takes the element-by-element fallback).
constexpr int kMaxFused = 16;

// All operations for vectors of length N (N = 0: the length is read from the vector), so the
// loops of the lengths the model uses are compiled with a constant trip count.
template <int N>
struct Ops {
  static sunindextype Length(N_Vector v) {
    if constexpr (N > 0) {
      return N;
    } else {
      return ContentOf(v)->length;
    }
  }

  static N_Vector_ID Id(N_Vector) { return SUNDIALS_NVEC_CUSTOM; }

  static N_Vector Clone(N_Vector w) {
    N_Vector v = N_VNewEmpty(w->sunctx);
    if (v == nullptr) return nullptr;
    if (N_VCopyOps(w, v) != 0) {
      N_VFreeEmpty(v);
      return nullptr;
    }
    auto* content = new (std::nothrow) Content{};
    if (content == nullptr) {
      N_VFreeEmpty(v);
      return nullptr;
    }
    content->length = ContentOf(w)->length;
    v->content = content;
    return v;
  }

  static void Destroy(N_Vector v) {
    if (v == nullptr) return;
    delete ContentOf(v);
    v->content = nullptr;
    N_VFreeEmpty(v);
  }

  static void Space(N_Vector v, sunindextype* lrw, sunindextype* liw) {
    *lrw = Length(v);
    *liw = 1;
  }
  static double* ArrayPointer(N_Vector v) { return Data(v); }

  // N_VLinearSum_Serial's cases, per element: ax + by, except a (x + y) when a == b and
  // a (x - y) when a == -b (a not +-1: its axpy, sum, difference and Lin1/Lin2 cases are all
  // ax + by to the bit, since multiplying by +-1 is exact).
  static void LinearSum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
    const sunindextype n = Length(z);
    const double* xd = Data(x);
    const double* yd = Data(y);
    double* zd = Data(z);
    const bool unit = a == 1.0 || a == -1.0 || b == 1.0 || b == -1.0;
    if (!unit && a == b) {
      for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    } else if (!unit && a == -b) {
      for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    } else {
      for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
    }
  }

  static void Const(double c, N_Vector z) {
    double* zd = Data(z);
    for (sunindextype i = 0; i < Length(z); ++i) zd[i] = c;
  }
  static void Prod(N_Vector x, N_Vector y, N_Vector z) {
    const double* xd = Data(x);
    const double* yd = Data(y);
    double* zd = Data(z);
    for (sunindextype i = 0; i < Length(z); ++i) zd[i] = xd[i] * yd[i];
  }
  static void Div(N_Vector x, N_Vector y, N_Vector z) {
    const double* xd = Data(x);
    const double* yd = Data(y);
    double* zd = Data(z);
    for (sunindextype i = 0; i < Length(z); ++i) zd[i] = xd[i] / yd[i];
  }
  // The serial copy (c = 1) and negation (c = -1) are c x to the bit.
  static void Scale(double c, N_Vector x, N_Vector z) {
    const double* xd = Data(x);
    double* zd = Data(z);
    for (sunindextype i = 0; i < Length(z); ++i) zd[i] = c * xd[i];
  }
  static void Abs(N_Vector x, N_Vector z) {
    const double* xd = Data(x);
    double* zd = Data(z);
    for (sunindextype i = 0; i < Length(z); ++i) zd[i] = std::fabs(xd[i]);
  }
  static void Inv(N_Vector x, N_Vector z) {
    const double* xd = Data(x);
    double* zd = Data(z);
    for (sunindextype i = 0; i < Length(z); ++i) zd[i] = 1.0 / xd[i];
  }
  static void AddConst(N_Vector x, double b, N_Vector z) {
    const double* xd = Data(x);
    double* zd = Data(z);
    for (sunindextype i = 0; i < Length(z); ++i) zd[i] = xd[i] + b;
  }
  static double DotProd(N_Vector x, N_Vector y) {
    const double* xd = Data(x);
    const double* yd = Data(y);
    double sum = 0.0;
    for (sunindextype i = 0; i < Length(x); ++i) sum += xd[i] * yd[i];
    return sum;
  }
  static double MaxNorm(N_Vector x) {
    const double* xd = Data(x);
    double max = 0.0;
    for (sunindextype i = 0; i < Length(x); ++i) {
      if (std::fabs(xd[i]) > max) max = std::fabs(xd[i]);
    }
    return max;
  }
  static double WSqrSum(N_Vector x, N_Vector w) {
    const double* xd = Data(x);
    const double* wd = Data(w);
    double sum = 0.0;
    for (sunindextype i = 0; i < Length(x); ++i) {
      const double p = xd[i] * wd[i];
      sum += p * p;
    }
    return sum;
  }
  static double WSqrSumMask(N_Vector x, N_Vector w, N_Vector id) {
    const double* xd = Data(x);
    const double* wd = Data(w);
    const double* idd = Data(id);
    double sum = 0.0;
    for (sunindextype i = 0; i < Length(x); ++i) {
      if (idd[i] > 0.0) {
        const double p = xd[i] * wd[i];
        sum += p * p;
      }
    }
    return sum;
  }
  static double WrmsNorm(N_Vector x, N_Vector w) {
    if constexpr (N == static_cast<int>(kEnsembleSize)) {
      // An ensemble: the largest member norm (small_vector.h).
      const double* xd = Data(x);
      const double* wd = Data(w);
      double largest = 0.0;
      for (std::size_t m = 0; m < kEnsembleMembers; ++m) {
        double sum = 0.0;
        for (std::size_t i = m * kStanceStateWithTangentSize;
             i < (m + 1) * kStanceStateWithTangentSize; ++i) {
          const double p = xd[i] * wd[i];
          sum += p * p;
        }
        largest = std::max(largest, sum);
      }
      return std::sqrt(largest / static_cast<double>(kStanceStateWithTangentSize));
    } else {
      return std::sqrt(WSqrSum(x, w) / static_cast<double>(Length(x)));
    }
  }
  static double WrmsNormMask(N_Vector x, N_Vector w, N_Vector id) {
    return std::sqrt(WSqrSumMask(x, w, id) / static_cast<double>(Length(x)));
  }
  static double Min(N_Vector x) {
    const double* xd = Data(x);
    double min = xd[0];
    for (sunindextype i = 1; i < Length(x); ++i) {
      if (xd[i] < min) min = xd[i];
    }
    return min;
  }
  static double WL2Norm(N_Vector x, N_Vector w) { return std::sqrt(WSqrSum(x, w)); }
  static double L1Norm(N_Vector x) {
    const double* xd = Data(x);
    double sum = 0.0;
    for (sunindextype i = 0; i < Length(x); ++i) sum += std::fabs(xd[i]);
    return sum;
  }
  static void Compare(double c, N_Vector x, N_Vector z) {
    const double* xd = Data(x);
    double* zd = Data(z);
    for (sunindextype i = 0; i < Length(z); ++i) zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0;
  }
  static booleantype InvTest(N_Vector x, N_Vector z) {
    const double* xd = Data(x);
    double* zd = Data(z);
    booleantype no_zero_found = SUNTRUE;
    for (sunindextype i = 0; i < Length(x); ++i) {
      if (xd[i] == 0.0) {
        no_zero_found = SUNFALSE;
      } else {
        zd[i] = 1.0 / xd[i];
      }
    }
    return no_zero_found;
  }
  static booleantype ConstrMask(N_Vector c, N_Vector x, N_Vector m) {
    const double* cd = Data(c);
    const double* xd = Data(x);
    double* md = Data(m);
    bool violated = false;
    for (sunindextype i = 0; i < Length(x); ++i) {
      md[i] = 0.0;
      if (cd[i] == 0.0) continue;
      if ((std::fabs(cd[i]) > 1.5 && xd[i] * cd[i] <= 0.0) ||
          (std::fabs(cd[i]) > 0.5 && xd[i] * cd[i] < 0.0)) {
        md[i] = 1.0;
        violated = true;
      }
    }
    return violated ? SUNFALSE : SUNTRUE;
  }
  static double MinQuotient(N_Vector num, N_Vector denom) {
    const double* nd = Data(num);
    const double* dd = Data(denom);
    bool first = true;
    double min = BIG_REAL;
    for (sunindextype i = 0; i < Length(num); ++i) {
      if (dd[i] == 0.0) continue;
      const double q = nd[i] / dd[i];
      if (first) {
        min = q;
        first = false;
      } else {
        min = min < q ? min : q;
      }
    }
    return min;
  }

  // What SUNDIALS's fallback computes, z = c0 X0 then z += ci Xi for i = 1.., accumulated in a
  // register per element instead of a pass over z per vector.
  static int LinearCombination(int nvec, double* c, N_Vector* X, N_Vector z) {
    if (nvec < 1) return -1;
    double* zd = Data(z);
    const double* xs[kMaxFused];
    bool fused = nvec <= kMaxFused;
    for (int k = 0; fused && k < nvec; ++k) {
      xs[k] = Data(X[k]);
      if (k > 0 && X[k] == z) fused = false;  // reads the partial sum: keep the pass order
    }
    const sunindextype n = Length(z);
    if (!fused) {
      Scale(c[0], X[0], z);
      for (int k = 1; k < nvec; ++k) {
        const double* xd = Data(X[k]);
        for (sunindextype i = 0; i < n; ++i) zd[i] = zd[i] + c[k] * xd[i];
      }
      return 0;
    }
    if constexpr (N > 0) {
      // The whole vector in registers, one pass per term.
      double sum[N];
      for (int i = 0; i < N; ++i) sum[i] = c[0] * xs[0][i];
      for (int k = 1; k < nvec; ++k) {
        const double ck = c[k];
        const double* xk = xs[k];
        for (int i = 0; i < N; ++i) sum[i] = sum[i] + ck * xk[i];
      }
      for (int i = 0; i < N; ++i) zd[i] = sum[i];
    } else {
      for (sunindextype i = 0; i < n; ++i) {
        double sum = c[0] * xs[0][i];
        for (int k = 1; k < nvec; ++k) sum = sum + c[k] * xs[k][i];
        zd[i] = sum;
      }
    }
    return 0;
  }

  // Z[k] = a[k] x + Y[k] (the fallback's N_VLinearSum(a[k], x, 1, Y[k], Z[k])).
  static int ScaleAddMulti(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
    if (nvec < 1) return -1;
    const sunindextype n = Length(x);
    for (int k = 0; k < nvec; ++k) {
      const double* xd = Data(x);
      const double* yd = Data(Y[k]);
      double* zd = Data(Z[k]);
      for (sunindextype i = 0; i < n; ++i) zd[i] = (a[k] * xd[i]) + yd[i];
    }
    return 0;
  }

  static int DotProdMulti(int nvec, N_Vector x, N_Vector* Y, double* dots) {
    if (nvec < 1) return -1;
    for (int k = 0; k < nvec; ++k) dots[k] = DotProd(x, Y[k]);
    return 0;
  }

  static int LinearSumVectorArray(int nvec, double a, N_Vector* X, double b, N_Vector* Y,
                                  N_Vector* Z) {
    if (nvec < 1) return -1;
    for (int k = 0; k < nvec; ++k) LinearSum(a, X[k], b, Y[k], Z[k]);
    return 0;
  }
  static int ScaleVectorArray(int nvec, double* c, N_Vector* X, N_Vector* Z) {
    if (nvec < 1) return -1;
    for (int k = 0; k < nvec; ++k) Scale(c[k], X[k], Z[k]);
    return 0;
  }
  static int ConstVectorArray(int nvec, double c, N_Vector* Z) {
    if (nvec < 1) return -1;
    for (int k = 0; k < nvec; ++k) Const(c, Z[k]);
    return 0;
  }
  static int WrmsNormVectorArray(int nvec, N_Vector* X, N_Vector* W, double* norms) {
    if (nvec < 1) return -1;
    for (int k = 0; k < nvec; ++k) norms[k] = WrmsNorm(X[k], W[k]);
    return 0;
  }
  static int WrmsNormMaskVectorArray(int nvec, N_Vector* X, N_Vector* W, N_Vector id,
                                     double* norms) {
    if (nvec < 1) return -1;
    for (int k = 0; k < nvec; ++k) norms[k] = WrmsNormMask(X[k], W[k], id);
    return 0;
  }
  // Z[j][k] = a[j] X[k] + Y[j][k].
  static int ScaleAddMultiVectorArray(int nvec, int nsum, double* a, N_Vector* X, N_Vector** Y,
                                      N_Vector** Z) {
    if (nvec < 1 || nsum < 1) return -1;
    for (int k = 0; k < nvec; ++k) {
      const double* xd = Data(X[k]);
      for (int j = 0; j < nsum; ++j) {
        const double* yd = Data(Y[j][k]);
        double* zd = Data(Z[j][k]);
        for (sunindextype i = 0; i < Length(X[k]); ++i) zd[i] = (a[j] * xd[i]) + yd[i];
      }
    }
    return 0;
  }
  static int LinearCombinationVectorArray(int nvec, int nsum, double* c, N_Vector** X,
                                          N_Vector* Z) {
    if (nvec < 1 || nsum < 1) return -1;
    for (int k = 0; k < nvec; ++k) {
      if (nsum <= kMaxFused) {
        N_Vector column[kMaxFused];
        for (int j = 0; j < nsum; ++j) column[j] = X[j][k];
        LinearCombination(nsum, c, column, Z[k]);
        continue;
      }
      // More terms than the stack holds: the fallback's passes, Z = c0 X0 then Z += cj Xj.
      Scale(c[0], X[0][k], Z[k]);
      double* zd = Data(Z[k]);
      for (int j = 1; j < nsum; ++j) {
        const double* xd = Data(X[j][k]);
        for (sunindextype i = 0; i < Length(Z[k]); ++i) zd[i] = zd[i] + c[j] * xd[i];
      }
    }
    return 0;
  }

  static void Attach(N_Vector v) {
    N_Vector_Ops o = v->ops;
    o->nvgetvectorid = Id;
    o->nvclone = Clone;
    o->nvdestroy = Destroy;
    o->nvspace = Space;
    o->nvgetarraypointer = ArrayPointer;
    o->nvgetlength = Length;
    o->nvlinearsum = LinearSum;
    o->nvconst = Const;
    o->nvprod = Prod;
    o->nvdiv = Div;
    o->nvscale = Scale;
    o->nvabs = Abs;
    o->nvinv = Inv;
    o->nvaddconst = AddConst;
    o->nvdotprod = DotProd;
    o->nvmaxnorm = MaxNorm;
    o->nvwrmsnorm = WrmsNorm;
    o->nvwrmsnormmask = WrmsNormMask;
    o->nvmin = Min;
    o->nvwl2norm = WL2Norm;
    o->nvl1norm = L1Norm;
    o->nvcompare = Compare;
    o->nvinvtest = InvTest;
    o->nvconstrmask = ConstrMask;
    o->nvminquotient = MinQuotient;
    o->nvlinearcombination = LinearCombination;
    o->nvscaleaddmulti = ScaleAddMulti;
    o->nvdotprodmulti = DotProdMulti;
    o->nvlinearsumvectorarray = LinearSumVectorArray;
    o->nvscalevectorarray = ScaleVectorArray;
    o->nvconstvectorarray = ConstVectorArray;
    o->nvwrmsnormvectorarray = WrmsNormVectorArray;
    o->nvwrmsnormmaskvectorarray = WrmsNormMaskVectorArray;
    o->nvscaleaddmultivectorarray = ScaleAddMultiVectorArray;
    o->nvlinearcombinationvectorarray = LinearCombinationVectorArray;
    o->nvdotprodlocal = DotProd;
    o->nvmaxnormlocal = MaxNorm;
    o->nvminlocal = Min;
    o->nvl1normlocal = L1Norm;
    o->nvinvtestlocal = InvTest;
    o->nvconstrmasklocal = ConstrMask;
    o->nvminquotientlocal = MinQuotient;
    o->nvwsqrsumlocal = WSqrSum;
    o->nvwsqrsummasklocal = WSqrSumMask;
    o->nvdotprodmultilocal = DotProdMulti;
  }
};

}  // namespace

N_Vector NewSmallVector(std::size_t length, SUNContext context) {
  if (length < 1 || length > kSmallVectorCapacity) return nullptr;
  N_Vector v = N_VNewEmpty(context);
  if (v == nullptr) return nullptr;
  switch (length) {
    case kStanceStateSize: Ops<kStanceStateSize>::Attach(v); break;
    case kStanceStateWithSensitivitySize: Ops<kStanceStateWithSensitivitySize>::Attach(v); break;
    case kStanceStateWithTangentSize: Ops<kStanceStateWithTangentSize>::Attach(v); break;
    case kEnsembleSize: Ops<kEnsembleSize>::Attach(v); break;
    default: Ops<0>::Attach(v); break;
  }
  auto* content = new (std::nothrow) Content{};
  if (content == nullptr) {
    N_VFreeEmpty(v);
    return nullptr;
  }
  content->length = static_cast<sunindextype>(length);
  v->content = content;
  return v;
}

}  // namespace hopsweep::model
