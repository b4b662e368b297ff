#pragma once
/// \file Time.hpp
/// \brief The run-time state of a run: the current time, index and step, write times,
/// stop requests and purgeWrite; built from the controlDict's TimeControls.
///
/// Solver loop (see applications/solvers/wcsphFoam):
///   Time runTime(caseDir, controlDict, args.found("-latestTime"));
///   // runTime.startName() is the folder to read; runTime.value() its exact time
///   while (runTime.running()) {
///       double dt = runTime.adjustDeltaT(scheme.stableDeltaT());
///       scheme.step(dt);
///       runTime.advance(dt);
///       if (runTime.writeTime()) { ... write runTime.timeName() ...; runTime.purge(); }
///   }
/// The controlDict keys are read by TimeControls (io/case/TimeControls.hpp); the time
/// folders and uniform/time files are in TimeIO.cpp.

#include "io/case/TimeControls.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace wcsph::io {

/// Contents of <time>/uniform/time.
struct TimeState {
    Scalar value = 0;
    Label index = 0;
    Scalar deltaT = 0;
    Scalar deltaT0 = 0;
    std::string name;
};

class Time {
public:
    /// Reads and validates the controlDict; resolves the start time (latestTime picks the
    /// newest numeric folder; forceLatest overrides startFrom, as the -latestTime option),
    /// and reads <start>/uniform/time when present for the exact value and index.
    Time(const std::filesystem::path& caseDir, const Dictionary& controlDict,
         bool forceLatest = false);
    Time(const std::filesystem::path& caseDir, TimeControls controls, bool forceLatest = false);

    /// The controlDict settings this run follows.
    const TimeControls& controls() const { return controls_; }

    const std::filesystem::path& caseDir() const { return caseDir_; }
    const std::string& startName() const { return startName_; }
    std::filesystem::path startPath() const { return caseDir_ / startName_; }

    Scalar value() const { return state_.value; }
    Label timeIndex() const { return state_.index; }
    Scalar deltaT() const { return state_.deltaT; }   ///< last step taken (or initial deltaT)
    Scalar startTime() const { return startValue_; }
    Scalar endTime() const { return controls_.endTime(); }
    /// Name of the current time (formatted by timeFormat/timePrecision).
    std::string timeName() const { return nameOf(state_.value); }
    std::string nameOf(Scalar t) const;
    const TimeState& state() const { return state_; }

    /// Keep going? False once value reaches endTime (advance() lands on it exactly), or
    /// after a stop (requestWriteNow, stopAt writeNow/noWriteNow/nextWrite).
    /// Unlike OpenFOAM, endTime is always reached exactly and always written (unless
    /// stopAt noWriteNow), whatever the writeControl: a run never ends unsaved.
    bool running() const;
    /// dtStable (or the controlDict deltaT when adjustTimeStep is off) limited by maxDeltaT,
    /// endTime and (adjustableRunTime) the next write time k*writeInterval, avoiding a
    /// sliver step: if the remainder r is below 1.5 dt but above dt, the step is r/2.
    Scalar adjustDeltaT(Scalar dtStable) const;
    /// value += dt (snapped exactly onto a write time / endTime when dt was clipped to it).
    void advance(Scalar dt);
    /// With runTimeModifiable yes: when the controlDict's modification time changed (looked
    /// at once per wall second at most), re-read and check it; a valid edit replaces the
    /// controls (endTime, writeInterval, writeControl, purgeWrite, stopAt, write format ...)
    /// and prints one line saying what changed; an invalid one prints one error line and the
    /// run goes on with the old values. Returns true when new controls were applied.
    bool readIfModified();
    /// True when this step ends on a write time (or at endTime, or on a writeNow request).
    bool writeTime() const { return writeTime_; }
    /// Ask for the current state to be written at the end of this step, then stop
    /// (signal handlers call this through an atomic flag).
    void requestWriteNow();
    /// After a write: remove older time folders beyond purgeWrite (never the start folder 0).
    /// purgeWrite N > 0 keeps the newest N folders written by this run; the start folder of
    /// the run and 0 are never removed. Call it after each write (it records the write).
    void purge();
    /// The next write time k*writeInterval (runTime and adjustableRunTime), else endTime.
    Scalar nextWriteTime() const;
    StopAt stopAt() const { return controls_.stopAt(); }
    TimeFormat timeFormat() const { return controls_.timeFormat(); }
    /// timePrecision, grown when a new time name would repeat the last one written.
    int timePrecision() const { return timePrecision_; }
    int purgeWrite() const { return controls_.purgeWrite(); }

    WriteFormat writeFormat() const { return controls_.writeFormat(); }
    int writePrecision() const { return controls_.writePrecision(); }
    FieldWriteOptions fieldOptions(const std::string& location) const {
        return controls_.fieldOptions(location);
    }
    WriteControl writeControl() const { return controls_.writeControl(); }
    Scalar writeInterval() const { return controls_.writeInterval(); }
    /// maxCo from the controlDict if given (the SPH CFL number), else -1.
    Scalar maxCo() const { return controls_.maxCo(); }
    bool adjustTimeStep() const { return controls_.adjustTimeStep(); }
    Scalar initialDeltaT() const { return controls_.deltaT(); }

    /// Write uniform/time (value with 17 digits) into 'timeDir'/uniform/time.
    void writeUniformTime(const std::filesystem::path& timeDir) const;

    /// Numeric time folders of a case, sorted by value: (value, name).
    static std::vector<std::pair<Scalar, std::string>> listTimes(const std::filesystem::path& caseDir);
    /// Read <timeDir>/uniform/time; returns false when absent.
    static bool readUniformTime(const std::filesystem::path& timeDir, TimeState& state);

private:
    /// At start-up: refuse a run that would write more than TimeControls::maxWrites time
    /// folders (runTime, adjustableRunTime) or take more than TimeControls::maxSteps fixed
    /// steps (adjustTimeStep off, or maxDeltaT), naming the entry and the count.
    void checkRunLength() const;
    bool writesAtMultiples() const;
    /// DivergenceError unless dt is a positive number.
    void checkStep(Scalar dt) const;
    /// Is the step ending at t a write time by writeControl? May snap t onto the write time.
    bool writeControlSays(Scalar& t);
    /// stopAt and a requestWriteNow after the step.
    void applyStopAt();

    std::filesystem::path caseDir_;
    TimeControls controls_;
    std::string startName_;
    Scalar startValue_ = 0;
    int timePrecision_ = 6;
    TimeState state_;
    bool writeTime_ = false;
    bool stopRequested_ = false;
    Label lastWriteIndex_ = 0;  ///< for runTime/adjustableRunTime: index k of the last write time k*interval
    double clockStart_ = 0;     ///< wall clock [s] at construction, for clockTime
    double cpuStart_ = 0;       ///< process CPU time [s] at construction, for cpuTime
    bool stopped_ = false;      ///< a stop condition was met: running() is false
    std::string lastWrittenName_; ///< for growing timePrecision when names would collide
    std::vector<std::string> written_; ///< folders written by this run, for purgeWrite
    double lastModCheck_ = 0;   ///< wall clock of the last look at the controlDict's mtime
    std::filesystem::file_time_type controlMtime_{}; ///< mtime of the controlDict read
};

} // namespace wcsph::io
