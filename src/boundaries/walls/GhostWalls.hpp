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
#include "sph/kernels/Kernels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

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

/// Update the wall particles wallIndex[w0 .. w1) from the flat copies 'a' of the particle
/// state (PairArrays, packed after the buffers imposed their state; its volFluid is 0 on
/// wall particles, which masks them out of the sums). Writes p, rho and velocity of those
/// wall particles in 'ps' only. The neighbour loop is branch-free over the contiguous row
/// ranges of the cell list, W candidates at a time (kernels::simd); the scheme calls this from its
/// instruction-set clones (WcsphScheme.cpp), so it must stay inline.
// The simd vectors never cross a call (all inline): the ABI note does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
template <int W, class Kernel>
[[gnu::always_inline]] inline void
updateGhostWallRange(ParticleSet& ps, const PairArrays& a, const CellList& cells,
                     const Kernel& K, const WallParams& wp, const std::uint32_t* wallIndex,
                     std::ptrdiff_t w0, std::ptrdiff_t w1) {
    const Scalar c02 = wp.c0 * wp.c0;
    const Scalar s2 = K.support2();
    const Scalar gx = wp.g.x(), gy = wp.g.y();
    const double* X = a.x.data();
    const double* Y = a.y.data();
    const double* UX = a.ux.data();
    const double* UY = a.uy.data();
    const double* R = a.rho.data();
    const double* P = a.p.data();
    const double* VF = a.volFluid.data();
    const Kernel Kl = K; // a local copy: its constants stay in registers
    using Vd = kernels::simd::Vd<W>;
    using Vi = kernels::simd::Vi<W>;
    // Lane numbers as doubles: one compare instruction at every width (SSE2 has no 64-bit
    // integer compare).
    const Vd lane = __builtin_convertvector(kernels::simd::iota<Vi>(), Vd);
    for (std::ptrdiff_t w = w0; w < w1; ++w) {
        const std::uint32_t k = wallIndex[w];
        const Vector2 node = ps.mirror[k];
        const Vector2 xk = ps.position[k];
        const double nodeX = node.x(), nodeY = node.y();
        const double xkX = xk.x(), xkY = xk.y();
        Vd vW{}, vP{}, vUx{}, vUy{};
        std::uint32_t rb[3], re[3];
        cells.rowRanges(node, rb, re);
        for (int row = 0; row < 3; ++row) {
            const std::uint32_t b = rb[row], e = re[row];
            for (std::uint32_t j = b; j < e; j += W) {
                // Lanes past e read the next particles or the padding, and are masked.
                const Vi valid = lane < static_cast<double>(e - j);
                const Vd xj = kernels::simd::load<Vd>(X + j);
                const Vd yj = kernels::simd::load<Vd>(Y + j);
                const Vd rx = nodeX - xj;
                const Vd ry = nodeY - yj;
                const Vd r2 = rx * rx + ry * ry;
                const Vi in = (r2 < s2) & valid;
                const Vd wV = kernels::simd::keep(Kl.WIn(r2) * kernels::simd::load<Vd>(VF + j), in);
                vW += wV;
                // Hydrostatic correction per neighbour: p_j + rho_j g . (r_k - r_j).
                vP += (kernels::simd::load<Vd>(P + j) +
                       kernels::simd::load<Vd>(R + j) * (gx * (xkX - xj) + gy * (xkY - yj))) *
                      wV;
                vUx += kernels::simd::load<Vd>(UX + j) * wV;
                vUy += kernels::simd::load<Vd>(UY + j) * wV;
            }
        }
        const Scalar sumW = kernels::simd::sum(vW), sumP = kernels::simd::sum(vP);
        const Scalar sumUx = kernels::simd::sum(vUx), sumUy = kernels::simd::sum(vUy);
        if (sumW < wp.minShepard) {
            ps.p[k] = 0;
            ps.rho[k] = wp.rho0;
            ps.velocity[k].setZero();
            continue;
        }
        const Scalar inv = 1.0 / sumW;
        const Vector2 uI(sumUx * inv, sumUy * inv);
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

#pragma GCC diagnostic pop

/// Update every wall particle of 'ps' from the non-wall particles binned in 'cells'
/// (the cell list must describe the current order of 'ps'). Parallel over wall particles;
/// each thread writes only its own wall particle, so there is no race. Convenience form
/// that packs its own PairArrays (allocates); the scheme packs once per evaluation and
/// calls updateGhostWallRange.
template <class Kernel>
void updateGhostWalls(ParticleSet& ps, const CellList& cells, const Kernel& K,
                      const WallParams& wp, const std::vector<std::uint32_t>& wallIndex) {
    PairArrays a;
    a.pack(ps);
    const auto n = static_cast<std::ptrdiff_t>(wallIndex.size());
    constexpr std::ptrdiff_t block = 64;
#pragma omp parallel for schedule(static) if (n > 1024)
    for (std::ptrdiff_t w = 0; w < n; w += block) {
        updateGhostWallRange<2>(ps, a, cells, K, wp, wallIndex.data(), w, std::min(n, w + block));
    }
}

} // namespace wcsph::boundaries
