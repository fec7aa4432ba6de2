find_package(benchmark REQUIRED)
add_executable(dyadsim_bench bench_tick.cpp)
# The reference measurement steps a raw ODE world of the same bodies, so this one
# program may see ODE through sim's internal world header.
target_link_libraries(dyadsim_bench PRIVATE dyadsim_controllers PkgConfig::ODE benchmark::benchmark)
