add_executable(auv_bench bench_core.cpp bench_fit.cpp bench_tune.cpp)
target_link_libraries(auv_bench PRIVATE auv::core auv::tuner auv::fitter benchmark::benchmark auv_warnings)
target_compile_definitions(auv_bench PRIVATE AUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
