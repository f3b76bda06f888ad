# libFuzzer targets, one per reader (clang; AUVTUNE_FUZZ=ON builds the whole tree with
# -fsanitize=fuzzer-no-link,address,undefined). Each target takes arbitrary bytes and must turn bad
# input into a ConfigError. `ctest` replays the seed corpus and every regression input found so far
# (fuzz/regressions/TARGET/); scripts/fuzz.sh runs each target for a while (CI: about a minute each).
set(AUV_FUZZ_TARGETS
    campaign campaign_rows checkpoint csv_log excite fit_config gains report scenario suite tolerance tune_job
    vehicle)
foreach(t IN LISTS AUV_FUZZ_TARGETS)
  add_executable(${t}_fuzz ${t}_fuzz.cpp)
  target_link_libraries(${t}_fuzz PRIVATE auvtune::report auvtune::campaign auvtune::tuner auvtune::fitter auvtune::core)
  target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${t}_fuzz PRIVATE AUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # the regression inputs (and the seeds) replayed as a test: a fixed crash must stay fixed
  if(AUVTUNE_BUILD_TESTS)
    add_test(NAME Fuzz.${t}.RegressionInputsAreRejectedCleanly
             COMMAND ${t}_fuzz -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  endif()
endforeach()
