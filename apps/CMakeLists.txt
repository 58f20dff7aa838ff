# The product: the `caper` command-line tool (caper/) on libraries of its own: the run folder
# with its plan cache and summary (run_folder/), the ablation experiments (ablation/) and the
# robustness trials (robust/).
add_subdirectory(run_folder)
add_subdirectory(ablation)
add_subdirectory(robust)
add_subdirectory(caper)
