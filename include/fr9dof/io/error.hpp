/// @file io/error.hpp
/// @brief Located errors of the I/O library (configs, decks, results files, outputs).
///
/// Every error of the I/O library says where it is: "FILE:LINE:COL" for text positions,
/// "FILE: /json/pointer" for a JSON value, just "FILE" otherwise (or "" for a command-line
/// value), and carries a sysexits(3) code that a command-line tool exits with. Both classes
/// derive from fr9dof::Error, so one catch of fr9dof::Error sees every error of fr9dof.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fr9dof/error.hpp"
#include "fr9dof/export.hpp"

namespace fr9dof::io {

/// @brief sysexits(3) codes carried by IoError (and used by the fr9dof CLI as exit codes).
enum ExitCode : int {
    ok = 0,
    usage = 64,        ///< EX_USAGE: bad command line or option value
    data_error = 65,   ///< EX_DATAERR: bad config, deck, results file or parameter values
    no_input = 66,     ///< EX_NOINPUT: input file missing or unreadable
    software = 70,     ///< EX_SOFTWARE: internal error
    cant_create = 73,  ///< EX_CANTCREAT: cannot create an output file or folder
    io_error = 74,     ///< EX_IOERR: error while writing
};

/// @brief " (did you mean 'x'?)" for the candidate closest to `word`, or "" when none is
/// close: the one rule of every did-you-mean of fr9dof (config keys, parameter paths,
/// subcommands and options of the CLI). Case is ignored; a candidate is close within
/// max(2, letters / 3) edits (insertions, deletions, substitutions, transpositions of
/// neighbours), or when it contains the word (3 letters or more).
FR9DOF_IO_API std::string did_you_mean(std::string_view word,
                                       const std::vector<std::string>& candidates);

/// @brief One located error: "<where>: <message>", with the exit code it maps to.
///
/// what() is the located text (as located()), so that a caller that catches only
/// fr9dof::Error or std::exception still sees the file; message() is the text alone.
class FR9DOF_IO_API IoError : public Error {
public:
    /// @param[in] code sysexits code @param[in] where "FILE:LINE:COL", "FILE: /pointer",
    /// "FILE" or "" @param[in] message lower case, no final period: the parameter, its value
    /// as written and the rule broken
    IoError(ExitCode code, std::string where, const std::string& message)
        : Error(where.empty() ? message : where + ": " + message),
          code_(code),
          where_(std::move(where)),
          message_(message) {}
    ExitCode code() const noexcept { return code_; }
    /// @brief The place: "FILE:LINE:COL", "FILE: /json/pointer", "FILE" or "".
    const std::string& where() const noexcept { return where_; }
    /// @brief The message without the place: the parameter, its value and the rule.
    const std::string& message() const noexcept { return message_; }
    /// @brief "<where>: <message>" (just the message when where() is empty); = what().
    std::string located() const { return what(); }

private:
    ExitCode code_;
    std::string where_;
    std::string message_;
};

/// @brief Every data error found in one input at once (code 65): a config or deck reports
/// all its problems together, each located.
class FR9DOF_IO_API IoErrors : public Error {
public:
    explicit IoErrors(std::vector<IoError> errors)
        : Error(errors.empty() ? std::string("invalid input") : errors.front().located()),
          errors_(std::move(errors)) {}
    const std::vector<IoError>& errors() const noexcept { return errors_; }
    /// @brief The exit code of the set: 65 (data_error) when any error is a data error (or
    /// there is none), else the first error's (66 for a config whose only problem is a
    /// missing table file).
    ExitCode code() const noexcept {
        for (const auto& e : errors_)
            if (e.code() == data_error) return data_error;
        return errors_.empty() ? data_error : errors_.front().code();
    }

private:
    std::vector<IoError> errors_;
};

}  // namespace fr9dof::io
