# ctest consumer_find_package (cmake -P): install the built project into a prefix under
# the build tree, then configure, build and run examples/consumer against it, the way a
# user embeds the library with find_package(fr9dof).
#
# Inputs (-D): FR9DOF_BUILD_DIR, FR9DOF_CONSUMER_SOURCE_DIR, FR9DOF_WORK_DIR, FR9DOF_CONFIG,
# FR9DOF_VERSION, FR9DOF_GENERATOR, FR9DOF_CXX_COMPILER, FR9DOF_CXX_FLAGS.
cmake_minimum_required(VERSION 3.20)

set(prefix "${FR9DOF_WORK_DIR}/prefix")
set(consumer_build "${FR9DOF_WORK_DIR}/build")
set(config "${FR9DOF_CONFIG}")
if(NOT config)
    set(config Release)
endif()

function(run_step what)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "consumer test: ${what} failed (${status})")
    endif()
endfunction()

file(REMOVE_RECURSE "${FR9DOF_WORK_DIR}")

run_step("install into ${prefix}"
    "${CMAKE_COMMAND}" --install "${FR9DOF_BUILD_DIR}" --prefix "${prefix}" --config "${config}")

# Same compiler and flags as the main build: an -fsanitize build needs them at link time.
run_step("configure examples/consumer"
    "${CMAKE_COMMAND}" -S "${FR9DOF_CONSUMER_SOURCE_DIR}" -B "${consumer_build}"
        -G "${FR9DOF_GENERATOR}"
        "-DCMAKE_BUILD_TYPE=${config}"
        "-DCMAKE_CXX_COMPILER=${FR9DOF_CXX_COMPILER}"
        "-DCMAKE_CXX_FLAGS=${FR9DOF_CXX_FLAGS}"
        "-DCMAKE_PREFIX_PATH=${prefix}"
        -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
run_step("build examples/consumer"
    "${CMAKE_COMMAND}" --build "${consumer_build}" --config "${config}")

find_program(consumer_exe NAMES fr9dof_consumer
    PATHS "${consumer_build}" "${consumer_build}/${config}" NO_DEFAULT_PATH REQUIRED)
execute_process(COMMAND "${consumer_exe}"
    RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
message(STATUS "consumer printed: ${output}")
if(NOT status EQUAL 0)
    message(FATAL_ERROR "consumer test: fr9dof_consumer exited with ${status}")
endif()
string(FIND "${output}" "${FR9DOF_VERSION}" found)
if(found EQUAL -1)
    message(FATAL_ERROR "consumer test: expected version ${FR9DOF_VERSION} in the output")
endif()
