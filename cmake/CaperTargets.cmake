# Helpers shared by every layer's CMakeLists.

# Compile options for the project's own code: zero warnings, optionally as errors.
function(caper_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Woverloaded-virtual)
  # GCC 12 at -O3 reports -Wrestrict inside libstdc++ for `"literal" + std::string&&` (GCC bug
  # 105651, fixed in GCC 13): a false positive in the library, not in our code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(CAPER_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(CAPER_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()

# caper_add_library(NAME DIRS dirs... [DEPS targets...]): one library from every .cc below DIRS
# (header-only while there is none). Sources are globbed with CONFIGURE_DEPENDS so that a new file in
# a layer's folder is picked up without editing the build: the folder is the unit that matters.
function(caper_add_library name)
  cmake_parse_arguments(ARG "" "" "DIRS;DEPS" ${ARGN})
  set(sources "")
  foreach(dir ${ARG_DIRS})
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${dir}/*.cc)
    list(APPEND sources ${found})
  endforeach()
  if(sources)
    add_library(${name} ${sources})
    target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
    target_link_libraries(${name} PUBLIC ${ARG_DEPS})
    caper_set_warnings(${name})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

# caper_add_tests(NAME DIRS dirs... [DEPS targets...]): the files DIRS/*_test.cc become the test
# executable NAME, and DIRS/*_slow_test.cc the executable NAME_slow, whose tests carry the ctest label
# `slow` (scripts/test leaves them out unless given --all). Each gtest case is one ctest test.
function(caper_add_tests name)
  cmake_parse_arguments(ARG "" "" "DIRS;DEPS" ${ARGN})
  set(all "")
  set(slow "")
  foreach(dir ${ARG_DIRS})
    file(GLOB found CONFIGURE_DEPENDS ${dir}/*_test.cc)
    file(GLOB found_slow CONFIGURE_DEPENDS ${dir}/*_slow_test.cc)
    list(APPEND all ${found})
    list(APPEND slow ${found_slow})
  endforeach()
  set(fast ${all})
  if(slow)
    list(REMOVE_ITEM fast ${slow})
  endif()
  foreach(kind "fast" "slow")
    if(NOT ${kind})
      continue()
    endif()
    # One label per test: gtest_discover_tests splits a list-valued property, so a slow test is
    # labelled `slow` alone (its executable, NAME_slow, still says which layer it belongs to).
    set(exe ${name})
    set(labels ${name})
    if(kind STREQUAL "slow")
      set(exe ${name}_slow)
      set(labels slow)
    endif()
    add_executable(${exe} ${${kind}})
    target_link_libraries(${exe} PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock)
    target_compile_definitions(${exe} PRIVATE CAPER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    caper_set_warnings(${exe})
    gtest_discover_tests(${exe} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()
