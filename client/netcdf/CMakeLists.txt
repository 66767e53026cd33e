# hopsweep_netcdf: a sweep's grid as a CF NetCDF-4 file (`hopsweep export --format netcdf`),
# written with Debian's libnetcdf.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
add_library(hopsweep_netcdf grid_layout.cc netcdf_export.cc)
target_include_directories(hopsweep_netcdf PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(hopsweep_netcdf PRIVATE
  HOPSWEEP_BUILD_VERSION="${HOPSWEEP_BUILD_VERSION}" HOPSWEEP_MODEL_VERSION=${HOPSWEEP_MODEL_VERSION})
target_link_libraries(hopsweep_netcdf
  PUBLIC hopsweep_store hopsweep_spec hopsweep_model
  PRIVATE PkgConfig::NETCDF hopsweep_warnings)
