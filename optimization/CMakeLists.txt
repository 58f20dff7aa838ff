caper_add_library(caper_optimization DIRS nlp qp srb_timing full_body jump_task
                  DEPS caper_models caper_math PkgConfig::IPOPT NLopt::nlopt yaml-cpp Eigen3::Eigen)
# The loader finds the shipped task files (examples/tasks) in the source tree.
target_compile_definitions(caper_optimization PRIVATE
                           CAPER_TASKS_DIR="${PROJECT_SOURCE_DIR}/examples/tasks")
