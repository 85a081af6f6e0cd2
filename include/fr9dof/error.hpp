/// @file error.hpp
/// @brief The exception hierarchy of fr9dof and the always-on check macro.
///
/// Every error the library reports derives from fr9dof::Error. Numerical conditions that
/// are not errors (an unstable speed, an ill-conditioned frequency, a truncated
/// integration band) are not thrown: they travel in the `warnings` of a result.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "fr9dof/export.hpp"

namespace fr9dof {

/// @brief Base class of every exception thrown by fr9dof.
class FR9DOF_API Error : public std::runtime_error {
public:
    explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// @brief One broken rule of a parameter set: which field, its value, the rule.
struct ParameterProblem {
    std::string field;  ///< dotted path of the field, e.g. "front_suspension.lateral_stiffness"
    double value;       ///< the offending value (in the unit system of the struct checked)
    std::string rule;   ///< the rule it breaks, e.g. "must be > 0"
};

/// @brief Thrown when parameters break one or more rules; carries all problems at once.
class FR9DOF_API InvalidParameter : public Error {
public:
    explicit InvalidParameter(std::vector<ParameterProblem> problems);
    const std::vector<ParameterProblem>& problems() const noexcept { return problems_; }

private:
    std::vector<ParameterProblem> problems_;
};

/// @brief Thrown when the system matrix [(K - w^2 M) + j w C] is singular at a frequency.
class FR9DOF_API SingularSystem : public Error {
public:
    SingularSystem(double frequency_hz, double reciprocal_condition);
    double frequency_hz() const noexcept { return frequency_hz_; }
    double reciprocal_condition() const noexcept { return rcond_; }

private:
    double frequency_hz_;
    double rcond_;
};

namespace detail {
/// FR9DOF_CHECK's throw, inline: each library (and user) has its copy, none is exported.
[[noreturn]] inline void throw_error(const std::string& message) { throw Error(message); }
}  // namespace detail

}  // namespace fr9dof

/// Always-on check: throws fr9dof::Error with the formatted message when cond is false.
/// The message is built with std::string concatenation by the caller (keep it cheap).
#define FR9DOF_CHECK(cond, message)                                   \
    do {                                                              \
        if (!(cond)) ::fr9dof::detail::throw_error(std::string(message)); \
    } while (false)

#ifndef NDEBUG
#define FR9DOF_ASSERT(cond) FR9DOF_CHECK(cond, "internal check failed: " #cond)
#else
#define FR9DOF_ASSERT(cond) ((void)0)
#endif
