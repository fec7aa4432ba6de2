add_executable(dyadsim dyadsim.cpp)
target_include_directories(dyadsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dyadsim PRIVATE dyadsim_controllers CLI11::CLI11 nlohmann_json::nlohmann_json)
