# analysis: from trial logs to the paper's tables. Reads logs, never runs simulations.
find_package(Boost REQUIRED)
add_library(dyadsim_analysis
  stats.cpp
  extract.cpp
  predictors.cpp
  summary.cpp
  summary_json.cpp
  report.cpp
  plots.cpp
  experiment.cpp
  robot_fit.cpp
  calibrate.cpp
  batch.cpp
  regress.cpp
)
find_package(yaml-cpp REQUIRED)
target_link_libraries(dyadsim_analysis PUBLIC dyadsim_scenarios nlohmann_json::nlohmann_json PRIVATE Boost::headers yaml-cpp)
