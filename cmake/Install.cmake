# cmake --install: the three binaries, the libraries and their headers, data/ and the scripts, and
# a CMake package, so that another code can
#   find_package(bendcap REQUIRED)
#   target_link_libraries(my_code PRIVATE bendcap::axisym bendcap::threed)
# Layout under the prefix: bin/, lib/ (static libraries), include/bendcap/{common,axisym,threed}/,
# share/bendcap/{data,scripts,python}/ and lib/cmake/bendcap/. The installed bendcap-validate
# finds its data in share/bendcap/ beside its bin/ (validate_main.cpp).
include(CMakePackageConfigHelpers)

set(_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/bendcap)
# Exported as bendcap::NAME; the INTERFACE targets go along because the libraries link them.
set_target_properties(bendcap_common PROPERTIES EXPORT_NAME common)
set_target_properties(bendcap_axisym PROPERTIES EXPORT_NAME axisym)
set_target_properties(bendcap_threed PROPERTIES EXPORT_NAME threed)
set_target_properties(bendcap_codegen PROPERTIES EXPORT_NAME codegen)
set_target_properties(bendcap_warnings PROPERTIES EXPORT_NAME warnings)
set_target_properties(bendcap_sanitize PROPERTIES EXPORT_NAME sanitize)
set_target_properties(bendcap_cli11 PROPERTIES EXPORT_NAME cli11)
install(TARGETS bendcap_common bendcap_axisym_config bendcap_axisym bendcap_threed_config bendcap_threed bendcap_codegen bendcap_warnings bendcap_sanitize
                bendcap_cli11
        EXPORT bendcapTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bendcap)
install(TARGETS bendcap-axisym bendcap-3d bendcap-validate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(_dir common axisym threed)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bendcap/${_dir}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "tests" EXCLUDE PATTERN "fuzz" EXCLUDE)
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/bendcap/data)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/validation/scripts/plot_figures.py
                 ${PROJECT_SOURCE_DIR}/validation/scripts/plot_relaxation.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bendcap/scripts)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/bendcap DESTINATION ${CMAKE_INSTALL_DATADIR}/bendcap/python
        PATTERN "__pycache__" EXCLUDE)
install(EXPORT bendcapTargets NAMESPACE bendcap:: DESTINATION ${_package_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bendcapConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/bendcapConfig.cmake INSTALL_DESTINATION ${_package_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bendcapConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/bendcapConfig.cmake ${PROJECT_BINARY_DIR}/bendcapConfigVersion.cmake
        DESTINATION ${_package_dir})
