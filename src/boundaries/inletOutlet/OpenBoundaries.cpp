#include "boundaries/inletOutlet/OpenBoundaries.hpp"

#include <algorithm>
#include <cmath>

namespace wcsph::boundaries {

OpenBoundaries::OpenBoundaries(const OpenBoundaryParams& params) : p_(params) {}

void OpenBoundaries::impose(ParticleSet& ps) const {
    const std::size_t n = ps.size();
    const Scalar c02 = p_.c0 * p_.c0;
    // Level in the outflow buffer: highest outlet particle + dx/2.
    Scalar eta = p_.bedY + p_.outflow.depth;
    if (p_.outflow.active) {
        Scalar top = -1e300;
        for (std::size_t i = 0; i < n; ++i) {
            if (ps.kind[i] == ParticleKind::outlet) {
                top = std::max(top, ps.position[i].y());
            }
        }
        if (top > -1e300) {
            eta = top + 0.5 * p_.dx;
        }
    }
    const Scalar etaIn = p_.bedY + p_.inflow.depth;
    for (std::size_t i = 0; i < n; ++i) {
        const ParticleKind k = ps.kind[i];
        if (k == ParticleKind::inlet) {
            const Scalar pr = p_.rho0 * p_.g * (etaIn - ps.position[i].y());
            ps.p[i] = pr;
            ps.rho[i] = p_.rho0 + pr / c02;
            ps.velocity[i] = Vector2(p_.inflow.velocity, 0);
        } else if (k == ParticleKind::outlet) {
            const Scalar pr = std::max<Scalar>(0, p_.rho0 * p_.g * (eta - ps.position[i].y()));
            ps.p[i] = pr;
            ps.rho[i] = p_.rho0 + pr / c02;
            ps.velocity[i] = Vector2(p_.outflow.velocity, 0);
        }
    }
}

void OpenBoundaries::advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const {
    const std::size_t n = ps.size();
    for (std::size_t i = 0; i < n; ++i) {
        const ParticleKind k = ps.kind[i];
        if (k == ParticleKind::inlet) {
            ps.position[i] = x0[i] + Vector2(dt * p_.inflow.velocity, 0);
        } else if (k == ParticleKind::outlet) {
            ps.position[i] = x0[i] + Vector2(dt * p_.outflow.velocity, 0);
        }
    }
}

void OpenBoundaries::transfer(ParticleSet& ps) {
    const std::size_t n = ps.size();
    remove_.assign(n, 0);
    bool anyRemoved = false;
    const Scalar span = p_.inflow.layers * p_.dx;
    for (std::size_t i = 0; i < n; ++i) {
        const ParticleKind k = ps.kind[i];
        const Scalar x = ps.position[i].x();
        if (k == ParticleKind::inlet && p_.inflow.active && x >= p_.inflow.xEnd) {
            ps.kind[i] = ParticleKind::fluid;
            ++counters_.entered;
            counters_.massIn += ps.mass[i];
            // Refill one lattice span upstream, same row: keeps the buffer a full lattice.
            const Vector2 xNew(x - span, ps.position[i].y());
            ps.add(xNew, ps.velocity[i], ps.rho[i], ps.p[i], ps.mass[i], ParticleKind::inlet,
                   nextId_++);
            ++counters_.created;
        } else if (k == ParticleKind::fluid) {
            if (p_.outflow.active && x >= p_.outflow.xStart) {
                ps.kind[i] = ParticleKind::outlet;
                ++counters_.toOutlet;
            } else if (p_.inflow.active && x < p_.inflow.xEnd) {
                // Fluid pushed back into the inflow buffer: it cannot stay there (the buffer
                // imposes the inflow state), so it is removed and counted as backflow.
                remove_[i] = 1;
                anyRemoved = true;
                ++counters_.backflow;
                counters_.massOut += ps.mass[i];
            }
        } else if (k == ParticleKind::outlet && x >= p_.outflow.xEnd) {
            remove_[i] = 1;
            anyRemoved = true;
            ++counters_.removed;
            counters_.massOut += ps.mass[i];
        }
    }
    if (anyRemoved) {
        remove_.resize(ps.size(), 0); // appended particles are kept
        ps.removeIf(remove_);
    }
}

} // namespace wcsph::boundaries
