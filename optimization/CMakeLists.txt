# The two transcriptions take 95 s and 150 s to compile (AutoDiff instantiations of every knot
# functor): alone, they compile beside the batches instead of lengthening one.
set_source_files_properties(full_body/full_body_transcription.cc srb_timing/srb_transcription.cc
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
caper_add_library(caper_optimization DIRS nlp qp srb_timing full_body jump_task plan_io
                  DEPS caper_models caper_math PkgConfig::IPOPT NLopt::nlopt yaml-cpp Eigen3::Eigen
                       nlohmann_json::nlohmann_json)
# The loader finds the shipped task files (examples/tasks) in the source tree.
target_compile_definitions(caper_optimization PRIVATE
                           CAPER_TASKS_DIR="${PROJECT_SOURCE_DIR}/examples/tasks")
