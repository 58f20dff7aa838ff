caper_add_library(caper_models DIRS multibody srb contact a1 DEPS caper_common caper_math Eigen3::Eigen
                  PRIVATE_DEPS caper_urdfdom)
