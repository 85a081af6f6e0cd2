# ctests consumer_* (cmake -P): programs that embed an installed fr9dof, built with other
# compile flags than the library, must get the library's numbers.
#
# FR9DOF_MODE=build (consumer_find_package): install the built project into a prefix under
# the build tree; write the reference (FR9DOF_REFERENCE_EXE: examples/consumer built in the
# main build, with the library's flags); configure and build examples/consumer against the
# prefix with find_package(fr9dof), the default program and one per flag variant
# (FR9DOF_CONSUMER_FLAG_VARIANTS); run the default one and compare with the reference.
# FR9DOF_MODE=run (consumer_flags_<variant>): run fr9dof_consumer_<FR9DOF_VARIANT> and
# compare; skipped (output "consumer test skipped") when the CPU cannot run the variant.
# FR9DOF_MODE=pkg_config (consumer_pkg_config): compile examples/consumer/main.cpp with
# `$(pkg-config --cflags --libs fr9dof)` of the prefix, run it and compare.
#
# Inputs (-D): FR9DOF_MODE, FR9DOF_BUILD_DIR, FR9DOF_CONSUMER_SOURCE_DIR, FR9DOF_WORK_DIR,
# FR9DOF_CONFIG, FR9DOF_VERSION, FR9DOF_GENERATOR, FR9DOF_CXX_COMPILER, FR9DOF_CXX_FLAGS,
# FR9DOF_REFERENCE_EXE, FR9DOF_VARIANT (run), FR9DOF_PKG_CONFIG (pkg_config).
cmake_minimum_required(VERSION 3.20)

set(prefix "${FR9DOF_WORK_DIR}/prefix")
set(consumer_build "${FR9DOF_WORK_DIR}/build")
set(reference "${FR9DOF_WORK_DIR}/reference.txt")
set(config "${FR9DOF_CONFIG}")
if(NOT config)
    set(config Release)
endif()
if(NOT FR9DOF_MODE)
    set(FR9DOF_MODE build)
endif()

function(run_step what)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "consumer test: ${what} failed (${status})")
    endif()
endfunction()

# Runs `exe --compare reference`; a program the CPU cannot run (SIGILL) is a skip.
function(run_and_compare exe what)
    execute_process(COMMAND "${exe}" --compare "${reference}"
        RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
    message(STATUS "${what} printed:\n${output}${errors}")
    if(status MATCHES "[Ii]llegal")
        message(STATUS "consumer test skipped: ${what} stopped with '${status}' (the CPU lacks the instructions)")
        return()
    endif()
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "consumer test: ${what} exited with '${status}' (1: numbers differ from the library's)")
    endif()
    string(FIND "${output}" "version ${FR9DOF_VERSION}" found)
    if(found EQUAL -1)
        message(FATAL_ERROR "consumer test: expected version ${FR9DOF_VERSION} in the output")
    endif()
endfunction()

# The prefix is this test's own: a DESTDIR of the caller's environment (scripts/check-docs.py
# sets one for the documented `cmake --install`) would move the install under it and leave the
# prefix empty.
unset(ENV{DESTDIR})

if(FR9DOF_MODE STREQUAL "build")
    file(REMOVE_RECURSE "${FR9DOF_WORK_DIR}")
    file(MAKE_DIRECTORY "${FR9DOF_WORK_DIR}")
    run_step("install into ${prefix}"
        "${CMAKE_COMMAND}" --install "${FR9DOF_BUILD_DIR}" --prefix "${prefix}" --config "${config}")
    execute_process(COMMAND "${FR9DOF_REFERENCE_EXE}" RESULT_VARIABLE status
        OUTPUT_FILE "${reference}")
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "consumer test: the reference ${FR9DOF_REFERENCE_EXE} failed (${status})")
    endif()

    # Same compiler and flags as the main build: an -fsanitize build needs them at link time.
    run_step("configure examples/consumer"
        "${CMAKE_COMMAND}" -S "${FR9DOF_CONSUMER_SOURCE_DIR}" -B "${consumer_build}"
            -G "${FR9DOF_GENERATOR}"
            "-DCMAKE_BUILD_TYPE=${config}"
            "-DCMAKE_CXX_COMPILER=${FR9DOF_CXX_COMPILER}"
            "-DCMAKE_CXX_FLAGS=${FR9DOF_CXX_FLAGS}"
            "-DCMAKE_PREFIX_PATH=${prefix}"
            -DFR9DOF_CONSUMER_FLAG_VARIANTS=ON
            -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
    # The package found must be the one installed above, not another on the machine (a build
    # tree whose bin/ is on PATH, as README's PATH line puts build-quick/bin, is a prefix to
    # find_package too).
    file(STRINGS "${consumer_build}/CMakeCache.txt" found_dir REGEX "^fr9dof_DIR:")
    string(REGEX REPLACE "^fr9dof_DIR:[A-Z]+=" "" found_dir "${found_dir}")
    file(REAL_PATH "${prefix}" real_prefix)
    file(REAL_PATH "${found_dir}" real_found)
    string(FIND "${real_found}/" "${real_prefix}/" at)
    if(NOT at EQUAL 0)
        message(FATAL_ERROR "consumer test: find_package(fr9dof) found ${found_dir}, not the package installed in ${prefix}")
    endif()
    run_step("build examples/consumer"
        "${CMAKE_COMMAND}" --build "${consumer_build}" --config "${config}")

    find_program(consumer_exe NAMES fr9dof_consumer
        PATHS "${consumer_build}" "${consumer_build}/${config}" NO_DEFAULT_PATH REQUIRED)
    run_and_compare("${consumer_exe}" "fr9dof_consumer (the build type's flags)")

elseif(FR9DOF_MODE STREQUAL "run")
    find_program(consumer_exe NAMES fr9dof_consumer_${FR9DOF_VARIANT}
        PATHS "${consumer_build}" "${consumer_build}/${config}" NO_DEFAULT_PATH)
    if(NOT consumer_exe)
        message(FATAL_ERROR "consumer test: fr9dof_consumer_${FR9DOF_VARIANT} not built (run consumer_find_package first)")
    endif()
    if(FR9DOF_VARIANT STREQUAL "x86-64-v3")
        # x86-64-v3: AVX, AVX2, BMI1, BMI2, F16C, FMA, MOVBE, XSAVE (and LZCNT, which not
        # every hypervisor lists as "abm"; a SIGILL is a skip as well).
        set(missing "")
        if(EXISTS /proc/cpuinfo)
            file(STRINGS /proc/cpuinfo flags REGEX "^flags" LIMIT_COUNT 1)
            foreach(flag avx avx2 bmi1 bmi2 f16c fma movbe xsave)
                if(NOT flags MATCHES " ${flag}( |$)")
                    list(APPEND missing ${flag})
                endif()
            endforeach()
        endif()
        if(missing)
            message(STATUS "consumer test skipped: the CPU lacks ${missing} of x86-64-v3")
            return()
        endif()
    endif()
    run_and_compare("${consumer_exe}" "fr9dof_consumer_${FR9DOF_VARIANT}")

elseif(FR9DOF_MODE STREQUAL "pkg_config")
    if(NOT FR9DOF_PKG_CONFIG)
        message(STATUS "consumer test skipped: pkg-config not found (Debian package pkg-config)")
        return()
    endif()
    set(pc_dir "")
    foreach(dir IN ITEMS lib lib64 lib/x86_64-linux-gnu)
        if(EXISTS "${prefix}/${dir}/pkgconfig/fr9dof.pc")
            set(pc_dir "${prefix}/${dir}/pkgconfig")
        endif()
    endforeach()
    if(NOT pc_dir)
        message(FATAL_ERROR "consumer test: no fr9dof.pc under ${prefix} (run consumer_find_package first)")
    endif()
    set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
    # fr9dof.pc requires no Eigen (only the optional fr9dof/eigen.hpp includes it): a
    # program that does not include it needs no eigen3.pc.
    execute_process(COMMAND "${FR9DOF_PKG_CONFIG}" --print-requires fr9dof
        RESULT_VARIABLE status OUTPUT_VARIABLE pc_requires ERROR_VARIABLE pc_errors)
    if(NOT status EQUAL 0 OR pc_requires MATCHES "eigen")
        message(FATAL_ERROR "consumer test: fr9dof.pc requires '${pc_requires}' (${pc_errors}): eigen3 is needed only by fr9dof/eigen.hpp")
    endif()
    # examples/consumer includes fr9dof/eigen.hpp, so it asks for eigen3 as README says.
    execute_process(COMMAND "${FR9DOF_PKG_CONFIG}" --cflags --libs fr9dof eigen3
        RESULT_VARIABLE status OUTPUT_VARIABLE pc_flags ERROR_VARIABLE pc_errors
        OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "consumer test: pkg-config --cflags --libs fr9dof failed: ${pc_errors}")
    endif()
    message(STATUS "pkg-config --cflags --libs fr9dof: ${pc_flags}")
    separate_arguments(pc_list UNIX_COMMAND "${pc_flags}")
    separate_arguments(cxx_flags UNIX_COMMAND "${FR9DOF_CXX_FLAGS}")
    set(exe "${FR9DOF_WORK_DIR}/fr9dof_consumer_pkg_config")
    # The one-liner of README.md: g++ main.cpp $(pkg-config --cflags --libs fr9dof eigen3)
    run_step("compile examples/consumer/main.cpp with pkg-config's flags"
        "${FR9DOF_CXX_COMPILER}" ${cxx_flags} -O2 "${FR9DOF_CONSUMER_SOURCE_DIR}/main.cpp"
            ${pc_list} -o "${exe}")
    # A shared build (BUILD_SHARED_LIBS=ON): pkg-config's -L gives no run path, so the
    # program finds the prefix's libraries as a user's would, by LD_LIBRARY_PATH.
    get_filename_component(pc_lib_dir "${pc_dir}" DIRECTORY)
    set(ENV{LD_LIBRARY_PATH} "${pc_lib_dir}")
    run_and_compare("${exe}" "fr9dof_consumer_pkg_config")
else()
    message(FATAL_ERROR "consumer test: unknown FR9DOF_MODE '${FR9DOF_MODE}'")
endif()
