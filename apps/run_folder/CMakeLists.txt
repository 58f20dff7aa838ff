# caper_run_folder: a jump's run folder (plans, cache, CSV logs, summary.json), shared by the CLI's
# commands and the ablations.
caper_add_library(caper_run_folder DIRS . DEPS caper_systems caper_optimization caper_models
                  nlohmann_json::nlohmann_json)
