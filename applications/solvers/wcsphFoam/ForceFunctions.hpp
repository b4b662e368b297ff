#pragma once
/// \file ForceFunctions.hpp
/// \brief controlDict's `functions { name { type forces; patches (...); } }`, as OpenFOAM's
/// forces function object: the pressure and viscous force of the fluid on wall patches, per
/// metre of width, written to postProcessing/<name>/<startTime>/force.dat (doc/forces.md).
///
/// Entries of a forces function: patches (names of constant/particleProperties' patches,
/// summed), writeControl (timeStep, the default; writeTime; runTime or adjustableRunTime)
/// and writeInterval (steps or seconds; default 1). OpenFOAM's libs, log, rho, rhoInf, CofR,
/// enabled are accepted (rho is the particles' own, the moment is not computed).
/// Functions of other types are named in the log and ignored, as OpenFOAM warns about them.
///
/// A sample is taken before a step, from the state of its first force evaluation, at
/// t = runTime.value(). A restart writes a new <startTime> folder and drops the rows at or
/// after the start time from the older files, so that no time appears twice.

#include "io/case/Time.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "solvers/wcsph/WcsphScheme.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace wcsph::solver {

/// The ghost id ranges of constant/particleProperties' patches (firstId, count).
struct WallPatch {
    std::string name;
    Label first = 0;
    Label count = 0;
};

/// The patches of particleProperties; a case without them (made before patches existed) has
/// one, "walls", with every id (then patchOf must only be asked for wall particles).
std::vector<WallPatch> readWallPatches(const io::Dictionary& particleProperties);

class ForceFunctions {
public:
    /// controlDict's functions, checked against the patches; 'writer' (processor 0) writes.
    ForceFunctions(const io::Dictionary& controlDict, const std::vector<WallPatch>& patches,
                   const std::filesystem::path& casePath, const io::Time& runTime, bool writer);
    ~ForceFunctions();
    ForceFunctions(const ForceFunctions&) = delete;
    ForceFunctions& operator=(const ForceFunctions&) = delete;

    bool empty() const { return functions_.empty(); }
    /// The log lines of the set-up (and the ignored functions).
    void printSetup(std::ostream& os) const;
    /// Between stableDeltaT and step: samples the functions that are due. justWrote: the
    /// state is that of a time folder just written.
    void sample(const io::Time& runTime, solvers::WcsphScheme& scheme, bool justWrote);

private:
    struct Function;
    int patchOf(Label id) const;

    std::vector<WallPatch> patches_;
    std::vector<std::unique_ptr<Function>> functions_;
    std::vector<std::string> ignored_;
    bool writer_ = true;
    Label startIndex_ = 0;
};

} // namespace wcsph::solver
