cmake_minimum_required(VERSION 3.22)
project(caper VERSION 0.1.0 DESCRIPTION "Contact-timing and trajectory optimization for 3D jumping"
        LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(CAPER_WERROR "Treat compiler warnings as errors (on under CI)" OFF)
option(CAPER_NATIVE "Compile for this machine's CPU (-march=native)" OFF)
option(CAPER_BUILD_TESTS "Build the tests" ON)
option(CAPER_BUILD_BENCHMARKS "Build the benchmarks" ON)

# ccache (a Debian package scripts/install-deps installs) when present: the template-heavy
# dynamics and AutoDiff units dominate a rebuild, and on a 2-core machine a cache hit is minutes.
# The base directory makes hits survive a fresh clone in another folder.
find_program(CAPER_CCACHE ccache)
if(CAPER_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
                                  CCACHE_NOHASHDIR=1 ${CAPER_CCACHE})
endif()

# GCC collects its own heap's garbage each time it grows by its size (from 128 MB); on these
# template-heavy units that is ~15 % of the compile time. Collecting from 1 GB and at 5x growth
# costs ~20 % more memory (the largest unit, full_body_transcription.cc, peaks at 3.1 GB).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(--param=ggc-min-expand=400 --param=ggc-min-heapsize=1048576)
endif()

include(cmake/CaperDependencies.cmake)
include(cmake/CaperTargets.cmake)

add_subdirectory(framework)
add_subdirectory(models)
add_subdirectory(optimization)
add_subdirectory(systems)
add_subdirectory(report)
add_subdirectory(apps)
add_subdirectory(examples)
if(CAPER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(CAPER_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
