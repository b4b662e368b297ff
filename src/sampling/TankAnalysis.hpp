#pragma once
/// \file TankAnalysis.hpp
/// \brief Still-water checks of a closed tank (hydrostaticTank): particles at rest, bed
/// pressure rho0 g H, a flat surface at H.

#include "core/Types.hpp"

#include <limits>
#include "particles/ParticleSet.hpp"
#include "sampling/FreeSurface.hpp"

namespace wcsph::sampling {

struct TankParams {
    Scalar depth = 0.1;   ///< still-water depth H [m]
    Scalar length = 0.2;  ///< inner length L [m]
    Scalar rho0 = 1000;   ///< [kg/m3]
    Scalar g = 9.81;      ///< [m/s2]
    Scalar dx = 0.0025;   ///< particle spacing [m]
    /// Surface probes keep this far from the side walls [m] (default 0: the whole tank; the
    /// side walls at 0 and L mirror the fluid in the surface search, see FreeSurface.hpp).
    Scalar margin = 0;
    Scalar spacing = 0;   ///< surface probe spacing [m]; <= 0: dx
    SurfaceParams surface; ///< measuring kernel (dx and the side walls are set from above)
};

struct TankMeasures {
    Scalar rmsVelocity = 0;      ///< RMS |U| of the fluid particles [m/s]
    Scalar bedPressure = 0;      ///< lowest-row p + rho0 g y, see bedPressure() [Pa]; with a
                                 ///< floor: rho0 g H times the mean ratio of the near-floor
                                 ///< particles' floor pressure to the still water's
    /// As bedPressure over the near-floor particles on sloped floor only (NaN: none) [Pa].
    Scalar slopePressure = std::numeric_limits<Scalar>::quiet_NaN();
    Scalar maxSurfaceError = 0;  ///< max |h(x) - H| over the probes [m]
    Scalar meanDepth = 0;        ///< mean h(x) over the probes [m] (with a floor: the level)
};

/// The surface probes actually used (margin applied).
std::vector<Scalar> tankProbes(const TankParams& params);

TankMeasures measureTank(const ParticleSet& ps, const TankParams& params);

} // namespace wcsph::sampling
