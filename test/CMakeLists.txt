# One test executable per layer (and one for its slow tests); see caper_add_tests.
caper_add_tests(math_tests DIRS framework/math DEPS caper_math)
caper_add_tests(framework_tests DIRS framework/common framework/core framework/primitives
                framework/simulator
                DEPS caper_framework mass_spring_damper_blocks)
caper_add_tests(models_tests DIRS models/multibody models/srb models/contact models/a1
                DEPS caper_models caper_framework caper_urdfdom)
caper_add_tests(optimization_tests DIRS optimization/nlp optimization/linear_solver optimization/qp
                optimization/srb_timing optimization/full_body optimization/jump_task
                optimization/plan_io
                DEPS caper_optimization)
# The caper CLI's model command is tested by running the built binary.
add_dependencies(models_tests caper)
target_compile_definitions(models_tests PRIVATE CAPER_CLI="$<TARGET_FILE:caper>")
target_link_libraries(models_tests PRIVATE nlohmann_json::nlohmann_json)
# `caper plan` and `caper tasks` likewise (test/optimization/srb_timing/plan_cli*_test.cc).
foreach(target optimization_tests optimization_tests_slow)
  add_dependencies(${target} caper)
  target_compile_definitions(${target} PRIVATE CAPER_CLI="$<TARGET_FILE:caper>")
  target_link_libraries(${target} PRIVATE nlohmann_json::nlohmann_json)
endforeach()
caper_add_tests(systems_tests DIRS systems/controllers systems/planners systems/plant
                systems/sensing systems/pipeline
                DEPS caper_systems)

# The report: synthetic run directories written by the tests; the browser test runs headless
# Chromium through the node script and npm packages in the build tree (report/CMakeLists.txt).
# zlib decodes the PNGs to check they are not blank.
find_package(ZLIB REQUIRED)
caper_add_tests(report_tests DIRS report DEPS caper_report caper_models)
target_sources(report_tests PRIVATE report/synthetic_run.cc report/png_check.cc)
add_dependencies(report_tests caper)
target_compile_definitions(report_tests PRIVATE CAPER_CLI="$<TARGET_FILE:caper>"
                                                CAPER_REPORT_WEB_DIR="${CAPER_REPORT_WEB_DIR}")
target_link_libraries(report_tests PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)

# The caper CLI's run, optimize and simulate commands end to end (one small jump), and the
# ablations.
caper_add_tests(apps_tests DIRS apps/caper apps/run_folder apps/ablation apps/robust
                DEPS caper_run_folder caper_ablation caper_robust caper_optimization caper_models)
foreach(target apps_tests apps_tests_slow)
  add_dependencies(${target} caper)
  target_compile_definitions(${target} PRIVATE CAPER_CLI="$<TARGET_FILE:caper>")
  target_link_libraries(${target} PRIVATE nlohmann_json::nlohmann_json)
endforeach()

# The installed package: installed, moved, and two examples built on their own against it.
add_test(NAME PackageTest.InstallMoveAndBuildTheExamples
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/install_test.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${CMAKE_GENERATOR})
set_tests_properties(PackageTest.InstallMoveAndBuildTheExamples PROPERTIES LABELS package
                     TIMEOUT 600)

# Fuzz targets (test/fuzz): the task loader, the URDF loader and the run-folder readers. Built
# with libFuzzer under CAPER_FUZZ (clang; scripts/fuzz), else with fuzz_driver.cc's main, which
# runs the committed corpus and seeded mutations of it: briefly in the default run, longer in the
# slow one.
set(caper_fuzz_deps_task_file caper_optimization)
set(caper_fuzz_deps_urdf caper_models)
set(caper_fuzz_deps_run_folder caper_report caper_optimization nlohmann_json::nlohmann_json)
foreach(target task_file urdf run_folder)
  add_executable(fuzz_${target} fuzz/${target}_fuzz.cc)
  target_link_libraries(fuzz_${target} PRIVATE ${caper_fuzz_deps_${target}})
  caper_set_warnings(fuzz_${target})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
  if(CAPER_FUZZ)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${target} PRIVATE fuzz/fuzz_driver.cc)
    add_test(NAME Fuzz.${target} COMMAND fuzz_${target} --runs 3000 ${corpus})
    add_test(NAME FuzzSlow.${target} COMMAND fuzz_${target} --runs 300000 --seed 2 ${corpus})
    set_tests_properties(Fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 300
                         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(FuzzSlow.${target} PROPERTIES LABELS slow TIMEOUT 3600
                         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endforeach()
