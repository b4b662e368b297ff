#include "core/Args.hpp"

#include "core/Error.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#ifndef WCSPH_VERSION
#define WCSPH_VERSION "0.1.0"
#endif

namespace wcsph {

namespace {

/// Parse a whole token as a double; false when it is not a number.
bool parseNumber(const std::string& s, double& v) {
    if (s.empty()) {
        return false;
    }
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (*first == '+') {
        ++first;
    }
    auto res = std::from_chars(first, last, v);
    return res.ec == std::errc() && res.ptr == last && std::isfinite(v);
}

/// Split a range list at commas and whitespace.
std::vector<std::string> splitRanges(const std::string& ranges) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : ranges) {
        if (c == ',' || std::isspace(static_cast<unsigned char>(c))) {
            if (!cur.empty()) {
                out.push_back(cur);
            }
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) {
        out.push_back(cur);
    }
    return out;
}

/// One range [lo, hi]; an open end is +-infinity.
struct TimeRange {
    double lo;
    double hi;
};

TimeRange parseRange(const std::string& token) {
    const auto bad = [&]() {
        return Error("-time: invalid time range '" + token +
                     "' (expected T, T1:T2, :T2 or T1:)");
    };
    const double inf = std::numeric_limits<double>::infinity();
    const auto colon = token.find(':');
    if (colon == std::string::npos) {
        double v;
        if (!parseNumber(token, v)) {
            throw bad();
        }
        return {v, v};
    }
    if (token.find(':', colon + 1) != std::string::npos) {
        throw bad();
    }
    const std::string a = token.substr(0, colon);
    const std::string b = token.substr(colon + 1);
    TimeRange r{-inf, inf};
    if (!a.empty() && !parseNumber(a, r.lo)) {
        throw bad();
    }
    if (!b.empty() && !parseNumber(b, r.hi)) {
        throw bad();
    }
    if (a.empty() && b.empty()) {
        throw bad();
    }
    if (r.lo > r.hi) {
        std::ostringstream os;
        os << "-time: reversed range '" << token << "' (" << r.lo << " > " << r.hi
           << "): the start is after the end";
        throw Error(os.str());
    }
    return r;
}

/// Time values come from folder names with a few digits, or from uniform/time with 17:
/// compare with a relative tolerance so that '-time 0.1' selects the folder 0.1.
bool nearlyLessEq(double a, double b) {
    const double tol = 1e-9 * std::max(std::abs(a), std::abs(b));
    return a <= b + tol;
}

/// Quote an argument for display if the shell would split or expand it.
std::string shellQuote(const std::string& a) {
    if (!a.empty() && a.find_first_of(" \t\n'\"\\$*?[]{}()<>|&;`~#!") == std::string::npos) {
        return a;
    }
    std::string q = "'";
    for (char c : a) {
        if (c == '\'') {
            q += "'\\''";
        } else {
            q += c;
        }
    }
    return q + "'";
}

} // namespace

Args::Args(int argc, char** argv, std::string appName, std::string description)
    : argc_(argc), argv_(argv), appName_(std::move(appName)),
      description_(std::move(description)) {
    addOption("-case", "dir", "case directory (default: the current directory)");
    addBool("-help", "print this usage and exit");
}

void Args::addBool(const std::string& opt, const std::string& help) {
    addOption(opt, "", help);
}

void Args::addOption(const std::string& opt, const std::string& argName,
                     const std::string& help) {
    if (options_.find(opt) == options_.end()) {
        order_.push_back(opt);
    }
    options_[opt] = Option{argName, help};
}

void Args::addTimeOptions() {
    addBool("-latestTime", "select the latest time");
    addOption("-time", "ranges",
              "select times, e.g. '0.5:0.6' or ':1,2 3:' (comma or space separated)");
    addBool("-noZero", "exclude the 0 folder from the selected times");
}

std::string Args::usage() const {
    std::ostringstream os;
    os << "Usage: " << appName_ << " [OPTIONS]\n";
    os << "Options:\n";
    // Align the help column, as OpenFOAM does.
    std::size_t width = 0;
    std::vector<std::string> heads;
    for (const auto& name : order_) {
        const Option& o = options_.at(name);
        std::string head = name;
        if (!o.argName.empty()) {
            head += " <" + o.argName + ">";
        }
        width = std::max(width, head.size());
        heads.push_back(head);
    }
    for (std::size_t i = 0; i < order_.size(); ++i) {
        os << "  " << std::left << std::setw(static_cast<int>(width)) << heads[i] << "  "
           << options_.at(order_[i]).help << "\n";
    }
    os << "\n" << description_ << "\n";
    return os.str();
}

bool Args::parseOrThrow() {
    values_.clear();
    const std::string seeHelp = "\nSee '" + appName_ + " -help' for usage";
    for (int i = 1; i < argc_; ++i) {
        std::string a = argv_[i];
        if (a == "--help") {
            a = "-help"; // users type it; costs nothing to accept
        }
        const auto it = options_.find(a);
        if (a.empty() || a[0] != '-') {
            throw ArgumentError("Unexpected argument: " + a + seeHelp);
        }
        if (it == options_.end()) {
            throw ArgumentError("Invalid option: " + a + seeHelp);
        }
        if (it->second.argName.empty()) {
            values_[a] = "";
        } else {
            if (i + 1 >= argc_) {
                throw ArgumentError("Option " + a + " requires an argument <" +
                                    it->second.argName + ">" + seeHelp);
            }
            values_[a] = argv_[++i];
        }
    }
    if (found("-help")) {
        return true;
    }
    if (found("-time")) {
        try {
            checkTimeRanges(get("-time"));
        } catch (const Error& e) {
            throw ArgumentError(e.what() + seeHelp);
        }
    }
    if (found("-case") && get("-case").empty()) {
        throw ArgumentError("Option -case: empty directory name" + seeHelp);
    }
    return false;
}

int Args::parse(std::ostream& out, std::ostream& err) {
    try {
        if (parseOrThrow()) {
            out << usage();
            return 0;
        }
    } catch (const ArgumentError& e) {
        err << e.what() << "\n";
        return 1;
    }
    return -1;
}

void Args::parse() {
    const int rc = parse(std::cout, std::cerr);
    if (rc >= 0) {
        std::cout.flush();
        std::exit(rc);
    }
}

bool Args::found(const std::string& opt) const {
    return values_.find(opt) != values_.end();
}

std::string Args::get(const std::string& opt) const {
    const auto it = values_.find(opt);
    if (it == values_.end()) {
        throw Error("option " + opt + " was not given");
    }
    return it->second;
}

std::string Args::getOrDefault(const std::string& opt, const std::string& deflt) const {
    const auto it = values_.find(opt);
    return it == values_.end() ? deflt : it->second;
}

std::filesystem::path Args::caseDir() const {
    // Absolute, for the banner ("Case : /path"); messages use casePath().
    std::filesystem::path p = std::filesystem::absolute(casePath());
    p = p.lexically_normal();
    if (p.has_parent_path() && p.filename().empty()) {
        p = p.parent_path(); // drop the trailing separator left by "dir/" or "."
    }
    return p;
}

std::filesystem::path Args::casePath() const {
    std::filesystem::path p = std::filesystem::path(getOrDefault("-case", ".")).lexically_normal();
    if (p.has_parent_path() && p.filename().empty()) {
        p = p.parent_path(); // "dir/" -> "dir"
    }
    return p.empty() ? std::filesystem::path(".") : p;
}

std::filesystem::path caseFile(const std::filesystem::path& casePath, const std::string& rel) {
    return casePath.empty() || casePath == "." ? std::filesystem::path(rel) : casePath / rel;
}

std::string Args::commandLine() const {
    std::string s;
    for (int i = 0; i < argc_; ++i) {
        if (i > 0) {
            s += ' ';
        }
        s += shellQuote(argv_[i]);
    }
    return s;
}

void Args::checkTimeRanges(const std::string& ranges) {
    const auto tokens = splitRanges(ranges);
    if (tokens.empty()) {
        throw Error("-time: empty time range list");
    }
    for (const auto& t : tokens) {
        parseRange(t);
    }
}

bool Args::inTimeRanges(const std::string& ranges, double t) {
    checkTimeRanges(ranges);
    for (const auto& token : splitRanges(ranges)) {
        const TimeRange r = parseRange(token);
        if (nearlyLessEq(r.lo, t) && nearlyLessEq(t, r.hi)) {
            return true;
        }
    }
    return false;
}

std::vector<std::pair<double, std::string>>
Args::selectTimes(const std::vector<std::pair<double, std::string>>& all) const {
    const bool latest = found("-latestTime");
    const bool ranged = found("-time");
    const bool noZero = found("-noZero");
    std::vector<std::pair<double, std::string>> out;
    for (std::size_t i = 0; i < all.size(); ++i) {
        const double t = all[i].first;
        bool take = !latest && !ranged;
        if (latest && i + 1 == all.size()) {
            take = true;
        }
        if (ranged && inTimeRanges(get("-time"), t)) {
            take = true;
        }
        if (noZero && t == 0) {
            take = false;
        }
        if (take) {
            out.push_back(all[i]);
        }
    }
    return out;
}

void printBanner(const Args& args) {
    const std::string rule =
        "/*---------------------------------------------------------------------------*\\";
    std::ostringstream os;
    os << rule << "\n"
       << "| wcsphFoam: weakly-compressible SPH for free-surface open-channel flow       |\n"
       << "| Version:   " << std::left << std::setw(65) << WCSPH_VERSION << "|\n"
       << "\\*---------------------------------------------------------------------------*/\n";

    char host[256] = "unknown";
    gethostname(host, sizeof(host) - 1);
    host[sizeof(host) - 1] = '\0';
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char date[64];
    char clock[64];
    std::strftime(date, sizeof(date), "%b %d %Y", &local);
    std::strftime(clock, sizeof(clock), "%H:%M:%S", &local);

    const auto line = [&](const char* key, const std::string& value) {
        os << std::left << std::setw(9) << key << ": " << value << "\n";
    };
    line("Build", std::string("wcsphFoam-") + WCSPH_VERSION + " (g++ " + __VERSION__ + ")");
    line("Exec", args.commandLine());
    line("Date", date);
    line("Time", clock);
    line("Host", host);
    line("PID", std::to_string(getpid()));
    line("Case", args.caseDir().string());
    line("nThreads", std::to_string(omp_get_max_threads()));
    os << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    std::cout << os.str() << std::flush;
}

} // namespace wcsph
