/// wcsphFoam: weakly-compressible SPH solver for free-surface flows with fixed ghost walls
/// and inflow/outflow buffers (Federico et al. 2012). Reads the case written by jumpGenerate,
/// runs it to endTime and writes time folders like an OpenFOAM solver.

#include "SolverOutput.hpp"
#include "SolverSettings.hpp"

#include "core/Args.hpp"
#include "core/Error.hpp"
#include "io/case/Time.hpp"
#include "io/case/TimeFolder.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/fields/ParticleFields.hpp"
#include "io/fields/VtkWriter.hpp"
#include "solvers/wcsph/WcsphScheme.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace wcsph;

namespace {

std::atomic<int> stopSignal{0};

extern "C" void onSignal(int sig) { stopSignal.store(sig); }

double peakMemoryMiB() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss / 1024.0; // ru_maxrss is in KiB on Linux
}

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string hms(double seconds) {
    const long s = static_cast<long>(seconds + 0.5);
    std::ostringstream o;
    o << std::setfill('0') << std::setw(2) << s / 3600 << ':' << std::setw(2) << (s / 60) % 60
      << ':' << std::setw(2) << s % 60;
    return o.str();
}

void printCounts(const ParticleSet& ps) {
    std::cout << "particles = " << ps.size() << " (fluid " << ps.count(ParticleKind::fluid)
              << ", wall " << ps.count(ParticleKind::wall) << ", inlet "
              << ps.count(ParticleKind::inlet) << ", outlet " << ps.count(ParticleKind::outlet)
              << ")";
}

int run(Args& args) {
    printBanner(args);
    const auto caseDir = args.caseDir();
    if (args.found("-threads")) {
        const std::string t = args.get("-threads");
        int n = 0;
        try {
            n = std::stoi(t);
        } catch (...) {
            n = 0;
        }
        if (n < 1) {
            throw Error("-threads: expected a positive integer, found '" + t + "'");
        }
        omp_set_num_threads(n);
    }

    std::cout << "Create time\n" << std::endl;
    const auto controlDict = io::Dictionary::read(caseDir / "system" / "controlDict");
    io::Time runTime(caseDir, controlDict, args.found("-latestTime"));
    io::TimeFolder::removeStale(caseDir);

    const solver::Settings settings = solver::readSettings(caseDir, controlDict);
    const solvers::SchemeParams& sp = settings.scheme;

    std::cout << "Reading particles from " << runTime.startName() << "/particles" << std::endl;
    ParticleSet ps = io::readParticles(runTime.startPath() / "particles");
    if (ps.count(ParticleKind::fluid) == 0) {
        throw Error((runTime.startPath() / "particles" / "kind").string() +
                    ": no fluid particles in the case");
    }
    boundaries::OpenBoundaries open(settings.open);
    solver::readBufferState(runTime.startPath(), ps, open);

    std::cout << "    ";
    printCounts(ps);
    std::cout << "\n    kernel " << (sp.kernel == kernels::KernelType::wendlandC2
                                         ? kernels::WendlandC2::name
                                         : kernels::RenormalisedGaussian::name)
              << ", dx = " << sp.dx << " m, h = " << sp.h << " m, c0 = " << sp.eos.c0
              << " m/s, alpha = " << sp.alpha << " (nu_art = " << sp.alpha * sp.h * sp.eos.c0 / 8
              << " m2/s), CFL = " << sp.cfl << "\n    density diffusion "
              << (sp.diffusion == sph::DensityDiffusion::none ? "none"
                  : sp.diffusion == sph::DensityDiffusion::fourtakas ? "fourtakas"
                                                                     : "molteniColagrossi")
              << " (delta = " << sp.delta << "), walls "
              << (sp.slip == boundaries::WallSlip::freeSlip ? "free slip" : "no slip")
              << (sp.singleFields ? ", fields U rho p in single precision" : "")
              << ", threads " << omp_get_max_threads() << "\n";
    if (open.params().inflow.active) {
        std::cout << "    inflow buffer: U1 = " << open.params().inflow.velocity
                  << " m/s, h1 = " << open.params().inflow.depth << " m\n";
    }
    if (open.params().outflow.active) {
        std::cout << "    outflow buffer: U2 = " << open.params().outflow.velocity
                  << " m/s, level " << open.params().outflow.depth << " m\n";
    }

    solvers::WcsphScheme scheme(sp, ps, &open);

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);

    std::cout << "\nStarting time loop\n" << std::endl;
    const auto wall0 = std::chrono::steady_clock::now();
    auto wallSince = [&]() {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    };
    const double cpu0 = cpuSeconds();
    const Scalar tStart = runTime.value();
    double lastProgress = 0;
    double ioSeconds = 0;
    Label steps = 0;
    Scalar dtMin = 1e300, dtMax = 0;

    while (runTime.running()) {
        if (const int sig = stopSignal.load()) {
            std::cout << "\n--> wcsph: caught signal " << sig
                      << ", writing the current time and stopping" << std::endl;
            runTime.requestWriteNow();
            stopSignal.store(0);
        }
        const auto diverged = [&](const DivergenceError& e) {
            const auto dir = solver::writeFailedState(runTime, ps, e.what());
            return DivergenceError(std::string("run diverged ") + e.what() +
                                   "\n    the failing state is in " + dir.string() +
                                   "\n    the last good time folder is kept");
        };
        Scalar dt = 0;
        try {
            dt = scheme.stableDeltaT(runTime.value());
        } catch (const DivergenceError& e) {
            throw diverged(e);
        }
        dt = runTime.adjustDeltaT(dt);
        scheme.step(dt);
        runTime.advance(dt);
        ++steps;
        dtMin = std::min(dtMin, dt);
        dtMax = std::max(dtMax, dt);

        const double wall = wallSince();
        if (wall - lastProgress > 10.0) {
            lastProgress = wall;
            const double done = (runTime.value() - tStart) / (runTime.endTime() - tStart);
            const double eta = done > 0 ? wall * (1 - done) / done : 0;
            std::cout << "    progress: t = " << runTime.value() << " (" << std::fixed
                      << std::setprecision(1) << 100 * done << " %)" << std::defaultfloat
                      << std::setprecision(6) << ", deltaT = " << dt << ", "
                      << std::setprecision(3) << scheme.particleSteps() / wall
                      << " particle-steps/s, estimated time left " << hms(eta)
                      << std::setprecision(6) << std::endl;
        }
        if (runTime.writeTime()) {
            // The scheme checks the walls every wallCheckInterval steps; a written state must
            // never hold a fluid particle behind a wall, so check once more here.
            try {
                scheme.checkWalls(runTime.value());
            } catch (const DivergenceError& e) {
                throw diverged(e);
            }
            const double t0 = wallSince();
            solver::writeTimeFolder(runTime, ps, open);
            runTime.purge();
            if (settings.writeVTK) {
                io::writeVtkTime(caseDir, ps, runTime.value(), runTime.timeIndex());
            }
            ioSeconds += wallSince() - t0;
            std::cout << "Time = " << runTime.timeName() << "\n    deltaT = " << dt << "  ";
            printCounts(ps);
            std::cout << "  steps = " << runTime.timeIndex() << "\n    ExecutionTime = "
                      << std::setprecision(4) << cpuSeconds() - cpu0
                      << " s  ClockTime = " << static_cast<long>(wallSince() + 0.5) << " s"
                      << std::setprecision(6) << "\n" << std::endl;
        }
    }

    const double wall = wallSince();
    const auto& tm = scheme.timers();
    const double other = std::max(0.0, wall - tm.neighbours - tm.forces - tm.boundaries -
                                           tm.integration - ioSeconds);
    auto share = [&](double t) {
        std::ostringstream o;
        o << std::fixed << std::setprecision(1) << (wall > 0 ? 100 * t / wall : 0) << " %";
        return o.str();
    };
    std::cout << "Summary\n"
              << "    steps " << steps << ", deltaT min " << dtMin << " max " << dtMax << "\n"
              << "    wall time " << std::setprecision(4) << wall << " s, "
              << std::setprecision(3) << scheme.particleSteps() / std::max(wall, 1e-9)
              << " particle-steps/s, " << scheme.interactions() / std::max(wall, 1e-9)
              << " neighbour interactions/s (" << omp_get_max_threads() << " threads)\n"
              << "    time shares: neighbour search " << share(tm.neighbours) << ", forces "
              << share(tm.forces) << ", boundaries " << share(tm.boundaries)
              << ", integration " << share(tm.integration) << ", I/O " << share(ioSeconds)
              << ", other " << share(other) << "\n"
              << "    peak memory " << std::setprecision(4) << peakMemoryMiB() << " MiB ("
              << std::setprecision(4) << peakMemoryMiB() * 1048576.0 / std::max<std::size_t>(ps.size(), 1)
              << " bytes/particle)\n";
    if (open.active()) {
        const auto& c = open.counters();
        std::cout << "    buffers: entered " << c.entered << ", to outlet " << c.toOutlet
                  << ", removed " << c.removed << ", backflow " << c.backflow << "\n";
    }
    std::cout << "\nEnd\n" << std::endl;
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    Args args(argc, argv, "wcsphFoam",
              "Weakly-compressible SPH solver for free-surface channel flow: fixed ghost walls,"
              " inflow/outflow buffers, delta-SPH density diffusion, symplectic time stepping.");
    args.addBool("-latestTime", "start from the latest time folder (overrides startFrom)");
    args.addOption("-threads", "N", "number of OpenMP threads (default: OMP_NUM_THREADS)");
    args.parse();
    try {
        return run(args);
    } catch (const Error& e) {
        std::cout << std::flush;
        std::cerr << "\n--> wcsph FATAL ERROR:\n    " << e.what() << "\n\nwcsph exiting\n";
        return 1;
    } catch (const std::exception& e) {
        std::cout << std::flush;
        std::cerr << "\n--> wcsph FATAL ERROR (internal):\n    " << e.what()
                  << "\n\nwcsph exiting\n";
        return 2;
    }
}
