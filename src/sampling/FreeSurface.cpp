#include "sampling/FreeSurface.hpp"

#include "core/Error.hpp"

#include "sph/kernels/Kernels.hpp"

#include <algorithm>
#include <cmath>

namespace wcsph::sampling {

namespace {

/// Non-wall particles binned by x into columns of one support width.
class ColumnBins {
public:
    ColumnBins(const ParticleSet& ps, Scalar width) : width_(width) {
        lo_ = 1e300;
        Scalar hi = -1e300;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != ParticleKind::wall) {
                lo_ = std::min(lo_, ps.position[i].x());
                hi = std::max(hi, ps.position[i].x());
            }
        }
        if (lo_ > hi) {
            return;
        }
        if (!((hi - lo_) / width_ < 1e8)) {
            throw Error("FreeSurface: more than 1e8 columns of width " + std::to_string(width_));
        }
        n_ = static_cast<int>((hi - lo_) / width_) + 1;
        start_.assign(n_ + 1, 0);
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != ParticleKind::wall) {
                ++start_[bin(ps.position[i].x()) + 1];
            }
        }
        for (int b = 0; b < n_; ++b) {
            start_[b + 1] += start_[b];
        }
        items_.resize(start_[n_]);
        std::vector<std::size_t> cur(start_.begin(), start_.end() - 1);
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != ParticleKind::wall) {
                items_[cur[bin(ps.position[i].x())]++] = i;
            }
        }
    }
    /// Indices of particles within one width of x.
    template <class F> void near(Scalar x, F&& f) const {
        if (n_ == 0) {
            return;
        }
        const int b = static_cast<int>(std::floor((x - lo_) / width_));
        for (int c = std::max(0, b - 1); c <= std::min(n_ - 1, b + 1); ++c) {
            for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) {
                f(items_[k]);
            }
        }
    }

private:
    int bin(Scalar x) const {
        return std::clamp(static_cast<int>((x - lo_) / width_), 0, n_ - 1);
    }
    Scalar width_;
    Scalar lo_ = 0;
    int n_ = 0;
    std::vector<std::size_t> start_;
    std::vector<std::size_t> items_;
};

/// A particle seen from the probe line, possibly through a side wall: its x image.
struct LocalParticle {
    std::size_t j;
    Scalar x;
};

/// phi at (x, y) from the particles 'local', with their mirror images below the bed so that
/// a wet bed reads phi = 1 (a flat bed: walls themselves are not counted).
Scalar phiAt(const ParticleSet& ps, const std::vector<LocalParticle>& local,
             const kernels::RenormalisedGaussian& K, Scalar x, Scalar y, Scalar bedY) {
    Scalar f = 0;
    for (const LocalParticle& l : local) {
        const Vector2& r = ps.position[l.j];
        const Scalar dX2 = (x - l.x) * (x - l.x);
        const Scalar dY = y - r.y();
        const Scalar dYm = y - (2 * bedY - r.y());
        f += (K.W(dX2 + dY * dY) + K.W(dX2 + dYm * dYm)) * ps.mass[l.j] / ps.rho[l.j];
    }
    return f;
}

} // namespace

Scalar fluidFraction(const ParticleSet& ps, const Vector2& r, const SurfaceParams& params) {
    const kernels::RenormalisedGaussian K(params.hByDx * params.dx);
    Scalar phi = 0;
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (ps.kind[j] != ParticleKind::wall) {
            phi += K.W((r - ps.position[j]).squaredNorm()) * ps.mass[j] / ps.rho[j];
        }
    }
    return phi;
}

std::vector<Scalar> surfaceDepths(const ParticleSet& ps, const std::vector<Scalar>& xs,
                                  const SurfaceParams& params) {
    const kernels::RenormalisedGaussian K(params.hByDx * params.dx);
    const ColumnBins bins(ps, K.support());
    const Scalar dy = 0.25 * params.dx;
    std::vector<Scalar> depth(xs.size(), 0);
    std::vector<LocalParticle> local;
    for (std::size_t p = 0; p < xs.size(); ++p) {
        const Scalar x = xs[p];
        local.clear();
        const Scalar bedY = params.floor.at(x);
        Scalar top = bedY;
        bins.near(x, [&](std::size_t j) {
            if (std::abs(ps.position[j].x() - x) < K.support()) {
                local.push_back({j, ps.position[j].x()});
                top = std::max(top, ps.position[j].y() + K.support());
            }
        });
        // Images through the side walls: particles within a support of the probe's mirror.
        for (const Scalar wall : {params.wallLeft, params.wallRight}) {
            if (!std::isfinite(wall) || std::abs(x - wall) >= K.support()) {
                continue;
            }
            const Scalar xm = 2 * wall - x;
            bins.near(xm, [&](std::size_t j) {
                const Scalar xi = 2 * wall - ps.position[j].x();
                if (std::abs(xi - x) < K.support()) {
                    local.push_back({j, xi});
                }
            });
        }
        if (local.empty()) {
            continue;
        }
        top = std::min(top, params.yMax);
        const int nSamples = static_cast<int>((top - bedY) / dy) + 2;
        Scalar prevY = bedY, prevPhi = 0;
        bool found = false;
        for (int s = 0; s < nSamples; ++s) {
            const Scalar y = bedY + s * dy;
            const Scalar f = phiAt(ps, local, K, x, y, bedY);
            if (f < params.level) {
                if (s > 0) {
                    const Scalar t = (prevPhi - params.level) / (prevPhi - f);
                    depth[p] = prevY + t * (y - prevY) - bedY;
                }
                found = true; // s == 0: dry at the bed
                break;
            }
            prevY = y;
            prevPhi = f;
        }
        if (!found) {
            depth[p] = top - bedY;
        }
    }
    return depth;
}

} // namespace wcsph::sampling
