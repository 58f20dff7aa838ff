caper_add_library(caper_models DIRS multibody srb contact a1 DEPS caper_math caper_urdfdom Eigen3::Eigen)
