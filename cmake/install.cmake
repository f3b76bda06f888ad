# `cmake --install`: the libraries, their public headers, the auvtune tool, the configs/ presets
# and a CMake package, so that a downstream project can
#   find_package(auvtune REQUIRED COMPONENTS core)   # Eigen alone
#   target_link_libraries(app PRIVATE auvtune::core)
# (COMPONENTS eval and campaign need Eigen alone; fitter, tuner, report add Ceres and NLopt; no
# COMPONENTS: everything installed).
include(CMakePackageConfigHelpers)
set(AUVTUNE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/auvtune)

set(_auv_targets auv_io auv_core auv_eval auv_campaign)
set(_auv_headers io/include/ core/include/ eval/include/ campaign/include/)
if(AUVTUNE_BUILD_FITTER)
  list(APPEND _auv_targets auv_fitter)
  list(APPEND _auv_headers fitter/include/)
endif()
if(AUVTUNE_BUILD_TUNER)
  list(APPEND _auv_targets auv_tuner)
  list(APPEND _auv_headers tuner/include/)
endif()
if(AUVTUNE_BUILD_APP)
  list(APPEND _auv_targets auv_report auvtune)
  list(APPEND _auv_headers report/include/)
endif()

install(TARGETS ${_auv_targets}
        EXPORT auvtuneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(dir IN LISTS _auv_headers)
  install(DIRECTORY ${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/auv/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/auv)
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/auvtune/configs)
install(EXPORT auvtuneTargets NAMESPACE auvtune:: DESTINATION ${AUVTUNE_INSTALL_CMAKEDIR})

configure_package_config_file(cmake/auvtuneConfig.cmake.in ${PROJECT_BINARY_DIR}/auvtuneConfig.cmake
                              INSTALL_DESTINATION ${AUVTUNE_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/auvtuneConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/auvtuneConfig.cmake ${PROJECT_BINARY_DIR}/auvtuneConfigVersion.cmake
        DESTINATION ${AUVTUNE_INSTALL_CMAKEDIR})
