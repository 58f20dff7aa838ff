# A custom diagram: the Fig. 2 pipeline with the landing controller swapped for another block.
# Builds inside caper's tree and on its own against an installed caper:
#   cmake -S examples/custom_jump_diagram -B build-example -DCMAKE_PREFIX_PATH=/path/to/prefix
cmake_minimum_required(VERSION 3.22)
project(custom_jump_diagram LANGUAGES CXX)
if(NOT TARGET caper::caper)
  find_package(caper 0.1 REQUIRED)
endif()
add_executable(custom_jump_diagram custom_jump_diagram.cc)
target_link_libraries(custom_jump_diagram PRIVATE caper::caper)
