#include "sampling/SurfaceStatistics.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <limits>

namespace wcsph::sampling {

namespace {
constexpr Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();

/// Fluid particles with their probe bin and the surface depth at their x.
template <class F>
void forEachFluid(const ParticleSet& ps, const DepthProfile& surface, F&& f) {
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (ps.kind[j] != ParticleKind::fluid) {
            continue;
        }
        const long b = probeBin(surface.x, ps.position[j].x());
        if (b >= 0) {
            f(j, static_cast<std::size_t>(b), depthAt(surface, ps.position[j].x()));
        }
    }
}
} // namespace

void BinnedSums::add(const BinnedSums& other) {
    if (other.size() != size()) {
        throw Error("BinnedSums::add: different bin counts");
    }
    for (std::size_t i = 0; i < size(); ++i) {
        sum[i] += other.sum[i];
        count[i] += other.count[i];
    }
}

long probeBin(const std::vector<Scalar>& xs, Scalar x) {
    if (xs.size() < 2 || !std::isfinite(x)) {
        return -1;
    }
    const Scalar spacing = xs[1] - xs[0];
    const Scalar k = std::floor((x - xs.front()) / spacing + 0.5);
    if (!(k >= 0 && k < static_cast<Scalar>(xs.size()))) {
        return -1;
    }
    return static_cast<long>(k);
}

namespace {
/// The floor under each probe (the depths of 'surface' are measured from it).
std::vector<Scalar> floorLevels(const DepthProfile& surface, const Floor& floor) {
    std::vector<Scalar> base(surface.size());
    for (std::size_t k = 0; k < surface.size(); ++k) {
        base[k] = floor.at(surface.x[k]);
    }
    return base;
}
} // namespace

BinnedSums surfaceVelocitySums(const ParticleSet& ps, const DepthProfile& surface, Scalar layer,
                               const Floor& floor) {
    BinnedSums b(surface.size());
    const std::vector<Scalar> base = floorLevels(surface, floor);
    forEachFluid(ps, surface, [&](std::size_t j, std::size_t bin, Scalar eta) {
        if (ps.position[j].y() >= base[bin] + eta - layer) {
            b.sum[bin] += ps.velocity[j].x();
            b.count[bin] += 1;
        }
    });
    return b;
}

BinnedSums pressureDeviationSums(const ParticleSet& ps, const DepthProfile& surface,
                                 Scalar rho0, Scalar g, Scalar pRef, const Floor& floor) {
    BinnedSums b(surface.size());
    const std::vector<Scalar> base = floorLevels(surface, floor);
    forEachFluid(ps, surface, [&](std::size_t j, std::size_t bin, Scalar eta) {
        const Scalar pHydro = rho0 * g * (base[bin] + eta - ps.position[j].y());
        const Scalar d = (ps.p[j] - pHydro) / pRef;
        b.sum[bin] += d * d;
        b.count[bin] += 1;
    });
    return b;
}

std::vector<Scalar> pooledMean(const BinnedSums& bins, const std::vector<Scalar>& xs,
                               Scalar width) {
    if (bins.size() != xs.size()) {
        throw Error("pooledMean: bins and probes differ in number");
    }
    std::vector<Scalar> out(xs.size(), nan);
    const Scalar half = width > 0 ? 0.5 * width * (1 + 1e-12) : 0;
    // Two-pointer window over the sorted probes with running sums: O(n).
    std::size_t lo = 0, hi = 0;
    Scalar s = 0, c = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
        while (hi < xs.size() && xs[hi] <= xs[i] + half) {
            s += bins.sum[hi];
            c += bins.count[hi++];
        }
        while (xs[lo] < xs[i] - half) {
            s -= bins.sum[lo];
            c -= bins.count[lo++];
        }
        if (c > 0.5) { // counts are whole numbers: c >= 1
            out[i] = s / c;
        }
    }
    return out;
}

Scalar pooledRms(const BinnedSums& bins, const std::vector<Scalar>& xs, const XRange& range) {
    Scalar s = 0, c = 0;
    for (std::size_t i = 0; i < xs.size() && i < bins.size(); ++i) {
        if (range.contains(xs[i])) {
            s += bins.sum[i];
            c += bins.count[i];
        }
    }
    return c > 0 ? std::sqrt(s / c) : nan;
}

Scalar meanPooledRms(const std::vector<BinnedSums>& perTime, const std::vector<Scalar>& xs,
                     const XRange& range) {
    Scalar s = 0;
    std::size_t n = 0;
    for (const BinnedSums& b : perTime) {
        const Scalar r = pooledRms(b, xs, range);
        if (std::isfinite(r)) {
            s += r;
            ++n;
        }
    }
    return n > 0 ? s / static_cast<Scalar>(n) : nan;
}

SurfaceWindow surfaceWindow(const std::vector<DepthProfile>& profiles) {
    SurfaceWindow w;
    w.mean = meanProfile(profiles);
    w.rms.assign(w.mean.size(), 0);
    if (profiles.empty()) {
        return w;
    }
    for (const DepthProfile& p : profiles) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Scalar d = p.h[i] - w.mean.h[i];
            w.rms[i] += d * d;
        }
    }
    for (Scalar& r : w.rms) {
        r = std::sqrt(r / static_cast<Scalar>(profiles.size()));
    }
    return w;
}

Scalar rangeMean(const std::vector<Scalar>& v, const std::vector<Scalar>& xs,
                 const XRange& range) {
    Scalar s = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < xs.size() && i < v.size(); ++i) {
        if (range.contains(xs[i]) && std::isfinite(v[i])) {
            s += v[i];
            ++n;
        }
    }
    return n > 0 ? s / static_cast<Scalar>(n) : nan;
}

long rangeArgMax(const std::vector<Scalar>& v, const std::vector<Scalar>& xs,
                 const XRange& range) {
    long best = -1;
    for (std::size_t i = 0; i < xs.size() && i < v.size(); ++i) {
        if (range.contains(xs[i]) && std::isfinite(v[i]) &&
            (best < 0 || v[i] > v[static_cast<std::size_t>(best)])) {
            best = static_cast<long>(i);
        }
    }
    return best;
}

} // namespace wcsph::sampling
