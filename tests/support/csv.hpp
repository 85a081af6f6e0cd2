/// @file csv.hpp
/// @brief Minimal RFC 4180 CSV reader for golden data in tests/data/.
///
/// Fields are separated by commas; a field in double quotes may hold commas, line breaks
/// and doubled quotes (""). Records end in LF or CRLF. The first record is the header;
/// a final line break does not start an empty record.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fr9dof::test {

struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;

    /// @return the index of the column named `name`
    /// @throws std::out_of_range if there is no such column
    std::size_t column(std::string_view name) const {
        for (std::size_t i = 0; i < header.size(); ++i) {
            if (header[i] == name) return i;
        }
        throw std::out_of_range("csv: no column \"" + std::string(name) + "\"");
    }
};

/// @brief Read a whole CSV file.
/// @throws std::runtime_error if the file cannot be read or a quoted field is not closed
inline CsvTable read_csv(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("csv: cannot open " + path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

    std::vector<std::vector<std::string>> records;
    std::vector<std::string> record;
    std::string field;
    bool quoted = false;     // inside "..."
    bool in_record = false;  // something read since the last record ended
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c != '"') {
                field += c;
            } else if (i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else {
                quoted = false;
            }
            continue;
        }
        if (c == '"') {
            quoted = true;
            in_record = true;
        } else if (c == ',') {
            record.push_back(std::move(field));
            field.clear();
            in_record = true;
        } else if (c == '\n' || c == '\r') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
            record.push_back(std::move(field));
            field.clear();
            records.push_back(std::move(record));
            record.clear();
            in_record = false;
        } else {
            field += c;
            in_record = true;
        }
    }
    if (quoted) throw std::runtime_error("csv: unterminated quoted field in " + path);
    if (in_record) {
        record.push_back(std::move(field));
        records.push_back(std::move(record));
    }

    CsvTable table;
    if (!records.empty()) {
        table.header = std::move(records.front());
        table.rows.assign(std::make_move_iterator(records.begin() + 1),
                          std::make_move_iterator(records.end()));
    }
    return table;
}

/// @brief Parse a CSV cell as a number; an empty (or blank) cell is NaN, e.g. a missing
///        row of the published sample.
/// @throws std::invalid_argument if the cell is not blank and not entirely a number
inline double to_double_or_nan(const std::string& cell) {
    const auto first = cell.find_first_not_of(" \t");
    if (first == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
    const auto last = cell.find_last_not_of(" \t");
    const std::string trimmed = cell.substr(first, last - first + 1);
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(trimmed.c_str(), &end);
    if (end != trimmed.c_str() + trimmed.size() || (errno == ERANGE && std::isinf(value))) {
        throw std::invalid_argument("csv: not a number: \"" + cell + "\"");
    }
    return value;
}

}  // namespace fr9dof::test
