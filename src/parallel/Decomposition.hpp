#pragma once
/// \file Decomposition.hpp
/// \brief A flume cut into slabs along x (decomposeParDict method simple): processor r owns
/// the particles with cuts[r - 1] <= x < cuts[r] (the first and last slabs open-ended).
///
/// The cuts are placed at equal particle counts, not equal widths: the shallow supercritical
/// reach holds fewer particles per metre than the deep subcritical one. Each processor
/// folder records the decomposition it belongs to (processorN/decomposition), so that the
/// solver and reconstructPar can refuse folders from another decomposition.

#include "core/Types.hpp"
#include "io/dictionary/Dictionary.hpp"

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace wcsph::parallel {

struct Decomposition {
    int processors = 1;
    std::vector<Scalar> cuts; ///< processors - 1 x values, increasing [m]
    std::string time;         ///< the time folder decomposePar split
    Label particles = 0;      ///< particles of that time, all processors together

    /// The processor that owns a particle at x.
    int owner(Scalar x) const;
    /// Slab ends of processor r (-inf / +inf at the ends of the line).
    Scalar lo(int r) const;
    Scalar hi(int r) const;
    /// Text that identifies the decomposition (processors and cuts to 17 digits): equal for
    /// folders written by one decomposePar.
    std::string signature() const;
};

/// Cuts at equal counts of the positions' x: cut k between the particles of rank
/// k N / n - 1 and k N / n in x order, halfway between them, so no particle sits on a cut.
/// 'minCut' and 'maxCut' bound the cuts (the buffers must stay whole on the first and last
/// processors); throws Error when the cuts cannot all fit between them with 'minWidth' of
/// slab each.
Decomposition cutAtEqualCounts(const std::vector<Scalar>& x, int processors, Scalar minCut,
                               Scalar maxCut, Scalar minWidth);

/// Moves increasing cuts into [minCut, maxCut] and at least minWidth apart where it can
/// (checkCuts says whether it could).
void fitCuts(std::vector<Scalar>& cuts, Scalar minCut, Scalar maxCut, Scalar minWidth);

/// Throws Error (saying which) unless the cuts increase, lie within [minCut, maxCut] and
/// leave every slab between two cuts at least minWidth wide.
void checkCuts(const Decomposition& d, Scalar minCut, Scalar maxCut, Scalar minWidth);

/// processorN/decomposition: write (atomically) and read (InputError naming the file and the
/// keyword on anything missing or inconsistent).
void writeDecomposition(const std::filesystem::path& processorDir, const Decomposition& d,
                        int processor);
/// Reads the file and checks that it names 'processor' (when >= 0).
Decomposition readDecomposition(const std::filesystem::path& processorDir, int processor);

/// decomposeParDict's re-balancing entries (defaults when absent): every `interval` steps
/// (rebalanceInterval, 0: never) the slabs are re-cut when the largest holds more than
/// (1 + maxImbalance) times the mean. Read by decomposePar (to refuse a bad value before
/// anything runs) and by wcsphFoam -parallel.
struct Rebalancing {
    int interval = 100;
    double maxImbalance = 0.05;
};
Rebalancing readRebalancing(const io::Dictionary& decomposeParDict);

/// "processor<r>"
std::string processorName(int r);
/// The N of every processorN folder of a case, sorted.
std::vector<int> processorFolders(const std::filesystem::path& caseDir);

/// <time>/uniform/buffers as decomposePar and reconstructPar handle it: the id counter and
/// the buffers' traffic counters (the solver's own reader and writer are in wcsphFoam).
struct BufferState {
    Label nextId = 0;
    Label entered = 0, created = 0, toOutlet = 0, removed = 0, backflow = 0;
    double massIn = 0, massOut = 0;
    /// The tailgate's outflow velocity (the same on every processor); NaN without one.
    double outflowVelocity = std::numeric_limits<double>::quiet_NaN();
    /// The variable-height inflow's depth and velocity (the same on every processor); NaN
    /// without one.
    double inflowDepth = std::numeric_limits<double>::quiet_NaN();
    double inflowVelocity = std::numeric_limits<double>::quiet_NaN();
    /// Reads the file (InputError naming file and keyword on a missing entry).
    static BufferState read(const std::filesystem::path& file);
    /// The file's text (17 digits), for io::writeFileAtomic.
    std::string text() const;
    /// Counters added, the id counter the larger of the two.
    void merge(const BufferState& o);
};

} // namespace wcsph::parallel
