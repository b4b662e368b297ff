#pragma once
/// \file WallDistance.hpp
/// \brief The smallest distance of a fluid particle to a wall, as the solver's wall check
/// measures it (src/solvers/wcsph/StateCheck.hpp), so that jumpSample's figure and the
/// solver's "closest fluid particle to a wall" line mean the same thing.
///
/// For each fluid particle (kind fluid; inlet and outlet buffers are left out, as in the
/// solver), take the nearest wall ghost particle k within 'radius'; its wall surface is the
/// point halfway between the ghost and its mirror node, with the normal towards the node.
/// The distance is (x_i - (x_k + node_k)/2) . n. For the flat bed of a channel (ghosts at
/// y = -(k + 1/2) dx, nodes at +(k + 1/2) dx) this is the particle's y: the first row of a
/// hydrostatic start reads 0.5 dx, and a negative value lies behind the bed surface.

#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"

namespace wcsph::sampling {

struct WallDistance {
    Scalar distance = 0; ///< smallest distance [m]; +infinity when no fluid particle has a
                         ///< wall ghost within the radius
    std::size_t particle = 0; ///< its index in the set (when finite)
};

/// Smallest fluid-to-wall distance; radius: the wall search radius (the solver uses its
/// kernel support, 3 h = 4 dx).
WallDistance closestFluidToWall(const ParticleSet& ps, Scalar radius);

} // namespace wcsph::sampling
