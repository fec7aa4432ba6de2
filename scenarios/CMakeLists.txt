# scenarios: the task, scenario files, the paper's protocol and the trial runner, shared
# by apps, tests and benches.
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
add_library(dyadsim_scenarios
  task.cpp
  scenario.cpp
  scenario_text.cpp
  scenario_doc.cpp
  scenario_validate.cpp
  protocol.cpp
  screen.cpp
  trial.cpp
  trial_io.cpp
  samples_writer.cpp
  table.cpp
  agent_factory.cpp
)
target_link_libraries(dyadsim_scenarios PUBLIC dyadsim_agents PRIVATE yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
