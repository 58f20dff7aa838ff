# The two transcriptions take 95 s and 150 s to compile (AutoDiff instantiations of every knot
# functor): alone, they compile beside the batches instead of lengthening one.
set_source_files_properties(full_body/full_body_transcription.cc srb_timing/srb_transcription.cc
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# MUMPS behind MA57's entry points, as the libhsl.so that Ipopt 3.11 loads for `linear_solver
# ma57` (see linear_solver/mumps_ma57_adapter.h); shared, so that Ipopt's dlopen finds it loaded.
add_library(caper_mumps_ma57 SHARED linear_solver/mumps_ma57_adapter.cc
                                   linear_solver/heap_retention_scope.cc)
set_target_properties(caper_mumps_ma57 PROPERTIES OUTPUT_NAME hsl)
target_include_directories(caper_mumps_ma57 PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(caper_mumps_ma57 PRIVATE ${MUMPS_INCLUDE_DIR})
target_link_libraries(caper_mumps_ma57 PRIVATE ${MUMPS_DMUMPS_SEQ})
caper_set_warnings(caper_mumps_ma57)

caper_add_library(caper_optimization DIRS nlp qp srb_timing full_body jump_task plan_io
                  DEPS caper_models caper_math caper_mumps_ma57 PkgConfig::IPOPT NLopt::nlopt
                       yaml-cpp Eigen3::Eigen nlohmann_json::nlohmann_json)
# The loader finds the shipped task files (data/tasks) in the source tree.
target_compile_definitions(caper_optimization PRIVATE
                           CAPER_TASKS_DIR="${PROJECT_SOURCE_DIR}/data/tasks")
target_link_libraries(caper_optimization PRIVATE Threads::Threads)  # nlp/thread_team.h
