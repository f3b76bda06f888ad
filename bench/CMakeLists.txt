add_executable(auv_bench bench_core.cpp bench_fit.cpp)
target_link_libraries(auv_bench PRIVATE auv::core auv::fitter benchmark::benchmark auv_warnings)
