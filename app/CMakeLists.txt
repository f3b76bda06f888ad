# auvtune, the command-line tool: one file per subcommand in commands/.
add_executable(auvtune
    main.cpp
    commands/bench_command.cpp
    commands/campaign_command.cpp
    commands/check_command.cpp
    commands/command.cpp
    commands/compare_command.cpp
    commands/evaluate_command.cpp
    commands/excite_command.cpp
    commands/fields_command.cpp
    commands/fit_command.cpp
    commands/plot_command.cpp
    commands/rescale_command.cpp
    commands/run_command.cpp
    commands/tune_command.cpp)
target_include_directories(auvtune PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# MPI when found (Debian: libopenmpi-dev): the same binary, which starts MPI only under mpirun
if(AUVTUNE_WITH_MPI AND MPI_CXX_FOUND)
  target_sources(auvtune PRIVATE cluster_mpi.cpp)
  target_link_libraries(auvtune PRIVATE MPI::MPI_CXX)
else()
  target_sources(auvtune PRIVATE cluster_none.cpp)
endif()
# `auvtune bench` records how the benchmarked code was compiled (the same build as auv_bench)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _auv_bt)
set_source_files_properties(commands/bench_command.cpp PROPERTIES COMPILE_DEFINITIONS
    "AUVTUNE_BUILD_DESCRIPTION=\"${CMAKE_BUILD_TYPE}, ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_auv_bt}}\"")
target_link_libraries(auvtune PRIVATE auvtune::report auvtune::tuner auvtune::fitter auvtune::core CLI11::CLI11
                                      Threads::Threads $<BUILD_INTERFACE:auv_warnings>)
