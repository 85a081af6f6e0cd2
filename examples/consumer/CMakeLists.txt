# A separate project that embeds an installed fr9dof, as a user would:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<fr9dof prefix>
# The ctest consumer_find_package builds it against a prefix under the build tree.
cmake_minimum_required(VERSION 3.20)
project(fr9dof_consumer LANGUAGES CXX)

find_package(fr9dof 0.1 REQUIRED)

add_executable(fr9dof_consumer main.cpp)
target_link_libraries(fr9dof_consumer PRIVATE fr9dof::fr9dof)
