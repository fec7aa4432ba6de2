# The commands and their helpers, one library for the two programs: dyadsim, and
# dyadsim-render, the only one that links OSMesa (its start-up costs every other command).
add_library(dyadsim_cli STATIC
  cli_main.cpp
  cmd_probe.cpp
  cmd_task.cpp
  cmd_trial.cpp
  cmd_scenario.cpp
  cmd_reproduce.cpp
  cmd_robot.cpp
  cmd_human.cpp
  cmd_calibrate.cpp
  cmd_batch.cpp
  cmd_sweep.cpp
  cmd_merge.cpp
  cmd_regress.cpp
  batch_dir.cpp
  output_set.cpp
  mpi_world.cpp
  scenario_options.cpp
  samples_h5.cpp
  provenance.cpp
  progress.cpp
)
add_executable(dyadsim dyadsim.cpp)
add_executable(dyadsim-render render_main.cpp cmd_render.cpp)
target_link_libraries(dyadsim PRIVATE dyadsim_cli)
target_link_libraries(dyadsim-render PRIVATE dyadsim_cli dyadsim_render)
add_dependencies(dyadsim dyadsim-render)  # `dyadsim render` runs it
# The commit dyadsim --version names, asked of git at every build (apps/version.cmake):
# "-dirty" with uncommitted edits to tracked files, "unknown" without git or a checkout.
find_package(Git QUIET)
set(version_h ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/version.h)
add_custom_target(dyadsim_version
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGIT=${GIT_EXECUTABLE}
                          -DVERSION=${PROJECT_VERSION} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/version.h.in -DOUT=${version_h}
                          -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
                  BYPRODUCTS ${version_h} VERBATIM)
add_dependencies(dyadsim_cli dyadsim_version)
target_include_directories(dyadsim_cli PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
find_package(ZLIB REQUIRED)  # CRC-32 of the output manifests (apps/output_set.h)
find_package(PkgConfig REQUIRED)  # HDF5 by pkg-config: the project enables no C compiler for FindHDF5
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # trial --samples-format h5 (apps/samples_h5.h)
target_link_libraries(dyadsim_cli PUBLIC dyadsim_experiment CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB
                      PkgConfig::HDF5)
if(DYADSIM_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_compile_definitions(dyadsim_cli PRIVATE DYADSIM_WITH_MPI)
  target_link_libraries(dyadsim_cli PRIVATE MPI::MPI_CXX)
endif()
