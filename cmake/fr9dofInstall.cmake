# Install rules and the exported CMake package: find_package(fr9dof) gives fr9dof::fr9dof
# (the core) and fr9dof::io (configs, decks, results files); COMPONENTS io asks for the latter.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FR9DOF_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/fr9dof")

install(TARGETS fr9dof fr9dof_io
    EXPORT fr9dofTargets
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
    INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/fr9dof"
    DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(EXPORT fr9dofTargets
    NAMESPACE fr9dof::
    DESTINATION "${FR9DOF_INSTALL_CMAKEDIR}")

# A static libfr9dof.a carries its private dependencies into the consumer's link line
# ($<LINK_ONLY:fmt::fmt>, ...), so the package config must find them too.
get_target_property(_fr9dof_type fr9dof_io TYPE)
if(_fr9dof_type STREQUAL "STATIC_LIBRARY")
    set(FR9DOF_STATIC ON)
else()
    set(FR9DOF_STATIC OFF)
endif()
unset(_fr9dof_type)

configure_package_config_file(
    "${PROJECT_SOURCE_DIR}/cmake/fr9dofConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/fr9dofConfig.cmake"
    INSTALL_DESTINATION "${FR9DOF_INSTALL_CMAKEDIR}")
write_basic_package_version_file(
    "${PROJECT_BINARY_DIR}/fr9dofConfigVersion.cmake"
    VERSION "${PROJECT_VERSION}"
    COMPATIBILITY SameMajorVersion)
install(FILES
    "${PROJECT_BINARY_DIR}/fr9dofConfig.cmake"
    "${PROJECT_BINARY_DIR}/fr9dofConfigVersion.cmake"
    DESTINATION "${FR9DOF_INSTALL_CMAKEDIR}")
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/fr9dof")
