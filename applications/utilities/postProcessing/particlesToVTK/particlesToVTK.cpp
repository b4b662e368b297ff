/// \file particlesToVTK.cpp
/// \brief Convert the particles of a case's time folders to ParaView files:
/// VTK/particles_<index>.vtp per time and the collection VTK/particles.pvd.
///
/// The index is the time index from <time>/uniform/time (as foamToVTK names its files);
/// folders without uniform/time (0/, hand-made ones) get their position in the list of
/// times, and if that would give two times one file, every time uses its position.

#include "core/Application.hpp"
#include "core/Error.hpp"
#include "io/case/Time.hpp"
#include "io/fields/ParticleFields.hpp"
#include "io/fields/VtkWriter.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <set>

namespace fs = std::filesystem;
using namespace wcsph;

namespace {

const char* const description =
    "Write the particles of each selected time folder as XML VTK PolyData "
    "(VTK/particles_<index>.vtp,\nappended binary, one vertex per particle) and the "
    "collection VTK/particles.pvd for ParaView.";

struct TimeEntry {
    double value; ///< exact value (uniform/time) or the folder name's value
    std::string name;
    Label index;
};

/// Every time folder of the case with its exact value and file index.
std::vector<TimeEntry> indexTimes(const fs::path& caseDir,
                                  const std::vector<std::pair<double, std::string>>& times) {
    std::vector<TimeEntry> out;
    std::set<Label> used;
    bool unique = true;
    for (std::size_t i = 0; i < times.size(); ++i) {
        TimeEntry e{times[i].first, times[i].second, static_cast<Label>(i)};
        io::TimeState s;
        if (io::Time::readUniformTime(caseDir / e.name, s)) {
            e.value = s.value;
            e.index = s.index;
        }
        unique = used.insert(e.index).second && unique;
        out.push_back(e);
    }
    if (!unique) {
        for (std::size_t i = 0; i < out.size(); ++i) {
            out[i].index = static_cast<Label>(i);
        }
    }
    return out;
}

int convert(const Args& args) {
    const fs::path caseDir = args.casePath();
    if (!fs::is_directory(caseDir)) {
        throw Error(caseDir.string() + ": no such case directory");
    }
    const auto all = io::Time::listTimes(caseDir);
    const auto selected = args.selectTimes(all);
    if (selected.empty()) {
        throw Error("no time folders selected in case " + caseDir.string() +
                    (all.empty() ? " (it has none)" : ""));
    }
    const auto entries = indexTimes(caseDir, all);
    // Read every selected time once before writing anything: a broken field file in any
    // of them stops the conversion with the case untouched (no VTK/ with half the times).
    // Reading is cheap next to writing the .vtp files.
    for (const auto& [value, name] : selected) {
        const fs::path particles = caseDir / name / "particles";
        if (fs::is_directory(particles)) {
            (void)io::readParticles(particles);
        }
    }
    const fs::path vtkDir = caseDir / "VTK";
    const std::string vtkName = caseFile(caseDir, "VTK").string();
    {
        // Before anything is written: VTK/ must be a folder (or absent) in a writable case.
        std::error_code ec;
        const auto st = fs::symlink_status(vtkDir, ec);
        if (st.type() != fs::file_type::not_found && !fs::is_directory(fs::status(vtkDir, ec))) {
            throw Error(vtkName + ": exists and is not a directory; move it away to convert");
        }
        const fs::path where = fs::is_directory(vtkDir) ? vtkDir : caseDir;
        if (::access(where.c_str(), W_OK | X_OK) != 0) {
            throw Error("cannot write " + vtkName + "/: " + std::strerror(errno) +
                        (where == caseDir ? " (the case folder is read-only)"
                                          : " (the VTK folder is read-only)"));
        }
    }
    io::PvdCollection pvd(vtkDir / "particles.pvd");

    std::size_t written = 0;
    for (const auto& [value, name] : selected) {
        const auto it = std::find_if(entries.begin(), entries.end(),
                                     [&](const TimeEntry& e) { return e.name == name; });
        const fs::path particles = caseDir / name / "particles";
        std::cout << "Time = " << name << "\n";
        if (!fs::is_directory(particles)) {
            std::cout << "    no particles/ folder: skipped\n\n";
            continue;
        }
        const ParticleSet ps = io::readParticles(particles);
        std::error_code mk;
        fs::create_directories(vtkDir, mk); // only now: a case with bad input gets nothing
        if (mk) {
            throw Error("cannot write " + vtkName + "/: " + mk.message());
        }
        const std::string file = io::vtpFileName(it->index);
        io::writeVtp(vtkDir / file, ps, it->value);
        pvd.add(it->value, file);
        pvd.write(); // after each time, so that an interrupted conversion leaves a valid .pvd
        ++written;
        std::cout << "    particles: " << ps.size() << " -> VTK/" << file << "\n\n";
    }
    if (written == 0) {
        throw Error("no particles/ folder in the selected times of case " + caseDir.string());
    }
    std::cout << "Wrote " << written << " time(s); open VTK/particles.pvd in ParaView\n\nEnd\n"
              << std::endl;
    return exitSuccess;
}

} // namespace

int main(int argc, char** argv) {
    Application app(argc, argv, "particlesToVTK", description);
    app.args().addTimeOptions();
    return app.run(convert);
}
