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

# Installed as PREFIX/bin/caper, PREFIX/lib/libcaper_*.so, PREFIX/include/caper/<layer>/...,
# PREFIX/share/caper (tasks/, robots/) and PREFIX/lib/cmake/caper (find_package(caper)). The
# build tree mirrors that layout (build/bin, build/lib, build/share/caper), so a program finds
# its data the same way in both: relative to its library (framework/common/find_resource.h).
include(GNUInstallDirs)
option(BUILD_SHARED_LIBS "Build caper's libraries shared (an installed program finds its data \
relative to them)" ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CAPER_INCLUDE_INSTALL_DIR ${CMAKE_INSTALL_INCLUDEDIR}/caper)
set(CAPER_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/caper)
set(CAPER_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/caper)
# Installed programs find the libraries relative to themselves: the tree can be moved.
file(RELATIVE_PATH caper_lib_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${caper_lib_from_bin};$ORIGIN/${caper_lib_from_bin}/caper")
# A shared library must link everything it uses (no symbol left for the program to supply).
string(APPEND CMAKE_SHARED_LINKER_FLAGS " -Wl,--no-undefined")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # Code in a shared library calls its own exported functions directly and may inline them, as in
  # a static one (GCC otherwise assumes they can be interposed at load time).
  add_compile_options(-fno-semantic-interposition)
endif()

option(CAPER_WERROR "Treat compiler warnings as errors (on under CI)" OFF)
option(CAPER_NATIVE "Compile for this machine's CPU (-march=native)" OFF)
option(CAPER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/test --sanitize)" OFF)
option(CAPER_FUZZ "Build the fuzz targets with libFuzzer and the sanitizers (clang; scripts/fuzz)" OFF)
option(CAPER_BUILD_TESTS "Build the tests" ON)
if(CAPER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CAPER_FUZZ needs clang (libFuzzer): CXX=clang++ cmake ... -DCAPER_FUZZ=ON")
  endif()
  # Coverage for libFuzzer's guidance in every library the targets call, and the sanitizers.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CAPER_SANITIZE)
  # Every finding is an error: UBSan stops at the first instead of printing and going on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
option(CAPER_BUILD_BENCHMARKS "Build the benchmarks" ON)

# ccache (a Debian package scripts/install-deps installs) when present: the template-heavy
# dynamics and AutoDiff units dominate a rebuild, and a cache hit saves minutes of compiling.
# The base directory makes hits survive a fresh clone in another folder.
find_program(CAPER_CCACHE ccache)
if(CAPER_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
                                  CCACHE_NOHASHDIR=1 ${CAPER_CCACHE})
endif()

# GCC collects its own heap's garbage each time it grows by its size (from 128 MB); on these
# template-heavy units that is ~15 % of the compile time. Collecting from 1 GB and at 5x growth
# costs ~20 % more memory (the largest unit, full_body_transcription.cc, peaks at 3.1 GB;
# benchmarks/RESULTS.md, "The default test run").
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(--param=ggc-min-expand=400 --param=ggc-min-heapsize=1048576)
endif()

include(cmake/CaperDependencies.cmake)
include(cmake/CaperTargets.cmake)

# The run-time data, copied into the build tree's share/caper (the install's layout).
file(GLOB_RECURSE caper_data_files CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/data
     ${PROJECT_SOURCE_DIR}/data/*)
set(caper_data_outputs "")
foreach(file ${caper_data_files})
  set(output ${PROJECT_BINARY_DIR}/${CAPER_DATA_INSTALL_DIR}/${file})
  add_custom_command(OUTPUT ${output}
                     COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/data/${file} ${output}
                     DEPENDS ${PROJECT_SOURCE_DIR}/data/${file} VERBATIM)
  list(APPEND caper_data_outputs ${output})
endforeach()
add_custom_target(caper_data ALL DEPENDS ${caper_data_outputs})
install(DIRECTORY data/ DESTINATION ${CAPER_DATA_INSTALL_DIR})

add_subdirectory(framework)
add_subdirectory(models)
add_subdirectory(optimization)
add_subdirectory(systems)
add_subdirectory(report)
add_subdirectory(apps)

# The package: caper::caper (every layer) and one target per layer, with the headers.
add_library(caper_package INTERFACE)
target_link_libraries(caper_package INTERFACE caper_framework caper_models caper_optimization
                                              caper_systems caper_report caper_run_folder
                                              caper_ablation caper_robust)
set_target_properties(caper_package PROPERTIES EXPORT_NAME caper)
add_library(caper::caper ALIAS caper_package)
install(TARGETS caper_package EXPORT caperTargets)
install(DIRECTORY framework models optimization systems report apps
        DESTINATION ${CAPER_INCLUDE_INSTALL_DIR} FILES_MATCHING PATTERN "*.h"
        PATTERN "web" EXCLUDE)
# The package is the shared libraries': static ones would export their private dependencies too.
if(BUILD_SHARED_LIBS)
  install(EXPORT caperTargets NAMESPACE caper:: DESTINATION ${CAPER_CMAKE_INSTALL_DIR})
  include(CMakePackageConfigHelpers)
  configure_package_config_file(cmake/caperConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/cmake/caperConfig.cmake
                                INSTALL_DESTINATION ${CAPER_CMAKE_INSTALL_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/caperConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/cmake/caperConfig.cmake
                ${PROJECT_BINARY_DIR}/cmake/caperConfigVersion.cmake
          DESTINATION ${CAPER_CMAKE_INSTALL_DIR})
endif()

add_subdirectory(examples)
if(CAPER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(CAPER_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
