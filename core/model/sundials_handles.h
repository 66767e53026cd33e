#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <sundials/sundials_nvector.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_nonlinearsolver.h>

// RAII owners for the SUNDIALS C handles, and the one place that turns a failed setup call into
// an exception. Failures *during* an integration are not exceptions: they become a sample
// status (see stance_integrator.h).

namespace hopsweep::model {

class SundialsContext {
 public:
  SundialsContext();
  ~SundialsContext();
  SundialsContext(const SundialsContext&) = delete;
  SundialsContext& operator=(const SundialsContext&) = delete;

  SUNContext get() const { return context_; }

 private:
  SUNContext context_ = nullptr;
};

struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
using UniqueVector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;

struct NonlinearSolverDeleter {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
using UniqueNonlinearSolver =
    std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverDeleter>;

// A zero-filled state vector of `size` doubles (small_vector.h: the project's N_Vector).
UniqueVector MakeStateVector(std::size_t size, const SundialsContext& context);

// Throws std::runtime_error when a SUNDIALS setup call returns a negative flag: that is a bug
// in our use of the library, not an outcome of physics.
inline void CheckSetup(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(std::string("SUNDIALS setup failed: ") + call +
                                         " returned " + std::to_string(flag));
}

inline void CheckSetup(const void* handle, const char* call) {
  if (handle == nullptr) throw std::runtime_error(std::string("SUNDIALS setup failed: ") + call);
}

}  // namespace hopsweep::model
