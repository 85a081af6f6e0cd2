// Smallest program that embeds an installed fr9dof through find_package(fr9dof).
#include <fr9dof/fr9dof.hpp>
#include <iostream>

int main() {
    std::cout << "fr9dof " << fr9dof::version_string() << '\n';
    return 0;
}
