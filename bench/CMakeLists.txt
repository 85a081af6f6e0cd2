# One google-benchmark program per bench/*.bench.cpp: bench/foo.bench.cpp -> bench_foo.
# Configure with the release preset for meaningful numbers (Release is -O3 already);
# -DFR9DOF_NATIVE=ON adds -march=native to the whole build (see the top-level CMakeLists).
file(GLOB FR9DOF_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.bench.cpp")

foreach(bench_source IN LISTS FR9DOF_BENCH_SOURCES)
    get_filename_component(bench_file "${bench_source}" NAME)
    string(REGEX REPLACE "\\.bench\\.cpp$" "" bench_name "${bench_file}")
    add_executable(bench_${bench_name} "${bench_source}")
    target_link_libraries(bench_${bench_name} PRIVATE
        fr9dof::fr9dof benchmark::benchmark benchmark::benchmark_main)
    fr9dof_set_warnings(bench_${bench_name})
endforeach()

# bench_outputs times the I/O library's renderers one by one, so it also reads its private
# headers (lib/io/plot/plot_detail.hpp) and the shipped examples/hopper.json.
target_link_libraries(bench_outputs PRIVATE fr9dof::io fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(bench_outputs PRIVATE FR9DOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
