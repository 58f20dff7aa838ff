# The two transcriptions take 95 s and 150 s to compile (AutoDiff instantiations of every knot
# functor): alone, they compile beside the batches instead of lengthening one.
set_source_files_properties(full_body/full_body_transcription.cc srb_timing/srb_transcription.cc
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# MUMPS behind MA57's entry points, as the libhsl.so that Ipopt 3.11 loads for `linear_solver
# ma57` (see linear_solver/mumps_ma57_adapter.h); shared, so that Ipopt's dlopen finds it loaded.
# It goes to lib/caper, not lib: in a system prefix a libhsl.so on the loader's path would be
# picked up by every other Ipopt program that asks for MA57.
add_library(caper_mumps_ma57 SHARED linear_solver/mumps_ma57_adapter.cc
                                   linear_solver/heap_retention_scope.cc)
set_target_properties(caper_mumps_ma57 PROPERTIES OUTPUT_NAME hsl LIBRARY_OUTPUT_DIRECTORY
                                                  ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/caper)
target_include_directories(caper_mumps_ma57 PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                   $<INSTALL_INTERFACE:${CAPER_INCLUDE_INSTALL_DIR}>)
target_include_directories(caper_mumps_ma57 PRIVATE ${MUMPS_INCLUDE_DIR})
target_link_libraries(caper_mumps_ma57 PRIVATE ${MUMPS_DMUMPS_SEQ})
caper_set_warnings(caper_mumps_ma57)
caper_install_library(caper_mumps_ma57 DESTINATION ${CMAKE_INSTALL_LIBDIR}/caper)

caper_add_library(caper_optimization DIRS nlp qp srb_timing full_body jump_task plan_io
                  DEPS caper_models caper_math caper_common caper_mumps_ma57 Eigen3::Eigen
                       NLopt::nlopt nlohmann_json::nlohmann_json
                  PRIVATE_DEPS PkgConfig::IPOPT yaml-cpp Threads::Threads)
