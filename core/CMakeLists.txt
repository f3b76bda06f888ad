# configs/*.json are compiled in, so the default job runs from the binary alone
set(AUV_EMBEDDED_CONFIGS
    scenarios/table1.json
    scenarios/table2.json
    vehicles/paper.json
    gains/los_pid.default.json
    gains/gappc.paper.json
    gains/ppc.paper.json
    gains/dcarc.paper.json
    suites/paper.json)
set(_embedded_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_configs.cpp")
set(_abs_configs)
foreach(f IN LISTS AUV_EMBEDDED_CONFIGS)
  list(APPEND _abs_configs "${PROJECT_SOURCE_DIR}/configs/${f}")
endforeach()
string(REPLACE ";" "|" _files_arg "${AUV_EMBEDDED_CONFIGS}")
add_custom_command(
  OUTPUT "${_embedded_cpp}"
  COMMAND ${CMAKE_COMMAND} -DOUT=${_embedded_cpp} -DROOT=${PROJECT_SOURCE_DIR}/configs
          "-DFILES=${_files_arg}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_configs.cmake
  DEPENDS ${_abs_configs} ${CMAKE_CURRENT_SOURCE_DIR}/embed_configs.cmake
  COMMENT "Embedding configs/ into auv_core"
  VERBATIM)

# auv_core: vehicle model, currents, trajectories, integrator, controllers (and their registry),
# the simulator loop, metrics, logs and the configuration files. Depends on Eigen and auv_io.
add_library(auv_core
    src/config_io.cpp
    src/actuators.cpp
    src/controller.cpp
    src/sensors.cpp
    src/controller_registry.cpp
    src/gain_scaling.cpp
    src/current.cpp
    src/dcarc.cpp
    src/log.cpp
    src/log_csv.cpp
    src/los_pid.cpp
    src/metrics.cpp
    src/parallel.cpp
    src/prescribed_performance.cpp
    src/scenario.cpp
    src/simulator.cpp
    src/trajectory.cpp
    src/waypoint_path.cpp
    src/vehicle_model.cpp
    "${_embedded_cpp}")
add_library(auvtune::core ALIAS auv_core)
target_include_directories(auv_core
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(auv_core PUBLIC auvtune::io Eigen3::Eigen Threads::Threads PRIVATE $<BUILD_INTERFACE:auv_warnings>)
set_target_properties(auv_core PROPERTIES EXPORT_NAME core)
# no errno from math functions: lets sqrt inline; results are unchanged (IEEE semantics kept)
target_compile_options(auv_core PRIVATE -fno-math-errno)
