/// \file TimeControls.cpp
/// \brief Reading and checking the controlDict's time and write controls.

#include "io/case/TimeControls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>

namespace wcsph::io {

namespace {

/// Every key of an OpenFOAM controlDict that a wcsphFoam case may carry. Keys that only
/// matter to OpenFOAM (libs, functions, graphFormat ...) are accepted and ignored.
const std::vector<std::string>& knownKeys() {
    static const std::vector<std::string> keys = {
        "application",      "startFrom",         "startTime",      "stopAt",
        "endTime",          "deltaT",            "writeControl",   "writeInterval",
        "purgeWrite",       "writeFormat",       "writePrecision", "writeCompression",
        "timeFormat",       "timePrecision",     "runTimeModifiable", "adjustTimeStep",
        "maxDeltaT",        "maxCo",             "functions",      "libs",
        "graphFormat",      "maxAlphaCo",        "maxDi",          "DebugSwitches",
        "InfoSwitches",     "OptimisationSwitches", "cacheTemporaryObjects"};
    return keys;
}

/// An integer entry in 1..17 (digits of a double), 6 when absent.
int digits(const Dictionary& dict, const std::string& key) {
    const int value = dict.getOrDefault<int>(key, 6);
    if (value < 1 || value > 17) {
        throw dict.error(key, "must be in 1..17, found " + std::to_string(value));
    }
    return value;
}

/// A number > 0 (and finite: get<double> rejects nan and inf).
double positive(const Dictionary& dict, const std::string& key) {
    const double value = dict.get<double>(key);
    if (!(value > 0)) {
        throw dict.error(key, "must be positive, found " + detail::shortest(value));
    }
    return value;
}

/// writeCompression: only off (in any of its spellings) is supported.
void checkCompression(const Dictionary& dict) {
    if (!dict.found("writeCompression")) {
        return;
    }
    const std::string c = dict.get<std::string>("writeCompression");
    const std::vector<std::string> off = {"off", "no", "false", "n", "f", "none", "uncompressed"};
    const std::vector<std::string> on = {"on", "yes", "true", "y", "t", "compressed"};
    if (std::find(on.begin(), on.end(), c) != on.end()) {
        throw dict.error("writeCompression", "compressed fields are not supported; use 'off'");
    }
    if (std::find(off.begin(), off.end(), c) == off.end()) {
        throw dict.error("writeCompression", "unknown value '" + c + "'; valid values: off");
    }
}

} // namespace

std::string detail::shortest(double v) {
    std::ostringstream os;
    os << std::setprecision(std::numeric_limits<double>::max_digits10) << v;
    // Prefer the short form when it reads back to the same value (messages stay readable).
    for (int p = 6; p < std::numeric_limits<double>::max_digits10; ++p) {
        std::ostringstream s;
        s << std::setprecision(p) << v;
        if (std::strtod(s.str().c_str(), nullptr) == v) {
            return s.str();
        }
    }
    return os.str();
}

TimeControls::TimeControls(const Dictionary& dict) : dict_(dict) {
    dict.checkKeys(knownKeys());

    // ---- output ----
    const std::string tf =
        dict.getChoiceOrDefault("timeFormat", {"general", "fixed", "scientific"}, "general");
    timeFormat_ = tf == "fixed"        ? TimeFormat::fixed
                  : tf == "scientific" ? TimeFormat::scientific
                                       : TimeFormat::general;
    timePrecision_ = digits(dict, "timePrecision");
    writePrecision_ = digits(dict, "writePrecision");
    writeFormatFromName(dict.getChoiceOrDefault("writeFormat", {"ascii", "binary"}, "ascii"),
                        writeFormat_);
    checkCompression(dict);
    purgeWrite_ = dict.getOrDefault<int>("purgeWrite", 0);
    if (purgeWrite_ < 0) {
        throw dict.error("purgeWrite", "must be >= 0 (0 keeps every time folder), found " +
                                           std::to_string(purgeWrite_));
    }
    runTimeModifiable_ = dict.getOrDefault<bool>("runTimeModifiable", false); // Time::readIfModified
    dict.getOrDefault<std::string>("application", "");

    // ---- time step ----
    deltaT_ = positive(dict, "deltaT");
    adjustTimeStep_ = dict.getOrDefault<bool>("adjustTimeStep", true);
    maxDeltaT_ = dict.found("maxDeltaT") ? positive(dict, "maxDeltaT")
                                         : std::numeric_limits<Scalar>::infinity();
    if (dict.found("maxCo")) {
        maxCo_ = dict.get<double>("maxCo");
        // Below 0.01 a run takes a hundred times the steps it needs (1e-300: for ever).
        if (!(maxCo_ > 0) || maxCo_ > 1) {
            throw dict.error("maxCo", "the CFL number must be in (0, 1], found " +
                                          detail::shortest(maxCo_) +
                                          (maxCo_ > 1 ? " (CFL above 1 is unstable)" : ""));
        }
        if (maxCo_ < 0.01) {
            throw dict.error("maxCo", "the CFL number must be in 0.01 .. 1, found " +
                                          detail::shortest(maxCo_) +
                                          " (a run would take 100 times the steps it needs)");
        }
    }

    // ---- write control ----
    const std::string wc = dict.getChoiceOrDefault(
        "writeControl",
        {"adjustableRunTime", "adjustable", "runTime", "timeStep", "clockTime", "cpuTime"},
        "adjustableRunTime");
    writeControl_ = (wc == "adjustableRunTime" || wc == "adjustable") ? WriteControl::adjustableRunTime
                    : wc == "runTime"                                  ? WriteControl::runTime
                    : wc == "timeStep"                                 ? WriteControl::timeStep
                    : wc == "clockTime"                                ? WriteControl::clockTime
                                                                       : WriteControl::cpuTime;
    writeInterval_ = positive(dict, "writeInterval");
    if (writeControl_ == WriteControl::timeStep && std::floor(writeInterval_) != writeInterval_) {
        throw dict.error("writeInterval", "with writeControl timeStep it is a number of steps "
                                          "(a positive integer), found " +
                                              detail::shortest(writeInterval_));
    }
    if (writeControl_ == WriteControl::timeStep && writeInterval_ > maxSteps) {
        // Compared in double before the cast to a step count (1e300 would be undefined).
        throw dict.error("writeInterval", detail::shortest(writeInterval_) +
                                              " time steps is more than the limit of a run (" +
                                              detail::shortest(maxSteps) + " steps)");
    }
    if ((writeControl_ == WriteControl::clockTime || writeControl_ == WriteControl::cpuTime) &&
        writeInterval_ < 1e-3) {
        throw dict.error("writeInterval", "with writeControl clockTime or cpuTime it is in "
                                          "seconds and must be at least 0.001, found " +
                                              detail::shortest(writeInterval_));
    }
    const std::string sa = dict.getChoiceOrDefault(
        "stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"}, "endTime");
    stopAt_ = sa == "writeNow"     ? StopAt::writeNow
              : sa == "noWriteNow" ? StopAt::noWriteNow
              : sa == "nextWrite"  ? StopAt::nextWrite
                                   : StopAt::endTime;

    // ---- start and end (checked against the time folders by Time) ----
    const std::string sf =
        dict.getChoiceOrDefault("startFrom", {"startTime", "firstTime", "latestTime"}, "startTime");
    startFrom_ = sf == "firstTime"    ? StartFrom::firstTime
                 : sf == "latestTime" ? StartFrom::latestTime
                                      : StartFrom::startTime;
    startTime_ = dict.getOrDefault<double>("startTime", 0.0);
    endTime_ = dict.get<double>("endTime");
}

std::string TimeControls::nameOf(Scalar t, int precision) const {
    if (t == 0) {
        return "0"; // also for -0
    }
    std::ostringstream os;
    if (timeFormat_ == TimeFormat::fixed) {
        os << std::fixed;
    } else if (timeFormat_ == TimeFormat::scientific) {
        os << std::scientific;
    }
    os << std::setprecision(precision) << t;
    return os.str();
}

FieldWriteOptions TimeControls::fieldOptions(const std::string& location) const {
    FieldWriteOptions o;
    o.format = writeFormat_;
    o.precision = writePrecision_;
    o.location = location;
    return o;
}

} // namespace wcsph::io
