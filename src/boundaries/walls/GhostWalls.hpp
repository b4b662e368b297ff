#pragma once
/// \file GhostWalls.hpp
/// \brief Fixed ghost wall particles (Marrone et al. 2011 / Federico et al. 2012).
///
/// Each wall particle k sits inside the wall on the particle lattice and never moves. Its
/// interpolation node r_I ('mirror' field) is its image across the wall (through the corner
/// point near corners). Before every force evaluation its values are set from the fluid
/// around r_I by a Shepard-normalised kernel interpolation over non-wall particles:
///   f_I = SUM_j f_j W(r_I - r_j) V_j / SUM_j W(r_I - r_j) V_j
///   p_k   = p_I + rho_I g . (r_k - r_I)            (hydrostatic correction)
///   rho_k = rho0 + p_k / c0^2                       (linear EOS)
///   u_k   = u_I - 2 (u_I . n) n                     (free slip: normal component reversed)
///   u_k   = -u_I                                    (no slip, wall at rest)
/// with n = (r_I - r_k)/|r_I - r_k| the wall normal into the fluid. A node with no fluid
/// within the support (dry wall) gets p = 0, rho = rho0, u = 0.

#include "core/Types.hpp"
#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>

namespace wcsph::boundaries {

enum class WallSlip { freeSlip, noSlip };

struct WallParams {
    Scalar rho0 = 1000;
    Scalar c0 = 10;
    Vector2 g = Vector2(0, -9.81);
    WallSlip slip = WallSlip::freeSlip;
    /// Below this Shepard sum the node counts as dry (fraction of a full support, ~1).
    Scalar minShepard = 0.1;
};

/// Update every wall particle of 'ps' from the non-wall particles binned in 'cells'
/// (the cell list must describe the current order of 'ps'). Parallel over wall particles;
/// each thread writes only its own wall particle, so there is no race.
template <class Kernel>
void updateGhostWalls(ParticleSet& ps, const CellList& cells, const Kernel& K,
                      const WallParams& wp, const std::vector<std::uint32_t>& wallIndex) {
    const Scalar c02 = wp.c0 * wp.c0;
    const auto n = static_cast<std::ptrdiff_t>(wallIndex.size());
    const Vector2* x = ps.position.data();
    const Vector2* u = ps.velocity.data();
    const Scalar* rho = ps.rho.data();
    const Scalar* p = ps.p.data();
    const Scalar* m = ps.mass.data();
    const ParticleKind* kind = ps.kind.data();
#pragma omp parallel for schedule(static) if (n > 1024)
    for (std::ptrdiff_t w = 0; w < n; ++w) {
        const std::uint32_t k = wallIndex[w];
        const Vector2 node = ps.mirror[k];
        const Vector2 xk = x[k];
        Scalar sumW = 0, sumP = 0;
        Vector2 sumU = Vector2::Zero();
        cells.forEachRowRange(node, [&](std::uint32_t b, std::uint32_t e) {
            for (std::uint32_t j = b; j < e; ++j) {
                if (kind[j] == ParticleKind::wall) {
                    continue;
                }
                const Scalar r2 = (node - x[j]).squaredNorm();
                if (r2 >= K.support2()) {
                    continue;
                }
                const Scalar wV = K.W(r2) * m[j] / rho[j];
                sumW += wV;
                sumP += (p[j] + rho[j] * wp.g.dot(xk - x[j])) * wV;
                sumU += u[j] * wV;
            }
        });
        if (sumW < wp.minShepard) {
            ps.p[k] = 0;
            ps.rho[k] = wp.rho0;
            ps.velocity[k].setZero();
            continue;
        }
        const Scalar inv = 1.0 / sumW;
        const Vector2 uI = sumU * inv;
        const Scalar pK = sumP * inv;
        ps.p[k] = pK;
        ps.rho[k] = wp.rho0 + pK / c02;
        if (wp.slip == WallSlip::freeSlip) {
            Vector2 nrm = node - xk;
            const Scalar len = nrm.norm();
            nrm /= (len > 0 ? len : 1.0);
            ps.velocity[k] = uI - 2.0 * uI.dot(nrm) * nrm;
        } else {
            ps.velocity[k] = -uI;
        }
    }
}

} // namespace wcsph::boundaries
