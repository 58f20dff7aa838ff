# caper_ablation: the paper's §IV-B comparisons, each the Fig. 2 pipeline with one block swapped.
caper_add_library(caper_ablation DIRS . DEPS caper_systems caper_optimization
                  caper_models nlohmann_json::nlohmann_json)
