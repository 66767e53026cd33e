cmake_minimum_required(VERSION 3.25)
project(hopsweep VERSION 0.1.0 LANGUAGES CXX)

# Release by default: sweeps are long and the numbers do not change with the build type.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The store's code is also loaded into sqlite3 and Python as an extension (core/store/extension.cc).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(HOPSWEEP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HOPSWEEP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Working on the science core alone: core/model and its tests, with SUNDIALS, Boost and GTest the
# only packages looked for (no DDS, SQLite, PLplot, httplib, SuiteSparse, ...).
option(HOPSWEEP_MODEL_ONLY "Build only core/model and its unit tests" OFF)
# The optional parts, each with the packages only it needs. Turning one off drops its programs,
# commands and tests; a part whose needs are off is off too (the dashboard needs DDS and plots).
include(CMakeDependentOption)
option(HOPSWEEP_WITH_DDS "idl/, worker/, coordinator/ and the sweep commands (Fast DDS, OpenSSL)" ON)
option(HOPSWEEP_WITH_PLOTS "Figures and the HTML report: plot, report (PLplot)" ON)
cmake_dependent_option(HOPSWEEP_WITH_SECURITY "DDS-Security identities: certs, run --secure (OpenSSL)" ON
  "HOPSWEEP_WITH_DDS" OFF)
cmake_dependent_option(HOPSWEEP_WITH_DASHBOARD "hopsweep serve, the web dashboard (cpp-httplib)" ON
  "HOPSWEEP_WITH_DDS;HOPSWEEP_WITH_PLOTS" OFF)

# Warnings apply to our targets only (generated and third-party code is not held to -Werror).
add_library(hopsweep_warnings INTERFACE)
target_compile_options(hopsweep_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  # GCC 12 reports std::string operator+ chains as overlapping memcpy (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# Bumped whenever a change alters any computed number; stored with every sample (replayable results).
set(HOPSWEEP_MODEL_VERSION 4)
# The build version stored as provenance with every sample: the git commit at configure time.
execute_process(COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE HOPSWEEP_GIT_VERSION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT HOPSWEEP_GIT_VERSION)
  set(HOPSWEEP_GIT_VERSION "unknown")
endif()
set(HOPSWEEP_BUILD_VERSION "${PROJECT_VERSION}+${HOPSWEEP_GIT_VERSION}")

# SUNDIALS: by default the project's own -O2 build of Debian's 6.4.1 (deploy/build-sundials.sh;
# Debian's package is compiled without optimisation, docs/benchmarks.md). SUNDIALS_DIR or
# CMAKE_PREFIX_PATH point elsewhere; system locations are not searched, so a missing project build
# fails here instead of silently linking the slow library. HOPSWEEP_SYSTEM_SUNDIALS=ON takes
# Debian's libsundials-dev instead.
option(HOPSWEEP_SYSTEM_SUNDIALS "Link Debian's libsundials-dev instead of the project's -O2 build" OFF)
set(HOPSWEEP_SUNDIALS_PREFIX /opt/hopsweep/sundials-6.4.1 CACHE PATH
    "Prefix of the project's SUNDIALS build (deploy/build-sundials.sh)")
# A cache from a configure in the other mode, or from before the project's build existed (when
# Debian's package was the only one), holds the other library's SUNDIALS_DIR: forget it.
if(HOPSWEEP_SYSTEM_SUNDIALS)
  set(_sundials_mode system)
else()
  set(_sundials_mode project)
endif()
if(SUNDIALS_DIR AND ((DEFINED CACHE{HOPSWEEP_SUNDIALS_MODE} AND
                      NOT HOPSWEEP_SUNDIALS_MODE STREQUAL _sundials_mode) OR
                     (NOT DEFINED CACHE{HOPSWEEP_SUNDIALS_MODE} AND
                      _sundials_mode STREQUAL "project" AND SUNDIALS_DIR MATCHES "^/usr/")))
  unset(SUNDIALS_DIR CACHE)
endif()
set(HOPSWEEP_SUNDIALS_MODE ${_sundials_mode} CACHE INTERNAL "SUNDIALS_DIR was found in this mode")
if(HOPSWEEP_SYSTEM_SUNDIALS)
  find_package(SUNDIALS 6.4 REQUIRED CONFIG PATHS /usr NO_DEFAULT_PATH)
else()
  find_package(SUNDIALS 6.4 REQUIRED CONFIG HINTS ${HOPSWEEP_SUNDIALS_PREFIX}
               NO_SYSTEM_ENVIRONMENT_PATH NO_CMAKE_SYSTEM_PATH)
endif()
message(STATUS "SUNDIALS ${SUNDIALS_VERSION} from ${SUNDIALS_DIR}")
find_package(Boost 1.74 REQUIRED)

if(HOPSWEEP_MODEL_ONLY)
  add_subdirectory(core/model)
  if(HOPSWEEP_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  return()
endif()

# Every other package, each found once here (the folders below use the targets).
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(PkgConfig REQUIRED)
if(HOPSWEEP_WITH_DDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  # idl/'s identities hash with libcrypto; certs/ makes the security documents with it.
  find_package(OpenSSL REQUIRED)
endif()
if(HOPSWEEP_WITH_PLOTS)
  pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
endif()
if(HOPSWEEP_WITH_DASHBOARD)
  pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
endif()

# SuiteSparse 5.12 on Debian ships neither a CMake config nor pkg-config: this is the one place
# that finds it, as the imported target SuiteSparse::SPQR.
find_path(SUITESPARSE_INCLUDE_DIR SuiteSparseQR.hpp PATH_SUFFIXES suitesparse REQUIRED)
foreach(lib spqr cholmod amd colamd suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
endforeach()
add_library(SuiteSparse::SPQR INTERFACE IMPORTED)
target_include_directories(SuiteSparse::SPQR INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(SuiteSparse::SPQR INTERFACE
  ${SUITESPARSE_spqr_LIBRARY} ${SUITESPARSE_cholmod_LIBRARY} ${SUITESPARSE_amd_LIBRARY}
  ${SUITESPARSE_colamd_LIBRARY} ${SUITESPARSE_suitesparseconfig_LIBRARY})

add_subdirectory(core)
if(HOPSWEEP_WITH_DDS)
  add_subdirectory(idl)
  add_subdirectory(worker)
  add_subdirectory(coordinator)
endif()
add_subdirectory(client)

if(HOPSWEEP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# `cmake --install build` puts the three programs in bin/, the programs behind the `hopsweep`
# front end in libexec/hopsweep/ (where it looks for them: client/cli/programs.cc), and the DDS
# profiles and systemd units in share/hopsweep/ (deploy/systemd/*.service expect /usr/local/bin).
install(TARGETS hopsweep RUNTIME DESTINATION bin)
install(TARGETS hopsweep_sqlite LIBRARY DESTINATION lib/hopsweep)
install(TARGETS hopsweep-results hopsweep-analysis RUNTIME DESTINATION libexec/hopsweep)
if(HOPSWEEP_WITH_DDS)
  install(TARGETS hopsweep-coordinator hopsweep-worker RUNTIME DESTINATION bin)
  install(TARGETS hopsweep-sweeps RUNTIME DESTINATION libexec/hopsweep)
  install(DIRECTORY deploy/dds deploy/systemd DESTINATION share/hopsweep)
endif()
if(HOPSWEEP_WITH_DASHBOARD)
  install(TARGETS hopsweep-serve RUNTIME DESTINATION libexec/hopsweep)
endif()
