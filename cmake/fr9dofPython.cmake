# The Python extension module `fr9dof` (python/, docs/python.md), included once from the top
# CMakeLists.txt after the libraries are defined.
#
# FR9DOF_PYTHON (default ON when pybind11 and the Python 3 development files are found):
# builds build/python/fr9dof.<abi>.so (use it with PYTHONPATH=build/python), installs it into
# the interpreter's site-packages (FR9DOF_PYTHON_INSTALL_DIR) and adds the pytest tests.
#
# Interpreter: -DPython3_EXECUTABLE=... chooses one. Otherwise, outside a virtualenv or conda
# environment, Debian's /usr/bin/python3 is preferred to an interpreter found earlier on PATH
# (pyenv, ...): that is the one the python3-* packages of scripts/install-deps.sh serve.

if(NOT DEFINED Python3_EXECUTABLE AND NOT DEFINED ENV{VIRTUAL_ENV} AND NOT DEFINED ENV{CONDA_PREFIX}
   AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python 3 interpreter of the fr9dof module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)  # pybind11 uses the Python3 found above
    find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
    set(_fr9dof_python_default ON)
else()
    set(_fr9dof_python_default OFF)
endif()
option(FR9DOF_PYTHON "Build the Python module fr9dof (pybind11)" ${_fr9dof_python_default})
if(NOT FR9DOF_PYTHON)
    message(STATUS "fr9dof: Python module off (pybind11 found: ${pybind11_FOUND}, "
                   "Python3 development found: ${Python3_FOUND})")
    return()
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "FR9DOF_PYTHON is ON but pybind11 (pybind11-dev) or the Python 3 "
                        "development files (python3-dev) were not found")
endif()

# A shared module links the static libraries: they must be position independent.
set_target_properties(fr9dof fr9dof_io PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Install destination: the interpreter's platlib (sysconfig), relative to the install prefix
# when it lies under it (Debian: /usr/local/lib/python3.X/dist-packages with the default
# prefix /usr/local), so that `cmake --install --prefix P` stays inside P; otherwise relative
# to the interpreter's platbase. An absolute FR9DOF_PYTHON_INSTALL_DIR is used as given.
execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c
        "import sysconfig; print(sysconfig.get_path('platlib')); print(sysconfig.get_config_var('platbase'))"
    OUTPUT_VARIABLE _fr9dof_py_paths OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _fr9dof_py_rc)
set(_fr9dof_py_dest "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
if(_fr9dof_py_rc EQUAL 0)
    string(REPLACE "\n" ";" _fr9dof_py_paths "${_fr9dof_py_paths}")
    list(GET _fr9dof_py_paths 0 _fr9dof_platlib)
    list(GET _fr9dof_py_paths 1 _fr9dof_platbase)
    cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${_fr9dof_platlib}" NORMALIZE _fr9dof_under_prefix)
    if(_fr9dof_under_prefix)
        file(RELATIVE_PATH _fr9dof_py_dest "${CMAKE_INSTALL_PREFIX}" "${_fr9dof_platlib}")
    elseif(_fr9dof_platbase)
        file(RELATIVE_PATH _fr9dof_py_dest "${_fr9dof_platbase}" "${_fr9dof_platlib}")
    endif()
endif()
set(FR9DOF_PYTHON_INSTALL_DIR "${_fr9dof_py_dest}" CACHE STRING
    "Where cmake --install puts the Python module (relative to the prefix, or absolute)")
message(STATUS "fr9dof: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
               "installed into ${FR9DOF_PYTHON_INSTALL_DIR}")

add_subdirectory("${PROJECT_SOURCE_DIR}/python" "${PROJECT_BINARY_DIR}/python-build")
