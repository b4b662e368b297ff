#pragma once
/// \file SymmetricForces.hpp
/// \brief The force evaluation in symmetric form (sphSchemes pairLoop symmetric): each pair
/// evaluated once and its terms applied to both particles (Newton's third law), in 8 float
/// lanes on AVX2. FluidForces.hpp is the gather form; both give the same rates to float
/// round-off (doc/performance.md, "Symmetric pairs").
///
/// Which pairs. Cells are row-major with x fastest, so the half of a particle's 3 x 3
/// neighbourhood that meets each pair once is two contiguous index ranges: its own row after
/// itself, and the row above. The ranges are those of the cell the particle is stored in
/// (not the cell of its current position): every pair within the support is then met exactly
/// once, because stored positions lie within one cell size of each other (the skin). Every
/// particle is an i; a lane counts where either side is fluid ('own': halo copies are
/// walls there, so their sums are dropped), and each side receives its terms only if it is
/// fluid. Wall ghosts and buffer particles enter as in the gather form: their state is what
/// the fluid sees.
///
/// The terms of pair (i, j), rIJ = r_i - r_j, F = F(r^2) <= 0 (grad_i W_ij = rIJ F):
///   t = alpha h c0 rho0 pi_ij - (p_i + p_j),  pi_ij = uIJ.rIJ / (r^2 + eta^2)
///   i: px += t F rIJ V_j,  div += uIJ.rIJ F V_j,  diff += dRho (-r^2 F)/(r^2+eta^2) V_j
///   j: px -= t F rIJ V_i,  div += uIJ.rIJ F V_i,  diff -= dRho (-r^2 F)/(r^2+eta^2) V_i
/// (grad_j W_ji = -rIJ F; pi, t and uIJ.rIJ are symmetric; dRho changes sign). The i side
/// sums its lanes in float and adds them in double, as the gather form; the j side is a
/// read-modify-write of 8 consecutive float sums per quantity (each particle gets about 23
/// terms that way). The rates come from the two sides added in double.
///
/// Threads and determinism. The columns of the cell list are cut into chunks of 2 xSplit
/// columns (at least two cell sizes). A chunk's particles write only into the columns within
/// xSplit of its own, so chunks of one colour (even, then odd) run concurrently without
/// touching the same sums, and each sum receives its terms from at most one chunk of each
/// colour, in that chunk's fixed order (rows upwards, index order along a row). The chunks
/// are numbered from the global cell grid: the result depends neither on the thread count nor
/// on the schedule, and a processor of a decomposed run (its cells the global grid, its halo
/// copies as j) adds every sum of its own particles in the serial run's order. The last,
/// partial vector of a range is read and written with masked AVX2 loads and stores, so that
/// no chunk writes past its ranges.

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "solvers/wcsph/FluidForces.hpp"
#include "sph/kernels/Simd.hpp"
#include "sph/physics/FluidPair.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#if defined(__GNUC__) && defined(__x86_64__)
#define WCSPH_SYMMETRIC_PAIRS 1
#include <immintrin.h>
#else
#define WCSPH_SYMMETRIC_PAIRS 0
#endif

#if WCSPH_SYMMETRIC_PAIRS

// The vector types are only ever used inside inline functions: no ABI crosses a call.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace wcsph::solvers {

/// The per-particle sums of the symmetric loop, reused between evaluations.
struct SymmetricSums {
    std::vector<double> px, py, div, diff; ///< the i side (double)
    std::vector<float> jx, jy, jdiv, jdiff; ///< the j side (float, padded)
    std::vector<float> fluid;               ///< 1 where the particle's rates are computed

    void resize(std::size_t n) {
        for (auto* v : {&px, &py, &div, &diff}) {
            v->resize(n);
        }
        for (auto* v : {&jx, &jy, &jdiv, &jdiff, &fluid}) {
            v->resize(n + PairArrays::padding);
        }
    }
};

namespace symmetric {

using T = kernels::simd::Vf<8>;
using I = kernels::simd::IntOf<T>;

/// out[j .. j + 7] += v; where the range ends inside these 8 lanes ('full' false) only the
/// lanes of 'valid' are read and written (another chunk may own the particles after it).
[[gnu::always_inline, gnu::target("arch=x86-64-v3")]] inline void add(float* out, T v, bool full,
                                                                     I valid) {
    if (full) {
        const T o = kernels::simd::load<T>(out) + v;
        __builtin_memcpy(out, &o, sizeof(T));
    } else {
        const __m256i m = (__m256i)valid;
        const T o = (T)_mm256_maskload_ps(out, m) + v;
        _mm256_maskstore_ps(out, m, (__m256)o);
    }
}

/// Whether any lane of the mask is set.
[[gnu::always_inline, gnu::target("arch=x86-64-v3")]] inline bool any(I m) {
    return !_mm256_testz_si256((__m256i)m, (__m256i)m);
}

} // namespace symmetric

template <class Kernel> struct SymmetricForces {
    const PairArrays& a; ///< the state, packed after the walls' update (with float copies)
    const CellList& cells;
    const ParticleKind* own; ///< fluid: the particles whose rates are computed
    Kernel K;
    sph::FluidPairParams<double> c;
    Vector2* acc;  ///< out: acceleration [m/s2]
    Scalar* drho;  ///< out: density rate [kg/(m3 s)]
    SymmetricSums& s;

    /// Columns per chunk: at least 2 xSplit (a cell size either side of a chunk's own).
    int chunkColumns() const { return 2 * cells.xSplit(); }
    /// Chunks over the inner columns of the cell list.
    int chunks() const {
        const int inner = cells.nx() - 2 * cells.xSplit();
        return (inner + chunkColumns() - 1) / chunkColumns();
    }

    /// The particles stored in chunk k's cells.
    std::uint64_t chunkParticles(int k) const {
        const int xs = cells.xSplit(), nx = cells.nx();
        const int x0 = xs + k * chunkColumns();
        const int x1 = std::min(x0 + chunkColumns(), nx - xs);
        std::uint64_t count = 0;
        for (int iy = 1; iy + 1 < cells.ny(); ++iy) {
            count += cells.cellStart(iy * nx + x1) - cells.cellStart(iy * nx + x0);
        }
        return count;
    }

    /// Before the chunks: the j sums of [i0, i1) zeroed, the fluid mask set.
    void prepare(std::ptrdiff_t i0, std::ptrdiff_t i1) const {
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            s.jx[i] = s.jy[i] = s.jdiv[i] = s.jdiff[i] = 0.0f;
            s.fluid[i] = own[i] == ParticleKind::fluid ? 1.0f : 0.0f;
        }
    }
    /// The padding of the mask (lanes past the last particle are not fluid).
    void preparePadding() const {
        std::fill(s.fluid.begin() + static_cast<std::ptrdiff_t>(a.size()), s.fluid.end(), 0.0f);
    }

    /// The lanes of particle i's two ranges: the i side into (sx, sy, sd, sf) when i is
    /// fluid, the j side into the j sums. A template on fluidI so that each form is its own
    /// loop (the ghosts' form skips vectors without fluid).
    template <bool fluidI>
    [[gnu::always_inline, gnu::target("arch=x86-64-v3")]] inline void
    pairsOf(std::uint32_t i, const std::uint32_t (&begin)[2], const std::uint32_t (&end)[2],
            const Kernel& Kl, const sph::FluidPairParams<float>& ce, symmetric::T& piMax,
            symmetric::I& count) const {
        namespace simd = kernels::simd;
        using T = symmetric::T;
        using I = symmetric::I;
        const T lane = simd::laneNumbers<T>();
        const float* const fl = s.fluid.data();
        const double xi = a.x[i], yi = a.y[i];
        const float uxi = a.fux[i], uyi = a.fuy[i], ri = a.fdrho[i], pi = a.fp[i];
        const float Vi = a.fvol[i];
        T sx{}, sy{}, sd{}, sf{};
        for (int r = 0; r < 2; ++r) {
            const std::uint32_t e = end[r];
            for (std::uint32_t j = begin[r]; j < e; j += 8) {
                const bool full = j + 8 <= e;
                const I valid = lane < static_cast<float>(e - j);
                const T rx = simd::differenceFrom<T>(xi, a.x.data() + j);
                const T ry = simd::differenceFrom<T>(yi, a.y.data() + j);
                const T r2 = rx * rx + ry * ry;
                I in = (r2 < ce.s2) & (r2 > 0.0f) & valid;
                const I fluidJ = simd::load<T>(fl + j) > 0.0f;
                if constexpr (!fluidI) {
                    in = in & fluidJ;
                    if (!symmetric::any(in)) {
                        continue; // a ghost or buffer pair without fluid
                    }
                }
                const T F = simd::keep(Kl.FIn(r2), in);
                const T ux = uxi - simd::load<T>(a.fux.data() + j);
                const T uy = uyi - simd::load<T>(a.fuy.data() + j);
                const T pj = simd::load<T>(a.fp.data() + j);
                const T rj = simd::load<T>(a.fdrho.data() + j);
                const T inv = 1.0f / (r2 + ce.eta2);
                const T ur = ux * rx + uy * ry;
                const T piIJ = ur * inv;
                const T tF = (ce.viscCoeff * piIJ - (pi + pj)) * F;
                const T qx = tF * rx, qy = tF * ry, qd = ur * F;
                // rho^H_j - rho^H_i = -rho0 g.rIJ / c0^2
                const T dRho = (rj - ri) + (ce.hgx * rx + ce.hgy * ry);
                const T qf = dRho * (-(r2 * F)) * inv;
                piMax = simd::maxOf(piMax, simd::absKept(piIJ, in));
                if constexpr (fluidI) {
                    const T Vj = simd::load<T>(a.fvol.data() + j);
                    sx += qx * Vj;
                    sy += qy * Vj;
                    sd += qd * Vj;
                    sf += qf * Vj;
                    count -= in;
                    count -= in & fluidJ;
                } else {
                    count -= in;
                }
                symmetric::add(s.jx.data() + j, -(qx * Vi), full, valid);
                symmetric::add(s.jy.data() + j, -(qy * Vi), full, valid);
                symmetric::add(s.jdiv.data() + j, qd * Vi, full, valid);
                symmetric::add(s.jdiff.data() + j, -(qf * Vi), full, valid);
            }
        }
        if constexpr (fluidI) {
            s.px[i] = simd::sumDouble(sx);
            s.py[i] = simd::sumDouble(sy);
            s.div[i] = simd::sumDouble(sd);
            s.diff[i] = simd::sumDouble(sf);
        }
    }

    /// The pairs of the particles stored in chunk k's cells; the largest |pi| and the
    /// interactions (pair terms applied to a fluid particle, as the gather form counts them)
    /// into m.
    [[gnu::target("arch=x86-64-v3"), gnu::noinline]] void runChunk(int k, ForceMax& m) const {
        namespace simd = kernels::simd;
        const Kernel Kl = K; // a local copy: its constants stay in registers
        const sph::FluidPairParams<float> ce = sph::singlePrecision(c);
        const int xs = cells.xSplit(), nx = cells.nx(), ny = cells.ny();
        const int x0 = xs + k * chunkColumns();
        const int x1 = std::min(x0 + chunkColumns(), nx - xs);
        symmetric::T piMax{};
        symmetric::I count{};
        for (int iy = 1; iy + 1 < ny; ++iy) {
            for (int cx = x0; cx < x1; ++cx) {
                const int cell = iy * nx + cx;
                const std::uint32_t cEnd = cells.cellStart(cell + 1);
                // The ranges of the cell the particles are stored in (see the file comment):
                // the own row after the particle, the row above.
                const std::uint32_t rowEnd = cells.cellStart(cell + xs + 1);
                const std::uint32_t upBegin = cells.cellStart(cell + nx - xs);
                const std::uint32_t upEnd = cells.cellStart(cell + nx + xs + 1);
                for (std::uint32_t i = cells.cellStart(cell); i < cEnd; ++i) {
                    const std::uint32_t begin[2] = {i + 1, upBegin};
                    const std::uint32_t end[2] = {rowEnd, upEnd};
                    if (s.fluid[i] > 0) {
                        pairsOf<true>(i, begin, end, Kl, ce, piMax, count);
                    } else {
                        pairsOf<false>(i, begin, end, Kl, ce, piMax, count);
                    }
                }
            }
        }
        m.visc = std::max(m.visc, c.h * static_cast<double>(simd::maxLane(piMax)));
        m.count += static_cast<std::uint64_t>(simd::sum(count));
    }

    /// After both colours: the rates of [i0, i1) from the two sides, and their extremes.
    void finish(std::ptrdiff_t i0, std::ptrdiff_t i1, ForceMax& m) const {
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (own[i] != ParticleKind::fluid) {
                acc[i].setZero();
                drho[i] = 0;
                continue;
            }
            const sph::PairState<double> si{a.ux[i], a.uy[i], a.rho[i], a.p[i]};
            sph::FluidSums<double> sum;
            sum.px = s.px[i] + static_cast<double>(s.jx[i]);
            sum.py = s.py[i] + static_cast<double>(s.jy[i]);
            sum.div = s.div[i] + static_cast<double>(s.jdiv[i]);
            sum.diff = s.diff[i] + static_cast<double>(s.jdiff[i]);
            const sph::FluidRates<double> r = sph::fluidRates(si, sum, c);
            const Vector2 acc1(r.ax, r.ay);
            acc[i] = acc1;
            drho[i] = r.drho;
            m.a2 = std::max(m.a2, acc1.squaredNorm());
            m.u2 = std::max(m.u2, si.ux * si.ux + si.uy * si.uy);
        }
    }
};

} // namespace wcsph::solvers

#pragma GCC diagnostic pop

#endif // WCSPH_SYMMETRIC_PAIRS
