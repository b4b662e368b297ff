#pragma once
/// \file Time.hpp
/// \brief controlDict time control, time-folder names and exact-restart state.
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
/// Keys (OpenFOAM semantics): application, startFrom (startTime|firstTime|latestTime),
/// startTime, stopAt (endTime|writeNow|noWriteNow|nextWrite), endTime, deltaT,
/// writeControl (adjustableRunTime|adjustable|runTime|timeStep|clockTime|cpuTime),
/// writeInterval, purgeWrite, writeFormat (ascii|binary), writePrecision,
/// writeCompression (off only), timeFormat (general|fixed|scientific), timePrecision,
/// runTimeModifiable, adjustTimeStep, maxDeltaT, maxCo (the SPH CFL number), functions.
/// Unknown keys are errors with a suggestion.

#include "io/dictionary/Dictionary.hpp"
#include "io/fields/ParticleFields.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace wcsph::io {

enum class WriteControl { adjustableRunTime, runTime, timeStep, clockTime, cpuTime };
enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
enum class TimeFormat { general, fixed, scientific };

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

    const std::filesystem::path& caseDir() const { return caseDir_; }
    const std::string& startName() const { return startName_; }
    std::filesystem::path startPath() const { return caseDir_ / startName_; }

    Scalar value() const { return state_.value; }
    Label timeIndex() const { return state_.index; }
    Scalar deltaT() const { return state_.deltaT; }   ///< last step taken (or initial deltaT)
    Scalar startTime() const { return startValue_; }
    Scalar endTime() const { return endTime_; }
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
    StopAt stopAt() const { return stopAt_; }
    TimeFormat timeFormat() const { return timeFormat_; }
    int timePrecision() const { return timePrecision_; }
    int purgeWrite() const { return purgeWrite_; }

    WriteFormat writeFormat() const { return writeFormat_; }
    int writePrecision() const { return writePrecision_; }
    FieldWriteOptions fieldOptions(const std::string& location) const;
    WriteControl writeControl() const { return writeControl_; }
    Scalar writeInterval() const { return writeInterval_; }
    /// maxCo from the controlDict if given (the SPH CFL number), else -1.
    Scalar maxCo() const { return maxCo_; }
    bool adjustTimeStep() const { return adjustTimeStep_; }
    Scalar initialDeltaT() const { return initialDeltaT_; }

    /// Write uniform/time (value with 17 digits) into 'timeDir'/uniform/time.
    void writeUniformTime(const std::filesystem::path& timeDir) const;

    /// Numeric time folders of a case, sorted by value: (value, name).
    static std::vector<std::pair<Scalar, std::string>> listTimes(const std::filesystem::path& caseDir);
    /// Read <timeDir>/uniform/time; returns false when absent.
    static bool readUniformTime(const std::filesystem::path& timeDir, TimeState& state);

private:
    std::filesystem::path caseDir_;
    std::string startName_;
    Scalar startValue_ = 0;
    Scalar endTime_ = 0;
    Scalar initialDeltaT_ = 0;
    Scalar maxDeltaT_ = 0;
    Scalar maxCo_ = -1;
    bool adjustTimeStep_ = true;
    WriteControl writeControl_ = WriteControl::adjustableRunTime;
    StopAt stopAt_ = StopAt::endTime;
    Scalar writeInterval_ = 0;
    int purgeWrite_ = 0;
    WriteFormat writeFormat_ = WriteFormat::ascii;
    int writePrecision_ = 6;
    TimeFormat timeFormat_ = TimeFormat::general;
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
};

} // namespace wcsph::io
