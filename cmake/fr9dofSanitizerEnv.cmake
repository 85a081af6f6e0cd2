# FR9DOF_UNINSTRUMENTED_ENV: the ctest ENVIRONMENT entries (";NAME=VALUE" each, empty without
# AddressSanitizer) for tests whose programs are not instrumented but load or run
# instrumented code: the Python tests (an uninstrumented python3 loading the module) and
# docs_commands (python3, bash and git running the documented commands).
# The ASan runtime must be loaded first (LD_PRELOAD of the compiler's libasan.so, else "ASan
# runtime does not come first" aborts), and libstdc++ right after it: python3 does not link
# libstdc++, so when ASan starts its __cxa_throw interceptor finds no real __cxa_throw and the
# first C++ exception the module throws aborts the interpreter ("CHECK failed:
# asan_interceptors.cpp:320 real___cxa_throw != 0"). LeakSanitizer stays off there, because
# the interpreter keeps its objects alive at exit by design (CPython's own leak reports).
set(FR9DOF_UNINSTRUMENTED_ENV "")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
        OUTPUT_VARIABLE _fr9dof_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libstdc++.so
        OUTPUT_VARIABLE _fr9dof_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(EXISTS "${_fr9dof_libasan}" AND EXISTS "${_fr9dof_libstdcxx}")
        set(FR9DOF_UNINSTRUMENTED_ENV
            ";LD_PRELOAD=${_fr9dof_libasan} ${_fr9dof_libstdcxx};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
    else()
        message(WARNING "fr9dof: libasan.so or libstdc++.so not found by ${CMAKE_CXX_COMPILER}; "
                        "the python_* tests and docs_commands will abort under AddressSanitizer")
    endif()
endif()
