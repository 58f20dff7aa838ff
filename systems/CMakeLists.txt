caper_add_library(caper_systems DIRS planners controllers plant pipeline DEPS caper_framework caper_optimization
                  caper_models)
