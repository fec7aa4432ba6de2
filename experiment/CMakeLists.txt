# experiment: runs the protocol's trials and hands their records to analysis/: one
# replication (reproduce), many (the batch aggregate), a grid of them (sweep) and the
# calibration search. apps/ parses options and calls it.
add_library(dyadsim_experiment
  experiment.cpp
  batch.cpp
  calibrate.cpp
  sweep.cpp
  robot_probe.cpp
)
find_package(yaml-cpp REQUIRED)
target_link_libraries(dyadsim_experiment PUBLIC dyadsim_analysis PRIVATE yaml-cpp)
