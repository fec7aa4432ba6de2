# analysis: from recorded choices to the paper's tables (records -> RunSummary -> report).
# It runs no trial of the protocol (experiment/ does); the one simulation left here is the
# robot fit's short BODY run (robot_fit.cpp, robot_body_rms).
find_package(Boost REQUIRED)
add_library(dyadsim_analysis
  stats.cpp
  extract.cpp
  predictors.cpp
  summary.cpp
  summary_json.cpp
  report.cpp
  report_html.cpp
  plots.cpp
  robot_fit.cpp
  regress.cpp
)
target_link_libraries(dyadsim_analysis PUBLIC dyadsim_scenarios nlohmann_json::nlohmann_json PRIVATE Boost::headers)
