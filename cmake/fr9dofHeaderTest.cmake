# ctest public_headers_without_eigen (cmake -P): every public header except fr9dof/eigen.hpp
# compiles on its own without Eigen's include path, i.e. no public type, argument or return
# value depends on Eigen (whose layout follows the user's compile flags); and no public header
# includes nlohmann_json or fmt (private to the I/O library; Debian puts both on the default
# include path, so the compile alone would not notice).
# Inputs (-D): FR9DOF_SOURCE_DIR, FR9DOF_CXX_COMPILER.
cmake_minimum_required(VERSION 3.20)
file(GLOB_RECURSE headers RELATIVE "${FR9DOF_SOURCE_DIR}/include"
    "${FR9DOF_SOURCE_DIR}/include/fr9dof/*.hpp")
set(failed "")
foreach(header IN LISTS headers)
    if(header STREQUAL "fr9dof/eigen.hpp")
        continue()
    endif()
    file(STRINGS "${FR9DOF_SOURCE_DIR}/include/${header}" private_includes
        REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](nlohmann|fmt)/")
    if(private_includes)
        message(SEND_ERROR "${header} includes a private dependency: ${private_includes}")
        list(APPEND failed "${header}")
    endif()
    file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/header_check.cpp" "#include <${header}>\n#include <${header}>\n")
    execute_process(
        COMMAND "${FR9DOF_CXX_COMPILER}" -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic
            "-I${FR9DOF_SOURCE_DIR}/include" "${CMAKE_CURRENT_BINARY_DIR}/header_check.cpp"
        RESULT_VARIABLE status ERROR_VARIABLE errors)
    if(NOT status EQUAL 0)
        message(SEND_ERROR "${header} does not compile alone without Eigen:\n${errors}")
        list(APPEND failed "${header}")
    else()
        message(STATUS "${header}: ok")
    endif()
endforeach()
if(failed)
    message(FATAL_ERROR "public headers that need Eigen or are not self-contained: ${failed}")
endif()
