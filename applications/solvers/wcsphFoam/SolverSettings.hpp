#pragma once
/// \file SolverSettings.hpp
/// \brief From the case dictionaries to the plain parameter structs of the libraries.
/// (src/sph never reads dictionaries; this is where they are read.)

#include "boundaries/inletOutlet/OpenBoundaries.hpp"
#include "io/case/Time.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "solvers/wcsph/WcsphScheme.hpp"

#include <filesystem>
#include <string>

namespace wcsph::solver {

struct Settings {
    solvers::SchemeParams scheme;
    boundaries::OpenBoundaryParams open;
    bool writeVTK = false;
};

/// Reads system/sphSchemes, constant/physicalProperties, constant/particleProperties (written
/// by jumpGenerate) and the CFL from the controlDict (maxCo) or sphSchemes (cfl).
/// Every physical input is range-checked (core/Limits.hpp) and the cell grid is counted in
/// double and refused (file, keyword) before the scheme builds it.
Settings readSettings(const std::filesystem::path& caseDir, const io::Dictionary& controlDict);

/// Where a parallel run may cut the flume (decomposePar, and the solver's re-balancing):
/// above the inflow buffer's end plus dx (the buffer whole on the first processor) and
/// below the outflow buffer's start minus the halo and dx (the outflow buffer and the halo
/// in front of it on the last). +-infinity without buffers.
struct CutLimits {
    Scalar minCut, maxCut, halo;
};
CutLimits cutLimits(const Settings& settings);

/// The nominal throughput of the wall-time estimate (doc/performance.md: 1.3e6 measured on
/// one core of the development machine).
inline constexpr double particleStepsPerThread = 1e6;

/// The length of a run, estimated at start-up from the start state as the scheme would step.
struct RunEstimate {
    double dtStable = 0;    ///< cfl * min(h / (c + max speed), sqrt(h / |g|))
    double dtLimitCfl1 = 0; ///< the same at CFL 1 (a fixed deltaT above it is unstable)
    double dt = 0;          ///< the step the run takes: dtStable, maxDeltaT or the fixed deltaT
    double steps = 0;       ///< (endTime - start) / dt
    double wallSeconds = 0; ///< at particleStepsPerThread x threads
    std::string limitedBy;  ///< the controlDict keyword to blame: endTime, maxDeltaT, deltaT
};
RunEstimate estimateRun(const io::Time& runTime, const Settings& settings,
                        const ParticleSet& ps);

/// Refuse (InputError at the controlDict keyword, nothing written) a run needing more than
/// limits::maxSteps steps, and a fixed deltaT above the stable step; warn above
/// limits::warnSteps with the estimated wall time.
void checkRunLength(const io::Time& runTime, const Settings& settings, const ParticleSet& ps);

} // namespace wcsph::solver
