# auv_io: the vocabulary of every configuration (field tables, rules, ConfigError, number
# formatting), the one strict JSON reader and writer, and the one file reader and writer.
# nlohmann-json is included by these sources only; no installed header mentions it.
add_library(auv_io
    src/field_bytes.cpp
    src/field_io.cpp
    src/fields.cpp
    src/files.cpp
    src/hash.cpp
    src/json.cpp
    src/json_schema.cpp)
add_library(auvtune::io ALIAS auv_io)
target_include_directories(auv_io PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auv_io
    PUBLIC Eigen3::Eigen
    PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:auv_warnings>)
set_target_properties(auv_io PROPERTIES EXPORT_NAME io)
