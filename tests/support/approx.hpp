/// @file approx.hpp
/// @brief Tolerance checks for fr9dof tests: one Catch2 matcher for Eigen vectors and
///        matrices and one helper for scalars, both real or complex.
///
/// Both accept
///
///     max_i |a_i - e_i|  <=  abs_tol + rel_tol * max_i |e_i|        (inf-norm test)
///
/// The relative part scales with the largest entry of the expected value, so a deep
/// notch in a PSD is held to the curve's scale, not to its own tiny value. abs_tol
/// covers expected values that are all zero or all tiny. Any NaN or Inf fails.
///
/// @code
///   using fr9dof::test::IsCloseTo;
///   REQUIRE_THAT(model.K, IsCloseTo(K_expected, 1e-12, 1e-9));   // or MatrixNear(...)
///   CHECK(fr9dof::test::within_rel(rms, 4.060e-3, 5e-3, 0.0));  // message on failure
/// @endcode
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <ostream>
#include <sstream>
#include <string>

#include "fr9dof/eigen.hpp"  // views of the plain matrices (FixedMatrix, Table)

namespace fr9dof::test {

/// @brief Outcome of a tolerance check: converts to bool, streams its message, so
///        `CHECK(within_rel(...))` prints why it failed.
struct CloseResult {
    bool ok = false;
    std::string message;
    operator bool() const { return ok; }  // NOLINT(google-explicit-constructor)
};

inline std::ostream& operator<<(std::ostream& os, const CloseResult& result) {
    return os << result.message;
}

namespace detail {

template <typename Scalar>
bool is_finite(const Scalar& x) {
    if constexpr (Eigen::NumTraits<Scalar>::IsComplex) {
        return std::isfinite(x.real()) && std::isfinite(x.imag());
    } else {
        return std::isfinite(x);
    }
}

/// 10 significant digits; (re,im) for std::complex.
template <typename T>
std::string str(const T& x) {
    std::ostringstream os;
    os.precision(10);
    os << x;
    return os.str();
}

inline std::string tolerance_text(double rel_tol, double abs_tol) {
    return "rel_tol " + str(rel_tol) + ", abs_tol " + str(abs_tol);
}

/// "err <= tolerance tol" or "err > ...", the tail of every message.
inline std::string verdict(double err, double tol) {
    return "|actual - expected| = " + str(err) + (err <= tol ? " <= " : " > ") + "tolerance " +
           str(tol);
}

/// Inf-norm comparison of two dense objects of the same shape.
template <typename DerivedA, typename DerivedE>
CloseResult compare_dense(const Eigen::DenseBase<DerivedA>& actual,
                          const Eigen::DenseBase<DerivedE>& expected, double rel_tol,
                          double abs_tol) {
    if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
        return {false, "shape " + str(actual.rows()) + "x" + str(actual.cols()) +
                           " differs from expected " + str(expected.rows()) + "x" +
                           str(expected.cols())};
    }
    double max_err = 0.0;
    double max_expected = 0.0;
    Eigen::Index worst_i = 0;
    Eigen::Index worst_j = 0;
    for (Eigen::Index j = 0; j < expected.cols(); ++j) {
        for (Eigen::Index i = 0; i < expected.rows(); ++i) {
            const auto a = actual(i, j);
            const auto e = expected(i, j);
            if (!is_finite(a) || !is_finite(e)) {
                return {false, "non-finite value at (" + str(i) + "," + str(j) + "): actual " +
                                   str(a) + ", expected " + str(e)};
            }
            max_expected = std::max(max_expected, double(std::abs(e)));
            if (const double err = std::abs(a - e); err > max_err) {
                max_err = err;
                worst_i = i;
                worst_j = j;
            }
        }
    }
    const double tol = abs_tol + rel_tol * max_expected;
    std::string message =
        "max " + verdict(max_err, tol) +
        " (abs_tol + rel_tol * max |expected|, max |expected| = " + str(max_expected) + ")";
    if (max_err > 0.0) {
        message += "; worst entry (" + str(worst_i) + "," + str(worst_j) + "): actual " +
                   str(actual(worst_i, worst_j)) + ", expected " + str(expected(worst_i, worst_j));
    }
    return {max_err <= tol, message};
}

}  // namespace detail

/// @brief Catch2 matcher: an Eigen vector or matrix close to `expected` in the inf-norm
///        sense above. Matches any dense object with the same scalar type (expressions are
///        evaluated).
template <typename Scalar>
class MatrixNear
    : public Catch::MatcherBase<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> {
public:
    using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

    /// @param[in] expected  reference values (any shape)
    /// @param[in] rel_tol   tolerance relative to max |expected| [-]
    /// @param[in] abs_tol   absolute tolerance [unit of the entries]
    template <typename Derived>
    MatrixNear(const Eigen::DenseBase<Derived>& expected, double rel_tol, double abs_tol)
        : expected_(expected), rel_tol_(rel_tol), abs_tol_(abs_tol) {}

    bool match(const Matrix& actual) const override {
        last_ = detail::compare_dense(actual, expected_, rel_tol_, abs_tol_);
        return last_.ok;
    }
    /// The library's plain matrices, through their Eigen views.
    template <int Rows, int Cols>
    bool match(const fr9dof::FixedMatrix<Scalar, Rows, Cols>& actual) const {
        return match(Matrix(fr9dof::as_eigen(actual)));
    }
    template <int Cols>
    bool match(const fr9dof::Table<Scalar, Cols>& actual) const {
        return match(Matrix(fr9dof::as_eigen(actual)));
    }

    std::string describe() const override {
        std::string text =
            "is close to the expected value (" + detail::tolerance_text(rel_tol_, abs_tol_) + ")";
        if (!last_.message.empty()) text += ": " + last_.message;
        return text;
    }

private:
    Matrix expected_;
    double rel_tol_;
    double abs_tol_;
    mutable CloseResult last_;  // filled by match(), shown by describe()
};

template <typename Derived>
MatrixNear(const Eigen::DenseBase<Derived>&, double, double)
    -> MatrixNear<typename Derived::Scalar>;

/// @brief Factory for MatrixNear, in the style of Catch::Matchers::WithinAbs.
/// @param[in] expected  reference values (Eigen vector or matrix, real or complex)
/// @param[in] rel_tol   tolerance relative to max |expected| [-]
/// @param[in] abs_tol   absolute tolerance [unit of the entries]
template <typename Derived>
MatrixNear<typename Derived::Scalar> IsCloseTo(const Eigen::DenseBase<Derived>& expected,
                                               double rel_tol, double abs_tol) {
    return MatrixNear<typename Derived::Scalar>(expected, rel_tol, abs_tol);
}

/// @brief IsCloseTo for the library's plain matrices (fr9dof/matrix.hpp) as expected values.
template <typename Scalar, int Rows, int Cols>
MatrixNear<Scalar> IsCloseTo(const fr9dof::FixedMatrix<Scalar, Rows, Cols>& expected,
                             double rel_tol, double abs_tol) {
    return MatrixNear<Scalar>(fr9dof::as_eigen(expected), rel_tol, abs_tol);
}
template <typename Scalar, int Cols>
MatrixNear<Scalar> IsCloseTo(const fr9dof::Table<Scalar, Cols>& expected, double rel_tol,
                             double abs_tol) {
    return MatrixNear<Scalar>(fr9dof::as_eigen(expected), rel_tol, abs_tol);
}

/// @brief Scalar check |actual - expected| <= abs_tol + rel_tol * |expected|.
/// @param[in] actual, expected  real or complex values
/// @param[in] rel_tol  tolerance relative to |expected| [-]
/// @param[in] abs_tol  absolute tolerance [unit of the values]
/// @return true/false with a message giving both values, the error and the tolerance
template <typename Scalar>
CloseResult within_rel(const Scalar& actual, const Scalar& expected, double rel_tol,
                       double abs_tol) {
    const std::string values =
        "actual " + detail::str(actual) + ", expected " + detail::str(expected);
    if (!detail::is_finite(actual) || !detail::is_finite(expected)) {
        return {false, "non-finite value: " + values};
    }
    const double err = std::abs(actual - expected);
    const double tol = abs_tol + rel_tol * double(std::abs(expected));
    return {err <= tol, values + ": " + detail::verdict(err, tol) + " (" +
                            detail::tolerance_text(rel_tol, abs_tol) + ")"};
}

/// Overload so that `within_rel(x, 4.06e-3, ...)` works for a float or int actual too.
inline CloseResult within_rel(double actual, double expected, double rel_tol, double abs_tol) {
    return within_rel<double>(actual, expected, rel_tol, abs_tol);
}

}  // namespace fr9dof::test
