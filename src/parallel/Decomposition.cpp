#include "parallel/Decomposition.hpp"

#include "core/Error.hpp"
#include "io/case/TimeFolder.hpp"
#include "io/dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace wcsph::parallel {

namespace fs = std::filesystem;

int Decomposition::owner(Scalar x) const {
    // upper_bound: a particle exactly on a cut belongs to the slab above it.
    return static_cast<int>(std::upper_bound(cuts.begin(), cuts.end(), x) - cuts.begin());
}

Scalar Decomposition::lo(int r) const {
    return r == 0 ? -std::numeric_limits<Scalar>::infinity() : cuts[static_cast<std::size_t>(r - 1)];
}

Scalar Decomposition::hi(int r) const {
    return r == processors - 1 ? std::numeric_limits<Scalar>::infinity()
                               : cuts[static_cast<std::size_t>(r)];
}

std::string Decomposition::signature() const {
    std::ostringstream s;
    s << std::setprecision(17) << processors;
    for (const Scalar c : cuts) {
        s << ' ' << c;
    }
    return s.str();
}

std::string processorName(int r) {
    std::string s = "processor"; // appended, not '+': GCC 12 -O3 warns -Wrestrict falsely
    s.append(std::to_string(r));
    return s;
}

Rebalancing readRebalancing(const io::Dictionary& d) {
    Rebalancing r;
    r.interval = d.getOrDefault<int>("rebalanceInterval", r.interval);
    if (r.interval < 0) {
        throw d.error("rebalanceInterval", "must be 0 (never) or a number of steps");
    }
    r.maxImbalance = d.getOrDefault<double>("maxImbalance", r.maxImbalance);
    if (!(r.maxImbalance >= 0 && r.maxImbalance < 10)) {
        std::ostringstream m;
        m << "expected a fraction in [0, 10), found " << r.maxImbalance;
        throw d.error("maxImbalance", m.str());
    }
    return r;
}

std::vector<int> processorFolders(const fs::path& caseDir) {
    std::vector<int> out;
    for (const auto& e : fs::directory_iterator(caseDir)) {
        const std::string n = e.path().filename().string();
        if (e.is_directory() && n.rfind("processor", 0) == 0 && n.size() > 9 &&
            n.find_first_not_of("0123456789", 9) == std::string::npos) {
            out.push_back(std::stoi(n.substr(9)));
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

BufferState BufferState::read(const fs::path& file) {
    const auto d = io::Dictionary::read(file);
    BufferState b;
    b.nextId = d.get<Label>("nextId");
    b.entered = d.getOrDefault<Label>("entered", 0);
    b.created = d.getOrDefault<Label>("created", 0);
    b.toOutlet = d.getOrDefault<Label>("toOutlet", 0);
    b.removed = d.getOrDefault<Label>("removed", 0);
    b.backflow = d.getOrDefault<Label>("backflow", 0);
    b.massIn = d.get<double>("massIn");
    b.massOut = d.get<double>("massOut");
    b.outflowVelocity = d.getOrDefault<double>("outflowVelocity",
                                               std::numeric_limits<double>::quiet_NaN());
    b.inflowDepth =
        d.getOrDefault<double>("inflowDepth", std::numeric_limits<double>::quiet_NaN());
    b.inflowVelocity =
        d.getOrDefault<double>("inflowVelocity", std::numeric_limits<double>::quiet_NaN());
    return b;
}

std::string BufferState::text() const {
    std::ostringstream s;
    s << std::setprecision(17);
    s << io::foamFileHeader("ascii", "dictionary", "\"uniform\"", "buffers");
    s << "// State of the inflow/outflow buffers, for an exact restart.\n";
    s << "nextId      " << nextId << ";\n";
    s << "entered     " << entered << ";\n";
    s << "created     " << created << ";\n";
    s << "toOutlet    " << toOutlet << ";\n";
    s << "removed     " << removed << ";\n";
    s << "backflow    " << backflow << ";\n";
    s << "massIn      " << massIn << ";\n";
    s << "massOut     " << massOut << ";\n";
    if (std::isfinite(outflowVelocity)) {
        s << "outflowVelocity " << outflowVelocity << "; // the tailgate's, now\n";
    }
    if (std::isfinite(inflowDepth)) {
        s << "inflowDepth " << inflowDepth << "; // the variable-height inflow's, now\n";
        s << "inflowVelocity " << inflowVelocity << ";\n";
    }
    return s.str();
}

void BufferState::merge(const BufferState& o) {
    nextId = std::max(nextId, o.nextId);
    entered += o.entered;
    created += o.created;
    toOutlet += o.toOutlet;
    removed += o.removed;
    backflow += o.backflow;
    massIn += o.massIn;
    massOut += o.massOut;
    if (!std::isfinite(outflowVelocity)) {
        outflowVelocity = o.outflowVelocity;
    }
    if (!std::isfinite(inflowDepth)) {
        inflowDepth = o.inflowDepth;
        inflowVelocity = o.inflowVelocity;
    }
}

Decomposition cutAtEqualCounts(const std::vector<Scalar>& x, int processors, Scalar minCut,
                               Scalar maxCut, Scalar minWidth) {
    if (processors < 1) {
        throw Error("numberOfSubdomains must be at least 1");
    }
    Decomposition d;
    d.processors = processors;
    d.particles = static_cast<Label>(x.size());
    if (processors == 1) {
        return d;
    }
    if (x.size() < static_cast<std::size_t>(processors)) {
        std::ostringstream m;
        m << "cannot split " << x.size() << " particles over " << processors << " processors";
        throw Error(m.str());
    }
    std::vector<Scalar> s = x;
    std::sort(s.begin(), s.end());
    const std::size_t n = s.size();
    for (int k = 1; k < processors; ++k) {
        const std::size_t i = k * n / static_cast<std::size_t>(processors);
        d.cuts.push_back(0.5 * (s[i - 1] + s[i]));
    }
    fitCuts(d.cuts, minCut, maxCut, minWidth);
    try {
        checkCuts(d, minCut, maxCut, minWidth);
    } catch (const Error& e) {
        std::ostringstream m;
        m << "cannot cut the flume into " << processors << " slabs at equal particle counts: "
          << e.what() << "; use fewer subdomains";
        throw Error(m.str());
    }
    return d;
}

void fitCuts(std::vector<Scalar>& cuts, Scalar minCut, Scalar maxCut, Scalar minWidth) {
    for (auto& c : cuts) {
        c = std::clamp(c, minCut, maxCut);
    }
    // Every slab at least minWidth wide: forward from the first cut, then back from the last.
    for (std::size_t k = 1; k < cuts.size(); ++k) {
        cuts[k] = std::max(cuts[k], cuts[k - 1] + minWidth);
    }
    if (!cuts.empty() && cuts.back() > maxCut) {
        cuts.back() = maxCut;
        for (std::size_t k = cuts.size() - 1; k-- > 0;) {
            cuts[k] = std::min(cuts[k], cuts[k + 1] - minWidth);
        }
    }
}

void checkCuts(const Decomposition& d, Scalar minCut, Scalar maxCut, Scalar minWidth) {
    for (std::size_t k = 0; k < d.cuts.size(); ++k) {
        std::ostringstream m;
        const Scalar c = d.cuts[k];
        if (!std::isfinite(c)) {
            m << "cut " << k + 1 << " is not a number";
        } else if (c < minCut) {
            m << "cut " << k + 1 << " at x = " << c << " m lies upstream of x = " << minCut
              << " m: the inflow buffer must stay whole on the first processor";
        } else if (c > maxCut) {
            m << "cut " << k + 1 << " at x = " << c << " m lies downstream of x = " << maxCut
              << " m: the outflow buffer and its halo must stay on the last processor";
        } else if (k > 0 && c - d.cuts[k - 1] < minWidth) {
            m << "the slab between cuts " << k << " and " << k + 1 << " is "
              << c - d.cuts[k - 1] << " m wide, less than the halo width " << minWidth << " m";
        }
        if (!m.str().empty()) {
            throw Error(m.str());
        }
    }
}

void writeDecomposition(const fs::path& processorDir, const Decomposition& d, int processor) {
    std::ostringstream s;
    s << std::setprecision(17);
    std::string location = "\"";
    location.append(processorName(processor)).append("\"");
    s << io::foamFileHeader("ascii", "dictionary", location,
                            "decomposition");
    s << "// Written by decomposePar: the slab of this processor folder. wcsphFoam -parallel and\n"
         "// reconstructPar refuse folders whose decompositions differ.\n";
    s << "numberOfSubdomains " << d.processors << ";\n";
    s << "processor       " << processor << ";\n";
    s << "method          simple;\n";
    s << "cuts            (";
    for (std::size_t k = 0; k < d.cuts.size(); ++k) {
        s << (k ? " " : "") << d.cuts[k];
    }
    s << ");\n";
    s << "time            " << d.time << ";\n";
    s << "particles       " << d.particles << ";\n";
    io::writeFileAtomic(processorDir / "decomposition", s.str());
}

Decomposition readDecomposition(const fs::path& processorDir, int processor) {
    const fs::path file = processorDir / "decomposition";
    if (!fs::exists(file)) {
        throw InputError(file.string(), 0, "",
                         "missing (this folder was not written by decomposePar; run "
                         "decomposePar again)");
    }
    const auto dict = io::Dictionary::read(file);
    dict.checkKeys({"numberOfSubdomains", "processor", "method", "cuts", "time", "particles"});
    Decomposition d;
    d.processors = dict.get<int>("numberOfSubdomains");
    if (d.processors < 1) {
        throw dict.error("numberOfSubdomains", "must be at least 1");
    }
    const int p = dict.get<int>("processor");
    if (processor >= 0 && p != processor) {
        std::ostringstream m;
        m << "says " << p << " in the folder of processor " << processor;
        throw dict.error("processor", m.str());
    }
    d.cuts = dict.get<std::vector<Scalar>>("cuts");
    if (d.cuts.size() != static_cast<std::size_t>(d.processors - 1)) {
        std::ostringstream m;
        m << "holds " << d.cuts.size() << " cuts for " << d.processors << " subdomains";
        throw dict.error("cuts", m.str());
    }
    for (std::size_t k = 1; k < d.cuts.size(); ++k) {
        if (!(d.cuts[k] > d.cuts[k - 1])) {
            throw dict.error("cuts", "must increase");
        }
    }
    d.time = dict.get<std::string>("time");
    d.particles = dict.get<Label>("particles");
    return d;
}

} // namespace wcsph::parallel
