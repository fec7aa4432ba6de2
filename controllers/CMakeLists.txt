# controllers: the 1 kHz control loop. Sees sensor readings, commands motor torques.
add_library(dyadsim_controllers
  pid.cpp
  min_jerk.cpp
  condition.cpp
  coupling.cpp
  closed_loop.cpp
  probe.cpp
)
target_link_libraries(dyadsim_controllers PUBLIC dyadsim_sim PRIVATE Eigen3::Eigen)
