# Installing and packaging (docs/hardening.md): the binary, man pages and completions (in
# src/cli/CMakeLists.txt), plus the JSON Schemas, the public headers, every module library and
# a CMake package, so that a consumer writes
#   find_package(mdesc REQUIRED)
#   target_link_libraries(app PRIVATE mdesc::mdesc)
# and CPack's .deb of all of it.
include(CMakePackageConfigHelpers)

get_property(_mdesc_modules GLOBAL PROPERTY MDESC_MODULES)

# mdesc::mdesc: every module library at once. Modules stay reachable one by one as
# mdesc::source, mdesc::syntax, ... (their EXPORT_NAME).
add_library(mdesc_all INTERFACE)
add_library(mdesc::mdesc ALIAS mdesc_all)
set_target_properties(mdesc_all PROPERTIES EXPORT_NAME mdesc)
target_link_libraries(mdesc_all INTERFACE ${_mdesc_modules})

set(MDESC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mdesc CACHE STRING
    "Where mdescConfig.cmake is installed, relative to the prefix")
install(TARGETS ${_mdesc_modules} mdesc_all EXPORT mdescTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/mdesc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT development)
install(EXPORT mdescTargets NAMESPACE mdesc:: DESTINATION ${MDESC_INSTALL_CMAKEDIR}
        COMPONENT development)

# The exported static libraries need only their public header dependencies found again: the
# live module reaches ROS through its plugin (installed with the binary, src/live), not by
# linking it.
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mdescConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mdescConfig.cmake INSTALL_DESTINATION ${MDESC_INSTALL_CMAKEDIR})
# 0.x: minor versions may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mdescConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mdescConfig.cmake ${PROJECT_BINARY_DIR}/mdescConfigVersion.cmake
        DESTINATION ${MDESC_INSTALL_CMAKEDIR} COMPONENT development)

# The JSON Schemas of the file formats (also printed by `mdesc schema`).
file(GLOB _mdesc_schemas ${PROJECT_SOURCE_DIR}/schemas/*.schema.json)
install(FILES ${_mdesc_schemas} DESTINATION ${CMAKE_INSTALL_DATADIR}/mdesc/schemas)

# ---- CPack: one .deb with everything ------------------------------------------------------
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME mdesc)
set(CPACK_PACKAGE_VENDOR "mdesc")
set(CPACK_PACKAGE_CONTACT "mdesc maintainers <mdesc@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
# Runtime dependencies from the shared libraries of the binary and the ROS plugin
# (dpkg-shlibdeps): libc, libstdc++, libfmt, and roscpp / rosbag_storage for the plugin when
# live was built with them. libspnav is loaded only by `live --input spacenav` (dlopen), so it
# is recommended with its daemon rather than required.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libspnav0, spacenavd")
# The headers and the CMake package need these to compile against.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, libfmt-dev, nlohmann-json3-dev, cmake")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Lint, ground, score and explain motion-descriptor PDDL domains.\n The mdesc command with its man pages, shell completions and JSON Schemas, and the\n libraries, headers and CMake package (find_package(mdesc)) to build on them.")
include(CPack)
