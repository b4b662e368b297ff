/// \file Time.cpp
/// \brief The run-time state: start folder, steps, write times, stops and purgeWrite.

#include "io/case/Time.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace wcsph::io {

namespace {

double wallSeconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

double cpuSeconds() {
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

/// Tolerance for "this time is that time": round-off of a sum of steps, far below any step.
double timeTol(double a, double b) {
    return 1e-12 * std::max({std::abs(a), std::abs(b), 1e-300});
}

} // namespace

Time::Time(const fs::path& caseDir, const Dictionary& controlDict, bool forceLatest)
    : Time(caseDir, TimeControls(controlDict), forceLatest) {}

Time::Time(const fs::path& caseDir, TimeControls controls, bool forceLatest)
    : caseDir_(caseDir), controls_(std::move(controls)),
      timePrecision_(controls_.timePrecision()), clockStart_(wallSeconds()),
      cpuStart_(cpuSeconds()) {
    const StartFrom startFrom = forceLatest ? StartFrom::latestTime : controls_.startFrom();
    const auto times = listTimes(caseDir_);
    if (startFrom == StartFrom::startTime) {
        const double st = controls_.startTime();
        const std::string want = nameOf(st);
        const auto it = std::find_if(times.begin(), times.end(), [&](const auto& t) {
            return t.second == want || std::abs(t.first - st) <= timeTol(t.first, st);
        });
        if (it == times.end()) {
            std::string have;
            for (const auto& t : times) {
                have += (have.empty() ? "" : " ") + t.second;
            }
            throw controls_.error("startTime", "no time folder '" + want + "' in case " +
                                                   caseDir_.string() +
                                                   (times.empty() ? " (it has none; run "
                                                                    "jumpGenerate first)"
                                                                  : " (it has: " + have + ")"));
        }
        startName_ = it->second;
        state_.value = it->first;
    } else {
        if (times.empty()) {
            const char* word = startFrom == StartFrom::firstTime ? "firstTime" : "latestTime";
            throw controls_.error("startFrom", "no time folder in case " + caseDir_.string() +
                                                   " (" + word +
                                                   "); run jumpGenerate first, it writes 0/");
        }
        const auto& start = startFrom == StartFrom::firstTime ? times.front() : times.back();
        startName_ = start.second;
        state_.value = start.first;
    }

    if (!readUniformTime(startPath(), state_)) {
        state_.index = 0;
        state_.deltaT = controls_.deltaT();
        state_.deltaT0 = controls_.deltaT();
    }
    state_.name = startName_;
    startValue_ = state_.value;
    lastWrittenName_ = startName_;

    const Scalar endTime = controls_.endTime();
    if (!(endTime > startValue_)) {
        throw controls_.error("endTime", "endTime " + detail::shortest(endTime) +
                                             " must be greater than the start time " +
                                             detail::shortest(startValue_) + " (time folder '" +
                                             startName_ + "'); nothing to run");
    }

    checkRunLength();
    if (controls_.runTimeModifiable()) {
        std::error_code ec;
        controlMtime_ = fs::last_write_time(controls_.fileName(), ec);
        lastModCheck_ = wallSeconds();
    }

    // Index of the last write time at or before the start, so the first write after a
    // restart is the next multiple of writeInterval (q is bounded by checkRunLength).
    if (writesAtMultiples()) {
        const double q = startValue_ / controls_.writeInterval();
        const double r = std::round(q);
        lastWriteIndex_ = static_cast<Label>(std::abs(q - r) <= 1e-9 * std::max(1.0, std::abs(q))
                                                 ? r
                                                 : std::floor(q));
    }
}

bool Time::readIfModified() {
    if (!controls_.runTimeModifiable()) {
        return false;
    }
    const double now = wallSeconds();
    if (now - lastModCheck_ < 1.0) {
        return false;
    }
    lastModCheck_ = now;
    std::error_code ec;
    const std::string file = controls_.fileName();
    const auto mtime = fs::last_write_time(file, ec);
    if (ec || mtime == controlMtime_) {
        return false;
    }
    controlMtime_ = mtime;
    try {
        TimeControls next{Dictionary::read(file)};
        if (!(next.endTime() > state_.value)) {
            throw next.error("endTime", "endTime " + detail::shortest(next.endTime()) +
                                            " is not after the current time " +
                                            detail::shortest(state_.value));
        }
        // The same bounds as at start-up, from now on.
        Time probe(*this);
        probe.controls_ = next;
        probe.startValue_ = state_.value;
        probe.checkRunLength();

        std::string changed;
        const auto note = [&](const char* key, const std::string& from, const std::string& to) {
            if (from != to) {
                changed += std::string(changed.empty() ? "" : ", ") + key + " " + from + " -> " + to;
            }
        };
        const auto num = [](double v) { return detail::shortest(v); };
        note("endTime", num(controls_.endTime()), num(next.endTime()));
        note("writeInterval", num(controls_.writeInterval()), num(next.writeInterval()));
        static const char* wcName[] = {"adjustableRunTime", "runTime", "timeStep", "clockTime",
                                       "cpuTime"};
        static const char* saName[] = {"endTime", "writeNow", "noWriteNow", "nextWrite"};
        note("writeControl", wcName[static_cast<int>(controls_.writeControl())],
             wcName[static_cast<int>(next.writeControl())]);
        note("purgeWrite", std::to_string(controls_.purgeWrite()), std::to_string(next.purgeWrite()));
        note("stopAt", saName[static_cast<int>(controls_.stopAt())],
             saName[static_cast<int>(next.stopAt())]);
        note("deltaT", num(controls_.deltaT()), num(next.deltaT()));
        note("maxDeltaT", num(controls_.maxDeltaT()), num(next.maxDeltaT()));
        note("writePrecision", std::to_string(controls_.writePrecision()),
             std::to_string(next.writePrecision()));
        controls_ = std::move(next);
        if (writesAtMultiples()) {
            const double q = state_.value / controls_.writeInterval();
            lastWriteIndex_ = static_cast<Label>(std::floor(q + 1e-9 * std::max(1.0, std::abs(q))));
        }
        std::cout << "controlDict modified at t = " << detail::shortest(state_.value) << ": "
                  << (changed.empty() ? std::string("no time or write control changed") : changed)
                  << std::endl;
        return true;
    } catch (const Error& e) {
        std::cerr << "--> wcsph warning: the edit of " << file
                  << " is ignored, the run goes on with the old values: " << e.what() << std::endl;
        return false;
    }
}

void Time::checkRunLength() const {
    const double span = controls_.endTime() - startValue_;
    const auto show = [](double v) { return detail::shortest(v); };
    const auto about = [](double v) {
        std::ostringstream os;
        os.precision(2);
        os << v;
        return os.str();
    };
    // Compared in double before any conversion: nothing here is cast to an integer.
    if (writesAtMultiples()) {
        const double writes = span / controls_.writeInterval();
        if (!(writes <= TimeControls::maxWrites)) {
            // Named by the entry that is out of the ordinary: a writeInterval of a
            // microsecond or more is plausible, then endTime is the one to look at.
            const bool endTimeIsOff = controls_.writeInterval() >= 1e-6;
            if (endTimeIsOff) {
                throw controls_.error("endTime", "the run from " + show(startValue_) + " to " +
                                                     show(controls_.endTime()) + " s would write about " +
                                                     about(writes) + " time folders at writeInterval " +
                                                     show(controls_.writeInterval()) +
                                                     " s, more than the limit " +
                                                     about(TimeControls::maxWrites));
            }
            throw controls_.error("writeInterval",
                                  show(controls_.writeInterval()) + " s would write about " +
                                      about(writes) + " time folders from " + show(startValue_) +
                                      " to endTime " + show(controls_.endTime()) +
                                      ", more than the limit " + about(TimeControls::maxWrites));
        }
        const double k = startValue_ / controls_.writeInterval();
        if (!(std::abs(k) <= 1e15)) {
            throw controls_.error("writeInterval",
                                  show(controls_.writeInterval()) + " s is too small for the start time " +
                                      show(startValue_) + " (" + about(k) + " intervals)");
        }
    }
    if (!controls_.adjustTimeStep()) {
        const double steps = span / controls_.deltaT();
        if (!(steps <= TimeControls::maxSteps)) {
            throw controls_.error("deltaT", "a fixed deltaT of " + show(controls_.deltaT()) +
                                                " s needs about " + about(steps) +
                                                " time steps to endTime " + show(controls_.endTime()) +
                                                ", more than the limit " + about(TimeControls::maxSteps));
        }
    }
    if (std::isfinite(controls_.maxDeltaT())) {
        const double steps = span / controls_.maxDeltaT();
        if (!(steps <= TimeControls::maxSteps)) {
            throw controls_.error("maxDeltaT", show(controls_.maxDeltaT()) + " s gives at least " +
                                                   about(steps) + " time steps to endTime " +
                                                   show(controls_.endTime()) + ", more than the limit " +
                                                   about(TimeControls::maxSteps));
        }
    }
}

std::string Time::nameOf(Scalar t) const { return controls_.nameOf(t, timePrecision_); }

bool Time::running() const {
    return !stopped_ && !stopRequested_ && state_.value < controls_.endTime();
}

/// runTime and adjustableRunTime write at k*writeInterval.
bool Time::writesAtMultiples() const {
    const WriteControl wc = controls_.writeControl();
    return wc == WriteControl::adjustableRunTime || wc == WriteControl::runTime;
}

Scalar Time::nextWriteTime() const {
    if (writesAtMultiples()) {
        // From the integer index, never by accumulation: k*writeInterval is reproducible.
        const Scalar next = static_cast<Scalar>(lastWriteIndex_ + 1) * controls_.writeInterval();
        return std::min(controls_.endTime(), next);
    }
    return controls_.endTime();
}

Scalar Time::adjustDeltaT(Scalar dtStable) const {
    Scalar dt = controls_.adjustTimeStep() ? dtStable : controls_.deltaT();
    checkStep(dt);
    dt = std::min(dt, controls_.maxDeltaT());
    const Scalar target = controls_.writeControl() == WriteControl::adjustableRunTime
                              ? nextWriteTime()
                              : controls_.endTime();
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

void Time::checkStep(Scalar dt) const {
    if (!(dt > 0) || !std::isfinite(dt)) {
        throw DivergenceError("time step collapsed at t = " + detail::shortest(state_.value) +
                              ": deltaT = " + detail::shortest(dt));
    }
}

bool Time::writeControlSays(Scalar& t) {
    const Scalar interval = controls_.writeInterval();
    switch (controls_.writeControl()) {
    case WriteControl::adjustableRunTime:
    case WriteControl::runTime: {
        const Label k = lastWriteIndex_ + 1;
        const Scalar tWrite = static_cast<Scalar>(k) * interval;
        const Scalar tol = timeTol(tWrite, interval);
        if (t < tWrite - tol) {
            return false;
        }
        if (controls_.writeControl() == WriteControl::adjustableRunTime &&
            std::abs(t - tWrite) <= tol) {
            t = tWrite; // the step was clipped to the write time: land on it exactly
        }
        lastWriteIndex_ = std::max(k, static_cast<Label>(std::floor((t + tol) / interval)));
        return true;
    }
    case WriteControl::timeStep:
        return state_.index % static_cast<Label>(interval) == 0;
    case WriteControl::clockTime:
    case WriteControl::cpuTime: {
        const double elapsed = controls_.writeControl() == WriteControl::clockTime
                                   ? wallSeconds() - clockStart_
                                   : cpuSeconds() - cpuStart_;
        const auto k = static_cast<Label>(std::floor(elapsed / interval));
        if (k <= lastWriteIndex_) {
            return false;
        }
        lastWriteIndex_ = k;
        return true;
    }
    }
    return false;
}

void Time::applyStopAt() {
    switch (controls_.stopAt()) {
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
        stopped_ = stopped_ || writeTime_;
        break;
    }
    if (stopRequested_) {
        writeTime_ = true;
        stopped_ = true;
    }
}

void Time::advance(Scalar dt) {
    checkStep(dt);
    state_.deltaT0 = state_.deltaT;
    state_.deltaT = dt;
    ++state_.index;
    Scalar t = state_.value + dt;
    writeTime_ = writeControlSays(t);
    // endTime is always hit exactly (adjustDeltaT clips to it) and always written.
    const Scalar endTime = controls_.endTime();
    if (t >= endTime - timeTol(endTime, dt)) {
        t = endTime;
        writeTime_ = true;
    }
    state_.value = t;
    applyStopAt();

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
    if (controls_.purgeWrite() <= 0) {
        return;
    }
    while (written_.size() > static_cast<std::size_t>(controls_.purgeWrite())) {
        std::error_code ec;
        fs::remove_all(caseDir_ / written_.front(), ec);
        if (ec) {
            throw Error((caseDir_ / written_.front()).string() +
                        ": cannot remove old time folder (purgeWrite): " + ec.message());
        }
        written_.erase(written_.begin());
    }
}

} // namespace wcsph::io
