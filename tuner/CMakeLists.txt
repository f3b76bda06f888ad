# auv_tuner: the NLopt search over gains (optimizer), tuning jobs, their objective, the tuning run
# and its checkpoints. NLopt is PRIVATE: no public header includes it.
add_library(auv_tuner
    src/checkpoint.cpp
    src/optimizer.cpp
    src/tune.cpp
    src/tune_job.cpp)
add_library(auvtune::tuner ALIAS auv_tuner)
target_include_directories(auv_tuner
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auv_tuner PUBLIC auvtune::eval auvtune::core PRIVATE NLopt::nlopt $<BUILD_INTERFACE:auv_warnings>)
set_target_properties(auv_tuner PROPERTIES EXPORT_NAME tuner)
