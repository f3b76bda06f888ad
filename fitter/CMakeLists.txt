# auv_fitter: identification of the vehicle model from logs (Ceres), and excitation manoeuvres.
# Ceres is PRIVATE: no public header includes it. Every Ceres template is in src/fit.cpp.
add_library(auv_fitter
    src/equation_error.cpp
    src/excitation.cpp
    src/fit.cpp
    src/fit_io.cpp
    src/fit_options.cpp
    src/ident_log.cpp)
add_library(auv::fitter ALIAS auv_fitter)
target_include_directories(auv_fitter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(auv_fitter PUBLIC auv::core PRIVATE Ceres::ceres nlohmann_json::nlohmann_json auv_warnings)
