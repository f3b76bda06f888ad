add_library(auv_tuner
    src/compare.cpp
    src/plot.cpp
    src/report.cpp)
add_library(auv::tuner ALIAS auv_tuner)
target_include_directories(auv_tuner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(auv_tuner PUBLIC auv::core PRIVATE nlohmann_json::nlohmann_json Threads::Threads auv_warnings)

add_executable(auvtune src/main.cpp)
target_link_libraries(auvtune PRIVATE auv::tuner auv::core CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads auv_warnings)
