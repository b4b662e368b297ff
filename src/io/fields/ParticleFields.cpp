#include "io/fields/ParticleFields.hpp"

#include "core/Error.hpp"
#include "io/dictionary/Dictionary.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <unordered_map>

namespace wcsph::io {

namespace {

static_assert(std::endian::native == std::endian::little,
              "binary field files are little-endian; add byte swapping for this platform");
static_assert(sizeof(double) == 8 && sizeof(Label) == 8, "arch is LSB;label=64;scalar=64");

enum class FieldClass { scalar, vector, label };

const char* className(FieldClass c) {
    switch (c) {
    case FieldClass::scalar: return "scalarField";
    case FieldClass::vector: return "vectorField";
    case FieldClass::label: return "labelField";
    }
    return "?";
}

constexpr const char* kArch = "LSB;label=64;scalar=64";
constexpr const char* kFooter =
    "// ************************************************************************* //\n";

/// The FoamFile header shared with the dictionaries the tools write, plus 'arch' for binary
/// (OpenFOAM adds it on binary writes; readers use it to know the label and scalar size).
std::string fieldHeader(WriteFormat format, FieldClass cls, const std::string& location,
                        const std::string& object) {
    const bool bin = format == WriteFormat::binary;
    std::string h = foamFileHeader(bin ? "binary" : "ascii", className(cls), location, object);
    if (bin) {
        const std::string formatLine = "    format      binary;\n";
        const auto at = h.find(formatLine);
        const std::string arch = std::string("    arch        \"") + kArch + "\";\n";
        if (at != std::string::npos) {
            h.insert(at + formatLine.size(), arch);
        } else {
            h.insert(h.find("FoamFile\n{\n") + 11, arch);
        }
    }
    return h;
}

/// Open for writing with a large buffer; the values are written one by one.
class FieldWriter {
public:
    FieldWriter(const std::filesystem::path& file, WriteFormat format, FieldClass cls,
                const FieldWriteOptions& opt, std::size_t n)
        : file_(file) {
        buffer_.resize(1 << 20);
        os_.rdbuf()->pubsetbuf(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
        os_.open(file, std::ios::binary | std::ios::trunc);
        if (!os_) {
            throw Error(file.string() + ": cannot open file for writing");
        }
        os_ << fieldHeader(format, cls, opt.location, file.filename().string());
        os_ << n << "\n(";
        if (format == WriteFormat::ascii) {
            os_ << "\n" << std::setprecision(opt.precision);
        }
    }

    std::ostream& stream() { return os_; }

    void raw(const void* data, std::size_t bytes) {
        os_.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
    }

    void finish() {
        os_ << ")\n\n\n" << kFooter;
        os_.close();
        if (!os_) {
            throw Error(file_.string() + ": error while writing the file (disk full?)");
        }
    }

private:
    std::filesystem::path file_;
    std::vector<char> buffer_;
    std::ofstream os_;
};

// ---------------------------------------------------------------------------------------
// Reading

/// What a field file holds after parsing: doubles (3 per vector) or labels.
struct ParsedField {
    std::vector<double> real;
    std::vector<Label> label;
    std::size_t count = 0;
    int countLine = 0;
    bool binary = false;
    std::vector<int> valueLines; ///< ascii, when asked for: the line of each value
};

class FieldReader {
public:
    FieldReader(const std::filesystem::path& file, FieldClass cls, bool wantLines)
        : fileName_(file.string()), cls_(cls), wantLines_(wantLines) {
        std::error_code ec;
        if (std::filesystem::is_directory(file, ec)) {
            throw InputError(fileName_, 0, "", "is a directory, expected a field file");
        }
        std::ifstream is(file, std::ios::binary);
        if (!is) {
            throw InputError(fileName_, 0, "", "cannot open file");
        }
        std::ostringstream ss;
        ss << is.rdbuf();
        text_ = ss.str();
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

    static std::string shown(const std::string& tok) {
        return tok.empty() ? "end of file" : "'" + tok + "'";
    }

    // ---- header ----
    struct HeaderEntry {
        std::string value;
        std::size_t pos;
    };

    void readHeader() {
        std::string t = token();
        if (t != "FoamFile") {
            throw errorAt(tokenPos_, "", "missing FoamFile header (found " + shown(t) + ")");
        }
        if (token() != "{") {
            throw errorAt(tokenPos_, "FoamFile", "expected '{' after FoamFile");
        }
        for (;;) {
            const std::string key = token();
            const std::size_t keyPos = tokenPos_;
            if (key == "}") {
                break;
            }
            if (key.empty()) {
                throw errorAt(keyPos, "FoamFile", "unterminated FoamFile header");
            }
            if (isPunct(key[0])) {
                throw errorAt(keyPos, "FoamFile", "unexpected '" + key + "' in FoamFile header");
            }
            std::string value;
            for (;;) {
                const std::string v = token();
                if (v == ";") {
                    break;
                }
                if (v.empty() || v == "}" || v == "{") {
                    throw errorAt(keyPos, key, "expected 'value;' in the FoamFile header");
                }
                value += value.empty() ? v : " " + v;
            }
            header_[key] = HeaderEntry{value, keyPos};
        }
        headerEnd_ = pos_;

        const auto fmt = header_.find("format");
        if (fmt == header_.end()) {
            throw errorAt(headerEnd_, "format", "missing in the FoamFile header");
        }
        if (fmt->second.value == "binary") {
            out_.binary = true;
        } else if (fmt->second.value != "ascii") {
            throw errorAt(fmt->second.pos, "format",
                          "expected ascii or binary, found '" + fmt->second.value + "'");
        }
        const auto cls = header_.find("class");
        if (cls == header_.end()) {
            throw errorAt(headerEnd_, "class", "missing in the FoamFile header");
        }
        if (cls->second.value != className(cls_)) {
            throw errorAt(cls->second.pos, "class",
                          std::string("expected class ") + className(cls_) + ", found " +
                              cls->second.value);
        }
        const auto arch = header_.find("arch");
        if (out_.binary && arch != header_.end()) {
            // OpenFOAM's default binary labels are 32 bit; ours are not: refuse, don't guess.
            const std::string& a = arch->second.value;
            const bool lsb = a.find("LSB") != std::string::npos;
            const bool label64 = a.find("label=64") != std::string::npos;
            const bool scalar64 = a.find("scalar=64") != std::string::npos ||
                                  a.find("scalar=") == std::string::npos;
            if (!lsb || (cls_ == FieldClass::label && !label64) ||
                (cls_ != FieldClass::label && !scalar64)) {
                throw errorAt(arch->second.pos, "arch",
                              "unsupported binary layout '" + a + "' (expected \"" + kArch +
                                  "\")");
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
            const std::size_t n = out_.count;
            if (n > (std::size_t(1) << 32)) {
                throw errorAt(tokenPos_, "", "count " + std::to_string(n) + " is too large");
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
    std::string text_;
    std::size_t pos_ = 0;
    std::size_t tokenPos_ = 0;
    std::size_t linePos_ = 0;
    int line_ = 1;
    std::size_t headerEnd_ = 0;
    std::map<std::string, HeaderEntry> header_;
    ParsedField out_;
};

ParsedField parseField(const std::filesystem::path& file, FieldClass cls,
                       bool wantLines = false) {
    return FieldReader(file, cls, wantLines).parse();
}

std::vector<Vector2> toVectors(const std::vector<double>& r) {
    std::vector<Vector2> v(r.size() / 3);
    for (std::size_t i = 0; i < v.size(); ++i) {
        v[i] = Vector2(r[3 * i], r[3 * i + 1]);
    }
    return v;
}

void checkCount(const std::filesystem::path& file, const ParsedField& f, std::size_t n) {
    if (f.count != n) {
        throw InputError(file.string(), f.countLine, "",
                         std::to_string(f.count) + " values, expected " + std::to_string(n) +
                             " (the count in positions): all fields must have the same length");
    }
}

} // namespace

// ---------------------------------------------------------------------------------------

void writeScalarField(const std::filesystem::path& file, const std::vector<Scalar>& v,
                      const FieldWriteOptions& opt) {
    FieldWriter w(file, opt.format, FieldClass::scalar, opt, v.size());
    if (opt.format == WriteFormat::binary) {
        w.raw(v.data(), v.size() * sizeof(Scalar));
    } else {
        std::ostream& os = w.stream();
        for (Scalar x : v) {
            os << x << '\n';
        }
    }
    w.finish();
}

void writeVectorField(const std::filesystem::path& file, const std::vector<Vector2>& v,
                      const FieldWriteOptions& opt) {
    FieldWriter w(file, opt.format, FieldClass::vector, opt, v.size());
    if (opt.format == WriteFormat::binary) {
        std::vector<double> buf(3 * v.size(), 0.0);
        for (std::size_t i = 0; i < v.size(); ++i) {
            buf[3 * i] = v[i].x();
            buf[3 * i + 1] = v[i].y();
        }
        w.raw(buf.data(), buf.size() * sizeof(double));
    } else {
        std::ostream& os = w.stream();
        for (const Vector2& x : v) {
            os << '(' << x.x() << ' ' << x.y() << " 0)\n";
        }
    }
    w.finish();
}

void writeLabelField(const std::filesystem::path& file, const std::vector<Label>& v,
                     const FieldWriteOptions& opt) {
    FieldWriter w(file, opt.format, FieldClass::label, opt, v.size());
    if (opt.format == WriteFormat::binary) {
        w.raw(v.data(), v.size() * sizeof(Label));
    } else {
        std::ostream& os = w.stream();
        for (Label x : v) {
            os << x << '\n';
        }
    }
    w.finish();
}

std::vector<Scalar> readScalarField(const std::filesystem::path& file) {
    return parseField(file, FieldClass::scalar).real;
}

std::vector<Vector2> readVectorField(const std::filesystem::path& file) {
    return toVectors(parseField(file, FieldClass::vector).real);
}

std::vector<Label> readLabelField(const std::filesystem::path& file) {
    return parseField(file, FieldClass::label).label;
}

int fieldValueLine(const std::filesystem::path& file, std::size_t index) {
    for (const FieldClass cls : {FieldClass::vector, FieldClass::scalar, FieldClass::label}) {
        try {
            const ParsedField f = parseField(file, cls, true);
            return index < f.valueLines.size() ? f.valueLines[index] : 0;
        } catch (const Error&) {
            // wrong class (or a broken file): try the next class, 0 in the end
        }
    }
    return 0;
}

void writeParticles(const std::filesystem::path& dir, const ParticleSet& particles,
                    const FieldWriteOptions& opt) {
    particles.checkConsistent("writeParticles " + dir.string());
    std::filesystem::create_directories(dir);
    FieldWriteOptions o = opt;
    if (o.location.empty()) {
        o.location = (dir.parent_path().filename() / dir.filename()).generic_string();
    }
    writeVectorField(dir / "positions", particles.position, o);
    writeVectorField(dir / "U", particles.velocity, o);
    writeScalarField(dir / "rho", particles.rho, o);
    writeScalarField(dir / "p", particles.p, o);
    writeScalarField(dir / "mass", particles.mass, o);
    std::vector<Label> kinds(particles.size());
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        kinds[i] = static_cast<Label>(particles.kind[i]);
    }
    writeLabelField(dir / "kind", kinds, o);
    writeLabelField(dir / "id", particles.id, o);
    writeVectorField(dir / "mirror", particles.mirror, o);
}

ParticleSet readParticles(const std::filesystem::path& dir) {
    if (!std::filesystem::is_directory(dir)) {
        throw InputError(dir.string(), 0, "", "no particle directory");
    }
    ParticleSet ps;
    const ParsedField pos = parseField(dir / "positions", FieldClass::vector);
    const std::size_t n = pos.count;
    ps.position = toVectors(pos.real);

    const auto vectorField = [&](const char* name) {
        const ParsedField f = parseField(dir / name, FieldClass::vector);
        checkCount(dir / name, f, n);
        return toVectors(f.real);
    };
    const auto scalarField = [&](const char* name) {
        ParsedField f = parseField(dir / name, FieldClass::scalar);
        checkCount(dir / name, f, n);
        return std::move(f.real);
    };
    ps.velocity = vectorField("U");
    ps.rho = scalarField("rho");
    ps.p = scalarField("p");
    ps.mass = scalarField("mass");

    {
        const auto file = dir / "kind";
        const ParsedField f = parseField(file, FieldClass::label, true);
        checkCount(file, f, n);
        ps.kind.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const Label k = f.label[i];
            if (k < 0 || k > 3) {
                throw InputError(file.string(), f.valueLines.empty() ? 0 : f.valueLines[i], "",
                                 "value " + std::to_string(i) + " is " + std::to_string(k) +
                                     ": a kind is 0 (fluid), 1 (wall), 2 (inlet) or 3 (outlet)");
            }
            ps.kind[i] = static_cast<ParticleKind>(k);
        }
    }
    {
        const auto file = dir / "id";
        ParsedField f = parseField(file, FieldClass::label, true);
        checkCount(file, f, n);
        std::unordered_map<Label, std::size_t> seen;
        seen.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            const auto [it, inserted] = seen.emplace(f.label[i], i);
            if (!inserted) {
                throw InputError(file.string(), f.valueLines.empty() ? 0 : f.valueLines[i], "",
                                 "duplicate id " + std::to_string(f.label[i]) + " (values " +
                                     std::to_string(it->second) + " and " + std::to_string(i) +
                                     ")");
            }
        }
        ps.id = std::move(f.label);
    }
    if (std::filesystem::exists(dir / "mirror")) {
        ps.mirror = vectorField("mirror");
    } else {
        ps.mirror.assign(n, Vector2::Zero());
    }
    return ps;
}

} // namespace wcsph::io
