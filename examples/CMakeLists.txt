# Each example is a project of its own that a user can copy; here they build in-tree, against
# the targets of this build, with the project's warnings.
add_subdirectory(mass_spring_damper)
add_subdirectory(custom_jump_diagram)
foreach(target mass_spring_damper_blocks mass_spring_damper custom_jump_diagram)
  caper_set_warnings(${target})
endforeach()
