add_library(caper_example_msd mass_spring_damper.cc discrete_pd_controller.cc
                              mass_spring_damper_diagram.cc)
target_link_libraries(caper_example_msd PUBLIC caper_framework)
caper_set_warnings(caper_example_msd)

add_executable(mass_spring_damper main.cc)
target_link_libraries(mass_spring_damper PRIVATE caper_example_msd)
caper_set_warnings(mass_spring_damper)
