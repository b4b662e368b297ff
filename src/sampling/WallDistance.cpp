#include "sampling/WallDistance.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace wcsph::sampling {

namespace {

/// Wall particles binned on a uniform grid of cells at least 'radius' wide (widened when the
/// walls span more than 1e6 cells), so that a query scans the 3 x 3 cells around it.
class WallGrid {
public:
    WallGrid(const ParticleSet& ps, Scalar radius) {
        Vector2 lo(1e300, 1e300), hi(-1e300, -1e300);
        for (std::size_t j = 0; j < ps.size(); ++j) {
            if (ps.kind[j] == ParticleKind::wall && ps.position[j].allFinite()) {
                lo = lo.cwiseMin(ps.position[j]);
                hi = hi.cwiseMax(ps.position[j]);
            }
        }
        if (lo.x() > hi.x()) {
            return;
        }
        lo_ = lo;
        cell_ = radius;
        const Vector2 span = hi - lo;
        const Scalar cells = (span.x() / cell_ + 1) * (span.y() / cell_ + 1);
        if (!(cells <= 1e6)) {
            cell_ *= std::sqrt(cells / 1e6) + 1;
        }
        nx_ = static_cast<long>(span.x() / cell_) + 1;
        ny_ = static_cast<long>(span.y() / cell_) + 1;
        start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
        std::vector<long> cellOf(ps.size(), -1);
        for (std::size_t j = 0; j < ps.size(); ++j) {
            if (ps.kind[j] == ParticleKind::wall && ps.position[j].allFinite()) {
                cellOf[j] = index(ps.position[j]);
                ++start_[static_cast<std::size_t>(cellOf[j]) + 1];
            }
        }
        for (std::size_t c = 1; c < start_.size(); ++c) {
            start_[c] += start_[c - 1];
        }
        items_.resize(start_.back());
        std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
        for (std::size_t j = 0; j < ps.size(); ++j) {
            if (cellOf[j] >= 0) {
                items_[fill[static_cast<std::size_t>(cellOf[j])]++] = j;
            }
        }
    }

    /// Calls f(j) for the wall particles of the 3 x 3 cells around x.
    template <class F> void near(const Vector2& x, F&& f) const {
        if (nx_ == 0) {
            return;
        }
        const Scalar fx = std::floor((x.x() - lo_.x()) / cell_);
        const Scalar fy = std::floor((x.y() - lo_.y()) / cell_);
        if (!(fx >= -1 && fx <= nx_ && fy >= -1 && fy <= ny_)) {
            return; // more than a cell away from every wall
        }
        const long cx = static_cast<long>(fx), cy = static_cast<long>(fy);
        for (long iy = std::max(0L, cy - 1); iy <= std::min(ny_ - 1, cy + 1); ++iy) {
            for (long ix = std::max(0L, cx - 1); ix <= std::min(nx_ - 1, cx + 1); ++ix) {
                const auto c = static_cast<std::size_t>(iy * nx_ + ix);
                for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) {
                    f(items_[k]);
                }
            }
        }
    }

private:
    long index(const Vector2& x) const {
        const long ix = std::clamp(static_cast<long>((x.x() - lo_.x()) / cell_), 0L, nx_ - 1);
        const long iy = std::clamp(static_cast<long>((x.y() - lo_.y()) / cell_), 0L, ny_ - 1);
        return iy * nx_ + ix;
    }
    Vector2 lo_ = Vector2::Zero();
    Scalar cell_ = 1;
    long nx_ = 0, ny_ = 0;
    std::vector<std::size_t> start_;
    std::vector<std::size_t> items_;
};

} // namespace

WallDistance closestFluidToWall(const ParticleSet& ps, Scalar radius) {
    if (!(radius > 0)) {
        throw Error("closestFluidToWall: the radius must be positive");
    }
    const WallGrid grid(ps, radius);
    WallDistance out;
    out.distance = std::numeric_limits<Scalar>::infinity();
    const Scalar r2 = radius * radius;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != ParticleKind::fluid) {
            continue;
        }
        const Vector2 xi = ps.position[i];
        Scalar best = r2;
        std::size_t kBest = 0;
        bool any = false;
        grid.near(xi, [&](std::size_t j) {
            // The solver's rule (StateCheck::checkWalls): only ghosts whose wall point the
            // particle faces, within 0.75 dx (radius / 4 = dx) of its foot on that wall.
            const Vector2 node = ps.mirror[j];
            if ((node - ps.position[j]).squaredNorm() > 0) {
                const Vector2 n = (node - ps.position[j]).normalized();
                const Vector2 rel = xi - 0.5 * (ps.position[j] + node);
                if (std::abs(rel.x() * n.y() - rel.y() * n.x()) > 0.1875 * radius) {
                    return;
                }
            }
            const Scalar d2 = (xi - ps.position[j]).squaredNorm();
            if (d2 < best) {
                best = d2;
                kBest = j;
                any = true;
            }
        });
        if (!any) {
            continue;
        }
        const Vector2 xk = ps.position[kBest];
        const Vector2 node = ps.mirror[kBest];
        if (!((node - xk).squaredNorm() > 0)) {
            continue; // a ghost without a mirror node has no wall surface
        }
        const Vector2 n = (node - xk).normalized();
        const Scalar d = (xi - 0.5 * (xk + node)).dot(n);
        if (d < out.distance) {
            out.distance = d;
            out.particle = i;
        }
    }
    return out;
}

} // namespace wcsph::sampling
