#include "sampling/Report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace wcsph::sampling {

namespace {
std::string padded(const std::string& s, std::size_t width) {
    return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}
} // namespace

Report::Report(std::string title) : title_(std::move(title)) {}

void Report::section(const std::string& heading) {
    lines_.push_back("");
    lines_.push_back("# " + heading);
}

void Report::value(const std::string& name, Scalar v, const std::string& unit,
                   const std::string& note) {
    word(name, padded(number(v, 6), 13) + unit, note);
}

void Report::word(const std::string& name, const std::string& word, const std::string& note) {
    std::string line = "  " + padded(name, 30) + padded(word, 21);
    if (!note.empty()) {
        line += "# " + note;
    }
    while (!line.empty() && line.back() == ' ') {
        line.pop_back();
    }
    lines_.push_back(line);
}

void Report::note(const std::string& text) { lines_.push_back("# " + text); }

bool Report::check(const std::string& target, bool pass, const std::string& detail) {
    targets_.push_back({target, pass, detail});
    return pass;
}

std::size_t Report::failures() const {
    std::size_t n = 0;
    for (const Target& t : targets_) {
        n += t.pass ? 0 : 1;
    }
    return n;
}

std::vector<std::string> Report::targetLines() const {
    std::vector<std::string> out;
    for (const Target& t : targets_) {
        out.push_back(std::string(t.pass ? "PASS" : "FAIL") + "  " + padded(t.name, 52) +
                      t.detail);
    }
    return out;
}

std::string Report::text() const {
    std::ostringstream os;
    os << "# " << title_ << "\n";
    for (const std::string& l : lines_) {
        os << l << "\n";
    }
    if (!targets_.empty()) {
        os << "\n# Targets\n";
        for (const std::string& l : targetLines()) {
            os << l << "\n";
        }
        os << "\n# " << (checks() - failures()) << " of " << checks() << " targets passed"
           << (allPassed() ? "" : ": " + std::to_string(failures()) + " FAILED") << "\n";
    }
    return os.str();
}

void ReportValues::set(const std::string& key, Scalar v) {
    if (!std::isfinite(v)) {
        set(key, std::string("nan"));
        return;
    }
    std::ostringstream os;
    os << std::setprecision(10) << v;
    set(key, os.str());
}

void ReportValues::set(const std::string& key, const std::string& text) {
    // A value is one word for the scripts' "read key value": blanks would split it.
    std::string v = text.empty() ? "nan" : text;
    for (char& c : v) {
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            c = '_';
        }
    }
    for (auto& e : entries_) {
        if (e.first == key) {
            e.second = v;
            return;
        }
    }
    entries_.emplace_back(key, v);
}

std::string ReportValues::get(const std::string& key) const {
    for (const auto& e : entries_) {
        if (e.first == key) {
            return e.second;
        }
    }
    return "";
}

std::string ReportValues::text() const {
    std::ostringstream os;
    for (const auto& [k, v] : entries_) {
        os << k << " " << v << "\n";
    }
    return os.str();
}

std::string number(Scalar v, int digits) {
    if (!std::isfinite(v)) {
        return "n/a";
    }
    std::ostringstream os;
    os << std::setprecision(digits) << v;
    return os.str();
}

std::string percent(Scalar relative) {
    if (!std::isfinite(relative)) {
        return "n/a";
    }
    std::ostringstream os;
    os << std::showpos << std::fixed << std::setprecision(2) << 100 * relative << "%";
    return os.str();
}

std::string compare(Scalar measured, Scalar target, const std::string& unit) {
    const std::string u = unit.empty() ? "" : " " + unit;
    return number(measured) + u + " vs " + number(target) + u + " (" +
           percent(measured / target - 1) + ")";
}

bool within(Scalar measured, Scalar target, Scalar relTol) {
    if (!std::isfinite(measured) || !std::isfinite(target) || target == 0) {
        return false;
    }
    return std::abs(measured / target - 1) <= relTol;
}

} // namespace wcsph::sampling
