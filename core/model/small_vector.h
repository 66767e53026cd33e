#pragma once

#include <cstddef>

#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

// A SUNDIALS N_Vector for the model's small states (5, 10 or 17 doubles), used instead of the
// serial vector: SUNDIALS's integrators spend most of a step in vector operations of a few
// dozen flops each, where the serial vector's generic loops, its missing fused operations (each
// stage combination becomes a chain of separate calls) and a pointer chase per access cost more
// than the arithmetic.
//
// Same numbers as the serial vector, bit for bit: every operation performs, per element, the
// same floating-point operations in the same order as N_VLinearSum_Serial & co. do -- including
// their special cases that round differently (a x + a y is computed as a (x + y)) -- and the
// fused and vector-array operations perform what SUNDIALS's fallbacks (sequences of N_VScale
// and N_VLinearSum on the serial vector) would. Only the loop order across elements changes,
// which no element's value depends on. tests/core/model/small_vector_test.cc checks this
// against N_Vector_Serial operation by operation.
//
// The data live inside the vector (one allocation, made once per vector; clones copy the ops
// table, whose loops are compiled for the vector's length when it is 5, 10, 17 or 136).
//
// One exception to "the serial vector's numbers": a vector of kEnsembleSize (kEnsembleMembers
// stance states with their tangents, one after another) is an ensemble, and its weighted RMS
// norm is the largest of its members' own norms (each over its kStanceStateWithTangentSize
// entries), not the RMS over all: an integrator's error test on it then passes only when every
// member's own test passes, so each member meets its own tolerance.

namespace hopsweep::model {

inline constexpr std::size_t kSmallVectorCapacity = 136;  // kEnsembleSize

// A new vector of `length` (1..kSmallVectorCapacity) doubles, zero-filled; nullptr on failure.
N_Vector NewSmallVector(std::size_t length, SUNContext context);

}  // namespace hopsweep::model
