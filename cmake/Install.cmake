include(CMakePackageConfigHelpers)

install(TARGETS tss_inverse EXPORT tss_inverseTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/tss DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${TSS_DATA_INSTALL_DIR})
install(EXPORT tss_inverseTargets NAMESPACE tss_inverse::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tss_inverse)

configure_package_config_file(cmake/tss_inverseConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tss_inverseConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tss_inverse)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tss_inverseConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tss_inverseConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/tss_inverseConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tss_inverse)
