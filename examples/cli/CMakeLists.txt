# The `caper` command-line tool: one subcommand per file (model_command.cc, ...).
add_executable(caper main.cc model_command.cc tasks_command.cc plan_command.cc jump_run.cc
                     run_command.cc)
target_link_libraries(caper PRIVATE caper_models caper_optimization caper_systems CLI11::CLI11
                                    nlohmann_json::nlohmann_json)
caper_set_warnings(caper)
# `caper report DIR` (report_command.cc) writes through caper_report (report/).
target_sources(caper PRIVATE report_command.cc)
target_link_libraries(caper PRIVATE caper_report)
# `caper ablate` (ablate_command.cc) on the ablation library caper_ablation (examples/ablation/:
# the Fig. 2 pipeline with one block swapped, issue #7), which the tests link too.
caper_add_library(caper_ablation DIRS ../ablation DEPS caper_systems caper_optimization caper_models
                  nlohmann_json::nlohmann_json)
target_sources(caper PRIVATE ablate_command.cc)
target_link_libraries(caper PRIVATE caper_ablation)
# Every command includes CLI11 (header-only, ~14 s a file to compile): one batch parses it once.
caper_compile_in_batches(caper)
