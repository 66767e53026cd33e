# hopsweep_model: the science core. Pure functions over plain parameter structs plus the
# SUNDIALS integrators that drive them. No DDS, no processes, no globals.
add_library(hopsweep_model
  analytic.cc
  apex_map.cc
  apex_stability.cc
  arkode_stance_integrator.cc
  cvode_stance_integrator.cc
  flight.cc
  gait_solver.cc
  motor.cc
  optimum.cc
  param_fields.cc
  params.cc
  pitch.cc
  sample.cc
  sample_fields.cc
  small_vector.cc
  stable_optimum.cc
  stance_callbacks.cc
  stance_dynamics.cc
  stance_integrator.cc
  sundials_handles.cc
  sundials_stance_integrator.cc
  validation_error.cc
  warm_start.cc
  workspace.cc
)
target_include_directories(hopsweep_model PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(hopsweep_model PUBLIC HOPSWEEP_MODEL_VERSION=${HOPSWEEP_MODEL_VERSION})
# SUNDIALS linked statically: the same Debian build as the shared libraries, without two more
# shared objects to load and relocate at every start (the `hopsweep` front end: docs/benchmarks.md).
target_link_libraries(hopsweep_model
  PUBLIC SUNDIALS::cvode_static SUNDIALS::arkode_static SUNDIALS::nvecserial_static
         SUNDIALS::sunnonlinsolfixedpoint_static Boost::headers
  PRIVATE hopsweep_warnings)

# The per-step arithmetic (vector operations, right-hand sides, event functions) with AVX2 when
# the build machine has it: 4-wide instead of SSE2's 2-wide loops, ~7 % of a warm sample with
# the stability ensemble (docs/benchmarks.md). No FMA and no contraction (-ffp-contract=off, in
# both builds), so every number is the same to the bit with or without it: workers of a mixed
# fleet agree, and [verify] compares them bit for bit. OFF for binaries that must run on CPUs
# without AVX2 (before ~2013).
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS -mavx2)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }"
                      HOPSWEEP_HOST_HAS_AVX2)
unset(CMAKE_REQUIRED_FLAGS)
option(HOPSWEEP_AVX2 "Compile the science core's per-step arithmetic for AVX2 (numbers unchanged)"
       ${HOPSWEEP_HOST_HAS_AVX2})
set(hopsweep_step_flags -ffp-contract=off)
if(HOPSWEEP_AVX2)
  list(APPEND hopsweep_step_flags -mavx2)
endif()
set_source_files_properties(small_vector.cc stance_dynamics.cc stance_callbacks.cc
                            PROPERTIES COMPILE_OPTIONS "${hopsweep_step_flags}")
