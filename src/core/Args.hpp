#pragma once
/// \file Args.hpp
/// \brief Command-line handling shared by all applications (OpenFOAM style).
///
///   Args args(argc, argv, "jumpGenerate", "Generate the initial particle set of a channel case");
///   args.addBool("-overwrite", "overwrite an existing 0/ folder");
///   args.addOption("-threads", "N", "number of OpenMP threads");
///   args.parse();             // handles -help (prints usage, exits 0) and bad options
///                             // (prints "Invalid option: -x" + "See 'app -help' for usage",
///                             //  exits 1); applications go through core/Application instead,
///                             // which calls parseOrThrow() and prints the FATAL banner
///   args.casePath();          // -case DIR as typed, default "."; caseDir() made absolute
///   args.found("-overwrite"); args.get("-threads"); args.getOrDefault("-threads", "2")
/// Common options always present: -case DIR, -help, -doc-less; time selection (-latestTime,
/// -time RANGES, -noZero) is added by addTimeOptions() for the tools that loop over times.

#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace wcsph {

class Args {
public:
    Args(int argc, char** argv, std::string appName, std::string description);

    void addBool(const std::string& opt, const std::string& help);
    void addOption(const std::string& opt, const std::string& argName, const std::string& help);
    /// -latestTime, -time RANGES, -noZero.
    void addTimeOptions();
    /// Parse; may print usage and exit(0) for -help, or print the error and exit(1).
    void parse();
    /// Parse; throws wcsph::ArgumentError (message and "See 'app -help' for usage") on a bad
    /// command line; returns true when -help was given (the caller prints usage()).
    bool parseOrThrow();
    /// parse() without exiting, for tests and embedding: writes usage to 'out' and errors
    /// to 'err'; returns -1 to carry on, else the exit code (0 after -help, 1 on an error).
    int parse(std::ostream& out, std::ostream& err);

    bool found(const std::string& opt) const;
    std::string get(const std::string& opt) const;
    std::string getOrDefault(const std::string& opt, const std::string& deflt) const;
    /// The case folder, absolute (for the banner).
    std::filesystem::path caseDir() const;
    /// The case folder as the user gave it (lexically normal, "." by default): the root of
    /// every path the applications hand to the libraries, so that messages name files as
    /// the user knows them ("system/controlDict:12: ...", "myCase/0/particles/rho: ...").
    std::filesystem::path casePath() const;
    const std::string& appName() const { return appName_; }
    /// The command line as typed, for the log header.
    std::string commandLine() const;

    /// True if time t (named 'name') is selected by -time/-latestTime/-noZero among 'all'.
    /// Ranges: "0.5", "0.5:1", ":1", "1:", comma or space separated.
    /// Throws wcsph::Error on a malformed range list.
    static bool inTimeRanges(const std::string& ranges, double t);
    /// Throws wcsph::Error naming the first malformed range; a no-op for a valid list.
    static void checkTimeRanges(const std::string& ranges);

    /// The times chosen by -time/-latestTime/-noZero among 'all' (value, name), in order.
    /// No selection option: every time. -time and -latestTime together: their union.
    std::vector<std::pair<double, std::string>>
    selectTimes(const std::vector<std::pair<double, std::string>>& all) const;

    std::string usage() const;

private:
    struct Option {
        std::string argName; // empty for a flag
        std::string help;
    };
    int argc_;
    char** argv_;
    std::string appName_;
    std::string description_;
    std::map<std::string, Option> options_;
    std::vector<std::string> order_;
    std::map<std::string, std::string> values_;
};

/// 'rel' inside the case: "system/controlDict" for the current folder (no "./"), else
/// "<casePath>/system/controlDict".
std::filesystem::path caseFile(const std::filesystem::path& casePath, const std::string& rel);

/// Print the OpenFOAM-like banner and header (Exec, Date, Time, Host, PID, Case, nThreads).
void printBanner(const Args& args);

} // namespace wcsph
