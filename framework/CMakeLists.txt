# framework/: robot-agnostic. common/ (the data folder, the version) and math/ are libraries of
# their own so that models/ can use them without the systems framework.

# The source revision, refreshed at every build (a custom command that always runs, writing only
# on a change).
set(caper_revision_cc ${PROJECT_BINARY_DIR}/generated/caper_revision.cc)
add_custom_target(caper_revision
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                          -DOUTPUT=${caper_revision_cc} -P ${PROJECT_SOURCE_DIR}/cmake/CaperRevision.cmake
                  BYPRODUCTS ${caper_revision_cc}
                  COMMENT "Recording the source revision" VERBATIM)
caper_add_library(caper_common DIRS common PRIVATE_DEPS ${CMAKE_DL_LIBS})
target_sources(caper_common PRIVATE ${caper_revision_cc})
add_dependencies(caper_common caper_revision caper_data)
# Relative paths from the library and program folders to the data folder (the install layout's,
# which the build tree mirrors).
file(RELATIVE_PATH caper_data_from_lib ${CMAKE_INSTALL_FULL_LIBDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/caper)
file(RELATIVE_PATH caper_data_from_bin ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/caper)
target_compile_definitions(caper_common PRIVATE CAPER_VERSION="${PROJECT_VERSION}"
                           CAPER_DATA_FROM_LIBDIR="${caper_data_from_lib}"
                           CAPER_DATA_FROM_BINDIR="${caper_data_from_bin}")

caper_add_library(caper_math DIRS math DEPS Eigen3::Eigen)
caper_add_library(caper_framework DIRS core primitives simulator
                  DEPS caper_common caper_math Eigen3::Eigen SUNDIALS::arkode SUNDIALS::cvode
                       SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
                  PRIVATE_DEPS Boost::boost)
