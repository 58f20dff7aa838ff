# caper_robust: `caper robust`, the closed loop under random perturbations (Monte Carlo), on the
# run folder's plans.
caper_add_library(caper_robust DIRS . DEPS caper_run_folder caper_report caper_systems
                  caper_optimization caper_models nlohmann_json::nlohmann_json
                  PRIVATE_DEPS yaml-cpp Threads::Threads)
