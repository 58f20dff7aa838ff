# A custom diagram: the Fig. 2 pipeline with the landing controller swapped for another block.
add_executable(custom_jump_diagram custom_jump_diagram.cc)
target_link_libraries(custom_jump_diagram PRIVATE caper_ablation caper_systems)
caper_set_warnings(custom_jump_diagram)
