#include "core/model/sundials_handles.h"

#include "core/model/small_vector.h"

namespace hopsweep::model {

SundialsContext::SundialsContext() {
  CheckSetup(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
}

SundialsContext::~SundialsContext() { SUNContext_Free(&context_); }

UniqueVector MakeStateVector(std::size_t size, const SundialsContext& context) {
  N_Vector v = NewSmallVector(size, context.get());
  CheckSetup(v, "NewSmallVector");
  return UniqueVector(v);
}

}  // namespace hopsweep::model
