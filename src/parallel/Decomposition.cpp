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

std::string processorName(int r) { return "processor" + std::to_string(r); }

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
        throw Error("cannot split " + std::to_string(x.size()) + " particles over " +
                    std::to_string(processors) + " processors");
    }
    std::vector<Scalar> s = x;
    std::sort(s.begin(), s.end());
    const std::size_t n = s.size();
    for (int k = 1; k < processors; ++k) {
        const std::size_t i = k * n / static_cast<std::size_t>(processors);
        Scalar c = 0.5 * (s[i - 1] + s[i]);
        c = std::clamp(c, minCut, maxCut);
        d.cuts.push_back(c);
    }
    // Keep every slab at least minWidth wide, moving cuts within [minCut, maxCut]: forward
    // from the first, then back from the last.
    for (std::size_t k = 1; k < d.cuts.size(); ++k) {
        d.cuts[k] = std::max(d.cuts[k], d.cuts[k - 1] + minWidth);
    }
    if (!d.cuts.empty() && d.cuts.back() > maxCut) {
        d.cuts.back() = maxCut;
        for (std::size_t k = d.cuts.size() - 1; k-- > 0;) {
            d.cuts[k] = std::min(d.cuts[k], d.cuts[k + 1] - minWidth);
        }
    }
    try {
        checkCuts(d, minCut, maxCut, minWidth);
    } catch (const Error& e) {
        throw Error(std::string("cannot cut the flume into ") + std::to_string(processors) +
                    " slabs at equal particle counts: " + e.what() + "; use fewer subdomains");
    }
    return d;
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
    s << io::foamFileHeader("ascii", "dictionary", "\"" + processorName(processor) + "\"",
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
        throw dict.error("processor", "says " + std::to_string(p) + " in the folder of processor " +
                                          std::to_string(processor));
    }
    d.cuts = dict.get<std::vector<Scalar>>("cuts");
    if (d.cuts.size() != static_cast<std::size_t>(d.processors - 1)) {
        throw dict.error("cuts", "holds " + std::to_string(d.cuts.size()) + " cuts for " +
                                     std::to_string(d.processors) + " subdomains");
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
