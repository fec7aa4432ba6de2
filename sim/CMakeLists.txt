# sim: the plant. The only folder that includes <ode/ode.h>.
add_library(dyadsim_sim
  field.cpp
  params.cpp
  random.cpp
  ode_world.cpp
  rig.cpp
)
target_include_directories(dyadsim_sim PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Boost REQUIRED)  # Boost.Random's normal distribution (random.cpp), header-only
target_link_libraries(dyadsim_sim PRIVATE PkgConfig::ODE Boost::headers PUBLIC random123)
