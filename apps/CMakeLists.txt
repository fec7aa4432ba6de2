add_executable(dyadsim
  dyadsim.cpp
  cmd_probe.cpp
  cmd_task.cpp
  cmd_trial.cpp
  cmd_scenario.cpp
  cmd_reproduce.cpp
  cmd_robot.cpp
  cmd_render.cpp
  cmd_calibrate.cpp
  cmd_batch.cpp
  cmd_sweep.cpp
  scenario_options.cpp
)
target_include_directories(dyadsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dyadsim PRIVATE dyadsim_analysis dyadsim_render CLI11::CLI11 nlohmann_json::nlohmann_json)
