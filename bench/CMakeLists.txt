find_package(benchmark REQUIRED)
# One program, so that every figure and its reference come from the same run.
add_executable(dyadsim_bench bench_main.cpp bench_tick.cpp bench_trial.cpp bench_samples.cpp bench_render.cpp
                             bench_replication.cpp)
target_include_directories(dyadsim_bench PRIVATE ${PROJECT_SOURCE_DIR})
# The reference measurement steps a raw ODE world of the same bodies, so this one
# program may see ODE through sim's internal world header.
target_link_libraries(dyadsim_bench PRIVATE dyadsim_experiment dyadsim_render PkgConfig::ODE benchmark::benchmark)
