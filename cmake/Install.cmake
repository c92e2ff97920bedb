include(CMakePackageConfigHelpers)

# One export set per component: find_package(tss_inverse COMPONENTS core) loads only core's
# targets and dependencies.
install(TARGETS tss_inverse_core EXPORT tss_inverse_coreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS tss_inverse_models EXPORT tss_inverse_modelsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS tss_inverse_io tss_inverse EXPORT tss_inverse_ioTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tss DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${TSS_DATA_INSTALL_DIR})
foreach(component core models io)
  install(EXPORT tss_inverse_${component}Targets NAMESPACE tss_inverse::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tss_inverse)
endforeach()

configure_package_config_file(cmake/tss_inverseConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tss_inverseConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tss_inverse
  PATH_VARS TSS_DATA_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tss_inverseConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tss_inverseConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/tss_inverseConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tss_inverse)
