#include "SolverOutput.hpp"

#include "core/Args.hpp"
#include "io/case/TimeFolder.hpp"
#include "io/fields/ParticleFields.hpp"
#include "io/fields/VtkWriter.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <numeric>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace wcsph::solver {

namespace fs = std::filesystem;

namespace {

std::string showNumber(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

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

std::string bufferDict(const boundaries::OpenBoundaries& open) {
    const auto& c = open.counters();
    std::ostringstream s;
    s << std::setprecision(17);
    s << io::foamFileHeader("ascii", "dictionary", "\"uniform\"", "buffers");
    s << "// State of the inflow/outflow buffers, for an exact restart.\n";
    s << "nextId      " << open.nextId() << ";\n";
    s << "entered     " << c.entered << ";\n";
    s << "created     " << c.created << ";\n";
    s << "toOutlet    " << c.toOutlet << ";\n";
    s << "removed     " << c.removed << ";\n";
    s << "backflow    " << c.backflow << ";\n";
    s << "massIn      " << c.massIn << ";\n";
    s << "massOut     " << c.massOut << ";\n";
    if (open.hasTailgate()) {
        s << "outflowVelocity " << open.outflowVelocity() << "; // the tailgate's, now\n";
    }
    if (open.hasVariableInflow()) {
        s << "inflowDepth " << open.inflowDepth() << "; // the variable-height inflow's, now\n";
        s << "inflowVelocity " << open.inflowVelocity() << ";\n";
    }
    return s.str();
}

/// <case>/<timeName>/{particles/, uniform/time, uniform/buffers}, atomically.
void writeTimeFolder(const io::Time& runTime, const ParticleSet& ps,
                     const boundaries::OpenBoundaries& open) {
    const std::string name = runTime.timeName();
    io::TimeFolder tf(runTime.caseDir(), name);
    // Written in id order, not in the cell order the scheme holds: a time folder then reads
    // the same whatever the thread count, the decomposition of a parallel run
    // (reconstructPar merges by id) or the history of the arrays. A restart sorts by cell
    // and id again, so this changes no result.
    std::vector<std::uint32_t> order(ps.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return ps.id[a] < ps.id[b]; });
    ParticleSet byId = ps;
    byId.permute(order);
    io::writeParticles(tf.path() / "particles", byId, runTime.fieldOptions(name + "/particles"));
    runTime.writeUniformTime(tf.path());
    fs::create_directories(tf.path() / "uniform");
    io::writeFileAtomic(tf.path() / "uniform" / "buffers", bufferDict(open));
    tf.commit();
}

/// <case>/failed.<timeName>/ (ascii, full precision) with a README-like 'reason' file.
fs::path writeFailedState(const io::Time& runTime, const ParticleSet& ps,
                          const std::string& reason) {
    const std::string name = "failed." + runTime.timeName();
    io::TimeFolder tf(runTime.caseDir(), name);
    io::FieldWriteOptions opt;
    opt.format = io::WriteFormat::ascii;
    opt.precision = 17;
    opt.location = name + "/particles";
    io::writeParticles(tf.path() / "particles", ps, opt);
    runTime.writeUniformTime(tf.path());
    io::writeFileAtomic(tf.path() / "reason", reason + "\n");
    tf.commit();
    return caseFile(runTime.caseDir(), name);
}

const char* diffusionName(sph::DensityDiffusion d) {
    return d == sph::DensityDiffusion::none        ? "none"
           : d == sph::DensityDiffusion::fourtakas ? "fourtakas"
                                                   : "molteniColagrossi";
}

} // namespace

SolverOutput::SolverOutput(io::Time& runTime, const ParticleSet& ps,
                           const boundaries::OpenBoundaries& open, const Settings& settings)
    : runTime_(runTime), ps_(ps), open_(open), settings_(settings),
      wall0_(std::chrono::steady_clock::now()), cpu0_(cpuSeconds()), tStart_(runTime.value()) {
}

double SolverOutput::wallSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
}

void SolverOutput::printSetup() const {
    const solvers::SchemeParams& sp = settings_.scheme;
    std::cout << "    ";
    printCounts(ps_);
    std::cout << "\n    kernel " << (sp.kernel == kernels::KernelType::wendlandC2
                                         ? kernels::WendlandC2::name
                                         : kernels::RenormalisedGaussian::name)
              << ", dx = " << sp.dx << " m, h = " << sp.h << " m, c0 = " << sp.eos.c0
              << " m/s, alpha = " << sp.alpha << " (nu_art = " << sp.alpha * sp.h * sp.eos.c0 / 8
              << " m2/s), CFL = " << sp.cfl << "\n    density diffusion "
              << diffusionName(sp.diffusion) << " (delta = " << sp.delta << "), walls "
              << (sp.slip == boundaries::WallSlip::freeSlip ? "free slip" : "no slip")
              << (sp.wallSeparation ? " with separation (the walls never pull)" : "")
              << (sp.singleFields ? ", fields U rho p in single precision" : "")
              << (sp.singlePairs ? ", float pair loops" : ", double pair loops")
              << (sp.singlePairs && sp.symmetricPairs ? " (symmetric pairs)" : "")
              << (sp.shifting.active ? ", particle shifting sun2017 (C = " +
                                           showNumber(sp.shifting.coefficient) +
                                           (sp.shifting.wallBand > 0
                                                ? ", within " +
                                                      showNumber(sp.shifting.wallBand) +
                                                      " dx of a wall"
                                                : std::string()) +
                                           ")"
                                     : "")
              << (sp.relaxation.active()
                      ? ", density relaxation to the summation density (time " +
                            showNumber(sp.relaxation.time) + " s, every " +
                            showNumber(sp.relaxation.step()) + " s)"
                      : "")
              << ", threads " << omp_get_max_threads() << "\n";
    if (open_.params().inflow.active) {
        std::cout << "    inflow buffer: U1 = " << open_.params().inflow.velocity
                  << " m/s, h1 = " << open_.params().inflow.depth << " m\n";
        if (open_.hasVariableInflow()) {
            const auto& v = open_.params().variableHeight;
            std::cout << "    variable height: the inflow imposes q = " << v.flowRate
                      << " m2/s; its level follows the water depth over x = " << v.bandStart
                      << " .. " << v.bandEnd << " m\n";
        }
    }
    if (open_.params().outflow.active) {
        std::cout << "    outflow buffer: U2 = " << open_.params().outflow.velocity
                  << " m/s, level " << open_.params().outflow.depth << " m\n";
        if (open_.hasTailgate()) {
            const auto& t = open_.params().tailgate;
            std::cout << "    tailgate: the outflow velocity holds the fluid mass at "
                      << t.targetMass << " kg/m, time scale " << t.timeScale << " s\n";
        }
    }
}

void SolverOutput::startLoop() {
    std::cout << "\nStarting time loop\n" << std::endl;
    wall0_ = std::chrono::steady_clock::now();
    cpu0_ = cpuSeconds();
    tStart_ = runTime_.value();
}

void SolverOutput::printSignal(int sig) const {
    std::cout << "\n--> wcsph: caught signal " << sig
              << ", writing the current time and stopping" << std::endl;
}

void SolverOutput::stepDone(Scalar dt, const solvers::WcsphScheme& scheme) {
    ++steps_;
    dtMin_ = std::min(dtMin_, dt);
    dtMax_ = std::max(dtMax_, dt);
    const double wall = wallSeconds();
    if (wall - lastProgress_ <= 10.0) {
        return;
    }
    lastProgress_ = wall;
    const double done = (runTime_.value() - tStart_) / (runTime_.endTime() - tStart_);
    const double eta = done > 0 ? wall * (1 - done) / done : 0;
    std::cout << "    progress: t = " << runTime_.value() << " (" << std::fixed
              << std::setprecision(1) << 100 * done << " %)" << std::defaultfloat
              << std::setprecision(6) << ", deltaT = " << dt << ", " << std::setprecision(3)
              << scheme.particleSteps() / wall << " particle-steps/s, estimated time left "
              << hms(eta) << std::setprecision(6) << std::endl;
}

void SolverOutput::writeTime(Scalar dt) {
    const double t0 = wallSeconds();
    writeTimeFolder(runTime_, ps_, open_);
    runTime_.purge();
    if (settings_.writeVTK) {
        io::writeVtkTime(runTime_.caseDir(), ps_, runTime_.value(), runTime_.timeIndex());
    }
    ioSeconds_ += wallSeconds() - t0;
    std::cout << "Time = " << runTime_.timeName() << "\n    deltaT = " << dt << "  ";
    printCounts(ps_);
    std::cout << "  steps = " << runTime_.timeIndex() << "\n    ExecutionTime = "
              << std::setprecision(4) << cpuSeconds() - cpu0_
              << " s  ClockTime = " << static_cast<long>(wallSeconds() + 0.5) << " s"
              << std::setprecision(6) << "\n";
    if (open_.hasTailgate()) {
        std::cout << "    tailgate: outflow velocity " << open_.outflowVelocity() << " m/s (U2 "
                  << open_.params().outflow.velocity << " m/s)\n";
    }
    if (open_.hasVariableInflow()) {
        std::cout << "    variable-height inflow: depth " << open_.inflowDepth() << " m, velocity "
                  << open_.inflowVelocity() << " m/s\n";
    }
    std::cout << std::endl;
}

DivergenceError SolverOutput::diverged(const DivergenceError& e) const {
    const fs::path dir = writeFailedState(runTime_, ps_, e.what());
    return DivergenceError(std::string("run diverged ") + e.what() +
                           "\n    the failing state is in " + dir.string() +
                           "\n    the last good time folder is kept");
}

void SolverOutput::printSummary(const solvers::WcsphScheme& scheme) const {
    const double wall = wallSeconds();
    const auto& tm = scheme.timers();
    const double other =
        std::max(0.0, wall - tm.neighbours - tm.forces - tm.boundaries - tm.integration -
                          tm.shifting - tm.relaxation - tm.exchange - ioSeconds_);
    auto share = [&](double t) {
        std::ostringstream o;
        o << std::fixed << std::setprecision(1) << (wall > 0 ? 100 * t / wall : 0) << " %";
        return o.str();
    };
    std::cout << "Summary\n"
              << "    steps " << steps_ << ", deltaT min " << dtMin_ << " max " << dtMax_ << "\n"
              << "    wall time " << std::setprecision(4) << wall << " s, "
              << std::setprecision(3) << scheme.particleSteps() / std::max(wall, 1e-9)
              << " particle-steps/s, " << scheme.interactions() / std::max(wall, 1e-9)
              << " neighbour interactions/s ("
              << (processes_ > 1 ? std::to_string(processes_) + " processes x " : std::string())
              << omp_get_max_threads() << " threads)\n"
              << "    time shares: neighbour search " << share(tm.neighbours) << ", forces "
              << share(tm.forces) << ", boundaries " << share(tm.boundaries) << " (walls "
              << share(tm.walls) << ")"
              << ", integration " << share(tm.integration)
              << (settings_.scheme.shifting.active ? ", shifting " + share(tm.shifting) : "")
              << (settings_.scheme.relaxation.active() ? ", density relaxation " + share(tm.relaxation) : "")
              << (processes_ > 1 ? ", exchange " + share(tm.exchange) : "")
              << ", I/O " << share(ioSeconds_)
              << ", other " << share(other) << "\n"
              << "    peak memory " << std::setprecision(4) << peakMemoryMiB() << " MiB ("
              << std::setprecision(4)
              << peakMemoryMiB() * 1048576.0 / std::max<std::size_t>(ps_.size(), 1)
              << " bytes/particle)\n";
    // The smallest fluid-to-wall distance the wall checks saw (issue 11): the first row of
    // a hydrostatic start is at 0.5 dx; a run whose near-wall layer collapses shows it here.
    if (std::isfinite(scheme.minWallDistance())) {
        std::cout << "    closest fluid particle to a wall: " << std::setprecision(3)
                  << scheme.minWallDistance() << " dx (wall checks every "
                  << settings_.scheme.wallCheckInterval << " steps and at each write)\n"
                  << std::setprecision(6);
    }
    if (open_.active()) {
        const auto& c = open_.counters();
        std::cout << "    buffers: entered " << c.entered << ", to outlet " << c.toOutlet
                  << ", removed " << c.removed << ", backflow " << c.backflow << "\n";
    }
    std::cout << "\nEnd\n" << std::endl;
}

} // namespace wcsph::solver
