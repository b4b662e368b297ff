#pragma once
/// \file Error.hpp
/// \brief Exception hierarchy. Library code throws; only main() catches and exits.

#include <stdexcept>
#include <string>

namespace wcsph {

/// Base of every error the applications report. what() is the full, user-facing message.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// An error located in an input file: "file:line: keyword: message".
/// line <= 0 means "no line" (e.g. a missing file); keyword may be empty.
class InputError : public Error {
public:
    InputError(std::string file, int line, std::string keyword, std::string message)
        : Error(format(file, line, keyword, message)),
          file_(std::move(file)), line_(line), keyword_(std::move(keyword)),
          message_(std::move(message)) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& keyword() const { return keyword_; }
    /// The message without the location prefix.
    const std::string& message() const { return message_; }

    static std::string format(const std::string& file, int line, const std::string& keyword,
                              const std::string& message) {
        // Built with append (not operator+ chains): GCC 12 -O3 warns -Wrestrict falsely on those.
        std::string s;
        s.reserve(file.size() + keyword.size() + message.size() + 16);
        s.append(file);
        if (line > 0) {
            s.append(":").append(std::to_string(line));
        }
        s.append(": ");
        if (!keyword.empty()) {
            s.append(keyword).append(": ");
        }
        s.append(message);
        return s;
    }

private:
    std::string file_;
    int line_;
    std::string keyword_;
    std::string message_;
};

/// A bad command line (unknown option, missing or malformed option value). what() is the
/// message followed by the "See 'app -help' for usage" line.
class ArgumentError : public Error {
public:
    explicit ArgumentError(const std::string& message) : Error(message) {}
};

/// A run that went wrong numerically (NaN, density out of band, particle escaped ...).
class DivergenceError : public Error {
public:
    explicit DivergenceError(const std::string& message) : Error(message) {}
};

} // namespace wcsph
