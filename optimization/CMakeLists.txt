caper_add_library(caper_optimization DIRS nlp qp srb_timing full_body jump_task plan_io
                  DEPS caper_models caper_math PkgConfig::IPOPT NLopt::nlopt yaml-cpp Eigen3::Eigen
                       nlohmann_json::nlohmann_json)
# The loader finds the shipped task files (examples/tasks) in the source tree.
target_compile_definitions(caper_optimization PRIVATE
                           CAPER_TASKS_DIR="${PROJECT_SOURCE_DIR}/examples/tasks")
