# Every dependency is a Debian package (scripts/install-deps installs them). Imported targets carry
# their include directories as SYSTEM, so third-party headers do not count against zero warnings.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# Sequential MUMPS (libmumps-seq-dev, which Ipopt's package depends on), called directly by the
# MA57 adapter (optimization/linear_solver/mumps_ma57_adapter.h). No CMake or pkg-config file.
find_path(MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED)
find_library(MUMPS_DMUMPS_SEQ dmumps_seq REQUIRED)
find_package(NLopt REQUIRED)
find_package(SUNDIALS REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
if(CAPER_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(CAPER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# urdfdom exports variables, not a target: wrap them in one so the rest of the build sees a target.
if(NOT TARGET caper_urdfdom)
  add_library(caper_urdfdom INTERFACE)
  target_include_directories(caper_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(caper_urdfdom INTERFACE ${urdfdom_LIBRARIES})
endif()
