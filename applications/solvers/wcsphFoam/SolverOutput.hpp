#pragma once
/// \file SolverOutput.hpp
/// \brief Everything wcsphFoam writes: the log (setup, progress every 10 s, a block per write
/// time, the summary) and the time folders (particles, uniform/time, uniform/buffers, written
/// atomically; VTK when asked; failed.<time>/ of a diverged run).

#include "SolverSettings.hpp"

#include "core/Error.hpp"
#include "io/case/Time.hpp"
#include "particles/ParticleSet.hpp"

#include <chrono>
#include <filesystem>
#include <string>

namespace wcsph::solver {

class SolverOutput {
public:
    SolverOutput(io::Time& runTime, const ParticleSet& ps,
                 const boundaries::OpenBoundaries& open, const Settings& settings);

    /// The model, the buffers and the particle counts.
    void printSetup() const;
    /// "Starting time loop"; the wall and CPU clocks of the log start here.
    void startLoop();
    /// A SIGINT/SIGTERM was caught: the current time is written and the run stops.
    void printSignal(int sig) const;
    /// After each step: the deltaT range and, every 10 s of wall time, a progress line.
    void stepDone(Scalar dt, const solvers::WcsphScheme& scheme);
    /// Write the current time folder (and VTK), purge old ones and print the time block.
    void writeTime(Scalar dt);
    /// A parallel run: the summary counts processes x threads, with an exchange share.
    void setProcesses(int n) { processes_ = n; }
    /// Steps, deltaT range, speed, time shares, memory, buffer counters, "End".
    void printSummary(const solvers::WcsphScheme& scheme) const;

    /// f() with a divergence turned into the solver's message: the failing state is written
    /// to failed.<time>/ and the DivergenceError rethrown naming that folder.
    template <class F> auto failSafe(F&& f) {
        try {
            return f();
        } catch (const DivergenceError& e) {
            throw diverged(e);
        }
    }

private:
    DivergenceError diverged(const DivergenceError& e) const;
    double wallSeconds() const;

    io::Time& runTime_;
    const ParticleSet& ps_;
    const boundaries::OpenBoundaries& open_;
    const Settings& settings_;
    std::chrono::steady_clock::time_point wall0_;
    double cpu0_;
    Scalar tStart_;
    double lastProgress_ = 0;
    double ioSeconds_ = 0;
    Label steps_ = 0;
    int processes_ = 1;
    Scalar dtMin_ = 1e300;
    Scalar dtMax_ = 0;
};

} // namespace wcsph::solver
