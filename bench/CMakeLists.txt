add_executable(auv_bench bench_core.cpp)
target_link_libraries(auv_bench PRIVATE auv::core benchmark::benchmark auv_warnings)
