#include "io/case/Time.hpp"

#include "core/Error.hpp"
#include "io/case/TimeFolder.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;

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

std::string show(double v) {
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

std::string exact(double v) {
    std::ostringstream os;
    os << std::setprecision(std::numeric_limits<double>::max_digits10) << v;
    return os.str();
}

double wallSeconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

double cpuSeconds() {
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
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

/// Tolerance for "this time is that time": round-off of a sum of steps, far below any step.
double timeTol(double a, double b) {
    return 1e-12 * std::max({std::abs(a), std::abs(b), 1e-300});
}

} // namespace

Time::Time(const fs::path& caseDir, const Dictionary& dict, bool forceLatest)
    : caseDir_(caseDir), clockStart_(wallSeconds()), cpuStart_(cpuSeconds()) {
    dict.checkKeys(knownKeys());

    // ---- output format first: the start folder is looked up by its name ----
    const std::string tf =
        dict.getChoiceOrDefault("timeFormat", {"general", "fixed", "scientific"}, "general");
    timeFormat_ = tf == "fixed"        ? TimeFormat::fixed
                  : tf == "scientific" ? TimeFormat::scientific
                                       : TimeFormat::general;
    timePrecision_ = dict.getOrDefault<int>("timePrecision", 6);
    if (timePrecision_ < 1 || timePrecision_ > 17) {
        throw dict.error("timePrecision", "must be in 1..17, found " +
                                              std::to_string(timePrecision_));
    }
    writePrecision_ = dict.getOrDefault<int>("writePrecision", 6);
    if (writePrecision_ < 1 || writePrecision_ > 17) {
        throw dict.error("writePrecision", "must be in 1..17, found " +
                                               std::to_string(writePrecision_));
    }
    writeFormat_ = dict.getChoiceOrDefault("writeFormat", {"ascii", "binary"}, "ascii") == "binary"
                       ? WriteFormat::binary
                       : WriteFormat::ascii;
    if (dict.found("writeCompression")) {
        const std::string c = dict.get<std::string>("writeCompression");
        const std::vector<std::string> off = {"off", "no", "false", "n", "f", "none",
                                              "uncompressed"};
        const std::vector<std::string> on = {"on", "yes", "true", "y", "t", "compressed"};
        if (std::find(on.begin(), on.end(), c) != on.end()) {
            throw dict.error("writeCompression",
                             "compressed fields are not supported; use 'off'");
        }
        if (std::find(off.begin(), off.end(), c) == off.end()) {
            throw dict.error("writeCompression", "unknown value '" + c + "'; valid values: off");
        }
    }
    purgeWrite_ = dict.getOrDefault<int>("purgeWrite", 0);
    if (purgeWrite_ < 0) {
        throw dict.error("purgeWrite", "must be >= 0 (0 keeps every time folder), found " +
                                           std::to_string(purgeWrite_));
    }
    dict.getOrDefault<bool>("runTimeModifiable", false); // type-checked; not monitored
    dict.getOrDefault<std::string>("application", "");

    // ---- time step ----
    initialDeltaT_ = dict.get<double>("deltaT");
    if (!(initialDeltaT_ > 0) || !std::isfinite(initialDeltaT_)) {
        throw dict.error("deltaT", "must be positive, found " + show(initialDeltaT_));
    }
    adjustTimeStep_ = dict.getOrDefault<bool>("adjustTimeStep", true);
    maxDeltaT_ = std::numeric_limits<Scalar>::infinity();
    if (dict.found("maxDeltaT")) {
        maxDeltaT_ = dict.get<double>("maxDeltaT");
        if (!(maxDeltaT_ > 0)) {
            throw dict.error("maxDeltaT", "must be positive, found " + show(maxDeltaT_));
        }
    }
    if (dict.found("maxCo")) {
        maxCo_ = dict.get<double>("maxCo");
        if (!(maxCo_ > 0) || maxCo_ > 1) {
            throw dict.error("maxCo", "the CFL number must be in (0, 1], found " + show(maxCo_) +
                                          (maxCo_ > 1 ? " (CFL above 1 is unstable)" : ""));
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
    writeInterval_ = dict.get<double>("writeInterval");
    if (!(writeInterval_ > 0) || !std::isfinite(writeInterval_)) {
        throw dict.error("writeInterval", "must be positive, found " + show(writeInterval_));
    }
    if (writeControl_ == WriteControl::timeStep && std::floor(writeInterval_) != writeInterval_) {
        throw dict.error("writeInterval", "with writeControl timeStep it is a number of steps "
                                          "(a positive integer), found " +
                                              show(writeInterval_));
    }
    const std::string sa = dict.getChoiceOrDefault(
        "stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"}, "endTime");
    stopAt_ = sa == "writeNow"     ? StopAt::writeNow
              : sa == "noWriteNow" ? StopAt::noWriteNow
              : sa == "nextWrite"  ? StopAt::nextWrite
                                   : StopAt::endTime;

    // ---- start time ----
    std::string startFrom =
        dict.getChoiceOrDefault("startFrom", {"startTime", "firstTime", "latestTime"}, "startTime");
    if (forceLatest) {
        startFrom = "latestTime";
    }
    const auto times = listTimes(caseDir_);
    if (startFrom == "startTime") {
        const double st = dict.getOrDefault<double>("startTime", 0.0);
        const std::string want = nameOf(st);
        const auto it = std::find_if(times.begin(), times.end(), [&](const auto& t) {
            return t.second == want || std::abs(t.first - st) <= timeTol(t.first, st);
        });
        if (it == times.end()) {
            std::string have;
            for (const auto& t : times) {
                have += (have.empty() ? "" : " ") + t.second;
            }
            throw dict.error("startTime", "no time folder '" + want + "' in case " +
                                              caseDir_.string() +
                                              (times.empty() ? " (it has none; run "
                                                               "jumpGenerate first)"
                                                             : " (it has: " + have + ")"));
        }
        startName_ = it->second;
    } else {
        if (times.empty()) {
            throw dict.error("startFrom", "no time folder in case " + caseDir_.string() +
                                              " (" + startFrom +
                                              "); run jumpGenerate first, it writes 0/");
        }
        startName_ = startFrom == "firstTime" ? times.front().second : times.back().second;
    }

    if (!readUniformTime(startPath(), state_)) {
        double v = 0;
        parseTimeName(startName_, v);
        state_.value = v;
        state_.index = 0;
        state_.deltaT = initialDeltaT_;
        state_.deltaT0 = initialDeltaT_;
    }
    state_.name = startName_;
    startValue_ = state_.value;
    lastWrittenName_ = startName_;

    endTime_ = dict.get<double>("endTime");
    if (!std::isfinite(endTime_) || !(endTime_ > startValue_)) {
        throw dict.error("endTime", "endTime " + show(endTime_) +
                                        " must be greater than the start time " +
                                        show(startValue_) + " (time folder '" + startName_ +
                                        "'); nothing to run");
    }

    // Index of the last write time at or before the start, so the first write after a
    // restart is the next multiple of writeInterval.
    if (writeControl_ == WriteControl::adjustableRunTime ||
        writeControl_ == WriteControl::runTime) {
        const double q = startValue_ / writeInterval_;
        const double r = std::round(q);
        lastWriteIndex_ = static_cast<Label>(std::abs(q - r) <= 1e-9 * std::max(1.0, std::abs(q))
                                                 ? r
                                                 : std::floor(q));
    }
}

std::string Time::nameOf(Scalar t) const {
    if (t == 0) {
        return "0"; // also for -0
    }
    std::ostringstream os;
    if (timeFormat_ == TimeFormat::fixed) {
        os << std::fixed;
    } else if (timeFormat_ == TimeFormat::scientific) {
        os << std::scientific;
    }
    os << std::setprecision(timePrecision_) << t;
    return os.str();
}

bool Time::running() const {
    return !stopped_ && !stopRequested_ && state_.value < endTime_;
}

Scalar Time::nextWriteTime() const {
    if (writeControl_ == WriteControl::adjustableRunTime ||
        writeControl_ == WriteControl::runTime) {
        // From the integer index, never by accumulation: k*writeInterval is reproducible.
        return std::min(endTime_, static_cast<Scalar>(lastWriteIndex_ + 1) * writeInterval_);
    }
    return endTime_;
}

Scalar Time::adjustDeltaT(Scalar dtStable) const {
    Scalar dt = adjustTimeStep_ ? dtStable : initialDeltaT_;
    if (!(dt > 0) || !std::isfinite(dt)) {
        throw DivergenceError("time step collapsed at t = " + show(state_.value) +
                              ": deltaT = " + show(dt));
    }
    dt = std::min(dt, maxDeltaT_);
    const Scalar target = writeControl_ == WriteControl::adjustableRunTime ? nextWriteTime()
                                                                           : endTime_;
    const Scalar r = target - state_.value;
    if (!(r > 0)) {
        return dt;
    }
    // A remainder within round-off of dt (k steps of 0.1 summing to 0.9999999999999999) is
    // taken whole: stretching dt by 1e-9 is harmless, a 1e-16 step or two halves are not.
    if (r <= dt * (1 + 1e-9)) {
        return r;
    }
    if (r < 1.5 * dt) {
        return 0.5 * r; // two even steps rather than a full one and a sliver
    }
    return dt;
}

void Time::advance(Scalar dt) {
    if (!(dt > 0) || !std::isfinite(dt)) {
        throw DivergenceError("time step collapsed at t = " + show(state_.value) +
                              ": deltaT = " + show(dt));
    }
    state_.deltaT0 = state_.deltaT;
    state_.deltaT = dt;
    ++state_.index;
    Scalar t = state_.value + dt;
    writeTime_ = false;

    switch (writeControl_) {
    case WriteControl::adjustableRunTime:
    case WriteControl::runTime: {
        const Label k = lastWriteIndex_ + 1;
        const Scalar tWrite = static_cast<Scalar>(k) * writeInterval_;
        const Scalar tol = timeTol(tWrite, writeInterval_);
        if (t >= tWrite - tol) {
            if (writeControl_ == WriteControl::adjustableRunTime && std::abs(t - tWrite) <= tol) {
                t = tWrite; // the step was clipped to the write time: land on it exactly
            }
            writeTime_ = true;
            lastWriteIndex_ = std::max(k, static_cast<Label>(std::floor((t + tol) / writeInterval_)));
        }
        break;
    }
    case WriteControl::timeStep:
        writeTime_ = state_.index % static_cast<Label>(writeInterval_) == 0;
        break;
    case WriteControl::clockTime:
    case WriteControl::cpuTime: {
        const double elapsed = writeControl_ == WriteControl::clockTime
                                   ? wallSeconds() - clockStart_
                                   : cpuSeconds() - cpuStart_;
        const auto k = static_cast<Label>(std::floor(elapsed / writeInterval_));
        if (k > lastWriteIndex_) {
            writeTime_ = true;
            lastWriteIndex_ = k;
        }
        break;
    }
    }

    // endTime is always hit exactly (adjustDeltaT clips to it) and always written.
    if (t >= endTime_ - timeTol(endTime_, dt)) {
        t = endTime_;
        writeTime_ = true;
    }
    state_.value = t;

    switch (stopAt_) {
    case StopAt::endTime: break;
    case StopAt::writeNow:
        writeTime_ = true;
        stopped_ = true;
        break;
    case StopAt::noWriteNow:
        writeTime_ = false;
        stopped_ = true;
        break;
    case StopAt::nextWrite:
        if (writeTime_) {
            stopped_ = true;
        }
        break;
    }
    if (stopRequested_) {
        writeTime_ = true;
        stopped_ = true;
    }

    state_.name = nameOf(t);
    if (writeTime_) {
        // Like OpenFOAM: grow timePrecision when the new folder would take an old name.
        while (state_.name == lastWrittenName_ && timePrecision_ < 17) {
            ++timePrecision_;
            state_.name = nameOf(t);
        }
        lastWrittenName_ = state_.name;
    }
}

void Time::requestWriteNow() {
    stopRequested_ = true;
    // If the step is already done, it is the one written.
    writeTime_ = true;
}

void Time::purge() {
    if (writeTime_) {
        const std::string name = timeName();
        if (name != startName_ && state_.value != 0 &&
            std::find(written_.begin(), written_.end(), name) == written_.end()) {
            written_.push_back(name);
        }
    }
    if (purgeWrite_ <= 0) {
        return;
    }
    while (written_.size() > static_cast<std::size_t>(purgeWrite_)) {
        std::error_code ec;
        fs::remove_all(caseDir_ / written_.front(), ec);
        if (ec) {
            throw Error((caseDir_ / written_.front()).string() +
                        ": cannot remove old time folder (purgeWrite): " + ec.message());
        }
        written_.erase(written_.begin());
    }
}

FieldWriteOptions Time::fieldOptions(const std::string& location) const {
    FieldWriteOptions o;
    o.format = writeFormat_;
    o.precision = writePrecision_;
    o.location = location;
    return o;
}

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
        throw d.error("deltaT", "must be positive, found " + show(s.deltaT));
    }
    if (s.index < 0) {
        throw d.error("index", "must be >= 0");
    }
    state = s;
    return true;
}

} // namespace wcsph::io
