add_library(auv_tuner
    src/bench_table.cpp
    src/check.cpp
    src/compare.cpp
    src/figures.cpp
    src/json_schema.cpp
    src/optimizer.cpp
    src/parallel.cpp
    src/plot.cpp
    src/report.cpp
    src/report_stamp.cpp
    src/tune.cpp
    src/tune_job.cpp
    "${CMAKE_CURRENT_BINARY_DIR}/report_schema.cpp")
add_library(auv::tuner ALIAS auv_tuner)
# the report schema is compiled in, so `auvtune check` validates without the source tree
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schema/report.schema.json)
file(READ ${PROJECT_SOURCE_DIR}/schema/report.schema.json AUV_REPORT_SCHEMA)
configure_file(src/report_schema.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/report_schema.cpp @ONLY)
# the git revision is read at configure time (re-run cmake to refresh it)
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE AUVTUNE_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT AUVTUNE_GIT_REVISION)
  set(AUVTUNE_GIT_REVISION unknown)
endif()
set_source_files_properties(src/report_stamp.cpp PROPERTIES COMPILE_DEFINITIONS
    "AUVTUNE_VERSION=\"${PROJECT_VERSION}\";AUVTUNE_GIT_REVISION=\"${AUVTUNE_GIT_REVISION}\"")
target_include_directories(auv_tuner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(auv_tuner PUBLIC auv::core PRIVATE NLopt::nlopt nlohmann_json::nlohmann_json Threads::Threads auv_warnings)

# the command-line tool: one file per subcommand under src/cli/
add_executable(auvtune
    src/main.cpp
    src/cli/bench_command.cpp
    src/cli/check_command.cpp
    src/cli/command.cpp
    src/cli/compare_command.cpp
    src/cli/excite_command.cpp
    src/cli/fields_command.cpp
    src/cli/fit_command.cpp
    src/cli/plot_command.cpp
    src/cli/run_command.cpp
    src/cli/tune_command.cpp)
target_include_directories(auvtune PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# `auvtune bench` records how the benchmarked code was compiled (the same build as auv_bench)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _auv_bt)
set_source_files_properties(src/cli/bench_command.cpp PROPERTIES COMPILE_DEFINITIONS
    "AUVTUNE_BUILD_DESCRIPTION=\"${CMAKE_BUILD_TYPE}, ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_auv_bt}}\"")
target_link_libraries(auvtune PRIVATE auv::tuner auv::fitter auv::core CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads auv_warnings)
