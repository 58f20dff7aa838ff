# A diagram from scratch: a mass-spring-damper plant under a discrete PD controller.
# Builds inside caper's tree and on its own against an installed caper:
#   cmake -S examples/mass_spring_damper -B build-example -DCMAKE_PREFIX_PATH=/path/to/prefix
cmake_minimum_required(VERSION 3.22)
project(mass_spring_damper LANGUAGES CXX)
if(NOT TARGET caper::framework)
  find_package(caper 0.1 REQUIRED)
endif()
add_library(mass_spring_damper_blocks mass_spring_damper.cc discrete_pd_controller.cc
                                      mass_spring_damper_diagram.cc)
target_link_libraries(mass_spring_damper_blocks PUBLIC caper::framework)
add_executable(mass_spring_damper main.cc)
target_link_libraries(mass_spring_damper PRIVATE mass_spring_damper_blocks)
