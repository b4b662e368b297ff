/// \file TimeIO.cpp
/// \brief Time folders of a case and their uniform/time files (exact restart).

#include "io/case/Time.hpp"

#include "io/case/TimeFolder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;

namespace wcsph::io {

namespace {

std::string exact(double v) {
    std::ostringstream os;
    os << std::setprecision(std::numeric_limits<double>::max_digits10) << v;
    return os.str();
}

bool parseTimeName(const std::string& name, double& v) {
    if (name.empty() || name[0] == '.') {
        return false;
    }
    const char* first = name.data();
    const char* last = name.data() + name.size();
    if (*first == '+') {
        ++first;
    }
    const auto res = std::from_chars(first, last, v);
    return res.ec == std::errc() && res.ptr == last && std::isfinite(v);
}

/// One unit of the last digit a time name was written with ("0.01" -> 0.01, "1.5e-05"
/// -> 1e-06, "12" -> 1): a uniform/time value within it of the name's value matches.
double lastDigitUnit(const std::string& name) {
    const std::size_t e = name.find_first_of("eE");
    const std::string mant = name.substr(0, e);
    int exponent = 0;
    if (e != std::string::npos) {
        std::from_chars(name.data() + e + 1 + (name[e + 1] == '+'), name.data() + name.size(),
                        exponent);
    }
    const std::size_t dot = mant.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mant.size() - dot - 1);
    return std::pow(10.0, exponent - decimals);
}

} // namespace

void Time::writeUniformTime(const fs::path& timeDir) const {
    const fs::path dir = timeDir / "uniform";
    fs::create_directories(dir);
    const std::string name = timeName();
    std::ostringstream os;
    os << foamFileHeader("ascii", "dictionary", name + "/uniform", "time");
    const auto entry = [&](const std::string& key, const std::string& value) {
        os << std::left << std::setw(16) << key << value << ";\n";
    };
    entry("value", exact(state_.value));
    entry("name", "\"" + name + "\"");
    entry("index", std::to_string(state_.index));
    entry("deltaT", exact(state_.deltaT));
    entry("deltaT0", exact(state_.deltaT0));
    os << "\n\n// ************************************************************************* //\n";
    writeFileAtomic(dir / "time", os.str());
}

std::vector<std::pair<Scalar, std::string>> Time::listTimes(const fs::path& caseDir) {
    std::vector<std::pair<Scalar, std::string>> out;
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec)) {
        return out;
    }
    for (const auto& entry : fs::directory_iterator(caseDir, ec)) {
        if (!entry.is_directory(ec)) {
            continue;
        }
        const std::string name = entry.path().filename().string();
        double v = 0;
        if (parseTimeName(name, v)) {
            // A folder whose uniform/time disagrees with its name (a renamed or copied
            // folder) is refused here, so that no application picks it by its name.
            TimeState state;
            readUniformTime(entry.path(), state);
            out.emplace_back(v, name);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

bool Time::readUniformTime(const fs::path& timeDir, TimeState& state) {
    const fs::path file = timeDir / "uniform" / "time";
    if (!fs::exists(file)) {
        return false;
    }
    const Dictionary d = Dictionary::read(file);
    TimeState s;
    s.value = d.get<double>("value");
    s.index = d.get<Label>("index");
    s.deltaT = d.get<double>("deltaT");
    s.deltaT0 = d.getOrDefault<double>("deltaT0", s.deltaT);
    s.name = d.getOrDefault<std::string>("name", "");
    if (!std::isfinite(s.value)) {
        throw d.error("value", "must be a finite number");
    }
    if (!(s.deltaT > 0) || !std::isfinite(s.deltaT)) {
        throw d.error("deltaT", "must be positive, found " + detail::shortest(s.deltaT));
    }
    if (s.index < 0) {
        throw d.error("index", "must be >= 0");
    }
    // The folder name is what every application selects and sorts by: it must say the
    // time the folder holds (to the digits it was written with).
    const std::string folder = timeDir.filename().string();
    double named = 0;
    if (parseTimeName(folder, named)) {
        const double tol = 0.5 * lastDigitUnit(folder) * (1 + 1e-9) + 1e-12 * std::max(std::abs(named), std::abs(s.value));
        if (!(std::abs(s.value - named) <= tol)) {
            throw d.error("value", detail::shortest(s.value) +
                                       " does not match the folder name '" + folder +
                                       "' (a renamed or copied time folder? rename it to its "
                                       "time or remove it)");
        }
    }
    state = s;
    return true;
}

} // namespace wcsph::io
