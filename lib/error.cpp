#include "fr9dof/error.hpp"

#include <cstdio>
#include <sstream>

namespace fr9dof {

namespace {
std::string describe(const std::vector<ParameterProblem>& problems) {
    std::ostringstream os;
    os << "invalid parameters:";
    for (const auto& p : problems) {
        char value[64];
        std::snprintf(value, sizeof value, "%.10g", p.value);
        os << "\n  " << p.field << " = " << value << ": " << p.rule;
    }
    return os.str();
}

std::string describe_singular(double f_hz, double rcond) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "system matrix singular at %.6g Hz (reciprocal condition %.3g)", f_hz, rcond);
    return buf;
}
}  // namespace

InvalidParameter::InvalidParameter(std::vector<ParameterProblem> problems)
    : Error(describe(problems)), problems_(std::move(problems)) {}

SingularSystem::SingularSystem(double frequency_hz, double reciprocal_condition)
    : Error(describe_singular(frequency_hz, reciprocal_condition)),
      frequency_hz_(frequency_hz),
      rcond_(reciprocal_condition) {}

}  // namespace fr9dof
