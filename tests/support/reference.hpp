// Access to the published FR9DOF sample run (tests/data/reference) and the statistics the
// acceptance criteria use: per column the median relative error, per table the share of
// cells within 1 %. Printed values carry 3-4 significant digits and ~1.7 % of the cells
// are damaged OCR, so single cells are never asserted.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/csv.hpp"

namespace fr9dof::test {

inline std::string reference_path(const std::string& name) {
    return std::string(FR9DOF_TEST_DATA_DIR) + "/reference/" + name;
}

/// A numeric table: rows x columns, NaN for missing cells; header kept.
struct NumericTable {
    std::vector<std::string> header;
    Eigen::MatrixXd values;
};

inline NumericTable read_numeric(const std::string& name) {
    const CsvTable t = read_csv(reference_path(name));
    NumericTable out;
    out.header = t.header;
    out.values.resize(Eigen::Index(t.rows.size()), Eigen::Index(t.header.size()));
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        for (std::size_t c = 0; c < t.header.size(); ++c)
            out.values(Eigen::Index(r), Eigen::Index(c)) =
                c < t.rows[r].size() ? to_double_or_nan(t.rows[r][c]) : std::nan("");
    return out;
}

/// A 9x9 printed matrix (K.csv, C.csv, M.csv): no header.
inline Eigen::Matrix<double, 9, 9> read_matrix9(const std::string& name) {
    std::ifstream in(reference_path(name));
    Eigen::Matrix<double, 9, 9> m;
    std::string line;
    for (int i = 0; i < 9 && std::getline(in, line); ++i) {
        std::stringstream ss(line);
        std::string cell;
        for (int j = 0; j < 9 && std::getline(ss, cell, ','); ++j) m(i, j) = std::stod(cell);
    }
    return m;
}

struct ColumnStats {
    double median_rel = 0;   ///< median |model/printed - 1| over the printed cells
    std::size_t cells = 0;   ///< printed (non-missing) cells
    std::size_t within = 0;  ///< cells with |model/printed - 1| <= 1 %
};

inline ColumnStats column_stats(const Eigen::VectorXd& model, const Eigen::VectorXd& printed) {
    std::vector<double> rel;
    ColumnStats s;
    for (Eigen::Index k = 0; k < printed.size(); ++k) {
        if (std::isnan(printed(k))) continue;
        const double r = std::abs(model(k) / printed(k) - 1.0);
        rel.push_back(r);
        if (r <= 0.01) ++s.within;
    }
    s.cells = rel.size();
    if (!rel.empty()) {
        std::sort(rel.begin(), rel.end());
        const std::size_t n = rel.size();
        s.median_rel = n % 2 ? rel[n / 2] : 0.5 * (rel[n / 2 - 1] + rel[n / 2]);
    }
    return s;
}

/// Rounds to the printed number of significant digits (E9.3 -> 3).
inline double round_sig(double v, int digits) {
    if (v == 0 || !std::isfinite(v)) return v;
    const double e = std::floor(std::log10(std::abs(v)));
    const double scale = std::pow(10.0, digits - 1 - e);
    return std::round(v * scale) / scale;
}

}  // namespace fr9dof::test
