# The `caper` command-line tool: one subcommand per file (model_command.cc, ...).
file(GLOB caper_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(caper ${caper_cli_sources})
target_link_libraries(caper PRIVATE caper_run_folder caper_ablation caper_robust caper_report caper_systems
                                    caper_optimization caper_models CLI11::CLI11
                                    nlohmann_json::nlohmann_json)
caper_set_warnings(caper)
# Every command includes CLI11 (header-only, ~14 s a file to compile): one batch parses it once.
caper_compile_in_batches(caper)
install(TARGETS caper RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
