/// wcsphFoam: weakly-compressible SPH solver for free-surface flows with fixed ghost walls
/// and inflow/outflow buffers (Federico et al. 2012). Reads the case written by jumpGenerate,
/// runs it to endTime and writes time folders like an OpenFOAM solver.
///
/// With -parallel (under mpirun, after decomposePar) every process runs the slab of one
/// processorN folder: it reads and writes processorN/<time>, reads system/ and constant/
/// of the case, and exchanges halo and migrating particles with its neighbours
/// (src/parallel). The log is printed by processor 0.

#include "ForceFunctions.hpp"
#include "SolverOutput.hpp"
#include "SolverSettings.hpp"
#include "StartState.hpp"

#include "core/Application.hpp"
#include "core/CaseLock.hpp"
#include "io/case/TimeFolder.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "parallel/Decomposition.hpp"
#include "parallel/SlabExchange.hpp"
#if WCSPH_WITH_MPI
#include "parallel/mpi/MpiCommunicator.hpp"
#endif

#include <atomic>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <streambuf>

using namespace wcsph;
namespace fs = std::filesystem;

namespace {

/// The last SIGINT/SIGTERM, set by the handler (a signal handler can only reach a static).
std::atomic<int> stopSignal{0};

extern "C" void onSignal(int sig) { stopSignal.store(sig); }

/// The parallel context of one process (null in a serial run).
struct Parallel {
    parallel::Communicator& comm;
    int rank;
    int size;
};

/// A stream buffer that drops everything: the log of processors other than 0.
class NullBuffer : public std::streambuf {
protected:
    int overflow(int c) override { return c; }
};

int solve(const Args& args, const Parallel* par) {
    std::cout << "Create time\n" << std::endl;
    const auto casePath = args.casePath();
    // One solver per case: a second one refuses (the lock goes with the process). In a
    // parallel run processor 0 locks the case and every processor its own folder.
    const fs::path runDir = par ? casePath / parallel::processorName(par->rank) : casePath;
    std::optional<CaseLock> caseLock, processorLock;
    if (!par || par->rank == 0) {
        caseLock.emplace(casePath, "wcsphFoam");
    }
    if (par) {
        // The process count first (every processor reads processor0's record): a wrong -np
        // gets one clear message instead of one per missing folder.
        const fs::path first = casePath / parallel::processorName(0);
        if (!fs::is_directory(first)) {
            throw Error(first.string() + ": no such folder (run decomposePar first)");
        }
        const parallel::Decomposition d0 = parallel::readDecomposition(first, 0);
        if (d0.processors != par->size) {
            throw Error("the case is decomposed into " + std::to_string(d0.processors) +
                        " subdomains (" + (first / "decomposition").string() + "), but " +
                        std::to_string(par->size) + " processes were started: use mpirun -np " +
                        std::to_string(d0.processors) + ", or decomposePar -force for " +
                        std::to_string(par->size));
        }
        if (!fs::is_directory(runDir)) {
            throw Error(runDir.string() + ": no such folder (run decomposePar again)");
        }
        processorLock.emplace(runDir, "wcsphFoam");
    }
    auto controlDict = io::Dictionary::read(caseFile(casePath, "system/controlDict"));
    bool latest = args.found("-latestTime");
    if (par && (latest || io::TimeControls(controlDict).startFrom() == io::StartFrom::latestTime)) {
        // The latest time that every processor holds (a processor killed while writing has
        // an older newest time than the others): all start from it.
        const auto times = io::Time::listTimes(runDir);
        double newest[2] = {times.empty() ? -1e300 : times.back().first,
                            times.empty() ? 1e300 : -times.back().first};
        par->comm.minAll(newest, 2);
        const double common = newest[0], newestAnywhere = -newest[1];
        std::string name;
        for (const auto& [v, n] : times) {
            if (v == common) {
                name = n;
            }
        }
        double missing = name.empty() ? 1.0 : 0.0;
        par->comm.maxAll(&missing, 1);
        if (missing > 0.5) {
            throw Error("no time folder is held by every processor (" + runDir.string() +
                        "): decompose again");
        }
        if (newestAnywhere != common) {
            std::cout << "Time " << newestAnywhere << " is not on every processor: starting "
                      << "from " << name << ", the latest time all of them hold\n" << std::endl;
        }
        controlDict.set("startFrom", "startTime");
        controlDict.set("startTime", name);
        latest = false;
    }
    io::Time runTime(runDir, controlDict, latest);
    io::TimeFolder::removeStale(runDir);
    const solver::Settings settings = solver::readSettings(casePath, controlDict);
    ParticleSet ps = solver::readStartParticles(runTime, settings, casePath);

    std::unique_ptr<parallel::SlabExchange> exchange;
    if (par) {
        parallel::Decomposition d = parallel::readDecomposition(runDir, par->rank);
        // Every processor must start from the same time (a run killed while writing leaves
        // the newest time on some processors only: -latestTime then finds different ones).
        exchange = std::make_unique<parallel::SlabExchange>(
            par->comm, d,
            solvers::WcsphScheme::haloWidth(settings.scheme));
        const parallel::Rebalancing rb =
            fs::exists(casePath / "system" / "decomposeParDict")
                ? parallel::readRebalancing(
                      io::Dictionary::read(caseFile(casePath, "system/decomposeParDict")))
                : parallel::Rebalancing{};
        const int interval = rb.interval;
        const double imbalance = rb.maxImbalance;
        const solver::CutLimits limits = solver::cutLimits(settings);
        exchange->setRebalancing(interval, imbalance, limits.minCut, limits.maxCut);
        double t[2] = {runTime.value(), -runTime.value()};
        par->comm.minAll(t, 2);
        if (t[0] != -t[1]) {
            throw Error("the processor folders start from different times (" +
                        runTime.startName() + " on " + parallel::processorName(par->rank) +
                        "): remove the newest time where it is incomplete, or restart with "
                        "-time");
        }
        double sig[2] = {static_cast<double>(d.processors), -static_cast<double>(d.processors)};
        par->comm.minAll(sig, 2);
        if (sig[0] != -sig[1]) {
            throw Error("the processor folders come from different decompositions");
        }
    }
    solver::checkRunLength(runTime, settings, ps);
    boundaries::OpenBoundaries open(settings.open);
    solver::readBufferState(runTime, ps, open);
    if (par) {
        // Ids must stay unique over all processors: the id counter (processor 0 creates the
        // inflow's particles) starts past the largest id anywhere.
        double next = static_cast<double>(open.nextId()); // exact below 2^53
        par->comm.maxAll(&next, 1);
        open.setNextId(static_cast<Label>(next));
    }
    solver::SolverOutput output(runTime, ps, open, settings);
    output.printSetup();
    if (exchange) {
        output.setProcesses(par->size);
        const auto& d = exchange->decomposition();
        double total = static_cast<double>(ps.size());
        par->comm.sumAll(&total, 1);
        std::cout << "    parallel: " << d.processors << " processors, slabs cut at x =";
        for (const Scalar c : d.cuts) {
            std::cout << ' ' << c;
        }
        std::cout << " m, halo width " << solvers::WcsphScheme::haloWidth(settings.scheme)
                  << " m, " << static_cast<long long>(total)
                  << " particles in all (the counts above are processor 0's)\n";
        if (runTime.controls().runTimeModifiable()) {
            std::cout << "    runTimeModifiable: not applied in parallel runs (the processors "
                         "would read an edit at different steps)\n";
        }
    }

    // controlDict's forces functions on the wall patches of constant/particleProperties.
    solver::ForceFunctions forces(
        controlDict,
        solver::readWallPatches(
            io::Dictionary::read(caseFile(casePath, "constant/particleProperties"))),
        casePath, runTime, !par || par->rank == 0);
    forces.printSetup(std::cout);

    solvers::WcsphScheme scheme(settings.scheme, ps, &open, exchange.get());
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    output.startLoop();
    bool justWrote = true; // the start state is a time folder
    while (runTime.running()) {
        if (!par) {
            runTime.readIfModified(); // runTimeModifiable yes: controlDict edits apply
        }
        int sig = stopSignal.exchange(0);
        if (par) {
            // A signal reaches the processors at different steps: all stop at the same one.
            sig = static_cast<int>(exchange->maxAll(static_cast<double>(sig)));
        }
        if (sig) {
            output.printSignal(sig);
            runTime.requestWriteNow();
        }
        const Scalar dt = runTime.adjustDeltaT(
            output.failSafe([&] { return scheme.stableDeltaT(runTime.value()); }));
        if (!forces.empty()) {
            forces.sample(runTime, scheme, justWrote);
        }
        justWrote = false;
        scheme.step(dt);
        runTime.advance(dt);
        output.stepDone(dt, scheme);
        if (runTime.writeTime()) {
            // A written state must never hold a fluid particle behind a wall: check once more.
            output.failSafe([&] { scheme.checkWalls(runTime.value()); });
            output.writeTime(dt);
            justWrote = true;
            if (par) {
                // A time counts as written once every processor holds it.
                par->comm.barrier();
            }
        }
    }
    scheme.reduceTotals();
    if (exchange) {
        // The summary's buffer counters: the inflow's are processor 0's, the outflow's the
        // last processor's (each keeps its own in its time folders, for reconstructPar).
        auto& c = open.counters();
        double v[7] = {double(c.entered), double(c.created), double(c.toOutlet),
                       double(c.removed), double(c.backflow), c.massIn, c.massOut};
        par->comm.sumAll(v, 7);
        c.entered = static_cast<Label>(v[0]);
        c.created = static_cast<Label>(v[1]);
        c.toOutlet = static_cast<Label>(v[2]);
        c.removed = static_cast<Label>(v[3]);
        c.backflow = static_cast<Label>(v[4]);
        c.massIn = v[5];
        c.massOut = v[6];
        double s[4] = {static_cast<double>(exchange->haloSize()), exchange->bytesSent(),
                       exchange->seconds(), static_cast<double>(exchange->migratedIn())};
        par->comm.sumAll(s, 4);
        const double steps = std::max<double>(1.0, static_cast<double>(exchange->steps()));
        std::cout << "\nParallel\n    " << par->size << " processes, halo " << std::setprecision(4)
                  << s[0] / par->size << " particles per process (last step), "
                  << s[1] / steps / 1024.0 << " KiB sent per step by all, "
                  << s[3] / steps << " particles migrating per step\n    exchanges and "
                  << "reductions " << s[2] / par->size
                  << " s per process (waiting for the slower process included)\n    "
                  << exchange->rebalances() << " re-balancings, imbalance "
                  << 100 * exchange->lastImbalance() << " % at the last check, cuts now at x =";
        for (const Scalar c : exchange->decomposition().cuts) {
            std::cout << ' ' << c;
        }
        std::cout << " m\n";
    }
    output.printSummary(scheme);
    return exitSuccess;
}

int solveParallel(const Args& args) {
#if WCSPH_WITH_MPI
    parallel::MpiSession session;
    parallel::MpiCommunicator comm;
    const Parallel par{comm, comm.rank(), comm.size()};
    NullBuffer null;
    std::streambuf* coutBuffer = std::cout.rdbuf();
    if (par.rank > 0) {
        std::cout.rdbuf(&null);
    }
    try {
        const int rc = solve(args, &par);
        std::cout.rdbuf(coutBuffer);
        return rc;
    } catch (const DivergenceError& e) {
        // Collective: every processor stops here (each with its own failed.<time>/).
        std::cout.rdbuf(coutBuffer);
        std::cout.flush();
        Application::printFatal(std::cerr,
                                parallel::processorName(par.rank) + ": " + e.what(), false);
        return exitFailure;
    } catch (const std::exception& e) {
        // This processor alone may have stopped: the others would wait for it forever.
        std::cout.rdbuf(coutBuffer);
        std::cout.flush();
        Application::printFatal(std::cerr,
                                parallel::processorName(par.rank) + ": " + e.what(), false);
        parallel::MpiSession::abort(exitFailure);
    }
#else
    (void)args;
    throw ArgumentError("-parallel: this wcsphFoam was built without MPI (install "
                        "libopenmpi-dev and openmpi-bin, e.g. with ./Allwmake, and rebuild)");
#endif
}

} // namespace

int main(int argc, char** argv) {
    Application app(argc, argv, "wcsphFoam",
                    "Weakly-compressible SPH solver for free-surface channel flow: fixed ghost "
                    "walls, inflow/outflow buffers, delta-SPH density diffusion, symplectic "
                    "time stepping.");
    app.args().addBool("-latestTime", "start from the latest time folder (overrides startFrom)");
    app.args().addBool("-parallel", "run the decomposed case (processor*/) under mpirun, one "
                                    "process per subdomain");
    app.addThreadsOption();
    return app.run([](const Args& args) {
        return args.found("-parallel") ? solveParallel(args) : solve(args, nullptr);
    });
}
