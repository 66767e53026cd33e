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
