# The thin CLI: target fr9dof_cli, installed program "fr9dof".
file(GLOB FR9DOF_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(NOT FR9DOF_CLI_SOURCES)
    message(STATUS "fr9dof: no sources in apps/fr9dof yet, CLI not built")
    return()
endif()

# The input side (JSON configs, FR9DOF decks) is a static library so that the tests link
# it instead of compiling it again; the fuzz targets compile it with their instrumentation.
set(FR9DOF_CLI_INPUT_SOURCES
    "${CMAKE_CURRENT_SOURCE_DIR}/config.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/deck.cpp")
list(REMOVE_ITEM FR9DOF_CLI_SOURCES ${FR9DOF_CLI_INPUT_SOURCES})
add_library(fr9dof_cli_input STATIC ${FR9DOF_CLI_INPUT_SOURCES})
target_include_directories(fr9dof_cli_input PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fr9dof_cli_input PUBLIC fr9dof::fr9dof fmt::fmt nlohmann_json::nlohmann_json)
fr9dof_set_warnings(fr9dof_cli_input)

add_executable(fr9dof_cli ${FR9DOF_CLI_SOURCES})
target_link_libraries(fr9dof_cli PRIVATE
    fr9dof_cli_input fr9dof::fr9dof fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11)
set_target_properties(fr9dof_cli PROPERTIES
    OUTPUT_NAME fr9dof
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
fr9dof_set_warnings(fr9dof_cli)

install(TARGETS fr9dof_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
if(EXISTS "${PROJECT_SOURCE_DIR}/schema/fr9dof-config.schema.json")
    install(FILES "${PROJECT_SOURCE_DIR}/schema/fr9dof-config.schema.json"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/fr9dof")
endif()
