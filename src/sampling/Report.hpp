#pragma once
/// \file Report.hpp
/// \brief Text of jumpSample's reports: named values with units and notes, then the targets
/// as PASS/FAIL lines and a summary line. Printed to stdout and written to report.dat.
///
///   Report r("jumpSample report: fullJump");
///   r.section("Depths");
///   r.value("upstream depth h1", 0.01001, "m", "mean over x = 0.05 .. 0.3 m");
///   r.check("upstream depth within 3% of h1", within(h1m, h1, 0.03),
///           compare(h1m, h1, "m"));
///   std::cout << r.text();  // ... "PASS  upstream depth within 3% of h1  0.01001 m vs ..."
/// Every non-comment line is "name  value  unit  note" or a PASS/FAIL line, so that scripts
/// can grep the figures; values that could not be measured print as "n/a" (and a target
/// on them fails).

#include "core/Types.hpp"

#include <string>
#include <utility>
#include <vector>

namespace wcsph::sampling {

class Report {
public:
    explicit Report(std::string title);

    void section(const std::string& heading);
    void value(const std::string& name, Scalar v, const std::string& unit,
               const std::string& note = "");
    /// A named value that is a word, not a number (e.g. "regime  breaking").
    void word(const std::string& name, const std::string& word, const std::string& note = "");
    /// A line of free text (e.g. a definition or a warning).
    void note(const std::string& text);
    /// Record a target; returns pass.
    bool check(const std::string& target, bool pass, const std::string& detail);

    std::size_t checks() const { return targets_.size(); }
    std::size_t failures() const;
    bool allPassed() const { return failures() == 0; }
    /// The PASS/FAIL lines only.
    std::vector<std::string> targetLines() const;
    std::string text() const;

private:
    struct Target {
        std::string name;
        bool pass;
        std::string detail;
    };
    std::string title_;
    std::vector<std::string> lines_;
    std::vector<Target> targets_;
};

/// The report's figures for scripts (postProcessing/jumpSample/reportValues.dat): one
/// "key value" line each, in the order first set, with "nan" where a value is not available
/// (NaN or infinite), so that a script can read every key of every case without parsing
/// the report's text. Setting a key again replaces its value.
class ReportValues {
public:
    void set(const std::string& key, Scalar v);
    void set(const std::string& key, const std::string& text);
    /// The value text of a key ("" when it was never set).
    std::string get(const std::string& key) const;
    std::size_t size() const { return entries_.size(); }
    std::string text() const;

private:
    std::vector<std::pair<std::string, std::string>> entries_;
};

/// v with 'digits' significant digits, "n/a" when not finite.
std::string number(Scalar v, int digits = 5);
/// Signed relative deviation in percent, e.g. "+1.23%" ("n/a" when not finite).
std::string percent(Scalar relative);
/// "measured unit vs target unit (+x.xx%)".
std::string compare(Scalar measured, Scalar target, const std::string& unit);
/// |measured / target - 1| <= relTol; false when either is not finite or target is 0.
bool within(Scalar measured, Scalar target, Scalar relTol);

} // namespace wcsph::sampling
