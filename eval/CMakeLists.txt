# auv_eval: the evaluation layer between the core and {tuner, campaign}: scenario sets and their
# generators, the run record, and the one Evaluate(entries x scenarios) with a pluggable back end
# (this process's threads; MPI ranks in the app), plus the suite's evaluation (`compare`).
add_library(auv_eval
    src/evaluate.cpp
    src/run_record.cpp
    src/scenario_set.cpp
    src/suite_run.cpp)
add_library(auvtune::eval ALIAS auv_eval)
target_include_directories(auv_eval
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auv_eval PUBLIC auvtune::core PRIVATE $<BUILD_INTERFACE:auv_warnings>)
set_target_properties(auv_eval PROPERTIES EXPORT_NAME eval)
