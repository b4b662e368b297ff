#pragma once
/// \file FreeSurface.hpp
/// \brief Free-surface depth of a particle set on vertical probe lines.
///
/// Method: the kernel-interpolated fluid fraction phi(y) = SUM_j W(r - r_j) V_j along the
/// vertical line x = const (fluid, inlet and outlet particles; walls excluded), sampled from
/// the bed upwards in steps of dx/4. The surface is the first level where phi falls below
/// 0.5, located by linear interpolation between samples. For a lattice half-plane of
/// particles the 0.5 level of phi is the geometric surface (half a spacing above the top
/// row), so a still column of depth H reads H. Isolated droplets (phi = W0 V, about 0.18 at
/// h = 4/3 dx) are ignored, and spray above the continuous column does not count.
/// Walls are excluded, so a vertical side wall would halve phi next to it; a closed tank
/// gives its side-wall positions (wallLeft, wallRight), and the fluid is mirrored across
/// them as it is below the bed (corners through both), so that the surface reads right up to
/// the wall.

#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"
#include "sampling/Floor.hpp"

#include <limits>
#include <vector>

namespace wcsph::sampling {

struct SurfaceParams {
    Scalar dx = 0.001;     ///< particle spacing [m]
    Scalar hByDx = 4.0 / 3.0; ///< smoothing length of the measuring kernel (Gaussian)
    Floor floor;           ///< the bed and the solids on it: depths are measured from it
    Scalar yMax = 1;       ///< top of the scan [m]
    Scalar level = 0.5;    ///< phi level of the surface
    /// Vertical walls that mirror the fluid (NaN: none), e.g. 0 and L for a tank.
    Scalar wallLeft = std::numeric_limits<Scalar>::quiet_NaN();
    Scalar wallRight = std::numeric_limits<Scalar>::quiet_NaN();
};

/// Depth above the floor at each probe x (0 where phi < level at the floor: dry); the fluid
/// is mirrored across the level floor(x) of each probe.
std::vector<Scalar> surfaceDepths(const ParticleSet& ps, const std::vector<Scalar>& xs,
                                  const SurfaceParams& params);

/// Fluid fraction phi at point r (for tests and diagnostics).
Scalar fluidFraction(const ParticleSet& ps, const Vector2& r, const SurfaceParams& params);

} // namespace wcsph::sampling
