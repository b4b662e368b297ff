#pragma once
/// \file GhostWalls.hpp
/// \brief Fixed ghost wall particles (Marrone et al. 2011 / Federico et al. 2012).
///
/// Each wall particle k sits inside the wall on the particle lattice and never moves. Its
/// interpolation node r_I ('mirror' field) is its image across the wall (through the corner
/// point near corners). Before every force evaluation its values are set from the fluid
/// around r_I by a Shepard-normalised kernel interpolation over non-wall particles:
///   f_I = SUM_j f_j W(r_I - r_j) V_j / SUM_j W(r_I - r_j) V_j
///   p_k   = p_I + rho_I g . (r_k - r_I)            (hydrostatic correction, per neighbour)
///   rho_k = rho(p_k)                                (inverse EOS)
///   u_k   = u_I - 2 (u_I . n) n                     (free slip: normal component reversed)
///   u_k   = -u_I                                    (no slip, wall at rest)
/// with n = (r_I - r_k)/|r_I - r_k| the wall normal into the fluid. A node with no fluid
/// within the support (dry wall) gets p = 0, rho = rho0, u = 0.
///
/// Separation (sphSchemes walls { separation yes; }, WallParams::separation): where air can
/// reach, the wall pushes water and never pulls it, as at a ventilated gate lip or a sill's
/// crest. Submerged water under (gauge) tension stays held, as the paper's walls hold it:
/// there is no air to separate into. At a ghost: a negative pressure becomes 0 where the
/// node's support holds air (nearAir), and a dry node in the open (its image is air, not a
/// solid: insideSolid) is flagged in 'dry' (one flag per wall of the list) so that the pair
/// loops give the ghost no volume: a ghost at rest with rho0 would otherwise act as a
/// no-slip solid on a jet that leaves the wall (the artificial viscosity acts on every
/// pair). The third part, no negative fluid pressure on the wall pairs of a particle near
/// a free surface, is the scheme's (PairLoops::removeWallTension). Without them water
/// clings to a gate's lip under the -300 Pa the kernel-rounded corner produces, and the jet
/// leaves 20 % too thick (doc/validation.md, "Sluice gate").

#include "boundaries/walls/GhostPair.hpp"
#include "core/Types.hpp"
#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/neighbours/Candidates.hpp"
#include "sph/neighbours/NeighbourLoop.hpp"
#include "sph/physics/EquationOfState.hpp"

#include <algorithm>
#include <limits>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace wcsph::boundaries {

enum class WallSlip { freeSlip, noSlip };

struct WallParams {
    sph::EosParams eos; ///< rho0 [kg/m3], c0 [m/s]
    Vector2 g = Vector2(0, -9.81);
    WallSlip slip = WallSlip::freeSlip;
    /// Below this Shepard sum the node counts as dry (fraction of a full support, ~1).
    Scalar minShepard = 0.1;
    bool separation = false; ///< the wall never pulls (see the file's comment)
    Scalar solidReach2 = 0;  ///< (0.75 dx)^2: a node this close to a ghost lies in a solid
};

/// The ghost-wall update as a body of sph::NeighbourLoop over the wall particles
/// wallIndex[0 .. n): reads the flat copies 'a' of the particle state (PairArrays, packed
/// after the buffers imposed their state; its volFluid is 0 on wall particles, which masks
/// them out of the sums) and writes p, rho and velocity of those wall particles in 'ps'.
/// single: the AVX2 path runs 8 float lanes over PairArrays' float copies of the non-wall
/// particles (sphSchemes pairPrecision single); the lane sums and the wall state are double.
template <class Kernel, bool single = false> struct GhostWallUpdate {
    using Result = sph::NoResult;
    static constexpr bool hasScalar = false;
    static constexpr std::ptrdiff_t blockSize = 64;

    ParticleSet& ps;
    const PairArrays& a;
    const CellList& cells;
    Kernel K;
    WallParams wp;
    const std::uint32_t* wallIndex;
    /// With separation: out, per wall of the list, 1 where the node is dry (else 0).
    std::uint8_t* dry = nullptr;

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t w0, std::ptrdiff_t w1, Result&) const {
        namespace simd = kernels::simd;
        using T = std::conditional_t<single && W == 4, simd::Vf<8>, simd::Vd<W>>;
        using E = simd::ElementOf<T>;
        constexpr bool f32 = std::is_same_v<E, float>;
        const Kernel Kl = K; // a local copy: its constants stay in registers
        E s2;
        if constexpr (f32) {
            s2 = sph::floatCut(Kl.support2()); // widened as the force loop's cut
        } else {
            s2 = Kl.support2();
        }
        const GhostPairParams<E> c{static_cast<E>(wp.g.x()), static_cast<E>(wp.g.y())};
        if constexpr (f32) {
            runFloat<T>(w0, w1, Kl, s2, c);
        } else {
            const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
            for (std::ptrdiff_t w = w0; w < w1; ++w) {
                const std::uint32_t k = wallIndex[w];
                const Vector2 node = ps.mirror[k];
                const Vector2 xk = ps.position[k];
                ShepardSums<T> s;
                sph::forEachCandidate<T, false>(
                    cells, node, node.x(), node.y(), pos, s2,
                    [&](std::uint32_t j, T, T, T r2, auto in) __attribute__((always_inline)) {
                        const T wV =
                            simd::keep(Kl.WIn(r2) * simd::load<T>(a.volFluid.data() + j), in);
                        ghostPair(wV, xk.x() - pos.xs<T>(j), xk.y() - pos.ys<T>(j),
                                  neighbourState<T>(j), c, s);
                    });
                finish(w, k, node, xk, laneSums(s));
            }
        }
    }

    /// The float lanes, over the non-wall particles alone (PairArrays::nonWall): the ghosts
    /// of the candidate ranges are skipped, not loaded and masked. Consecutive walls whose
    /// nodes lie in one cell (the layers of a bed column, mostly) share their candidate
    /// ranges, so up to 'maxGroup' of them run over the candidates together: the candidates'
    /// positions and state are loaded, and their positions taken relative to the cell's
    /// centre, once for the group. Each node's relative position is then the centre's plus
    /// the node's offset from the centre, the same for a node alone or in a group: results do
    /// not depend on the grouping (nor on the blocks, the threads or a decomposition).
    static constexpr int maxGroup = 4;
    template <class T>
    [[gnu::always_inline]] void runFloat(std::ptrdiff_t w0, std::ptrdiff_t w1, const Kernel& Kl,
                                         float s2, const GhostPairParams<float>& c) const {
        std::ptrdiff_t w = w0;
        while (w < w1) {
            const int cell = cells.cellOf(ps.mirror[wallIndex[w]]);
            int g = 1;
            while (g < maxGroup && w + g < w1 &&
                   cells.cellOf(ps.mirror[wallIndex[w + g]]) == cell) {
                ++g;
            }
            if (g == 4) {
                groupFloat<T, 4>(w, cell, Kl, s2, c);
            } else if (g == 3) {
                groupFloat<T, 3>(w, cell, Kl, s2, c);
            } else if (g == 2) {
                groupFloat<T, 2>(w, cell, Kl, s2, c);
            } else {
                groupFloat<T, 1>(w, cell, Kl, s2, c);
            }
            w += g;
        }
    }

    /// Walls w .. w + G - 1, whose nodes lie in 'cell'.
    template <class T, int G>
    [[gnu::always_inline]] void groupFloat(std::ptrdiff_t w, int cell, const Kernel& Kl, float s2,
                                           const GhostPairParams<float>& c) const {
        namespace simd = kernels::simd;
        const PairArrays::NonWall& nw = a.nonWall;
        const sph::FlatPositions<double> pos{nw.x.data(), nw.y.data()};
        const sph::NonWallParticles ranges{nw.before.data()};
        const float rhoRef = static_cast<float>(a.rhoRef);
        const Vector2 centre = cells.cellCentre(cell);
        float ox[G], oy[G], kx[G], ky[G];
        for (int m = 0; m < G; ++m) {
            const std::uint32_t k = wallIndex[w + m];
            const Vector2 node = ps.mirror[k];
            const Vector2 xk = ps.position[k];
            // r_I - r_j = (r_I - centre) + (centre - r_j); r_k - r_j = (r_k - r_I) + (r_I - r_j):
            // float lanes never hold an absolute position.
            ox[m] = static_cast<float>(node.x() - centre.x());
            oy[m] = static_cast<float>(node.y() - centre.y());
            kx[m] = static_cast<float>(xk.x() - node.x());
            ky[m] = static_cast<float>(xk.y() - node.y());
        }
        ShepardSums<T> s[G];
        // The support cut is per node (below): the candidate loop's own cut is off.
        sph::forEachCandidate<T, false>(
            cells, ps.mirror[wallIndex[w]], centre.x(), centre.y(), pos,
            std::numeric_limits<float>::infinity(),
            [&](std::uint32_t j, T cx, T cy, T, auto valid) __attribute__((always_inline)) {
                const T vol = simd::load<T>(nw.vol.data() + j);
                const sph::PairState<T> sj{simd::load<T>(nw.ux.data() + j),
                                           simd::load<T>(nw.uy.data() + j),
                                           simd::load<T>(nw.drho.data() + j) + rhoRef,
                                           simd::load<T>(nw.p.data() + j)};
                for (int m = 0; m < G; ++m) {
                    const T rx = cx + ox[m];
                    const T ry = cy + oy[m];
                    const T r2 = rx * rx + ry * ry;
                    const T wV = simd::keep(Kl.WIn(r2) * vol, valid & (r2 < s2));
                    ghostPair(wV, kx[m] + rx, ky[m] + ry, sj, c, s[m]);
                }
            },
            ranges);
        for (int m = 0; m < G; ++m) {
            const std::uint32_t k = wallIndex[w + m];
            finish(w + m, k, ps.mirror[k], ps.position[k], laneSumsDouble(s[m]));
        }
    }

    /// Separation's tests at a node, for the few ghosts that need them (dry, or under
    /// tension), in a scalar pass over the packed state: every particle with a volume
    /// (fluid, buffers, walls) counts. nearAir: the first moment of the neighbours,
    /// h |SUM grad W(node - r_j) V_j|, is above 0.03 (0 in a full support, loose or not;
    /// 0.49, 0.16, 0.017 on the first three rows under a flat surface). insideSolid: the
    /// nearest particle is a wall particle within 0.75 dx (a node in the open next to a
    /// wall is at least a spacing from the first ghost row).
    bool nearAir(const Vector2& node) const {
        Vector2 m = Vector2::Zero();
        const Scalar s2 = K.support2();
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        sph::forEachCandidate<double, false>(
            cells, node, node.x(), node.y(), pos, s2,
            [&](std::uint32_t j, double, double, double, kernels::simd::AllLanes) {
                const Vector2 r(node.x() - a.x[j], node.y() - a.y[j]);
                const Scalar r2 = r.squaredNorm();
                if (r2 < s2 && r2 > 0) {
                    m += K.F(r2) * a.vol[j] * r;
                }
            });
        return K.h() * m.norm() > 0.03;
    }
    bool insideSolid(const Vector2& node) const {
        Scalar best = 1e300;
        bool wall = false;
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        sph::forEachCandidate<double, false>(
            cells, node, node.x(), node.y(), pos, K.support2(),
            [&](std::uint32_t j, double, double, double, kernels::simd::AllLanes) {
                if (!(a.vol[j] > 0)) {
                    return; // padding
                }
                const Scalar r2 = (node - Vector2(a.x[j], a.y[j])).squaredNorm();
                if (r2 < best) {
                    best = r2;
                    wall = a.volFluid[j] == 0;
                }
            });
        return wall && best < wp.solidReach2;
    }

    template <class T>
    [[gnu::always_inline]] sph::PairState<T> neighbourState(std::uint32_t j) const {
        namespace simd = kernels::simd;
        return {simd::load<T>(a.ux.data() + j), simd::load<T>(a.uy.data() + j),
                simd::load<T>(a.rho.data() + j), simd::load<T>(a.p.data() + j)};
    }

    /// Wall particle k from the Shepard sums around its node.
    [[gnu::always_inline]] void finish(std::ptrdiff_t w, std::uint32_t k, const Vector2& node,
                                       const Vector2& xk, const ShepardSums<double>& s) const {
        const bool isDry = s.w < wp.minShepard;
        if (dry) {
            // A dry node in the open (its image is air) takes the ghost out; one inside a
            // solid (a deep ghost, a corner's) keeps the paper's dry values.
            dry[w] = isDry && !insideSolid(node) ? 1 : 0;
        }
        if (isDry) {
            ps.p[k] = 0;
            ps.rho[k] = wp.eos.rho0;
            ps.velocity[k].setZero();
            return;
        }
        const Scalar inv = 1.0 / s.w;
        const Vector2 uI(s.ux * inv, s.uy * inv);
        Scalar pK = s.p * inv;
        if (wp.separation && pK < 0 && nearAir(node)) {
            pK = 0; // air reaches the node: the wall cannot hold its water under tension
        }
        ps.p[k] = pK;
        ps.rho[k] = sph::density(pK, wp.eos);
        if (wp.slip == WallSlip::freeSlip) {
            Vector2 nrm = node - xk;
            const Scalar len = nrm.norm();
            nrm /= (len > 0 ? len : 1.0);
            ps.velocity[k] = uI - 2.0 * uI.dot(nrm) * nrm;
        } else {
            ps.velocity[k] = -uI;
        }
    }
};

/// Update every wall particle of 'ps' from the non-wall particles binned in 'cells'
/// (the cell list must describe the current order of 'ps'). Convenience form that packs
/// its own PairArrays (allocates) and runs the 2-wide loop; the scheme packs once per
/// evaluation and keeps its own NeighbourLoop.
template <class Kernel>
void updateGhostWalls(ParticleSet& ps, const CellList& cells, const Kernel& K,
                      const WallParams& wp, const std::vector<std::uint32_t>& wallIndex,
                      std::vector<std::uint8_t>* dry = nullptr) {
    PairArrays a;
    a.pack(ps);
    if (dry) {
        dry->assign(wallIndex.size(), 0);
    }
    const GhostWallUpdate<Kernel> body{ps, a, cells, K, wp, wallIndex.data(),
                                       dry ? dry->data() : nullptr};
    sph::NeighbourLoop<GhostWallUpdate<Kernel>>(2)(body,
                                                   static_cast<std::ptrdiff_t>(wallIndex.size()));
}

} // namespace wcsph::boundaries
