# POST_BUILD step of a static libfr9dof.a (cmake -P; FR9DOF_LOCALIZE_EIGEN): makes the
# library's own instantiations of Eigen templates local symbols, so that a program's
# instantiations of the same templates, compiled with other flags (other SIMD width and
# alignment), can neither replace them at link time nor be replaced by them.
#
#   ld -r --force-group-allocation   one relocatable object, COMDAT groups dissolved (else
#                                    the final link could still drop our copy for the
#                                    program's group of the same name)
#   objcopy --localize-symbol        every symbol whose mangled name has namespace Eigen
#
# Inputs (-D): ARCHIVE, AR, LINKER, OBJCOPY, WORK_DIR.
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/members")
function(step)
    execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK_DIR}/members"
        RESULT_VARIABLE status ERROR_VARIABLE errors)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "fr9dofLocalizeEigen: '${ARGN}' failed (${status}): ${errors}")
    endif()
endfunction()
step("${AR}" x "${ARCHIVE}")
file(GLOB members "${WORK_DIR}/members/*")
list(LENGTH members count)
if(count EQUAL 1 AND members MATCHES "fr9dof_localized\\.o$")
    return()  # already processed (an archive rebuilt without new objects)
endif()
set(merged "${WORK_DIR}/fr9dof_localized.o")
step("${LINKER}" -r --force-group-allocation -o "${merged}" ${members})
step("${OBJCOPY}" --wildcard "--localize-symbol=*5Eigen*" "${merged}")
file(REMOVE "${ARCHIVE}")
step("${AR}" qc "${ARCHIVE}" "${merged}")
step("${AR}" s "${ARCHIVE}")
