# The extension module `fr9dof` (docs/python.md); included by cmake/fr9dofPython.cmake.
# NO_EXTRAS: no LTO and no strip (the libraries are not built with LTO); hidden visibility
# is set below as pybind11 recommends.
pybind11_add_module(fr9dof_python MODULE NO_EXTRAS
    module.cpp errors.cpp units.cpp parameters.cpp study.cpp analysis.cpp stability.cpp sweep.cpp
    optimize.cpp sensitivity.cpp labels.cpp)
target_link_libraries(fr9dof_python PRIVATE fr9dof::fr9dof fr9dof::io)
set_target_properties(fr9dof_python PROPERTIES
    OUTPUT_NAME fr9dof
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/python")
target_compile_definitions(fr9dof_python PRIVATE "FR9DOF_PYTHON_VERSION=\"${PROJECT_VERSION}\"")
fr9dof_set_warnings(fr9dof_python)
# OPTIONAL: `cmake --install` of a build that made only the CLI (cmake --build --target
# fr9dof_cli, as scripts/run-sample.sh does) installs the rest without the module.
install(TARGETS fr9dof_python
    LIBRARY DESTINATION "${FR9DOF_PYTHON_INSTALL_DIR}" COMPONENT python OPTIONAL)
# The type stubs beside the module, in the build tree and installed (IDEs, mypy, and
# tests/python/test_stubs.py, which checks them against the module).
configure_file(fr9dof.pyi "${PROJECT_BINARY_DIR}/python/fr9dof.pyi" COPYONLY)
install(FILES fr9dof.pyi DESTINATION "${FR9DOF_PYTHON_INSTALL_DIR}" COMPONENT python)

# pytest, one ctest per file of tests/python (exit 5, no test collected, fails as any non-zero).
# Under AddressSanitizer the tests get the runtime preloaded (FR9DOF_UNINSTRUMENTED_ENV,
# cmake/fr9dofSanitizerEnv.cmake).
if(BUILD_TESTING)
    file(GLOB _fr9dof_py_tests CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/python/test_*.py")
    foreach(_test_file IN LISTS _fr9dof_py_tests)
        get_filename_component(_name "${_test_file}" NAME_WE)
        string(REGEX REPLACE "^test_" "" _name "${_name}")
        add_test(NAME python_${_name}
            COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
                    --basetemp "${PROJECT_BINARY_DIR}/python-test-${_name}" "${_test_file}")
        set_tests_properties(python_${_name} PROPERTIES
            LABELS "python"
            TIMEOUT 600
            ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPLBACKEND=Agg;FR9DOF_SOURCE_DIR=${PROJECT_SOURCE_DIR};FR9DOF_CLI=$<TARGET_FILE:fr9dof_cli>;PYTHONDONTWRITEBYTECODE=1${FR9DOF_UNINSTRUMENTED_ENV}")
    endforeach()
    # python_pip builds the libraries and the module once more (Release, in a scratch copy):
    # minutes on two cores.
    if(TEST python_pip)
        set_tests_properties(python_pip PROPERTIES TIMEOUT 1800 LABELS "python;slow")
    endif()
endif()
