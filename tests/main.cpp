// The Catch2 2.x main() for fr9dof_tests; the test cases live in tests/*.test.cpp.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
