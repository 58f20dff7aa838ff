# framework/: robot-agnostic. math/ is its own library so that models/ can use it without the
# systems framework.
caper_add_library(caper_math DIRS math DEPS Eigen3::Eigen)
caper_add_library(caper_framework DIRS core primitives simulator
                  DEPS caper_math Eigen3::Eigen Boost::boost SUNDIALS::arkode SUNDIALS::cvode
                       SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
