/// wcsphFoam: weakly-compressible SPH solver for free-surface flows with fixed ghost walls
/// and inflow/outflow buffers (Federico et al. 2012). Reads the case written by jumpGenerate,
/// runs it to endTime and writes time folders like an OpenFOAM solver.

#include "SolverOutput.hpp"
#include "SolverSettings.hpp"
#include "StartState.hpp"

#include "core/Application.hpp"
#include "core/CaseLock.hpp"
#include "io/case/TimeFolder.hpp"
#include "io/dictionary/Dictionary.hpp"

#include <atomic>
#include <csignal>
#include <iostream>

using namespace wcsph;

namespace {

/// The last SIGINT/SIGTERM, set by the handler (a signal handler can only reach a static).
std::atomic<int> stopSignal{0};

extern "C" void onSignal(int sig) { stopSignal.store(sig); }

int solve(const Args& args) {
    std::cout << "Create time\n" << std::endl;
    const auto casePath = args.casePath();
    // One solver per case: a second one refuses (the lock goes with the process).
    const CaseLock lock(casePath, "wcsphFoam");
    const auto controlDict = io::Dictionary::read(caseFile(casePath, "system/controlDict"));
    io::Time runTime(casePath, controlDict, args.found("-latestTime"));
    io::TimeFolder::removeStale(casePath);
    const solver::Settings settings = solver::readSettings(casePath, controlDict);
    ParticleSet ps = solver::readStartParticles(runTime, settings);
    solver::checkRunLength(runTime, settings, ps);
    boundaries::OpenBoundaries open(settings.open);
    solver::readBufferState(runTime, ps, open);
    solver::SolverOutput output(runTime, ps, open, settings);
    output.printSetup();

    solvers::WcsphScheme scheme(settings.scheme, ps, &open);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    output.startLoop();
    while (runTime.running()) {
        runTime.readIfModified(); // runTimeModifiable yes: controlDict edits apply
        if (const int sig = stopSignal.exchange(0)) {
            output.printSignal(sig);
            runTime.requestWriteNow();
        }
        const Scalar dt = runTime.adjustDeltaT(
            output.failSafe([&] { return scheme.stableDeltaT(runTime.value()); }));
        scheme.step(dt);
        runTime.advance(dt);
        output.stepDone(dt, scheme);
        if (runTime.writeTime()) {
            // A written state must never hold a fluid particle behind a wall: check once more.
            output.failSafe([&] { scheme.checkWalls(runTime.value()); });
            output.writeTime(dt);
        }
    }
    output.printSummary(scheme);
    return exitSuccess;
}

} // namespace

int main(int argc, char** argv) {
    Application app(argc, argv, "wcsphFoam",
                    "Weakly-compressible SPH solver for free-surface channel flow: fixed ghost "
                    "walls, inflow/outflow buffers, delta-SPH density diffusion, symplectic "
                    "time stepping.");
    app.args().addBool("-latestTime", "start from the latest time folder (overrides startFrom)");
    app.addThreadsOption();
    return app.run(solve);
}
