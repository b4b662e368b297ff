#pragma once
/// \file BedProfile.hpp
/// \brief The bed of a basin as a polyline of (x y) points, x non-decreasing, level beyond
/// its ends (constant/particleProperties 'bed'); shared by jumpGenerate, the solver's start
/// checks and jumpSample, which measures depths from it.

#include "core/Types.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace wcsph {

/// The bed level at x (0 for an empty polyline); at a vertical step the higher side.
inline Scalar bedLevel(const std::vector<Vector2>& bed, Scalar x) {
    if (bed.empty()) {
        return 0;
    }
    if (x < bed.front().x()) {
        return bed.front().y();
    }
    if (x > bed.back().x()) {
        return bed.back().y();
    }
    Scalar best = -std::numeric_limits<Scalar>::infinity();
    for (std::size_t k = 0; k + 1 < bed.size(); ++k) {
        const Vector2& a = bed[k];
        const Vector2& c = bed[k + 1];
        if (x < a.x() || x > c.x()) {
            continue;
        }
        if (c.x() == a.x()) {
            best = std::max({best, a.y(), c.y()});
        } else {
            best = std::max(best, a.y() + (x - a.x()) / (c.x() - a.x()) * (c.y() - a.y()));
        }
    }
    return bed.size() == 1 ? bed.front().y() : best;
}

} // namespace wcsph
