/// @file matrix.hpp
/// @brief The plain matrix types of the public API: a fixed-size matrix over std::array and
///        a table of a fixed number of columns over std::vector.
///
/// Why not Eigen: the layout, the alignment and the allocator of Eigen's fixed-size and
/// dynamic matrices depend on the SIMD flags of the translation unit that includes Eigen
/// (EIGEN_MAX_ALIGN_BYTES, -march=..., EIGEN_DONT_VECTORIZE). A program compiled with other
/// flags than the library would then disagree with it on sizeof, on member offsets and on
/// which free() releases a table. The types below are standard-layout aggregates of
/// std::array, std::vector and std::complex: their layout is the same for any compile flag.
///
/// Layout: both are column-major, element (r, c) at linear index c * rows() + r, with no
/// padding, so that `Eigen::Map<Eigen::Matrix<T, Rows, Cols>>(m.data.data())` (or the
/// views of fr9dof/eigen.hpp) sees the same matrix. Indices are 0-based; no bounds checks.
/// Units are those of the field that holds the matrix (see its documentation).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace fr9dof {

/// Signed index type of the matrix accessors (as Eigen::Index).
using Index = std::ptrdiff_t;

/// @brief A Rows x Cols matrix of T, column-major in `data`. Value-initialised (zero) unless
/// assigned; an aggregate: `FixedMatrix<double, 2, 2>{{1, 2, 3, 4}}` is [[1, 3], [2, 4]].
template <class T, int Rows, int Cols>
struct FixedMatrix {
    static_assert(Rows > 0 && Cols > 0, "FixedMatrix: positive dimensions");
    using value_type = T;
    static constexpr int kRows = Rows;
    static constexpr int kCols = Cols;

    /// Elements, column-major: (r, c) is data[c * Rows + r].
    std::array<T, std::size_t(Rows) * std::size_t(Cols)> data{};

    static constexpr Index rows() noexcept { return Rows; }
    static constexpr Index cols() noexcept { return Cols; }
    static constexpr Index size() noexcept { return Index(Rows) * Cols; }

    /// Element (r, c), 0-based.
    T& operator()(Index r, Index c) noexcept { return data[std::size_t(c * Rows + r)]; }
    const T& operator()(Index r, Index c) const noexcept {
        return data[std::size_t(c * Rows + r)];
    }
    /// Element i in column-major order (for vectors: component i).
    T& operator()(Index i) noexcept { return data[std::size_t(i)]; }
    const T& operator()(Index i) const noexcept { return data[std::size_t(i)]; }
    T& operator[](Index i) noexcept { return data[std::size_t(i)]; }
    const T& operator[](Index i) const noexcept { return data[std::size_t(i)]; }

    T* begin() noexcept { return data.data(); }
    T* end() noexcept { return data.data() + data.size(); }
    const T* begin() const noexcept { return data.data(); }
    const T* end() const noexcept { return data.data() + data.size(); }

    void setZero() noexcept { data.fill(T{}); }
    void setConstant(const T& value) noexcept { data.fill(value); }
    /// Ones on the diagonal, zero elsewhere (also for non-square matrices).
    void setIdentity() noexcept {
        data.fill(T{});
        for (int i = 0; i < (Rows < Cols ? Rows : Cols); ++i) (*this)(i, i) = T(1);
    }
    static FixedMatrix Zero() noexcept { return FixedMatrix{}; }
    static FixedMatrix Constant(const T& value) noexcept {
        FixedMatrix m;
        m.setConstant(value);
        return m;
    }
    static FixedMatrix Identity() noexcept {
        FixedMatrix m;
        m.setIdentity();
        return m;
    }

    friend bool operator==(const FixedMatrix& a, const FixedMatrix& b) { return a.data == b.data; }
    friend bool operator!=(const FixedMatrix& a, const FixedMatrix& b) { return a.data != b.data; }
};

/// @brief A contiguous run of elements (one column of a Table): pointer and length.
template <class T>
struct Column {
    T* ptr = nullptr;
    Index length = 0;

    Index size() const noexcept { return length; }
    T* data() const noexcept { return ptr; }
    T& operator[](Index i) const noexcept { return ptr[i]; }
    T& operator()(Index i) const noexcept { return ptr[i]; }
    T* begin() const noexcept { return ptr; }
    T* end() const noexcept { return ptr + length; }
};

/// @brief A table of rows() x Cols values of T, column-major over one std::vector<T>
/// (the column c is contiguous: elements c * rows() .. c * rows() + rows() - 1).
template <class T, int Cols>
class Table {
public:
    static_assert(Cols > 0, "Table: positive column count");
    using value_type = T;
    static constexpr int kCols = Cols;

    Table() = default;
    explicit Table(Index rows) { resize(rows); }

    Index rows() const noexcept { return rows_; }
    static constexpr Index cols() noexcept { return Cols; }
    Index size() const noexcept { return rows_ * Cols; }

    /// Sets the number of rows; the contents are unspecified afterwards (as Eigen's resize):
    /// write every element. Keeps the capacity, so a smaller or equal size allocates nothing.
    void resize(Index rows) {
        if (rows < 0) throw std::invalid_argument("fr9dof::Table::resize: negative row count");
        values_.resize(std::size_t(rows) * std::size_t(Cols));
        rows_ = rows;
    }
    /// resize(rows) for code written against Eigen; cols must be Cols.
    void resize(Index rows, Index cols) {
        if (cols != Cols) throw std::invalid_argument("fr9dof::Table::resize: wrong column count");
        resize(rows);
    }

    /// Element (r, c), 0-based.
    T& operator()(Index r, Index c) noexcept { return values_[std::size_t(c * rows_ + r)]; }
    const T& operator()(Index r, Index c) const noexcept {
        return values_[std::size_t(c * rows_ + r)];
    }

    /// Column c as a contiguous view of rows() elements.
    Column<T> col(Index c) noexcept { return {values_.data() + c * rows_, rows_}; }
    Column<const T> col(Index c) const noexcept { return {values_.data() + c * rows_, rows_}; }

    /// All elements, column-major.
    T* data() noexcept { return values_.data(); }
    const T* data() const noexcept { return values_.data(); }
    const std::vector<T>& values() const noexcept { return values_; }

    void setConstant(const T& value) { std::fill(values_.begin(), values_.end(), value); }
    void setZero() { setConstant(T{}); }
    /// Every element of row r set to value.
    void set_row(Index r, const T& value) noexcept {
        for (Index c = 0; c < Cols; ++c) (*this)(r, c) = value;
    }

    friend bool operator==(const Table& a, const Table& b) {
        return a.rows_ == b.rows_ && a.values_ == b.values_;
    }
    friend bool operator!=(const Table& a, const Table& b) { return !(a == b); }

private:
    Index rows_ = 0;
    std::vector<T> values_;
};

}  // namespace fr9dof
