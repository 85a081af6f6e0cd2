# A separate project that embeds an installed fr9dof, as a user would:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<fr9dof prefix>
# The ctest consumer_find_package builds it against a prefix under the build tree, with
# FR9DOF_CONSUMER_FLAG_VARIANTS=ON: the same program once more per set of compile flags
# that changes Eigen's vectorisation and alignment (the library itself is built without
# them); the consumer_flags_* tests run each and compare its numbers with the library's.
cmake_minimum_required(VERSION 3.20)
project(fr9dof_consumer LANGUAGES CXX)

find_package(fr9dof 0.1 REQUIRED COMPONENTS io)

add_executable(fr9dof_consumer main.cpp)
target_link_libraries(fr9dof_consumer PRIVATE fr9dof::fr9dof fr9dof::io)

option(FR9DOF_CONSUMER_FLAG_VARIANTS "Also build fr9dof_consumer_<variant> with other flags" OFF)
if(FR9DOF_CONSUMER_FLAG_VARIANTS)
    # name|compile options (comma-separated)
    set(variants
        "native|-march=native"
        "x86-64-v3|-march=x86-64-v3"
        "O0_g|-O0,-g"
        "eigen_dont_vectorize|-DEIGEN_DONT_VECTORIZE")
    foreach(variant IN LISTS variants)
        string(REPLACE "|" ";" parts "${variant}")
        list(GET parts 0 name)
        list(GET parts 1 options)
        string(REPLACE "," ";" options "${options}")
        add_executable(fr9dof_consumer_${name} main.cpp)
        target_link_libraries(fr9dof_consumer_${name} PRIVATE fr9dof::fr9dof fr9dof::io)
        # After the build type's flags (-O2 ...), so that -O0 wins.
        set_target_properties(fr9dof_consumer_${name} PROPERTIES COMPILE_OPTIONS "${options}")
    endforeach()
endif()
