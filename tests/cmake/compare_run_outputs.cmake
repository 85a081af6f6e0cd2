# ctest example_embed_config_* (cmake -P): `fr9dof run CONFIG` and
# `example_embed_config CONFIG X.json` must write byte-identical results.json.
# Inputs (-D): CLI, EXAMPLE, CONFIG, WORK_DIR.
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${CLI}" run "${CONFIG}" -o "${WORK_DIR}/run"
    RESULT_VARIABLE rc_run ERROR_VARIABLE err_run OUTPUT_QUIET)
if(NOT rc_run EQUAL 0)
    message(FATAL_ERROR "fr9dof run ${CONFIG} exited ${rc_run}: ${err_run}")
endif()
execute_process(COMMAND "${EXAMPLE}" "${CONFIG}" "${WORK_DIR}/embed.json"
    RESULT_VARIABLE rc_ex OUTPUT_VARIABLE out_ex ERROR_VARIABLE err_ex)
message(STATUS "example printed: ${out_ex}")
if(NOT rc_ex EQUAL 0)
    message(FATAL_ERROR "example_embed_config ${CONFIG} exited ${rc_ex}: ${err_ex}")
endif()
file(SHA256 "${WORK_DIR}/run/results.json" h_run)
file(SHA256 "${WORK_DIR}/embed.json" h_ex)
file(SIZE "${WORK_DIR}/embed.json" size)
if(NOT h_run STREQUAL h_ex)
    message(FATAL_ERROR "results.json of fr9dof run and of example_embed_config differ")
endif()
message(STATUS "identical results.json (${size} bytes, sha256 ${h_run})")
