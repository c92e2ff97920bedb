include(CMakePackageConfigHelpers)

# One export set per component: find_package(tss_inverse COMPONENTS core) loads only core's
# targets and dependencies.
install(TARGETS tss_inverse_core EXPORT tss_inverse_coreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS tss_inverse_models EXPORT tss_inverse_modelsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# With the JSBSim adapter, io depends on it (and on the libJSBSim.a it was built with).
set(tss_io_targets tss_inverse_io tss_inverse)
if(TSS_WITH_JSBSIM)
  list(APPEND tss_io_targets tss_inverse_jsbsim)
endif()
install(TARGETS ${tss_io_targets} EXPORT tss_inverse_ioTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(TSS_WITH_JSBSIM)
  install(DIRECTORY include/tss DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
else()  # the adapter's header only where it is built
  install(DIRECTORY include/tss DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          PATTERN "jsbsim" EXCLUDE)
endif()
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
