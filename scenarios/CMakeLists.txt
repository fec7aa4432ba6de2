# scenarios: the tracking task and scenario builders shared by apps, tests and benches.
add_library(dyadsim_scenarios
  task.cpp
)
target_link_libraries(dyadsim_scenarios PUBLIC dyadsim_sim)
