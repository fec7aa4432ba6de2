add_executable(dyadsim
  dyadsim.cpp
  cmd_probe.cpp
  cmd_task.cpp
  cmd_trial.cpp
  cmd_scenario.cpp
  cmd_reproduce.cpp
  cmd_robot.cpp
  cmd_human.cpp
  cmd_render.cpp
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
)
target_include_directories(dyadsim PRIVATE ${PROJECT_SOURCE_DIR})
find_package(ZLIB REQUIRED)  # CRC-32 of the output manifests (apps/output_set.h)
find_package(PkgConfig REQUIRED)  # HDF5 by pkg-config: the project enables no C compiler for FindHDF5
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # trial --samples-format h5 (apps/samples_h5.h)
target_link_libraries(dyadsim PRIVATE dyadsim_analysis dyadsim_render CLI11::CLI11 nlohmann_json::nlohmann_json ZLIB::ZLIB
                      PkgConfig::HDF5)
if(DYADSIM_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_compile_definitions(dyadsim PRIVATE DYADSIM_WITH_MPI)
  target_link_libraries(dyadsim PRIVATE MPI::MPI_CXX)
endif()
