find_package(GTest REQUIRED)
include(GoogleTest)

# Tests are registered folder by folder, mirroring the source tree, each with ctest labels:
#   unit         in-process tests (ctest -L unit: seconds)
#   integration  real processes, real DDS, a real database, in a private network namespace (root)
#   fault        integration tests that break something on purpose (kill, pause, corrupt, fill)
#   security     DDS-Security: identities, permissions, intruders
#   browser      headless Chromium against hopsweep serve
#   slurm        a real one-node Slurm cluster
# A test whose libraries are not built (a HOPSWEEP_WITH_* part off, HOPSWEEP_MODEL_ONLY) is left out.

# Tests that need example files or the build's programs find them through these.
set(HOPSWEEP_TEST_DEFINES HOPSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(HOPSWEEP_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# One test binary per unit: hopsweep_add_test(core/model/params LIBS hopsweep_model [LABELS ...])
# builds tests/core/model/params_test.cc as core_model_params_test (label unit by default).
function(hopsweep_add_test path)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  foreach(lib IN LISTS ARG_LIBS)
    if(NOT TARGET ${lib})
      return()
    endif()
  endforeach()
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  string(REPLACE "/" "_" name "${path}")
  add_executable(${name}_test ${HOPSWEEP_TESTS_DIR}/${path}_test.cc)
  target_include_directories(${name}_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name}_test PRIVATE ${HOPSWEEP_TEST_DEFINES})
  target_link_libraries(${name}_test PRIVATE ${ARG_LIBS} GTest::gtest_main hopsweep_warnings)
  gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(core)
# The model-only configure asks for SUNDIALS, Boost and GTest alone (a configure of its own: seconds).
add_test(NAME build.model_only_packages
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/model_only_packages_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(build.model_only_packages PROPERTIES LABELS integration)
if(HOPSWEEP_MODEL_ONLY)
  return()
endif()
add_subdirectory(client)
if(HOPSWEEP_WITH_DDS)
  add_subdirectory(idl)
  add_subdirectory(worker)
  add_subdirectory(coordinator)
  add_subdirectory(integration)
  add_subdirectory(deploy)
endif()

if(HOPSWEEP_BUILD_BENCHMARKS AND HOPSWEEP_WITH_DDS)
  add_subdirectory(bench)
endif()
