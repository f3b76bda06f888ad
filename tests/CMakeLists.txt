# one GoogleTest executable per folder of the tree; tests are discovered by ctest
function(auv_test_executable name)
  # test_dir.cpp: every test writes only in a new folder of its own, removed when it ends
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/test_dir.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE auvtune::core GTest::gtest GTest::gtest_main auv_warnings)
  # tests read what auvtune writes with an independent JSON parser
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE
      AUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      AUV_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

auv_test_executable(io_tests
    io/field_io_test.cpp
    io/files_test.cpp
    io/json_test.cpp)

auv_test_executable(core_tests
    test_dir_test.cpp
    core/alloc_counter.cpp
    core/vehicle_model_test.cpp
    core/current_test.cpp
    core/trajectory_test.cpp
    core/waypoint_path_test.cpp
    core/integrator_test.cpp
    core/error_system_test.cpp
    core/metrics_test.cpp
    core/simulator_test.cpp
    core/los_pid_test.cpp
    core/config_io_test.cpp
    core/log_csv_test.cpp
    core/prescribed_performance_test.cpp
    core/exponential_decay_test.cpp
    core/sensors_test.cpp
    core/random_test.cpp
    core/angles_test.cpp
    core/actuators_test.cpp
    core/dcarc_test.cpp
    core/controller_properties_test.cpp
)

# the two TestDirTest cases in one process: the second sees the first one's folder removed
add_test(NAME TestDirTest.FoldersOfOneProcessAreRemovedBetweenTests
         COMMAND core_tests --gtest_filter=TestDirTest.*)

if(AUVTUNE_BUILD_FITTER)
  auv_test_executable(fitter_tests
      fitter/fit_test.cpp
      fitter/ident_log_test.cpp
      fitter/vehicle_dynamics_test.cpp)
  target_link_libraries(fitter_tests PRIVATE auvtune::fitter Ceres::ceres)
endif()

if(AUVTUNE_BUILD_TUNER)
  auv_test_executable(tuner_tests
      tuner/optimizer_test.cpp
      tuner/tune_job_test.cpp)
  target_link_libraries(tuner_tests PRIVATE auvtune::tuner)
endif()

# the evaluation layer and the campaigns stand on the core alone (no NLopt)
auv_test_executable(eval_tests
    eval/evaluate_test.cpp
    eval/field_bytes_test.cpp)
target_link_libraries(eval_tests PRIVATE auvtune::eval)
auv_test_executable(campaign_tests
    campaign/campaign_run_test.cpp
    campaign/statistics_test.cpp)
target_link_libraries(campaign_tests PRIVATE auvtune::campaign)

if(AUVTUNE_BUILD_APP)
  # the report library and the command-line tool: the tests run the real executable
  auv_test_executable(report_tests
      report/bench_table_test.cpp
      report/check_test.cpp
      report/figures_test.cpp
      report/paired_test.cpp
      report/schema_test.cpp)
  target_link_libraries(report_tests PRIVATE auvtune::report)
  target_compile_definitions(report_tests PRIVATE AUVTUNE_EXE="$<TARGET_FILE:auvtune>")
  add_dependencies(report_tests auvtune)

  auv_test_executable(app_tests
      app/bad_input_test.cpp
      app/cli_test.cpp
      app/fit_cli_test.cpp
      app/tune_cli_test.cpp
      app/campaign_cli_test.cpp
      app/evaluate_cli_test.cpp)
  target_link_libraries(app_tests PRIVATE auvtune::report)
  target_compile_definitions(app_tests PRIVATE AUVTUNE_EXE="$<TARGET_FILE:auvtune>")
  if(AUVTUNE_WITH_MPI AND MPI_CXX_FOUND)
    # auvtune is built with MPI: the campaign tests run it under mpirun too
    target_compile_definitions(app_tests PRIVATE AUVTUNE_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
  add_dependencies(app_tests auvtune)
  if(TARGET auv_bench)
    target_compile_definitions(report_tests PRIVATE AUV_BENCH_EXE="$<TARGET_FILE:auv_bench>")
    add_dependencies(report_tests auv_bench)
  endif()

  # what is left of the Python around the tool: the held-out scorer wraps `auvtune evaluate --job`
  # (its temporary files go to TMPDIR and are removed); the table must list the start and the file
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME Scripts.HeldOutGainsScoresAGainsFileAndTheStartOnAJobsSets
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/held-out-gains.py
                     ${PROJECT_SOURCE_DIR}/tests/data/tune/job.json ${PROJECT_SOURCE_DIR}/configs/gains/gappc.paper.json
                     --auvtune $<TARGET_FILE:auvtune>)
    set_tests_properties(Scripts.HeldOutGainsScoresAGainsFileAndTheStartOnAJobsSets PROPERTIES
                         PASS_REGULAR_EXPRESSION "[|] start [(]the job's gains[)] [|][^\n]*\n[|] [^|]*gappc[.]paper[.]json [|] [0-9]")
    # the job tunes GAPPC: DCARC gains are refused by evaluate, so the script must fail
    add_test(NAME Scripts.HeldOutGainsFailsOnGainsOfAnotherController
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/held-out-gains.py
                     ${PROJECT_SOURCE_DIR}/tests/data/tune/job.json ${PROJECT_SOURCE_DIR}/configs/gains/dcarc.paper.json
                     --auvtune $<TARGET_FILE:auvtune>)
    set_tests_properties(Scripts.HeldOutGainsFailsOnGainsOfAnotherController PROPERTIES WILL_FAIL TRUE)
  endif()
endif()
