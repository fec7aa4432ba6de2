# agents: synthetic subjects and the robot partner. Observation in, finger force out.
add_library(dyadsim_agents
  scripted.cpp
  human.cpp
  human_machine.cpp
  human_motor.cpp
  human_perception.cpp
  machine.cpp
  partner_estimate.cpp
  population.cpp
  robot.cpp
  robot_machine.cpp
)
target_link_libraries(dyadsim_agents PUBLIC dyadsim_controllers Eigen3::Eigen)
