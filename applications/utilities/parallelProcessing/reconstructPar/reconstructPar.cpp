/// reconstructPar: merge the times of a decomposed case (processorN/<time>) back into
/// <time>/ of the case, the particles ordered by id, so that jumpSample, particlesToVTK and
/// a serial restart read them as a serial run's.
///
///   reconstructPar [-case DIR] [-latestTime | -time RANGES] [-noZero]
///
/// A time is merged only when every processor of the decomposition holds it (a processor
/// killed while writing leaves it incomplete: it is named and skipped). Times the case
/// already holds are left as they are. The processor folders must be those of one
/// decomposition (processorN/decomposition) with as many folders as it has subdomains.

#include "core/Application.hpp"
#include "core/CaseLock.hpp"
#include "core/Error.hpp"
#include "io/case/Time.hpp"
#include "io/case/TimeFolder.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/fields/ParticleFields.hpp"
#include "parallel/Decomposition.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;
using namespace wcsph;

namespace {

const char* const description =
    "Reconstruct the times of a decomposed case: processor<N>/<time>/particles merged into "
    "<time>/particles\n(ordered by particle id), uniform/time and the buffers' state "
    "(counters summed, the id counter\nthe largest).";

/// Whether processor folder 'dir' holds time 'name' whole: particles/ with every field, and
/// uniform/time (written last by the solver into the temporary it renames).
bool holdsTime(const fs::path& dir, const std::string& name) {
    const fs::path t = dir / name;
    return fs::is_directory(t / "particles") && fs::exists(t / "uniform" / "time");
}

std::string mergedBuffers(const std::vector<fs::path>& files) {
    parallel::BufferState all = parallel::BufferState::read(files.front());
    for (std::size_t k = 1; k < files.size(); ++k) {
        all.merge(parallel::BufferState::read(files[k]));
    }
    return all.text();
}

int reconstruct(const Args& args) {
    const fs::path caseDir = args.casePath();
    if (!fs::is_directory(caseDir)) {
        throw Error(caseDir.string() + ": no such case directory");
    }
    const CaseLock lock(caseDir, "reconstructPar");
    const auto procs = parallel::processorFolders(caseDir);
    if (procs.empty()) {
        throw Error("case " + caseDir.string() + " has no processor folders (run decomposePar "
                    "and wcsphFoam -parallel first)");
    }
    // One decomposition: the folders 0 .. N-1 of it, each saying so.
    const parallel::Decomposition d =
        parallel::readDecomposition(caseDir / parallel::processorName(0), 0);
    if (procs.size() != static_cast<std::size_t>(d.processors) || procs.front() != 0 ||
        procs.back() != d.processors - 1) {
        throw Error("case " + caseDir.string() + " has " + std::to_string(procs.size()) +
                    " processor folders (processor" + std::to_string(procs.front()) +
                    " .. processor" + std::to_string(procs.back()) + ") for the " +
                    std::to_string(d.processors) + " subdomains of " +
                    (caseDir / "processor0" / "decomposition").string());
    }
    for (int r = 1; r < d.processors; ++r) {
        const parallel::Decomposition dr =
            parallel::readDecomposition(caseDir / parallel::processorName(r), r);
        if (dr.signature() != d.signature() || dr.time != d.time) {
            throw Error((caseDir / parallel::processorName(r) / "decomposition").string() +
                        ": from another decomposition than processor0 (cuts or subdomains "
                        "differ): decompose again, or remove the stray folder");
        }
    }
    if (fs::exists(caseFile(caseDir, "system/decomposeParDict"))) {
        const auto dd = io::Dictionary::read(caseFile(caseDir, "system/decomposeParDict"));
        const int n = dd.get<int>("numberOfSubdomains");
        if (n != d.processors) {
            throw dd.error("numberOfSubdomains", std::to_string(n) +
                                                     ", but the processor folders hold a "
                                                     "decomposition into " +
                                                     std::to_string(d.processors));
        }
    }
    const auto controlDict = io::Dictionary::read(caseFile(caseDir, "system/controlDict"));
    const io::TimeControls controls(controlDict);

    // The times of processor0; each must be whole on every processor.
    const fs::path p0 = caseDir / parallel::processorName(0);
    const auto all = io::Time::listTimes(p0);
    const bool latestOnly = args.found("-latestTime") && !args.found("-time");
    std::vector<std::pair<double, std::string>> complete, selected;
    for (const auto& t : all) {
        bool whole = true;
        for (int r = 0; r < d.processors && whole; ++r) {
            whole = holdsTime(caseDir / parallel::processorName(r), t.second);
            if (!whole) {
                std::cout << "Time " << t.second << ": not complete on "
                          << parallel::processorName(r)
                          << " (a processor stopped while writing it?): skipped\n";
            }
        }
        if (whole) {
            complete.push_back(t);
        }
    }
    if (latestOnly) {
        if (!complete.empty()) {
            selected.push_back(complete.back());
        }
    } else {
        selected = args.selectTimes(complete);
    }
    if (selected.empty()) {
        throw Error("no complete time of the processor folders matches the selection");
    }
    std::size_t merged = 0;
    for (const auto& [value, name] : selected) {
        std::cout << "Time = " << name << "\n";
        if (fs::exists(caseDir / name)) {
            std::cout << "    " << name << "/ exists in the case: left as it is\n\n";
            continue;
        }
        ParticleSet all;
        std::vector<fs::path> buffers;
        for (int r = 0; r < d.processors; ++r) {
            const fs::path t = caseDir / parallel::processorName(r) / name;
            const ParticleSet part = io::readParticles(t / "particles");
            for (std::size_t i = 0; i < part.size(); ++i) {
                all.add(part.position[i], part.velocity[i], part.rho[i], part.p[i], part.mass[i],
                        part.kind[i], part.id[i], part.mirror[i]);
            }
            if (fs::exists(t / "uniform" / "buffers")) {
                buffers.push_back(t / "uniform" / "buffers");
            }
        }
        std::vector<std::uint32_t> order(all.size());
        std::iota(order.begin(), order.end(), 0u);
        std::sort(order.begin(), order.end(),
                  [&](std::uint32_t a, std::uint32_t b) { return all.id[a] < all.id[b]; });
        for (std::size_t k = 1; k < order.size(); ++k) {
            if (all.id[order[k]] == all.id[order[k - 1]]) {
                throw Error("time " + name + ": particle id " + std::to_string(all.id[order[k]]) +
                            " is on two processors (the folders do not belong to one run)");
            }
        }
        all.permute(order);
        io::TimeFolder tf(caseDir, name);
        io::writeParticles(tf.path() / "particles", all, controls.fieldOptions(name + "/particles"));
        fs::create_directories(tf.path() / "uniform");
        fs::copy_file(p0 / name / "uniform" / "time", tf.path() / "uniform" / "time");
        if (!buffers.empty()) {
            io::writeFileAtomic(tf.path() / "uniform" / "buffers", mergedBuffers(buffers));
        }
        tf.commit();
        ++merged;
        std::cout << "    " << all.size() << " particles from " << d.processors
                  << " processors\n\n";
    }
    std::cout << "Reconstructed " << merged << " time(s)\n\nEnd\n" << std::endl;
    return exitSuccess;
}

} // namespace

int main(int argc, char** argv) {
    Application app(argc, argv, "reconstructPar", description);
    app.args().addTimeOptions();
    return app.run(reconstruct);
}
