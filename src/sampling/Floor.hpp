#pragma once
/// \file Floor.hpp
/// \brief What the water stands on, for the depth probes: the bed (level at bedY, or a
/// basin's polyline) and the solids on it (blocks, a gate), from constant/particleProperties.
/// Depths are measured from the floor at x: the bed, or the top of a block standing on it.

#include "core/Types.hpp"

#include <vector>

namespace wcsph::sampling {

struct Floor {
    Scalar bedY = 0;                          ///< the level bed when 'bed' is empty [m]
    std::vector<Vector2> bed;                 ///< a basin's bed polyline (x non-decreasing)
    std::vector<std::vector<Vector2>> solids; ///< closed outlines of blocks and the gate

    /// The bed level at x.
    Scalar bedAt(Scalar x) const;
    /// The floor at x: the bed, or the top of a solid whose outline reaches down to the bed
    /// (within 'touch') at x.
    Scalar at(Scalar x, Scalar touch = 1e-6) const;
    /// Whether p lies below the bed or inside a solid.
    bool behind(const Vector2& p) const;
};

} // namespace wcsph::sampling
