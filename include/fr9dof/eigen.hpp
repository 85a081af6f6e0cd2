/// @file eigen.hpp
/// @brief Optional Eigen views of fr9dof's matrices, for programs that do Eigen arithmetic
///        on results (inline, header only).
///
/// This is the only public header of fr9dof that includes Eigen; the library's API never
/// takes or returns an Eigen type (fr9dof/matrix.hpp). The views are `Eigen::Map`s with
/// Eigen's default map options (Unaligned, no stride): they assume nothing about the
/// alignment of the data, so they are safe with any compile flags of the program
/// (-march=..., -DEIGEN_DONT_VECTORIZE, EIGEN_MAX_ALIGN_BYTES, ...). A view is valid while
/// the matrix it looks at lives and, for a Table, until its next resize.
///
///   const fr9dof::VehicleModel m = fr9dof::build_model(car, speed, {});
///   const Eigen::Matrix<double, 9, 9> k_sym = 0.5 * (fr9dof::as_eigen(m.stiffness) +
///                                                   fr9dof::as_eigen(m.stiffness).transpose());
///   Eigen::VectorXd psd_q = fr9dof::as_eigen(result.alignment.psd).col(q);
///   fr9dof::as_eigen(m.mass) = my_eigen_matrix;  // writes through the view
#pragma once

#include <Eigen/Core>

#include "fr9dof/matrix.hpp"

namespace fr9dof {

/// Eigen's matrix type with the shape and scalar of FixedMatrix<T, Rows, Cols>.
template <class T, int Rows, int Cols>
using EigenMatrixOf =
    Eigen::Matrix<T, Rows, Cols, (Rows == 1 && Cols != 1) ? Eigen::RowMajor : Eigen::ColMajor>;

/// @brief Unaligned view of a fixed-size matrix (reads and writes go to m.data).
template <class T, int Rows, int Cols>
Eigen::Map<EigenMatrixOf<T, Rows, Cols>> as_eigen(FixedMatrix<T, Rows, Cols>& m) noexcept {
    return Eigen::Map<EigenMatrixOf<T, Rows, Cols>>(m.data.data());
}
/// @brief Unaligned read-only view of a fixed-size matrix.
template <class T, int Rows, int Cols>
Eigen::Map<const EigenMatrixOf<T, Rows, Cols>> as_eigen(const FixedMatrix<T, Rows, Cols>& m) noexcept {
    return Eigen::Map<const EigenMatrixOf<T, Rows, Cols>>(m.data.data());
}

/// @brief Unaligned view of a table as a rows() x Cols column-major matrix.
template <class T, int Cols>
Eigen::Map<Eigen::Matrix<T, Eigen::Dynamic, Cols>> as_eigen(Table<T, Cols>& t) noexcept {
    return Eigen::Map<Eigen::Matrix<T, Eigen::Dynamic, Cols>>(t.data(), t.rows(), Cols);
}
/// @brief Unaligned read-only view of a table.
template <class T, int Cols>
Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, Cols>> as_eigen(const Table<T, Cols>& t) noexcept {
    return Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, Cols>>(t.data(), t.rows(), Cols);
}

/// @brief Copies an Eigen expression of matching shape into a FixedMatrix.
template <class T, int Rows, int Cols, class Derived>
void assign(FixedMatrix<T, Rows, Cols>& out, const Eigen::MatrixBase<Derived>& e) {
    as_eigen(out) = e;
}

/// @brief A FixedMatrix holding the value of an Eigen expression of fixed shape.
template <class Derived>
FixedMatrix<typename Derived::Scalar, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime>
to_fixed(const Eigen::MatrixBase<Derived>& e) {
    FixedMatrix<typename Derived::Scalar, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime> m;
    as_eigen(m) = e;
    return m;
}

}  // namespace fr9dof
