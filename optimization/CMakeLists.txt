caper_add_library(caper_optimization DIRS nlp qp srb_timing full_body jump_task
                  DEPS caper_models caper_math PkgConfig::IPOPT NLopt::nlopt yaml-cpp Eigen3::Eigen)
