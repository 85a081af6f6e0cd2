# One Catch2 executable holding every tests/*.test.cpp; each TEST_CASE becomes a ctest.
include(Catch) # catch_discover_tests, from Debian's catch2 package

file(GLOB FR9DOF_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp")

add_executable(fr9dof_tests main.cpp ${FR9DOF_TEST_SOURCES})
target_include_directories(fr9dof_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fr9dof_tests PRIVATE
    fr9dof::fr9dof fr9dof::io fmt::fmt nlohmann_json::nlohmann_json Catch2::Catch2)
target_compile_definitions(fr9dof_tests PRIVATE
    "FR9DOF_TEST_DATA_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/data\""
    "FR9DOF_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
if(TARGET fr9dof_cli)
    target_compile_definitions(fr9dof_tests PRIVATE
        "FR9DOF_CLI_PATH=\"$<TARGET_FILE:fr9dof_cli>\"")
    add_dependencies(fr9dof_tests fr9dof_cli) # tests that run the CLI need it built
endif()
fr9dof_set_warnings(fr9dof_tests)

catch_discover_tests(fr9dof_tests)
