caper_add_library(caper_models DIRS multibody srb contact a1 DEPS caper_math caper_urdfdom Eigen3::Eigen)
# Where the A1 URDF lives in the source tree (models/a1/a1_parameters.cc: A1UrdfPath()).
target_compile_definitions(caper_models PRIVATE CAPER_A1_URDF_PATH="${PROJECT_SOURCE_DIR}/data/robots/a1/a1.urdf")
