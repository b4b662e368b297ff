/// decomposePar: split one time of a case into processorN/ folders, one per subdomain of
/// system/decomposeParDict, for wcsphFoam -parallel (method simple: slabs along the flume,
/// cut at equal particle counts).
///
///   decomposePar [-case DIR] [-latestTime | -time T] [-force]
///
/// Each processorN/ gets the decomposition it belongs to (processorN/decomposition) and the
/// time folder with the particles of its slab, uniform/time and uniform/buffers (the buffer
/// counters on processor 0, which owns the inflow; the id counter on every processor).
/// processorN/ folders are written whole or not at all (a temporary folder renamed at the
/// end); existing ones are kept unless -force.

#include "SolverSettings.hpp"

#include "core/Application.hpp"
#include "core/CaseLock.hpp"
#include "core/Error.hpp"
#include "io/case/Time.hpp"
#include "io/case/TimeFolder.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/fields/ParticleFields.hpp"
#include "parallel/Decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;
using namespace wcsph;

namespace {

const char* const description =
    "Decompose a case for wcsphFoam -parallel: the particles of one time folder are split "
    "into\nslabs along x at equal particle counts (system/decomposeParDict: "
    "numberOfSubdomains,\nmethod simple), written to processor<N>/<time>.";

struct DecomposeDict {
    int processors = 1;
    std::vector<Scalar> cuts; ///< given by the user (else at equal counts)
    std::unique_ptr<io::Dictionary> dict;
};

DecomposeDict readDecomposeDict(const fs::path& caseDir) {
    const auto d = io::Dictionary::read(caseFile(caseDir, "system/decomposeParDict"));
    d.checkKeys({"numberOfSubdomains", "method", "simpleCoeffs", "coeffs", "cuts",
                 "rebalanceInterval", "maxImbalance"});
    DecomposeDict out;
    out.processors = d.get<int>("numberOfSubdomains");
    if (out.processors < 1 || out.processors > 4096) {
        throw d.error("numberOfSubdomains", "expected 1 .. 4096, found " +
                                                std::to_string(out.processors));
    }
    const std::string method = d.getOrDefault<std::string>("method", "simple");
    if (method != "simple") {
        throw d.error("method", "'" + method + "' is not supported: the flume is cut into "
                                               "slabs along x (method simple)");
    }
    for (const char* coeffs : {"simpleCoeffs", "coeffs"}) {
        if (!d.found(coeffs)) {
            continue;
        }
        const auto& c = d.subDict(coeffs);
        c.checkKeys({"n", "delta", "order"});
        if (c.found("n")) {
            const auto n = c.get<std::vector<int>>("n");
            if (n.size() != 3 || n[0] != out.processors || n[1] != 1 || n[2] != 1) {
                throw c.error("n", "slabs along x only: expected (" +
                                       std::to_string(out.processors) + " 1 1)");
            }
        }
    }
    if (d.found("cuts")) {
        out.cuts = d.get<std::vector<Scalar>>("cuts");
        if (out.cuts.size() != static_cast<std::size_t>(out.processors - 1)) {
            throw d.error("cuts", std::to_string(out.cuts.size()) + " cuts for " +
                                      std::to_string(out.processors) +
                                      " subdomains: expected " +
                                      std::to_string(out.processors - 1));
        }
    }
    (void)parallel::readRebalancing(d); // checked here, used by wcsphFoam -parallel
    out.dict = std::make_unique<io::Dictionary>(d);
    return out;
}

/// Processor 0 keeps the counters (it owns the inflow, and the sum over processors must give
/// the case's totals back); the others start them at 0. The id counter is everywhere: only
/// processor 0 creates particles.
std::string buffersFor(const fs::path& file, int processor) {
    parallel::BufferState b = parallel::BufferState::read(file);
    if (processor != 0) {
        parallel::BufferState zero;
        zero.nextId = b.nextId;
        b = zero;
    }
    return b.text();
}

int decompose(const Args& args) {
    const fs::path caseDir = args.casePath();
    if (!fs::is_directory(caseDir)) {
        throw Error(caseDir.string() + ": no such case directory");
    }
    const CaseLock lock(caseDir, "decomposePar");
    const DecomposeDict dd = readDecomposeDict(caseDir);
    const auto controlDict = io::Dictionary::read(caseFile(caseDir, "system/controlDict"));
    const solver::Settings settings = solver::readSettings(caseDir, controlDict);

    // The time: -time T, -latestTime, or the controlDict's start time.
    std::string timeName;
    const auto all = io::Time::listTimes(caseDir);
    if (args.found("-time") || args.found("-latestTime")) {
        const auto sel = args.selectTimes(all);
        if (sel.empty()) {
            throw Error("no time folder of case " + caseDir.string() + " matches the selection");
        }
        timeName = sel.back().second;
    } else {
        // The time the solver would start from (startFrom in the controlDict).
        const io::TimeControls controls(controlDict);
        if (all.empty()) {
            throw Error("case " + caseDir.string() + " has no time folder (run jumpGenerate first)");
        }
        switch (controls.startFrom()) {
        case io::StartFrom::latestTime:
            timeName = all.back().second;
            break;
        case io::StartFrom::firstTime:
            timeName = all.front().second;
            break;
        case io::StartFrom::startTime:
            for (const auto& [v, n] : all) {
                if (std::abs(v - controls.startTime()) <= 1e-12 * std::max(1.0, std::abs(v))) {
                    timeName = n;
                }
            }
            if (timeName.empty()) {
                throw Error("case " + caseDir.string() + " has no time folder for startTime " +
                            std::to_string(controls.startTime()) +
                            " (system/controlDict); use -time or -latestTime");
            }
            break;
        }
    }
    const fs::path particlesDir = caseDir / timeName / "particles";
    const ParticleSet ps = io::readParticles(particlesDir);

    const auto existing = parallel::processorFolders(caseDir);
    if (!existing.empty()) {
        if (!args.found("-force")) {
            throw Error("case " + caseDir.string() + " is already decomposed (" +
                        std::to_string(existing.size()) +
                        " processor folders): use -force to replace them, or reconstructPar "
                        "first to keep their times");
        }
    }

    const solver::CutLimits limits = solver::cutLimits(settings);
    const Scalar halo = limits.halo, minCut = limits.minCut, maxCut = limits.maxCut;
    std::vector<Scalar> x(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
        x[i] = ps.position[i].x();
    }
    parallel::Decomposition d;
    if (dd.cuts.empty()) {
        d = parallel::cutAtEqualCounts(x, dd.processors, minCut, maxCut, halo);
    } else {
        d.processors = dd.processors;
        d.cuts = dd.cuts;
        d.particles = static_cast<Label>(ps.size());
        try {
            parallel::checkCuts(d, minCut, maxCut, halo);
        } catch (const Error& e) {
            throw dd.dict->error("cuts", e.what());
        }
    }
    d.time = timeName;

    std::cout << "Decomposing time " << timeName << " of " << ps.size() << " particles into "
              << d.processors << " slabs (method simple, halo width " << halo << " m)\n"
              << "    cuts allowed from x = " << std::setprecision(10) << minCut << " m to x = "
              << maxCut << " m (the buffers whole on the first and last processors)\n\n"
              << std::setprecision(6);
    // Everything is written into hidden temporaries first; only then are old folders
    // removed and the new ones put in place.
    std::vector<std::unique_ptr<io::TimeFolder>> folders;
    const io::FieldWriteOptions opt =
        io::TimeControls(controlDict).fieldOptions(timeName + "/particles");
    for (int r = 0; r < d.processors; ++r) {
        std::vector<std::uint32_t> mine;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (d.owner(x[i]) == r) {
                mine.push_back(static_cast<std::uint32_t>(i));
            }
        }
        ParticleSet part;
        part.reserve(mine.size());
        for (const std::uint32_t i : mine) {
            part.add(ps.position[i], ps.velocity[i], ps.rho[i], ps.p[i], ps.mass[i], ps.kind[i],
                     ps.id[i], ps.mirror[i]);
        }
        auto tf = std::make_unique<io::TimeFolder>(caseDir, parallel::processorName(r));
        fs::create_directories(tf->path());
        parallel::writeDecomposition(tf->path(), d, r);
        io::writeParticles(tf->path() / timeName / "particles", part, opt);
        const fs::path uniform = caseDir / timeName / "uniform";
        if (fs::exists(uniform / "time")) {
            fs::create_directories(tf->path() / timeName / "uniform");
            fs::copy_file(uniform / "time", tf->path() / timeName / "uniform" / "time");
        }
        if (fs::exists(uniform / "buffers")) {
            fs::create_directories(tf->path() / timeName / "uniform");
            io::writeFileAtomic(tf->path() / timeName / "uniform" / "buffers",
                                buffersFor(uniform / "buffers", r));
        }
        std::cout << "Processor " << r << ": x in [" << d.lo(r) << ", " << d.hi(r) << ") m, "
                  << part.size() << " particles (fluid " << part.count(ParticleKind::fluid)
                  << ", wall " << part.count(ParticleKind::wall) << ", inlet "
                  << part.count(ParticleKind::inlet) << ", outlet "
                  << part.count(ParticleKind::outlet) << ")\n";
        folders.push_back(std::move(tf));
    }
    for (const int r : existing) {
        fs::remove_all(caseDir / parallel::processorName(r));
    }
    for (auto& tf : folders) {
        tf->commit();
    }
    std::cout << "\nEnd\n" << std::endl;
    return exitSuccess;
}

} // namespace

int main(int argc, char** argv) {
    Application app(argc, argv, "decomposePar", description);
    app.args().addTimeOptions();
    app.args().addBool("-force", "replace existing processor folders");
    return app.run(decompose);
}
