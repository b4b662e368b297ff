#pragma once
/// \file BedProfile.hpp
/// \brief The bed of a basin as a polyline of (x y) points, x non-decreasing, level beyond
/// its ends (constant/particleProperties 'bed'), and the crossing-number test of a closed
/// outline; shared by jumpGenerate, the solver's start checks and jumpSample.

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

/// Crossing-number test: whether p lies inside the closed outline 'pts' (points on the
/// outline itself may go either way; callers that care measure the distance to it).
inline bool crossingInside(const std::vector<Vector2>& pts, const Vector2& p) {
    bool in = false;
    const std::size_t n = pts.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vector2& a = pts[i];
        const Vector2& b = pts[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
            in = !in;
        }
    }
    return in;
}

} // namespace wcsph
