# One Google Benchmark program; `auvtune bench` runs all of it and renders every benchmark.
# Add further benchmark sources (bench_tune.cpp, bench_fit.cpp) to this list: bench_core.cpp holds
# BENCHMARK_MAIN(), the others only register benchmarks.
add_executable(auv_bench
    bench_core.cpp)
target_link_libraries(auv_bench PRIVATE auv::tuner auv::core benchmark::benchmark auv_warnings)
