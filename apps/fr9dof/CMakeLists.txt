# The thin CLI: target fr9dof_cli, installed program "fr9dof".
file(GLOB FR9DOF_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(NOT FR9DOF_CLI_SOURCES)
    message(STATUS "fr9dof: no sources in apps/fr9dof yet, CLI not built")
    return()
endif()

add_executable(fr9dof_cli ${FR9DOF_CLI_SOURCES})
target_link_libraries(fr9dof_cli PRIVATE fr9dof::io fr9dof::fr9dof fmt::fmt CLI11::CLI11)
set_target_properties(fr9dof_cli PROPERTIES
    OUTPUT_NAME fr9dof
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
fr9dof_set_warnings(fr9dof_cli)

install(TARGETS fr9dof_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
if(EXISTS "${PROJECT_SOURCE_DIR}/schema/fr9dof-config.schema.json")
    install(FILES "${PROJECT_SOURCE_DIR}/schema/fr9dof-config.schema.json"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/fr9dof")
endif()
