#pragma once
/// \file TimeControls.hpp
/// \brief The time and write controls of a controlDict, read and validated once.
///
/// Keys (OpenFOAM semantics): application, startFrom (startTime|firstTime|latestTime),
/// startTime, stopAt (endTime|writeNow|noWriteNow|nextWrite), endTime, deltaT,
/// writeControl (adjustableRunTime|adjustable|runTime|timeStep|clockTime|cpuTime),
/// writeInterval, purgeWrite, writeFormat (ascii|binary), writePrecision,
/// writeCompression (off only), timeFormat (general|fixed|scientific), timePrecision,
/// runTimeModifiable, adjustTimeStep, maxDeltaT, maxCo (the SPH CFL number), functions.
/// Unknown keys are errors with a suggestion. What needs the case folders (which start
/// folder, endTime after the start) is checked by Time, which holds the run-time state.

#include "io/dictionary/Dictionary.hpp"
#include "io/format/WriteOptions.hpp"

#include <string>

namespace wcsph::io {

enum class WriteControl { adjustableRunTime, runTime, timeStep, clockTime, cpuTime };
enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
enum class TimeFormat { general, fixed, scientific };
enum class StartFrom { startTime, firstTime, latestTime };

class TimeControls {
public:
    /// Limits of a run checked at start-up (doc/reliability.md, "Issue 13: input files and
    /// time controls"): the time folders it may write, and the time steps it may take
    /// (the solver checks its estimated step against maxSteps too).
    static constexpr double maxWrites = 1e5;
    static constexpr double maxSteps = 1e9;

    /// Reads and checks every key; throws InputError naming the controlDict line.
    explicit TimeControls(const Dictionary& controlDict);

    StartFrom startFrom() const { return startFrom_; }
    /// The startTime entry (0 when absent); used with startFrom startTime.
    Scalar startTime() const { return startTime_; }
    Scalar endTime() const { return endTime_; }
    /// The deltaT entry: the first step, and every step when adjustTimeStep is off.
    Scalar deltaT() const { return deltaT_; }
    bool adjustTimeStep() const { return adjustTimeStep_; }
    /// maxDeltaT, infinite when absent.
    Scalar maxDeltaT() const { return maxDeltaT_; }
    /// maxCo (the SPH CFL number) if given, else -1.
    Scalar maxCo() const { return maxCo_; }
    StopAt stopAt() const { return stopAt_; }

    WriteControl writeControl() const { return writeControl_; }
    Scalar writeInterval() const { return writeInterval_; }
    int purgeWrite() const { return purgeWrite_; }
    WriteFormat writeFormat() const { return writeFormat_; }
    int writePrecision() const { return writePrecision_; }
    TimeFormat timeFormat() const { return timeFormat_; }
    int timePrecision() const { return timePrecision_; }
    FieldWriteOptions fieldOptions(const std::string& location) const;
    /// runTimeModifiable: Time::readIfModified re-reads the controlDict while running.
    bool runTimeModifiable() const { return runTimeModifiable_; }
    /// The controlDict's file name (as it was read).
    const std::string& fileName() const { return dict_.fileName(); }

    /// Name of time t in timeFormat with 'precision' digits ("0" for zero).
    std::string nameOf(Scalar t, int precision) const;
    /// An InputError located at the controlDict entry 'key'.
    InputError error(const std::string& key, const std::string& message) const {
        return dict_.error(key, message);
    }

private:
    Dictionary dict_; ///< kept for the locations of errors found later (start time, endTime)
    StartFrom startFrom_ = StartFrom::startTime;
    Scalar startTime_ = 0;
    Scalar endTime_ = 0;
    Scalar deltaT_ = 0;
    bool adjustTimeStep_ = true;
    Scalar maxDeltaT_ = 0;
    Scalar maxCo_ = -1;
    StopAt stopAt_ = StopAt::endTime;
    WriteControl writeControl_ = WriteControl::adjustableRunTime;
    Scalar writeInterval_ = 0;
    int purgeWrite_ = 0;
    WriteFormat writeFormat_ = WriteFormat::ascii;
    int writePrecision_ = 6;
    TimeFormat timeFormat_ = TimeFormat::general;
    int timePrecision_ = 6;
    bool runTimeModifiable_ = false;
};

namespace detail {
/// The shortest decimal form of v that reads back to v (6 digits at least), for messages.
std::string shortest(double v);
} // namespace detail

} // namespace wcsph::io
