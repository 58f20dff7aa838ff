caper_add_library(caper_systems DIRS planners controllers plant sensing pipeline
                  DEPS caper_framework caper_optimization
                  caper_models)
