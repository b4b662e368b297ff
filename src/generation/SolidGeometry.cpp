#include "generation/SolidGeometry.hpp"

#include "core/BedProfile.hpp"
#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wcsph::generation {

namespace {

Scalar cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Distance of x to the closed polygon's boundary.
Scalar boundaryDistance(const std::vector<Vector2>& pts, const Vector2& x) {
    Scalar best = std::numeric_limits<Scalar>::infinity();
    const std::size_t n = pts.size();
    for (std::size_t e = 0; e < n; ++e) {
        bool end = false;
        const Vector2 q = nearestOnSegment(pts[e], pts[(e + 1) % n], x, end);
        best = std::min(best, (x - q).norm());
    }
    return best;
}

/// Largest extent of the polygons' bounding box (the scale of the tolerances).
Scalar extent(const std::vector<SolidPolygon>& solids) {
    Vector2 lo = Vector2::Constant(std::numeric_limits<Scalar>::infinity());
    Vector2 hi = -lo;
    for (const auto& s : solids) {
        for (const auto& p : s.points) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    }
    return std::max<Scalar>((hi - lo).maxCoeff(), 1e-300);
}

} // namespace

Scalar signedArea(const std::vector<Vector2>& pts) {
    Scalar a = 0;
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i < n; ++i) {
        a += cross(pts[i], pts[(i + 1) % n]);
    }
    return 0.5 * a;
}

Vector2 nearestOnSegment(const Vector2& a, const Vector2& b, const Vector2& x, bool& atEnd) {
    const Vector2 d = b - a;
    const Scalar l2 = d.squaredNorm();
    Scalar t = l2 > 0 ? (x - a).dot(d) / l2 : 0;
    atEnd = t <= 0 || t >= 1;
    t = std::clamp<Scalar>(t, 0, 1);
    // Level and vertical walls exactly: the mirror images of a flat bed are then (x, -y)
    // bit for bit, as the plain channel's.
    if (d.y() == 0 && !atEnd) {
        return Vector2(x.x(), a.y());
    }
    if (d.x() == 0 && !atEnd) {
        return Vector2(a.x(), x.y());
    }
    return a + t * d;
}

bool segmentsIntersect(const Vector2& a, const Vector2& b, const Vector2& c, const Vector2& d) {
    const Scalar scale = std::max({(b - a).norm(), (d - c).norm(), 1e-300});
    const Scalar tol = 1e-12 * scale * scale;
    const Scalar d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    const Scalar d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    auto onSegment = [&](const Vector2& p, const Vector2& q, const Vector2& x) {
        return std::min(p.x(), q.x()) - 1e-12 * scale <= x.x() &&
               x.x() <= std::max(p.x(), q.x()) + 1e-12 * scale &&
               std::min(p.y(), q.y()) - 1e-12 * scale <= x.y() &&
               x.y() <= std::max(p.y(), q.y()) + 1e-12 * scale;
    };
    if (((d1 > tol && d2 < -tol) || (d1 < -tol && d2 > tol)) &&
        ((d3 > tol && d4 < -tol) || (d3 < -tol && d4 > tol))) {
        return true;
    }
    return (std::abs(d1) <= tol && onSegment(a, b, c)) || (std::abs(d2) <= tol && onSegment(a, b, d)) ||
           (std::abs(d3) <= tol && onSegment(c, d, a)) || (std::abs(d4) <= tol && onSegment(c, d, b));
}

bool selfIntersecting(const std::vector<Vector2>& pts) {
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2& a = pts[i];
        const Vector2& b = pts[(i + 1) % n];
        for (std::size_t j = i + 1; j < n; ++j) {
            const Vector2& c = pts[j];
            const Vector2& d = pts[(j + 1) % n];
            const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if (adjacent) {
                // Neighbours share one end; they must not fold back onto each other.
                const Vector2 shared = j == i + 1 ? b : a;
                const Vector2 u = (j == i + 1 ? a : b) - shared;
                const Vector2 v = (j == i + 1 ? d : c) - shared;
                if (std::abs(cross(u, v)) <= 1e-12 * u.norm() * v.norm() && u.dot(v) > 0) {
                    return true;
                }
                continue;
            }
            if (segmentsIntersect(a, b, c, d)) {
                return true;
            }
        }
    }
    return false;
}

int SolidGeometry::addPatch(const std::string& name) {
    const auto it = std::find(patches_.begin(), patches_.end(), name);
    if (it != patches_.end()) {
        return static_cast<int>(it - patches_.begin());
    }
    patches_.push_back(name);
    return static_cast<int>(patches_.size()) - 1;
}

void SolidGeometry::addSolid(SolidPolygon poly, const std::string& what) {
    const std::size_t n = poly.points.size();
    if (n < 3) {
        throw Error(what + ": a solid needs at least 3 points");
    }
    for (const auto& p : poly.points) {
        if (!p.allFinite()) {
            throw Error(what + ": a point is not finite");
        }
    }
    if (poly.edgeDry.empty()) {
        poly.edgeDry.assign(n, false);
    }
    if (poly.edgeDry.size() != n) {
        throw Error(what + ": one dry flag per edge expected");
    }
    for (std::size_t i = 0; i < n; ++i) {
        if ((poly.points[i] - poly.points[(i + 1) % n]).norm() == 0) {
            throw Error(what + ": a point repeats its predecessor");
        }
    }
    if (selfIntersecting(poly.points)) {
        throw Error(what + ": its outline crosses itself");
    }
    const Scalar area = signedArea(poly.points);
    if (!(std::abs(area) > 0)) {
        throw Error(what + ": it has no area");
    }
    if (area < 0) {
        // Counter-clockwise: the outward normal of edge a -> b is (b - a) turned clockwise.
        std::reverse(poly.points.begin(), poly.points.end());
        // Edge e ran points[e] -> points[e + 1]; reversed, it runs points'[n - 2 - e] ->
        // points'[n - 1 - e]: edge index n - 2 - e (mod n).
        std::vector<bool> dry(n);
        for (std::size_t e = 0; e < n; ++e) {
            dry[(2 * n - 2 - e) % n] = poly.edgeDry[e];
        }
        poly.edgeDry = dry;
    }
    if (poly.patch < 0 || poly.patch >= static_cast<int>(patches_.size())) {
        throw Error(what + ": unknown patch index");
    }
    solids_.push_back(std::move(poly));
    extent_ = extent(solids_);
}

bool SolidGeometry::insideSolid(std::size_t s, const Vector2& x) const {
    const auto& pts = solids_[s].points;
    if (!crossingInside(pts, x)) {
        return false;
    }
    return boundaryDistance(pts, x) > 1e-10 * extent_;
}

bool SolidGeometry::inside(const Vector2& x) const {
    for (std::size_t s = 0; s < solids_.size(); ++s) {
        if (insideSolid(s, x)) {
            return true;
        }
    }
    return false;
}

void SolidGeometry::finalise() {
    segments_.clear();
    extent_ = extent(solids_);
    const Scalar tol = 1e-10 * extent_;
    for (std::size_t s = 0; s < solids_.size(); ++s) {
        const auto& P = solids_[s];
        const std::size_t n = P.points.size();
        for (std::size_t e = 0; e < n; ++e) {
            if (P.edgeDry[e]) {
                continue;
            }
            const Vector2 a = P.points[e];
            const Vector2 b = P.points[(e + 1) % n];
            const Vector2 d = b - a;
            const Scalar len = d.norm();
            const Vector2 normal(d.y() / len, -d.x() / len);
            // Split where another solid's outline meets the edge.
            std::vector<Scalar> ts = {0, 1};
            for (std::size_t o = 0; o < solids_.size(); ++o) {
                if (o == s) {
                    continue;
                }
                const auto& Q = solids_[o].points;
                const std::size_t m = Q.size();
                for (std::size_t f = 0; f < m; ++f) {
                    const Vector2 c = Q[f];
                    const Vector2 q = Q[(f + 1) % m];
                    // The other's vertices on this edge (collinear contacts).
                    bool end = false;
                    const Vector2 onC = nearestOnSegment(a, b, c, end);
                    if ((onC - c).norm() <= tol) {
                        ts.push_back((c - a).dot(d) / (len * len));
                    }
                    // Proper crossings.
                    const Scalar den = cross(d, q - c);
                    if (std::abs(den) > 1e-14 * len * (q - c).norm()) {
                        const Scalar t = cross(c - a, q - c) / den;
                        const Scalar u = cross(c - a, d) / den;
                        if (t > 0 && t < 1 && u >= 0 && u <= 1) {
                            ts.push_back(t);
                        }
                    }
                }
            }
            std::sort(ts.begin(), ts.end());
            for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
                const Scalar t0 = std::clamp<Scalar>(ts[k], 0, 1);
                const Scalar t1 = std::clamp<Scalar>(ts[k + 1], 0, 1);
                if ((t1 - t0) * len <= tol) {
                    continue;
                }
                const Vector2 mid = a + 0.5 * (t0 + t1) * d;
                const Vector2 outside = mid + 1e3 * tol * normal;
                bool covered = false;
                for (std::size_t o = 0; o < solids_.size() && !covered; ++o) {
                    covered = o != s && insideSolid(o, outside);
                }
                if (covered) {
                    continue;
                }
                WallSegment w{a + t0 * d, a + t1 * d, normal, P.patch};
                // Merge with the previous piece of the same edge (a split that left both sides wet).
                if (!segments_.empty() && segments_.back().patch == w.patch &&
                    (segments_.back().b - w.a).norm() <= tol &&
                    (segments_.back().normal - w.normal).norm() <= 1e-12) {
                    segments_.back().b = w.b;
                } else {
                    segments_.push_back(w);
                }
            }
        }
    }
}

NearestWall SolidGeometry::nearest(const Vector2& x) const {
    NearestWall best;
    best.distance = std::numeric_limits<Scalar>::infinity();
    for (const WallSegment& w : segments_) {
        bool end = false;
        const Vector2 q = nearestOnSegment(w.a, w.b, x, end);
        const Scalar dist = (x - q).norm();
        // Ties (the bisector inside a corner, both ends of two segments at a vertex): the
        // first segment wins, so the result does not depend on round-off order.
        if (dist < best.distance - 1e-12 * std::max<Scalar>(dist, 1e-300)) {
            best = NearestWall{q, dist, w.patch, end};
        }
    }
    return best;
}

Scalar SolidGeometry::signedDistance(const Vector2& x) const {
    const NearestWall w = nearest(x);
    return inside(x) ? -w.distance : w.distance;
}

} // namespace wcsph::generation
