# auv_report: what auvtune writes and reads back as reports: the common stamp, the report schema,
# `check`, the compare tables, the run, tune and fit reports, the benchmark tables and every figure.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schema/report.schema.json)
file(READ ${PROJECT_SOURCE_DIR}/schema/report.schema.json AUV_REPORT_SCHEMA)
configure_file(src/schema_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp @ONLY)
add_library(auv_report
    src/bench_table.cpp
    src/campaign_report.cpp
    src/check.cpp
    src/compare_tables.cpp
    src/paired.cpp
    src/figures.cpp
    src/fit_report.cpp
    src/run_report.cpp
    src/schema.cpp
    src/stamp.cpp
    src/tune_report.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp)
add_library(auvtune::report ALIAS auv_report)
target_include_directories(auv_report
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auv_report PUBLIC auvtune::campaign auvtune::tuner auvtune::fitter auvtune::eval auvtune::core PRIVATE $<BUILD_INTERFACE:auv_warnings>)
set_target_properties(auv_report PROPERTIES EXPORT_NAME report)
# the git revision is read at configure time (re-run cmake to refresh it)
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE AUVTUNE_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT AUVTUNE_GIT_REVISION)
  set(AUVTUNE_GIT_REVISION unknown)
endif()
set_source_files_properties(src/stamp.cpp PROPERTIES COMPILE_DEFINITIONS "AUVTUNE_GIT_REVISION=\"${AUVTUNE_GIT_REVISION}\"")
