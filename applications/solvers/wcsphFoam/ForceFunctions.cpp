#include "ForceFunctions.hpp"

#include "core/Error.hpp"
#include "io/case/TimeFolder.hpp"
#include "io/dictionary/DictionaryChecks.hpp"
#include "solvers/wcsph/PairLoops.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace wcsph::solver {

namespace fs = std::filesystem;
using io::showValue;

enum class SampleControl { timeStep, writeTime, runTime };

struct ForceFunctions::Function {
    std::string name;
    std::vector<int> patches; ///< indices into patches_
    SampleControl control = SampleControl::timeStep;
    double interval = 1;      ///< steps or seconds
    double nextTime = 0;      ///< runTime control: the next sample time [s]
    fs::path file;
    std::ofstream out;
};

std::vector<WallPatch> readWallPatches(const io::Dictionary& props) {
    std::vector<WallPatch> out;
    if (!props.isDict("patches")) {
        out.push_back({"walls", 0, std::numeric_limits<Label>::max()});
        return out;
    }
    const io::Dictionary& d = props.subDict("patches");
    for (const std::string& name : d.keys()) {
        const io::Dictionary& p = d.subDict(name);
        WallPatch w{name, p.get<Label>("firstId"), p.get<Label>("count")};
        if (w.first < 0 || w.count < 0) {
            throw p.error("count", "firstId and count must not be negative");
        }
        out.push_back(w);
    }
    std::sort(out.begin(), out.end(),
              [](const WallPatch& a, const WallPatch& b) { return a.first < b.first; });
    return out;
}

namespace {

/// The rows of an older force.dat before 'start' (its header kept); whether any data is left.
bool truncateFrom(const fs::path& file, double start) {
    std::ifstream in(file);
    std::string line, kept;
    bool data = false;
    while (std::getline(in, line)) {
        if (!line.empty() && line[0] != '#') {
            std::istringstream ls(line);
            double t = 0;
            if ((ls >> t) && t >= start - 1e-12 * std::max(1.0, std::abs(start))) {
                continue;
            }
            data = true;
        }
        kept.append(line).append("\n");
    }
    in.close();
    io::writeFileAtomic(file, kept);
    return data;
}

} // namespace

ForceFunctions::ForceFunctions(const io::Dictionary& controlDict,
                               const std::vector<WallPatch>& patches, const fs::path& casePath,
                               const io::Time& runTime, bool writer)
    : patches_(patches), writer_(writer), startIndex_(runTime.timeIndex()) {
    if (!controlDict.isDict("functions")) {
        if (controlDict.found("functions")) {
            throw controlDict.error("functions", "expected a sub-dictionary of function objects, "
                                                 "e.g. functions { f { type forces; patches "
                                                 "(bed); } }");
        }
        return;
    }
    const io::Dictionary& fns = controlDict.subDict("functions");
    for (const std::string& name : fns.keys()) {
        if (!fns.isDict(name)) {
            continue; // #includeFunc lines and the like: not ours
        }
        const io::Dictionary& d = fns.subDict(name);
        const std::string type = d.getOrDefault("type", "");
        if (type != "forces") {
            ignored_.push_back(name + " (type " + (type.empty() ? "not given" : type) + ")");
            continue;
        }
        d.checkKeys({"type", "libs", "patches", "writeControl", "writeInterval", "log", "rho",
                     "rhoInf", "CofR", "enabled", "executeControl", "executeInterval"});
        if (!d.getOrDefault<bool>("enabled", true)) {
            ignored_.push_back(name + " (enabled false)");
            continue;
        }
        auto f = std::make_unique<Function>();
        f->name = name;
        if (name.find('/') != std::string::npos || name == "." || name == "..") {
            throw fns.error(name, "a function's name is a folder name under postProcessing/");
        }
        const auto wanted = d.get<std::vector<std::string>>("patches");
        if (wanted.empty()) {
            throw d.error("patches", "name at least one patch");
        }
        std::string known;
        for (const WallPatch& p : patches_) {
            known.append(known.empty() ? "" : " ").append(p.name);
        }
        for (const std::string& w : wanted) {
            const auto it = std::find_if(patches_.begin(), patches_.end(),
                                         [&](const WallPatch& p) { return p.name == w; });
            if (it == patches_.end()) {
                throw d.error("patches", "unknown patch '" + w + "': the case has (" + known +
                                             ") (constant/particleProperties)");
            }
            const int index = static_cast<int>(it - patches_.begin());
            if (std::find(f->patches.begin(), f->patches.end(), index) != f->patches.end()) {
                throw d.error("patches", "patch '" + w + "' is listed twice (its force would "
                                                         "be counted twice)");
            }
            f->patches.push_back(index);
        }
        const std::string control = d.getOrDefault("writeControl", "timeStep");
        if (control == "timeStep") {
            f->control = SampleControl::timeStep;
        } else if (control == "writeTime" || control == "outputTime") {
            f->control = SampleControl::writeTime;
        } else if (control == "runTime" || control == "adjustableRunTime") {
            f->control = SampleControl::runTime;
        } else {
            throw d.error("writeControl", "unknown writeControl '" + control +
                                              "': choose timeStep, writeTime, runTime or "
                                              "adjustableRunTime");
        }
        f->interval = d.found("writeInterval") ? d.get<double>("writeInterval") : 1.0;
        if (!(f->interval > 0) || !std::isfinite(f->interval) ||
            (f->control == SampleControl::timeStep && f->interval != std::floor(f->interval))) {
            throw d.error("writeInterval", f->control == SampleControl::timeStep
                                               ? "a whole number of steps, 1 or more"
                                               : "a positive time [s]");
        }
        f->nextTime = runTime.value();
        if (writer_) {
            const fs::path dir = casePath / "postProcessing" / name;
            std::error_code ec;
            // Older starts: their rows from this start on are dropped (no time twice).
            for (const auto& [t, folder] : io::Time::listTimes(dir)) {
                const fs::path old = dir / folder / "force.dat";
                if (folder == runTime.startName() || !fs::exists(old)) {
                    continue;
                }
                if (!truncateFrom(old, runTime.value()) && t >= runTime.value()) {
                    fs::remove_all(dir / folder, ec);
                }
            }
            fs::create_directories(dir / runTime.startName());
            f->file = dir / runTime.startName() / "force.dat";
            f->out.open(f->file, std::ios::trunc);
            if (!f->out) {
                throw Error(f->file.string() + ": cannot write");
            }
            f->out << "# Forces on (";
            for (std::size_t k = 0; k < wanted.size(); ++k) {
                f->out << (k ? " " : "") << wanted[k];
            }
            f->out << ") per metre of width [N/m]: the reaction of the fluid-ghost pair forces "
                      "(doc/forces.md)\n"
                   << "# Time total_x total_y total_z pressure_x pressure_y pressure_z viscous_x "
                      "viscous_y viscous_z\n";
            f->out.flush();
        }
        functions_.push_back(std::move(f));
    }
}

ForceFunctions::~ForceFunctions() = default;

void ForceFunctions::printSetup(std::ostream& os) const {
    for (const auto& f : functions_) {
        os << "    function " << f->name << ": forces on (";
        for (std::size_t k = 0; k < f->patches.size(); ++k) {
            os << (k ? " " : "") << patches_[static_cast<std::size_t>(f->patches[k])].name;
        }
        os << ") every ";
        switch (f->control) {
        case SampleControl::timeStep:
            os << f->interval << " step" << (f->interval == 1 ? "" : "s");
            break;
        case SampleControl::writeTime:
            os << "write time";
            break;
        case SampleControl::runTime:
            os << f->interval << " s";
            break;
        }
        os << " -> postProcessing/" << f->name << "/" << f->file.parent_path().filename().string()
           << "/force.dat\n";
    }
    for (const auto& n : ignored_) {
        os << "--> wcsph Warning : function " << n << " is not a function wcsphFoam runs: ignored\n";
    }
}

int ForceFunctions::patchOf(Label id) const {
    // The last patch starting at or before id, if id lies within it.
    auto it = std::upper_bound(patches_.begin(), patches_.end(), id,
                               [](Label v, const WallPatch& p) { return v < p.first; });
    if (it == patches_.begin()) {
        return -1;
    }
    --it;
    return id - it->first < it->count ? static_cast<int>(it - patches_.begin()) : -1;
}

void ForceFunctions::sample(const io::Time& runTime, solvers::WcsphScheme& scheme,
                            bool justWrote) {
    const double t = runTime.value();
    std::vector<Function*> due;
    for (const auto& f : functions_) {
        bool now = false;
        switch (f->control) {
        case SampleControl::timeStep:
            now = (runTime.timeIndex() - startIndex_) % static_cast<Label>(f->interval) == 0;
            break;
        case SampleControl::writeTime:
            now = justWrote || runTime.timeIndex() == startIndex_;
            break;
        case SampleControl::runTime:
            now = t >= f->nextTime - 1e-9 * f->interval;
            if (now) {
                f->nextTime = (std::floor(t / f->interval + 1e-9) + 1) * f->interval;
            }
            break;
        }
        if (now) {
            due.push_back(f.get());
        }
    }
    if (due.empty()) {
        return;
    }
    const std::vector<solvers::PatchForce> forces =
        scheme.wallForces([this](Label id) { return patchOf(id); },
                          static_cast<int>(patches_.size()));
    if (!writer_) {
        return;
    }
    for (Function* f : due) {
        Vector2 p = Vector2::Zero(), v = Vector2::Zero();
        for (int k : f->patches) {
            p += forces[static_cast<std::size_t>(k)].pressure;
            v += forces[static_cast<std::size_t>(k)].viscous;
        }
        const Vector2 total = p + v;
        f->out << std::setprecision(10) << t << std::setprecision(8) << ' ' << total.x() << ' '
               << total.y() << " 0 " << p.x() << ' ' << p.y() << " 0 " << v.x() << ' ' << v.y()
               << " 0\n";
        f->out.flush();
    }
}

} // namespace wcsph::solver
