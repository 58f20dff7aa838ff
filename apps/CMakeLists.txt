# The product: the `caper` command-line tool (caper/) on two libraries of its own, the run folder
# with its plan cache and summary (run_folder/) and the ablation experiments (ablation/).
add_subdirectory(run_folder)
add_subdirectory(ablation)
add_subdirectory(caper)
