#include "sampling/Floor.hpp"

#include "core/BedProfile.hpp"

#include <algorithm>
#include <limits>

namespace wcsph::sampling {

namespace {

/// The lowest and highest y of an outline on the vertical line x (none: lo > hi).
std::pair<Scalar, Scalar> verticalSpan(const std::vector<Vector2>& pts, Scalar x) {
    Scalar lo = std::numeric_limits<Scalar>::infinity(), hi = -lo;
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2& a = pts[i];
        const Vector2& b = pts[(i + 1) % n];
        if (x < std::min(a.x(), b.x()) || x > std::max(a.x(), b.x())) {
            continue;
        }
        if (a.x() == b.x()) {
            lo = std::min({lo, a.y(), b.y()});
            hi = std::max({hi, a.y(), b.y()});
        } else {
            const Scalar y = a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
            lo = std::min(lo, y);
            hi = std::max(hi, y);
        }
    }
    return {lo, hi};
}

} // namespace

Scalar Floor::bedAt(Scalar x) const { return bed.empty() ? bedY : bedLevel(bed, x); }

Scalar Floor::at(Scalar x, Scalar touch) const {
    const Scalar b = bedAt(x);
    Scalar top = b;
    for (const auto& s : solids) {
        const auto [lo, hi] = verticalSpan(s, x);
        if (lo <= hi && lo <= b + touch) {
            top = std::max(top, hi);
        }
    }
    return top;
}

bool Floor::behind(const Vector2& p) const {
    if (p.y() < bedAt(p.x())) {
        return true;
    }
    for (const auto& s : solids) {
        if (crossingInside(s, p)) {
            return true;
        }
    }
    return false;
}

} // namespace wcsph::sampling
