#include "solvers/wcsph/StateCheck.hpp"

#include <limits>

#include "core/Error.hpp"
#include "sph/neighbours/Candidates.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace wcsph::solvers {

namespace {

std::string describe(const ParticleSet& ps, std::size_t i) {
    std::ostringstream s;
    s.precision(8);
    s << "particle id " << ps.id[i] << " (" << kindName(ps.kind[i]) << ") at ("
      << ps.position[i].x() << ", " << ps.position[i].y() << "), U = (" << ps.velocity[i].x()
      << ", " << ps.velocity[i].y() << "), rho = " << ps.rho[i];
    return s.str();
}

bool finiteFields(const ParticleSet& ps, std::size_t i) {
    const Vector2& x = ps.position[i];
    return std::isfinite(x.x()) && std::isfinite(x.y()) && std::isfinite(ps.velocity[i].x()) &&
           std::isfinite(ps.velocity[i].y()) && std::isfinite(ps.rho[i]);
}

/// The divergence of a fluid particle found across a wall ('how': the exact depth, if known).
[[noreturn]] void throwCrossed(const ParticleSet& ps, std::size_t i, Scalar time,
                               const std::string& how) {
    std::ostringstream s;
    s.precision(8);
    s << "at t = " << time << ": fluid particle crossed a wall" << how << ": " << describe(ps, i);
    throw DivergenceError(s.str());
}

bool inBox(const Vector2& x, const Vector2& lo, const Vector2& hi) {
    return x.x() >= lo.x() && x.x() <= hi.x() && x.y() >= lo.y() && x.y() <= hi.y();
}

} // namespace

void StateCheck::checkState(const ParticleSet& ps, Scalar time) const {
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
    std::ptrdiff_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n > 2048)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const bool inBand = std::abs(ps.rho[k] / p_.rho0 - 1.0) <= p_.densityBand;
        if (!finiteFields(ps, k) || !inBox(ps.position[k], p_.lo, p_.hi) ||
            (ps.kind[k] == ParticleKind::fluid && !inBand)) {
            bad = std::min(bad, i);
        }
    }
    if (bad == n) {
        return;
    }
    const auto i = static_cast<std::size_t>(bad);
    std::ostringstream s;
    s.precision(8);
    s << "at t = " << time << ": ";
    if (!finiteFields(ps, i)) {
        s << "NaN or Inf in the fields of ";
    } else if (!inBox(ps.position[i], p_.lo, p_.hi)) {
        s << "particle left the domain box (" << p_.lo.x() << ", " << p_.lo.y() << ") - ("
          << p_.hi.x() << ", " << p_.hi.y() << "): ";
    } else {
        s << "density outside the band rho0 (1 +/- " << p_.densityBand << "): ";
    }
    s << describe(ps, i);
    throw DivergenceError(s.str());
}

Scalar StateCheck::checkWalls(const ParticleSet& ps, const CellList& cells, Scalar time) const {
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
    if (p_.wallDistance) {
        // The basin's own geometry: exact near corners and thin structures, where a ghost's
        // wall point says little about which side of the solid a particle is on.
        std::ptrdiff_t bad = n;
        Scalar closest = std::numeric_limits<Scalar>::infinity();
        const Scalar reach = std::sqrt(p_.support2);
#pragma omp parallel for schedule(static) reduction(min : bad, closest) if (n > 2048)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (ps.kind[i] != ParticleKind::fluid) {
                continue;
            }
            const Scalar d = p_.wallDistance(ps.position[i]);
            if (d < reach) {
                closest = std::min(closest, d / p_.dx);
            }
            if (d < -0.5 * p_.dx) {
                bad = std::min(bad, i);
            }
        }
        if (bad < n) {
            std::ostringstream depth;
            depth.precision(8);
            depth << " (" << p_.wallDistance(ps.position[bad]) / p_.dx << " dx inside a solid)";
            throwCrossed(ps, static_cast<std::size_t>(bad), time, depth.str());
        }
        return closest;
    }
    const sph::PointPositions pos{ps.position.data()};
    std::ptrdiff_t bad = n;
    Scalar closest = std::numeric_limits<Scalar>::infinity();
#pragma omp parallel for schedule(static) reduction(min : bad, closest) if (n > 2048)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (ps.kind[i] != ParticleKind::fluid) {
            continue;
        }
        const Vector2 xi = ps.position[i];
        Scalar best = p_.support2;
        std::uint32_t kBest = 0;
        bool any = false;
        sph::forEachCandidate<double, false>(
            cells, xi, xi.x(), xi.y(), pos, p_.support2,
            [&](std::uint32_t j, double, double, double, kernels::simd::AllLanes) {
                if (ps.kind[j] != ParticleKind::wall) {
                    return;
                }
                // Only a ghost whose wall point the particle faces: next to the crest of a
                // block the nearest ghost may belong to the other face (the top), whose plane
                // the particle beside the block is below without being behind any wall.
                const Vector2 node = ps.mirror[j];
                const Vector2 surf = 0.5 * (ps.position[j] + node);
                const Vector2 nrm = (node - ps.position[j]).normalized();
                const Vector2 rel = xi - surf;
                if (std::abs(rel.x() * nrm.y() - rel.y() * nrm.x()) > 0.75 * p_.dx) {
                    return;
                }
                const Scalar r2 = (xi - ps.position[j]).squaredNorm();
                if (r2 < best) {
                    best = r2;
                    kBest = j;
                    any = true;
                }
            });
        if (any) {
            const Vector2 xk = ps.position[kBest];
            const Vector2 node = ps.mirror[kBest];
            const Vector2 surf = 0.5 * (xk + node);
            const Vector2 nrm = (node - xk).normalized();
            const Scalar distance = (xi - surf).dot(nrm);
            closest = std::min(closest, distance / p_.dx);
            if (distance < -0.5 * p_.dx) {
                bad = std::min(bad, i);
            }
        }
    }
    if (bad < n) {
        throwCrossed(ps, static_cast<std::size_t>(bad), time, "");
    }
    return closest;
}

} // namespace wcsph::solvers
