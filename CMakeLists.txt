cmake_minimum_required(VERSION 3.20)

project(fr9dof
    VERSION 0.1.0
    DESCRIPTION "Linear lateral forced response of a rail freight car (successor of FRA FR9DOF)"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CTest) # defines BUILD_TESTING (default ON)

# -march=native changes Eigen's vectorisation and alignment (EIGEN_MAX_ALIGN_BYTES), so it
# must reach every translation unit that shares Eigen objects: the option is global, not
# per benchmark. A package built with it runs only on CPUs like the build machine.
option(FR9DOF_NATIVE "Compile everything with -march=native (benchmarking only)" OFF)
if(FR9DOF_NATIVE)
    add_compile_options(-march=native)
endif()

# ---------------------------------------------------------------------------------------------
# Dependencies (Debian packages only; see scripts/install-deps.sh)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(Threads REQUIRED)  # parallel sweeps (lib/sweep.cpp)
find_package(NLopt 2.4 REQUIRED CONFIG)  # suspension optimization (lib/optimize.cpp), private
if(BUILD_TESTING)
    find_package(Catch2 2 REQUIRED)
endif()
find_package(benchmark QUIET)
option(FR9DOF_BUILD_BENCH "Build the benchmarks in bench/" ${benchmark_FOUND})

# Warnings for the project's own targets only (never exported to users).
function(fr9dof_set_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# ---------------------------------------------------------------------------------------------
# Library
file(GLOB FR9DOF_LIB_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/lib/*.cpp")
if(NOT FR9DOF_LIB_SOURCES)
    message(FATAL_ERROR "fr9dof: no library sources in ${PROJECT_SOURCE_DIR}/lib/*.cpp")
endif()

add_library(fr9dof ${FR9DOF_LIB_SOURCES})
add_library(fr9dof::fr9dof ALIAS fr9dof)
target_include_directories(fr9dof PUBLIC
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_features(fr9dof PUBLIC cxx_std_17)
# The public headers hold no Eigen type (fr9dof/matrix.hpp: their layout does not depend on
# the user's compile flags). Eigen is the library's own arithmetic (lib/detail/eigen_view.hpp);
# the interface keeps its include path only for the optional views of fr9dof/eigen.hpp.
target_link_libraries(fr9dof
    PUBLIC Eigen3::Eigen
    PRIVATE Threads::Threads NLopt::nlopt)
target_compile_definitions(fr9dof PRIVATE "FR9DOF_VERSION_STRING=\"${PROJECT_VERSION}\"")
set_target_properties(fr9dof PROPERTIES
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
fr9dof_set_warnings(fr9dof)
# Hidden visibility: a shared build exports what the public headers mark FR9DOF_API /
# FR9DOF_IO_API (fr9dof/export.hpp) and nothing else, no fr9dof::detail symbol.
# FR9DOF_SHARED / FR9DOF_BUILDING_CORE select dllexport/dllimport on Windows.
function(fr9dof_hide_symbols target shared_define building_define)
    set_target_properties(${target} PROPERTIES
        CXX_VISIBILITY_PRESET hidden
        VISIBILITY_INLINES_HIDDEN ON)
    get_target_property(_type ${target} TYPE)
    if(_type STREQUAL "SHARED_LIBRARY")
        target_compile_definitions(${target} PUBLIC ${shared_define})
    endif()
    target_compile_definitions(${target} PRIVATE ${building_define})
endfunction()
fr9dof_hide_symbols(fr9dof FR9DOF_SHARED FR9DOF_BUILDING_CORE)
# ABI rule (README "Embedding the library"): no public type, argument or return value is
# an Eigen type, and no public header but the inline unaligned views of fr9dof/eigen.hpp
# instantiates an Eigen template (ctest public_headers_without_eigen).
# The transfer kernel (lib/transfer.cpp) is compiled for AVX-512, AVX2+FMA and baseline
# x86-64, and the first solve picks the best the CPU has (GCC/Clang on x86-64; other
# targets build the single version of their flags).
option(FR9DOF_MULTIVERSION "Multi-versioned transfer kernel (GCC/Clang, x86-64)" ON)
if(FR9DOF_MULTIVERSION)
    target_compile_definitions(fr9dof PRIVATE FR9DOF_MULTIVERSION)
endif()
# The lane kernel's element-wise square roots vectorise only without errno (lib/detail/lane_lu.hpp);
# -Wno-psabi: its 64-byte vector types never cross a function boundary (all inlined).
set_source_files_properties(lib/transfer.cpp PROPERTIES
    COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno;-Wno-psabi>")
# The fused lane case's post step (lib/fused_lanes.cpp) gives the scalar code's bits only
# if no product is fused into an addition: GCC contracts by default even with -std=c++17,
# and its AVX2/AVX-512 versions have FMA (the scalar code, built for baseline x86-64, has none).
set_source_files_properties(lib/fused_lanes.cpp PROPERTIES
    COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off;-fno-math-errno;-Wno-psabi>")

# ---------------------------------------------------------------------------------------------
# I/O library (target fr9dof_io, fr9dof::io): JSON configs, FR9DOF decks, sweep definitions,
# results.json, CSV tables, report.txt and SVG plots. nlohmann_json and fmt are private to it:
# no public header of include/fr9dof/io names them.
# The I/O library in wings (lib/io/input, output, plot, files), each file found here.
file(GLOB_RECURSE FR9DOF_IO_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/lib/io/*.cpp")
add_library(fr9dof_io ${FR9DOF_IO_SOURCES})
add_library(fr9dof::io ALIAS fr9dof_io)
target_link_libraries(fr9dof_io
    PUBLIC fr9dof
    PRIVATE fmt::fmt $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
set_target_properties(fr9dof_io PROPERTIES
    EXPORT_NAME io
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
fr9dof_set_warnings(fr9dof_io)
# Hidden visibility as the core: a shared libfr9dof_io exports what include/fr9dof/io marks
# FR9DOF_IO_API, nothing of lib/io/*/detail.hpp.
fr9dof_hide_symbols(fr9dof_io FR9DOF_IO_SHARED FR9DOF_BUILDING_IO)

# ---------------------------------------------------------------------------------------------
# CLI (target fr9dof_cli, program "fr9dof"); the subdirectory skips itself without sources.
if(EXISTS "${PROJECT_SOURCE_DIR}/apps/fr9dof/CMakeLists.txt")
    find_package(CLI11 CONFIG QUIET)
    if(NOT TARGET CLI11::CLI11)
        # Header-only fallback when no CLI11Config.cmake is installed.
        find_path(CLI11_INCLUDE_DIR NAMES CLI/CLI.hpp REQUIRED)
        add_library(CLI11::CLI11 INTERFACE IMPORTED)
        target_include_directories(CLI11::CLI11 INTERFACE "${CLI11_INCLUDE_DIR}")
    endif()
    add_subdirectory(apps/fr9dof)
endif()

# ---------------------------------------------------------------------------------------------
# Unity build (the `quick` preset): each target compiles its sources in batches of 8 in one
# translation unit, so the header-only CLI11 and nlohmann_json are parsed and their inline code
# generated once per batch instead of once per file (CLI11 costs ~3 s a file at -O2 even when
# nothing of it is used: its validators are namespace-scope objects). The results are the same
# code; a development build keeps one file per unit for quick incremental rebuilds.
option(FR9DOF_UNITY_BUILD "Compile each target's sources in batches (faster cold builds)" OFF)
if(FR9DOF_UNITY_BUILD)
    foreach(target IN ITEMS fr9dof_io fr9dof_cli)
        if(TARGET ${target})
            set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
        endif()
    endforeach()
endif()

# ---------------------------------------------------------------------------------------------
# Examples: every examples/*.cpp is a program that embeds the library.
file(GLOB FR9DOF_EXAMPLE_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/*.cpp")
foreach(example_source IN LISTS FR9DOF_EXAMPLE_SOURCES)
    get_filename_component(example_name "${example_source}" NAME_WE)
    add_executable(example_${example_name} "${example_source}")
    target_link_libraries(example_${example_name} PRIVATE fr9dof::fr9dof fr9dof::io)
    fr9dof_set_warnings(example_${example_name})
endforeach()

# ---------------------------------------------------------------------------------------------
# Tests
# FR9DOF_UNINSTRUMENTED_ENV: the sanitizer runtime preloaded for the tests whose programs are
# not instrumented (python/ and docs_commands below); empty without AddressSanitizer.
include(cmake/fr9dofSanitizerEnv.cmake)
if(BUILD_TESTING)
    add_subdirectory(tests)

    # The consumer tests (cmake/fr9dofConsumerTest.cmake): install into a prefix under the
    # build tree, then build examples/consumer against it with find_package(fr9dof), once
    # with the build's flags and once per flag set that changes Eigen's layout and
    # vectorisation, and with pkg-config; each program computes the sample run and
    # compares its numbers with fr9dof_consumer_reference (the same source built here).
    add_executable(fr9dof_consumer_reference examples/consumer/main.cpp)
    target_link_libraries(fr9dof_consumer_reference PRIVATE fr9dof::fr9dof fr9dof::io)
    fr9dof_set_warnings(fr9dof_consumer_reference)
    find_program(FR9DOF_PKG_CONFIG_EXECUTABLE NAMES pkg-config pkgconf)
    set(_consumer_args
        "-DFR9DOF_BUILD_DIR=${PROJECT_BINARY_DIR}"
        "-DFR9DOF_CONSUMER_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/consumer"
        "-DFR9DOF_WORK_DIR=${PROJECT_BINARY_DIR}/consumer-test"
        "-DFR9DOF_CONFIG=$<CONFIG>"
        "-DFR9DOF_VERSION=${PROJECT_VERSION}"
        "-DFR9DOF_GENERATOR=${CMAKE_GENERATOR}"
        "-DFR9DOF_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
        "-DFR9DOF_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
        "-DFR9DOF_REFERENCE_EXE=$<TARGET_FILE:fr9dof_consumer_reference>"
        "-DFR9DOF_PKG_CONFIG=${FR9DOF_PKG_CONFIG_EXECUTABLE}")
    set(_consumer_script "${PROJECT_SOURCE_DIR}/cmake/fr9dofConsumerTest.cmake")
    add_test(NAME consumer_find_package
        COMMAND "${CMAKE_COMMAND}" ${_consumer_args} -DFR9DOF_MODE=build -P "${_consumer_script}")
    set_tests_properties(consumer_find_package PROPERTIES
        LABELS "consumer"
        TIMEOUT 600
        FIXTURES_SETUP fr9dof_consumer)
    # The variants of examples/consumer/CMakeLists.txt (FR9DOF_CONSUMER_FLAG_VARIANTS).
    foreach(_variant native x86-64-v3 O0_g eigen_dont_vectorize)
        add_test(NAME consumer_flags_${_variant}
            COMMAND "${CMAKE_COMMAND}" ${_consumer_args} -DFR9DOF_MODE=run
                "-DFR9DOF_VARIANT=${_variant}" -P "${_consumer_script}")
        set_tests_properties(consumer_flags_${_variant} PROPERTIES
            LABELS "consumer"
            TIMEOUT 120
            FIXTURES_REQUIRED fr9dof_consumer
            SKIP_REGULAR_EXPRESSION "consumer test skipped")
    endforeach()
    # Every public header but fr9dof/eigen.hpp compiles alone without Eigen's include path.
    add_test(NAME public_headers_without_eigen
        COMMAND "${CMAKE_COMMAND}" "-DFR9DOF_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
            "-DFR9DOF_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
            -P "${PROJECT_SOURCE_DIR}/cmake/fr9dofHeaderTest.cmake")
    set_tests_properties(public_headers_without_eigen PROPERTIES LABELS "consumer" TIMEOUT 300)
    add_test(NAME consumer_pkg_config
        COMMAND "${CMAKE_COMMAND}" ${_consumer_args} -DFR9DOF_MODE=pkg_config -P "${_consumer_script}")
    set_tests_properties(consumer_pkg_config PROPERTIES
        LABELS "consumer"
        TIMEOUT 300
        FIXTURES_REQUIRED fr9dof_consumer
        SKIP_REGULAR_EXPRESSION "consumer test skipped")

    # Every example is run. example_embed_config must write what `fr9dof run` writes, on
    # the sample configs and on one with tabulated track spectra (tests/data).
    if(TARGET fr9dof_cli)
        foreach(input examples/hopper.json examples/hopper.deck examples/hopper_si.json
                      tests/data/hopper_tables.json)
            get_filename_component(input_name "${input}" NAME)
            add_test(NAME example_embed_config_${input_name}
                COMMAND "${CMAKE_COMMAND}"
                    "-DCLI=$<TARGET_FILE:fr9dof_cli>"
                    "-DEXAMPLE=$<TARGET_FILE:example_embed_config>"
                    "-DCONFIG=${PROJECT_SOURCE_DIR}/${input}"
                    "-DWORK_DIR=${PROJECT_BINARY_DIR}/example-embed-${input_name}"
                    -P "${PROJECT_SOURCE_DIR}/tests/cmake/compare_run_outputs.cmake")
            set_tests_properties(example_embed_config_${input_name} PROPERTIES LABELS "example")
        endforeach()
    endif()
    # Its first row (FR9DOF formulation, alignment) holds the published RMS of the front truck
    # lateral and warp (tests/data/reference/rms.csv: 4.060E-03 ft, 1.040E-04 rad) within
    # one unit of the third printed digit.
    add_test(NAME example_compare_formulations COMMAND example_compare_formulations)
    set_tests_properties(example_compare_formulations PROPERTIES LABELS "example"
        PASS_REGULAR_EXPRESSION "fr9dof +4\\.0[56][0-9]e-03 1\\.0[34][0-9]e-04")
    add_test(NAME example_dump_model COMMAND example_dump_model)
    set_tests_properties(example_dump_model PROPERTIES LABELS "example")

    # Every documented command of README.md and docs/*.md, run as written in a scratch clone
    # of HEAD with this build's programs (scripts/check-docs.py; blocks that build presets of
    # their own run with --builds only). Label docs: ctest -L docs.
    find_program(FR9DOF_PYTHON3_FOR_DOCS NAMES python3)
    if(TARGET fr9dof_cli AND FR9DOF_PYTHON3_FOR_DOCS)
        add_test(NAME docs_commands
            COMMAND "${FR9DOF_PYTHON3_FOR_DOCS}" "${PROJECT_SOURCE_DIR}/scripts/check-docs.py"
                --build "${PROJECT_BINARY_DIR}")
        set_tests_properties(docs_commands PROPERTIES
            LABELS "docs" TIMEOUT 1800 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
        if(FR9DOF_UNINSTRUMENTED_ENV)  # python3, bash and git run the commands
            string(SUBSTRING "${FR9DOF_UNINSTRUMENTED_ENV}" 1 -1 _fr9dof_docs_env)
            set_tests_properties(docs_commands PROPERTIES ENVIRONMENT "${_fr9dof_docs_env}")
        endif()
    endif()
endif()

# ---------------------------------------------------------------------------------------------
# Fuzz targets of the CLI's input parsers and the replay of their corpus (fuzz/CMakeLists.txt)
if(EXISTS "${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt")
    add_subdirectory(fuzz)
endif()

# ---------------------------------------------------------------------------------------------
# Benchmarks
if(FR9DOF_BUILD_BENCH)
    if(NOT benchmark_FOUND)
        message(FATAL_ERROR "FR9DOF_BUILD_BENCH is ON but google benchmark was not found")
    endif()
    add_subdirectory(bench)
endif()

# ---------------------------------------------------------------------------------------------
include(cmake/fr9dofPython.cmake)  # the Python module (python/, docs/python.md), option FR9DOF_PYTHON
include(cmake/fr9dofInstall.cmake)

# ---------------------------------------------------------------------------------------------
# What a shared build (BUILD_SHARED_LIBS=ON) would not export, checked in this static build
# (scripts/check-exports.py): the objects of the static libraries carry the visibility of the
# shared ones (hidden, but for FR9DOF_API / FR9DOF_IO_API), so a symbol that the I/O library,
# the CLI, an example, the consumer or the Python module needs and finds only hidden is a
# missing export macro. The tests themselves use the libraries' internals and are left out.
find_program(FR9DOF_READELF NAMES readelf)
find_program(FR9DOF_PYTHON3_FOR_EXPORTS NAMES python3)
get_target_property(_fr9dof_core_type fr9dof TYPE)
get_target_property(_fr9dof_io_type fr9dof_io TYPE)
if(BUILD_TESTING AND NOT WIN32 AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND FR9DOF_READELF
   AND FR9DOF_PYTHON3_FOR_EXPORTS AND _fr9dof_core_type STREQUAL "STATIC_LIBRARY"
   AND _fr9dof_io_type STREQUAL "STATIC_LIBRARY")
    set(_fr9dof_export_users fr9dof_consumer_reference)
    foreach(_target IN LISTS FR9DOF_EXAMPLE_SOURCES)
        get_filename_component(_name "${_target}" NAME_WE)
        list(APPEND _fr9dof_export_users example_${_name})
    endforeach()
    foreach(_target fr9dof_cli fr9dof_python)
        if(TARGET ${_target})
            list(APPEND _fr9dof_export_users ${_target})
        endif()
    endforeach()
    set(_fr9dof_export_objects "")
    foreach(_target IN LISTS _fr9dof_export_users)
        list(APPEND _fr9dof_export_objects "$<TARGET_OBJECTS:${_target}>")
    endforeach()
    add_test(NAME exports_for_shared_build
        COMMAND "${FR9DOF_PYTHON3_FOR_EXPORTS}" "${PROJECT_SOURCE_DIR}/scripts/check-exports.py"
            "$<TARGET_FILE:fr9dof>" "$<TARGET_FILE:fr9dof_io>" ${_fr9dof_export_objects}
        COMMAND_EXPAND_LISTS)
    set_tests_properties(exports_for_shared_build PROPERTIES LABELS "consumer" TIMEOUT 120)
endif()
