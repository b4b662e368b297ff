/// \file FieldReader.cpp
/// \brief Reading one particle field file: the FoamFile header through the dictionary
/// (Dictionary::parseHeader), then the body, ascii or binary, with its own small scanner
/// (a body of a million values is no dictionary, and binary bytes are no tokens).

#include "io/fields/FieldFile.hpp"

#include "core/Error.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/format/RegularFile.hpp"
#include "io/format/TextBytes.hpp"
#include "io/format/WriteOptions.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace wcsph::io::detail {

namespace {

static_assert(std::endian::native == std::endian::little,
              "binary field files are little-endian; add byte swapping for this platform");
static_assert(sizeof(double) == 8 && sizeof(Label) == 8, "arch is LSB;label=64;scalar=64");

class FieldReader {
public:
    FieldReader(const std::filesystem::path& file, FieldClass cls, bool wantLines,
                std::size_t maxCount, const std::string& countLimitWhat)
        : fileName_(file.string()), cls_(cls), wantLines_(wantLines), maxCount_(maxCount),
          countLimitWhat_(countLimitWhat) {
        std::error_code ec;
        if (std::filesystem::is_directory(file, ec)) {
            throw InputError(fileName_, 0, "", "is a directory, expected a field file");
        }
        // A regular file only (a named pipe blocks, /dev/zero never ends), and no larger
        // than maxFieldFileSize: see io/format/RegularFile.hpp.
        FileRead r = readRegularFile(file, maxFieldFileSize);
        if (r.status != FileStatus::ok) {
            throw InputError(fileName_, 0, "",
                             r.status == FileStatus::notRegular && r.problem == "is a directory"
                                 ? "is a directory, expected a field file"
                                 : r.problem);
        }
        text_ = std::move(r.text);
    }

    ParsedField parse() {
        readHeader();
        readBody();
        return std::move(out_);
    }

private:
    // ---- low-level scanning ----
    bool atEnd() const { return pos_ >= text_.size(); }

    int lineAt(std::size_t pos) {
        pos = std::min(pos, text_.size());
        if (pos < linePos_) {
            linePos_ = 0;
            line_ = 1;
        }
        line_ += static_cast<int>(
            std::count(text_.begin() + static_cast<std::ptrdiff_t>(linePos_),
                       text_.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
        linePos_ = pos;
        return line_;
    }

    /// Errors in binary data have no meaningful line; errors in text do.
    InputError errorAt(std::size_t pos, const std::string& keyword, const std::string& msg) {
        return InputError(fileName_, lineAt(pos), keyword, msg);
    }
    InputError errorNoLine(const std::string& msg) const {
        return InputError(fileName_, 0, "", msg);
    }

    void skipSpace() {
        while (!atEnd() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
            ++pos_;
        }
    }

    void skipSpaceAndComments() {
        for (;;) {
            skipSpace();
            if (pos_ + 1 < text_.size() && text_[pos_] == '/' && text_[pos_ + 1] == '/') {
                const auto nl = text_.find('\n', pos_);
                pos_ = nl == std::string::npos ? text_.size() : nl + 1;
            } else if (pos_ + 1 < text_.size() && text_[pos_] == '/' && text_[pos_ + 1] == '*') {
                const auto end = text_.find("*/", pos_ + 2);
                if (end == std::string::npos) {
                    throw errorAt(pos_, "", "unterminated /* comment");
                }
                pos_ = end + 2;
            } else {
                return;
            }
        }
    }

    static bool isPunct(char c) {
        return c == '(' || c == ')' || c == '{' || c == '}' || c == ';';
    }

    /// Next token: a punctuation character, a "quoted string" or a run of other characters.
    /// Sets tokenPos_ to where it starts; returns "" at the end of the file.
    std::string token() {
        skipSpaceAndComments();
        tokenPos_ = pos_;
        if (atEnd()) {
            return "";
        }
        const char c = text_[pos_];
        if (isPunct(c)) {
            ++pos_;
            return std::string(1, c);
        }
        if (c == '"') {
            const auto end = text_.find('"', pos_ + 1);
            if (end == std::string::npos) {
                throw errorAt(pos_, "", "unterminated string");
            }
            std::string s = text_.substr(pos_ + 1, end - pos_ - 1);
            pos_ = end + 1;
            return s;
        }
        const std::size_t start = pos_;
        while (!atEnd() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
               !isPunct(text_[pos_]) && text_[pos_] != '"') {
            if (text_[pos_] == '/' && pos_ + 1 < text_.size() &&
                (text_[pos_ + 1] == '/' || text_[pos_ + 1] == '*')) {
                break;
            }
            ++pos_;
        }
        return text_.substr(start, pos_ - start);
    }

    /// A token quoted for a message; odd bytes (binary data, a no-break space) are named,
    /// never printed raw.
    static std::string shown(const std::string& tok) {
        return tok.empty() ? "end of file" : "'" + printable(tok) + "'";
    }

    /// "value N: U+00A0 no-break space before '1011'" for a token with odd bytes, "" else.
    static std::string oddBytes(std::size_t index, const std::string& tok) {
        const std::string odd = describeOddBytes(tok);
        return odd.empty() ? odd : "value " + std::to_string(index) + ": " + odd;
    }

    // ---- header: the dictionary's lexer and parser, stopped at the header's '}' ----
    void readHeader() {
        const Dictionary header = Dictionary::parseHeader(text_, fileName_, pos_);
        if (!header.found("format")) {
            throw header.error("format", "missing in the FoamFile header");
        }
        const std::string format = header.get<std::string>("format");
        WriteFormat f = WriteFormat::ascii;
        if (!writeFormatFromName(format, f)) {
            throw header.error("format", "expected ascii or binary, found '" + format + "'");
        }
        out_.binary = f == WriteFormat::binary;
        if (!header.found("class")) {
            throw header.error("class", "missing in the FoamFile header");
        }
        const std::string cls = header.get<std::string>("class");
        if (cls != className(cls_)) {
            throw header.error("class", std::string("expected class ") + className(cls_) +
                                            ", found " + cls);
        }
        if (out_.binary && header.found("arch")) {
            // OpenFOAM's default binary labels are 32 bit; ours are not: refuse, don't guess.
            const std::string a = header.get<std::string>("arch");
            const bool lsb = a.find("LSB") != std::string::npos;
            const bool label64 = a.find("label=64") != std::string::npos;
            const bool scalar64 = a.find("scalar=64") != std::string::npos ||
                                  a.find("scalar=") == std::string::npos;
            if (!lsb || (cls_ == FieldClass::label && !label64) ||
                (cls_ != FieldClass::label && !scalar64)) {
                throw header.error("arch", "unsupported binary layout '" + a +
                                               "' (expected \"" + kArch + "\")");
            }
        }
    }

    // ---- body ----
    std::size_t components() const { return cls_ == FieldClass::vector ? 3 : 1; }

    void readBody() {
        const std::string t = token();
        const std::size_t countPos = tokenPos_;
        out_.countLine = lineAt(countPos);
        long long n = -1;
        const auto res = std::from_chars(t.data(), t.data() + t.size(), n);
        if (t.empty() || res.ec != std::errc() || res.ptr != t.data() + t.size() || n < 0) {
            throw errorAt(countPos, "", "expected the number of values, found " + shown(t));
        }
        out_.count = static_cast<std::size_t>(n);
        countPos_ = countPos;
        if (out_.binary) {
            readBinary(countPos);
        } else {
            readAscii();
        }
    }

    /// Only whitespace and comments may follow the list.
    void checkTrailing() {
        const std::string t = token();
        if (!t.empty()) {
            throw errorAt(tokenPos_, "", "unexpected " + shown(t) + " after the list");
        }
    }

    bool cleanTailFrom(std::size_t p) {
        const std::size_t save = pos_;
        pos_ = p;
        bool clean = true;
        try {
            skipSpaceAndComments();
            clean = atEnd();
        } catch (const InputError&) {
            clean = false;
        }
        pos_ = save;
        return clean;
    }

    void readBinary(std::size_t countPos) {
        skipSpace();
        if (atEnd() || text_[pos_] != '(') {
            throw errorAt(pos_, "", "expected '(' after the count, found " +
                                        shown(atEnd() ? "" : std::string(1, text_[pos_])));
        }
        const std::size_t start = pos_ + 1;
        const std::size_t width = 8 * components();
        // Compare before multiplying: a corrupt count must not overflow the byte count.
        std::size_t need = 0;
        const bool overflow = __builtin_mul_overflow(out_.count, width, &need);
        const bool fits = !overflow && need <= text_.size() - start;
        const std::string what =
            (overflow ? std::to_string(out_.count) + " x " + std::to_string(width)
                      : std::to_string(need)) +
            " bytes (" + std::to_string(out_.count) + " values of " + std::to_string(width) +
            " bytes)";
        const bool exact = fits && start + need < text_.size() && text_[start + need] == ')' &&
                           cleanTailFrom(start + need + 1);
        if (!exact && fits && start + need < text_.size() && text_[start + need] == ')') {
            // The data has the right size; something follows the list.
            pos_ = start + need + 1;
            const std::string t = token();
            throw errorNoLine("unexpected " + shown(t) + " after the list");
        }
        if (!exact) {
            // Find the closing bracket the writer put last, to say how much data there is.
            const auto close = text_.rfind(')');
            if (close != std::string::npos && close >= start && cleanTailFrom(close + 1)) {
                throw errorNoLine("binary data size mismatch: expected " + what + ", found " +
                                  std::to_string(close - start) + " bytes (line " +
                                  std::to_string(lineAt(countPos)) + ": count " +
                                  std::to_string(out_.count) + ")");
            }
            const std::size_t have = text_.size() > start ? text_.size() - start : 0;
            throw errorNoLine("truncated binary data: expected " + what +
                              " and ')', the file ends " + std::to_string(have) +
                              " bytes after '('");
        }
        // need == 0 (an empty field) leaves data() null: memcpy must not see it (UB, found
        // by the fields fuzzer: test/fuzz/regressions/fields/emptyBinaryField).
        if (cls_ == FieldClass::label) {
            out_.label.resize(out_.count);
            if (need > 0) {
                std::memcpy(out_.label.data(), text_.data() + start, need);
            }
        } else {
            out_.real.resize(out_.count * components());
            if (need > 0) {
                std::memcpy(out_.real.data(), text_.data() + start, need);
            }
            for (std::size_t i = 0; i < out_.real.size(); ++i) {
                if (!std::isfinite(out_.real[i])) {
                    throw errorNoLine("value " + std::to_string(i / components()) + " is " +
                                      (std::isnan(out_.real[i]) ? "nan" : "inf"));
                }
            }
        }
        pos_ = start + need + 1;
        text_.clear(); // the data is copied; free the buffer early on big files
        text_.shrink_to_fit();
    }

    double number(std::size_t index, const std::string& tok) {
        const char* first = tok.data();
        const char* last = tok.data() + tok.size();
        if (first != last && *first == '+') {
            ++first;
        }
        double v = 0;
        const auto res = std::from_chars(first, last, v);
        if (tok.empty() || res.ec != std::errc() || res.ptr != last) {
            if (const std::string odd = oddBytes(index, tok); !odd.empty()) {
                throw errorAt(tokenPos_, "", odd);
            }
            if (res.ec == std::errc::result_out_of_range) {
                throw errorAt(tokenPos_, "",
                              "value " + std::to_string(index) + " is out of range: '" + tok + "'");
            }
            throw errorAt(tokenPos_, "", "value " + std::to_string(index) +
                                             ": expected a number, found " + shown(tok));
        }
        if (!std::isfinite(v)) {
            throw errorAt(tokenPos_, "",
                          "value " + std::to_string(index) + " is " + (std::isnan(v) ? "nan" : "inf"));
        }
        return v;
    }

    Label integer(std::size_t index, const std::string& tok) {
        Label v = 0;
        const char* first = tok.data();
        const char* last = tok.data() + tok.size();
        if (first != last && *first == '+') {
            ++first;
        }
        const auto res = std::from_chars(first, last, v);
        if (tok.empty() || res.ec != std::errc() || res.ptr != last) {
            if (const std::string odd = oddBytes(index, tok); !odd.empty()) {
                throw errorAt(tokenPos_, "", odd);
            }
            throw errorAt(tokenPos_, "", "value " + std::to_string(index) +
                                             ": expected an integer, found " + shown(tok));
        }
        return v;
    }

    /// One value at the current position; false on ')' (end of a short list).
    bool readValue(std::size_t index) {
        std::string t = token();
        if (t == ")" || t.empty()) {
            return false;
        }
        if (wantLines_) {
            out_.valueLines.push_back(lineAt(tokenPos_));
        }
        if (cls_ == FieldClass::label) {
            out_.label.push_back(integer(index, t));
            return true;
        }
        if (cls_ == FieldClass::scalar) {
            out_.real.push_back(number(index, t));
            return true;
        }
        if (t != "(") {
            throw errorAt(tokenPos_, "", "value " + std::to_string(index) +
                                             ": expected a vector (x y z), found " + shown(t));
        }
        double c[3] = {0, 0, 0};
        int k = 0;
        for (;;) {
            t = token();
            if (t == ")") {
                break;
            }
            if (k == 3 || t.empty()) {
                throw errorAt(tokenPos_, "", "value " + std::to_string(index) +
                                                 ": a vector has 2 or 3 components");
            }
            c[k++] = number(index, t);
        }
        if (k < 2) {
            throw errorAt(tokenPos_, "", "value " + std::to_string(index) +
                                             ": a vector has 2 or 3 components");
        }
        out_.real.insert(out_.real.end(), c, c + 3);
        return true;
    }

    void readAscii() {
        std::string t = token();
        if (t == "{") {
            // OpenFOAM's uniform list form: N{value}.
            // The count is all the file says about the size: bound it before allocating.
            const std::size_t n = out_.count;
            if (n > maxCount_) {
                throw errorAt(countPos_, "",
                              "count " + std::to_string(n) + " of the uniform list " +
                                  std::to_string(n) + "{...} is more than " + countLimitWhat_ +
                                  " (" + std::to_string(maxCount_) + ")");
            }
            out_.count = 1;
            if (!readValue(0)) {
                throw errorAt(tokenPos_, "", "expected a value inside N{...}");
            }
            if (token() != "}") {
                throw errorAt(tokenPos_, "", "expected '}' after the uniform value");
            }
            out_.count = n;
            if (cls_ == FieldClass::label) {
                out_.label.assign(n, out_.label.empty() ? 0 : out_.label[0]);
            } else {
                std::vector<double> one = out_.real;
                out_.real.clear();
                for (std::size_t i = 0; i < n; ++i) {
                    out_.real.insert(out_.real.end(), one.begin(), one.end());
                }
            }
            if (wantLines_) {
                out_.valueLines.assign(n, out_.valueLines.empty() ? 0 : out_.valueLines[0]);
            }
            checkTrailing();
            return;
        }
        if (t != "(") {
            throw errorAt(tokenPos_, "", "expected '(' after the count, found " + shown(t));
        }
        const std::size_t n = out_.count;
        // A value takes at least two characters: cap the reservation for corrupt counts.
        const std::size_t cap = std::min(n, text_.size() / 2);
        if (cls_ == FieldClass::label) {
            out_.label.reserve(cap);
        } else {
            out_.real.reserve(cap * components());
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (!readValue(i)) {
                throw errorAt(tokenPos_, "", "expected " + std::to_string(n) +
                                                 " values, found " + std::to_string(i));
            }
        }
        t = token();
        if (t != ")") {
            if (t.empty()) {
                throw errorAt(tokenPos_, "", "expected ')' at the end of the list of " +
                                                 std::to_string(n) + " values");
            }
            throw errorAt(tokenPos_, "", "expected " + std::to_string(n) +
                                             " values, found more (next is " + shown(t) + ")");
        }
        checkTrailing();
    }

    std::string fileName_;
    FieldClass cls_;
    bool wantLines_;
    std::size_t maxCount_;
    std::string countLimitWhat_;
    std::size_t countPos_ = 0;
    std::string text_;
    std::size_t pos_ = 0;
    std::size_t tokenPos_ = 0;
    std::size_t linePos_ = 0; ///< lineAt() counts on from here
    int line_ = 1;            ///< the line of linePos_
    ParsedField out_;
};

} // namespace

ParsedField parseField(const std::filesystem::path& file, FieldClass cls, bool wantLines,
                       std::size_t maxCount, const std::string& countLimitWhat) {
    return FieldReader(file, cls, wantLines, maxCount, countLimitWhat).parse();
}

} // namespace wcsph::io::detail
