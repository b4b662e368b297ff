#pragma once
/// \file SummationDensity.hpp
/// \brief The summation density of every fluid particle and how full its kernel support
/// is, as a body of sph::NeighbourLoop: what sphSchemes densityRelaxation relaxes the
/// continuity equation's density towards (WcsphScheme::relaxDensity, doc/validation.md,
/// "The volume of the tailwater").
///
/// Why: the continuity equation integrates a density that nothing ties to the spacing of
/// the particles. Behind a breaking roller the particle field comes out looser than its
/// volumes m / rho say (a Fr1 = 3.5 tailwater at h1/4 held 91 % of the lattice's number
/// density 10 mm below its surface while its density read hydrostatic): the surface rises
/// above the conjugate depth while the mass depth falls below it. The kernel sum of the
/// masses measures the spacing itself; where the support is full, it is the density the
/// particles' arrangement has.

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/neighbours/Candidates.hpp"
#include "sph/neighbours/NeighbourLoop.hpp"

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace wcsph::solvers {

/// For every fluid particle i (others: rhoSum = rho, edge = 1):
///   rhoSum_i = SUM_j m_j W_ij / S, S = dx^2 SUM_lattice W (the particle's own m_i W(0)
///   included, m_j = V_j rho_j), so that rhoSum = rho on a lattice of spacing dx;
///   edge_i   = |SUM_j grad_i W_ij| h dx^2, number-based (no volumes): 0 inside a full
///   support however loose the particles are, about 0.49, 0.16, 0.017 and 6e-4 on the
///   first four lattice rows under a flat free surface (Gaussian, h = 4/3 dx).
/// Every particle kind counts as a neighbour: the wall ghosts and the buffers fill the
/// support at the walls and the ends as water does.
template <class Kernel> struct SummationDensity {
    using Result = sph::NoResult;
    static constexpr bool hasScalar = true;
    static constexpr std::ptrdiff_t blockSize = 128;

    const PairArrays& a; ///< the state after the corrector and the shift
    const CellList& cells;
    const ParticleKind* kind;
    Kernel K;
    Scalar invLattice; ///< 1 / S
    Scalar edgeScale;  ///< h dx^2
    Scalar* rhoSum;    ///< out [kg/m3]
    Scalar* edge;      ///< out

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult&) const {
        using T = std::conditional_t<W == 1, double, kernels::simd::Vd<W>>;
        namespace simd = kernels::simd;
        const Kernel Kl = K; // a local copy: its constants stay in registers
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const double* V = a.vol.data();
        const double* rho = a.rho.data();
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid) {
                rhoSum[i] = a.rho[i];
                edge[i] = 1;
                continue;
            }
            const double xi = a.x[i], yi = a.y[i];
            T s{}, gx{}, gy{};
            sph::forEachCandidate<T, false>(
                cells, Vector2(xi, yi), xi, yi, pos, Kl.support2(),
                [&](std::uint32_t j, T rx, T ry, T r2, auto in) __attribute__((always_inline)) {
                    T Wk, Fk;
                    Kl.WFIn(r2, Wk, Fk);
                    const T m = simd::load<T>(V + j) * simd::load<T>(rho + j);
                    s += simd::keep(Wk * m, in);
                    gx += simd::keep(Fk * rx, in);
                    gy += simd::keep(Fk * ry, in);
                });
            const double sx = simd::sum(gx), sy = simd::sum(gy);
            rhoSum[i] = simd::sum(s) * invLattice;
            edge[i] = std::sqrt(sx * sx + sy * sy) * edgeScale;
        }
    }
};

/// dx^2 SUM over the square lattice of spacing dx of W (the node itself included): the
/// kernel sum of a lattice particle, for SummationDensity's normalisation.
template <class Kernel> Scalar latticeKernelSum(const Kernel& K, Scalar dx) {
    const int n = static_cast<int>(std::ceil(K.support() / dx)) + 1;
    Scalar sum = 0;
    for (int i = -n; i <= n; ++i) {
        for (int j = -n; j <= n; ++j) {
            const Scalar r2 = (i * dx) * (i * dx) + (j * dx) * (j * dx);
            if (r2 < K.support2()) {
                sum += K.WIn(r2);
            }
        }
    }
    return sum * dx * dx;
}

} // namespace wcsph::solvers
