#include "sph/schemes/WcsphScheme.hpp"

#include "core/Error.hpp"
#include "particles/CellList.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

// The simd vectors (kernels::simd) never cross a call (all inline): the ABI note of
// -Wpsabi about 64-byte vectors does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace wcsph::sph {

class SchemeImplBase {
public:
    virtual ~SchemeImplBase() = default;
    virtual Scalar stableDeltaT(Scalar time) = 0;
    virtual void step(Scalar dt) = 0;
    virtual void checkWallsNow(Scalar time) = 0;
    virtual std::size_t scratchBytes() const = 0;

    SchemeParams params;
    SchemeTimers timers;
    StepInfo info;
    std::uint64_t interactions = 0;
    std::uint64_t particleSteps = 0;
};

namespace {

double now() { return omp_get_wtime(); }

std::string describe(const ParticleSet& ps, std::size_t i) {
    std::ostringstream s;
    s.precision(8);
    s << "particle id " << ps.id[i] << " (" << kindName(ps.kind[i]) << ") at ("
      << ps.position[i].x() << ", " << ps.position[i].y() << "), U = (" << ps.velocity[i].x()
      << ", " << ps.velocity[i].y() << "), rho = " << ps.rho[i];
    return s.str();
}

namespace simd = kernels::simd;

/// v rounded to the nearest float (fieldPrecision single).
inline double toFloat(double v) { return static_cast<double>(static_cast<float>(v)); }

/// Round velocity, rho and p of particles [0, n) to float (fieldPrecision single): one pass
/// over the arrays per stage, outside the pair loops.
void roundFields(ParticleSet& ps) {
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
    Vector2* u = ps.velocity.data();
    Scalar* rho = ps.rho.data();
    Scalar* p = ps.p.data();
#pragma omp parallel for schedule(static) if (n > 2048)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        u[i] = Vector2(toFloat(u[i].x()), toFloat(u[i].y()));
        rho[i] = toFloat(rho[i]);
        p[i] = toFloat(p[i]);
    }
}

/// The same for the listed particles only (the walls, after their update).
void roundFields(ParticleSet& ps, const std::vector<std::uint32_t>& which) {
    for (const std::uint32_t k : which) {
        ps.velocity[k] = Vector2(toFloat(ps.velocity[k].x()), toFloat(ps.velocity[k].y()));
        ps.rho[k] = toFloat(ps.rho[k]);
        ps.p[k] = toFloat(ps.p[k]);
    }
}

/// Constants of the force loop, per run.
struct ForceConsts {
    double s2 = 0;        ///< support^2 (the kernel's, with its widening)
    double eta2 = 0;      ///< (0.1 h)^2
    double viscCoeff = 0; ///< alpha h c0 rho0
    double diffCoeff = 0; ///< 2 delta h c0 (0: no diffusion)
    double hgx = 0, hgy = 0; ///< rho0 g / c0^2 for the hydrostatic diffusion part, else 0
    double gx = 0, gy = -9.81;
    double h = 0;
};

/// What the force loop reduces over particles (max and integer sums: order-independent, so
/// any OpenMP schedule gives the same values).
struct ForceMax {
    double a2 = 0;   ///< max |a|^2 over fluid
    double visc = 0; ///< max h |pi_ij| over fluid pairs
    double u2 = 0;   ///< max |u|^2 over fluid
    std::uint64_t count = 0; ///< interactions
};

/// Forces on particles [i0, i1): gather form, each particle sums over the contiguous row
/// ranges of its 3 x 3 cells and writes only itself. The inner loop is branch-free over 8
/// neighbour candidates at a time (simd::Vd; pairs beyond the support or at r = 0 get F = 0
/// through a mask), with one reciprocal 1/(r^2 + eta^2) shared by the viscous and the
/// diffusion terms and V_j = m_j/rho_j precomputed (PairArrays). Always inline: it is
/// compiled once per instruction-set clone below.
template <int W, class Kernel>
[[gnu::always_inline]] inline void
forceRange(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
           const Kernel& K, const ForceConsts& c, std::ptrdiff_t i0, std::ptrdiff_t i1,
           Vector2* acc, Scalar* drho, ForceMax& m) {
    const double* X = a.x.data();
    const double* Y = a.y.data();
    const double* UX = a.ux.data();
    const double* UY = a.uy.data();
    const double* R = a.rho.data();
    const double* P = a.p.data();
    const double* V = a.vol.data();
    const double s2 = c.s2, eta2 = c.eta2, hgx = c.hgx, hgy = c.hgy;
    using Vd = simd::Vd<W>;
    using Vi = simd::Vi<W>;
    const Kernel Kl = K; // a local copy: its constants stay in registers
    // Lane numbers as doubles: a double compare is one instruction at every width (SSE2 has
    // no 64-bit integer compare).
    const Vd lane = __builtin_convertvector(simd::iota<Vi>(), Vd);
    for (std::ptrdiff_t i = i0; i < i1; ++i) {
        if (kind[i] != ParticleKind::fluid) {
            acc[i].setZero();
            drho[i] = 0;
            continue;
        }
        const double xi = X[i], yi = Y[i];
        const double uxi = UX[i], uyi = UY[i];
        const double rhoI = R[i], pI = P[i];
        std::uint32_t rb[3], re[3];
        cells.rowRanges(Vector2(xi, yi), rb, re);
        // Per-lane partial sums over the three row ranges; lane l of a range takes
        // j = b + l, b + l + W, ... and the lanes are summed in a fixed order at the end, so
        // the result depends on the data only (not on threads or alignment).
        Vd vDiv{}, vPx{}, vPy{}, vVx{}, vVy{}, vDiff{}, vPi{};
        Vi vCnt{};
        for (int row = 0; row < 3; ++row) {
            const std::uint32_t b = rb[row], e = re[row];
            for (std::uint32_t j = b; j < e; j += W) {
                // Lanes past e read the next particles or the padding, and are masked.
                const Vi valid = lane < static_cast<double>(e - j);
                const Vd rx = xi - simd::load<Vd>(X + j);
                const Vd ry = yi - simd::load<Vd>(Y + j);
                const Vd r2 = rx * rx + ry * ry;
                const Vi in = (r2 < s2) & (r2 > 0.0) & valid;
                // grad_i W_ij V_j = rIJ F V_j; F for every lane, then masked.
                const Vd FV = simd::keep(Kl.FIn(r2) * simd::load<Vd>(V + j), in);
                const Vd gx = rx * FV;
                const Vd gy = ry * FV;
                const Vd uxIJ = uxi - simd::load<Vd>(UX + j);
                const Vd uyIJ = uyi - simd::load<Vd>(UY + j);
                vDiv += uxIJ * gx + uyIJ * gy;
                const Vd pSum = pI + simd::load<Vd>(P + j);
                vPx -= pSum * gx;
                vPy -= pSum * gy;
                // One reciprocal for the viscous and the diffusion terms.
                const Vd inv = 1.0 / (r2 + eta2);
                const Vd piIJ = (uxIJ * rx + uyIJ * ry) * inv;
                vVx += piIJ * gx;
                vVy += piIJ * gy;
                // |pi| by clearing the sign bit, masked to the pairs within the support.
                const Vd absPi = simd::keep(piIJ, in & std::numeric_limits<std::int64_t>::max());
                vPi = simd::maxOf(vPi, absPi);
                // rho_j - rho_i - (rho^H_j - rho^H_i), rho^H_j - rho^H_i = -rho0 g.rIJ/c0^2
                const Vd dRho = (simd::load<Vd>(R + j) - rhoI) + (hgx * rx + hgy * ry);
                vDiff += dRho * (-r2 * FV) * inv;
                vCnt -= in; // a true lane is -1
            }
        }
        const double div = simd::sum(vDiv), aPx = simd::sum(vPx), aPy = simd::sum(vPy);
        const double aVx = simd::sum(vVx), aVy = simd::sum(vVy), diff = simd::sum(vDiff);
        const double piMax = simd::maxLane(vPi);
        const auto cnt = static_cast<std::uint64_t>(simd::sum(vCnt));
        const double invRho = 1.0 / rhoI;
        const Vector2 acc1(invRho * (aPx + c.viscCoeff * aVx) + c.gx,
                           invRho * (aPy + c.viscCoeff * aVy) + c.gy);
        acc[i] = acc1;
        drho[i] = rhoI * div + c.diffCoeff * diff;
        m.a2 = std::max(m.a2, acc1.squaredNorm());
        m.visc = std::max(m.visc, c.h * piMax);
        m.u2 = std::max(m.u2, uxi * uxi + uyi * uyi);
        m.count += cnt;
    }
}

/// The same sums as forceRange, one candidate at a time with a branch on the support: for
/// x86-64 CPUs without AVX2, where the 2-wide masked loop computes exp and the division for
/// every candidate (2.5 per neighbour) and was 1.7x to 2x slower than a branchy scalar loop
/// (doc/performance.md). Summation order differs from the SIMD loops (last bits only).
template <class Kernel>
void forceRangeScalar(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                      const Kernel& K, const ForceConsts& c, std::ptrdiff_t i0,
                      std::ptrdiff_t i1, Vector2* acc, Scalar* drho, ForceMax& m) {
    const double* X = a.x.data();
    const double* Y = a.y.data();
    const double* UX = a.ux.data();
    const double* UY = a.uy.data();
    const double* R = a.rho.data();
    const double* P = a.p.data();
    const double* V = a.vol.data();
    const Kernel Kl = K;
    for (std::ptrdiff_t i = i0; i < i1; ++i) {
        if (kind[i] != ParticleKind::fluid) {
            acc[i].setZero();
            drho[i] = 0;
            continue;
        }
        const double xi = X[i], yi = Y[i];
        const double uxi = UX[i], uyi = UY[i];
        const double rhoI = R[i], pI = P[i];
        std::uint32_t rb[3], re[3];
        cells.rowRanges(Vector2(xi, yi), rb, re);
        double div = 0, aPx = 0, aPy = 0, aVx = 0, aVy = 0, diff = 0, piMax = 0;
        std::uint64_t cnt = 0;
        for (int row = 0; row < 3; ++row) {
            for (std::uint32_t j = rb[row]; j < re[row]; ++j) {
                const double rx = xi - X[j], ry = yi - Y[j];
                const double r2 = rx * rx + ry * ry;
                if (!(r2 < c.s2 && r2 > 0.0)) {
                    continue;
                }
                const double FV = Kl.FIn(r2) * V[j];
                const double gx = rx * FV, gy = ry * FV;
                const double uxIJ = uxi - UX[j], uyIJ = uyi - UY[j];
                div += uxIJ * gx + uyIJ * gy;
                const double pSum = pI + P[j];
                aPx -= pSum * gx;
                aPy -= pSum * gy;
                const double inv = 1.0 / (r2 + c.eta2);
                const double piIJ = (uxIJ * rx + uyIJ * ry) * inv;
                aVx += piIJ * gx;
                aVy += piIJ * gy;
                piMax = std::max(piMax, std::abs(piIJ));
                const double dRho = (R[j] - rhoI) + (c.hgx * rx + c.hgy * ry);
                diff += dRho * (-r2 * FV) * inv;
                ++cnt;
            }
        }
        const double invRho = 1.0 / rhoI;
        const Vector2 acc1(invRho * (aPx + c.viscCoeff * aVx) + c.gx,
                           invRho * (aPy + c.viscCoeff * aVy) + c.gy);
        acc[i] = acc1;
        drho[i] = rhoI * div + c.diffCoeff * diff;
        m.a2 = std::max(m.a2, acc1.squaredNorm());
        m.visc = std::max(m.visc, c.h * piMax);
        m.u2 = std::max(m.u2, uxi * uxi + uyi * uyi);
        m.count += cnt;
    }
}

// The pair loops are compiled twice: with 2-double vectors for the baseline x86-64 (SSE2)
// and with 4-double vectors for x86-64-v3 (AVX2 + FMA), chosen once at run time from the CPU,
// so that a portable build runs AVX2 loops where the machine has them. AVX-512 machines use
// the AVX2 loops too: GCC 12 lowered the 8-wide mask arithmetic lane by lane with branches,
// and 8-wide was slower than 4-wide (doc/performance.md). Results differ between the two
// builds in the last bits (FMA contraction, lane count of the partial sums), never between
// thread counts or runs. Without AVX2 the force loop is the branchy scalar one
// (forceRangeScalar) and the wall loop the 2-wide one. WCSPH_SIMD_WIDTH=1 or 2 in the
// environment forces those paths (2: the 2-wide masked force loop too, for comparisons). The OpenMP regions stay outside these functions: an outlined parallel
// body would not inherit the target attribute.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX2__)
#define WCSPH_X86_DISPATCH 1
#else
#define WCSPH_X86_DISPATCH 0
#endif

/// Vector width of the pair loops on this machine: 4 doubles (AVX2), or 1 (the branchy
/// scalar force loop, with the 2-wide wall loop) on CPUs without AVX2.
/// WCSPH_SIMD_WIDTH = 1, 2 or 4 forces a narrower path (2: the 2-wide masked loops, for
/// comparisons).
int simdWidth() {
    int best = 1;
#if WCSPH_X86_DISPATCH
    if (__builtin_cpu_supports("x86-64-v3")) {
        best = 4;
    }
#elif defined(__AVX2__)
    best = 4;
#endif
    if (const char* env = std::getenv("WCSPH_SIMD_WIDTH")) {
        const int w = std::atoi(env);
        if ((w == 1 || w == 2 || w == 4) && (w <= best || w == 2)) {
            return w;
        }
    }
    return best;
}

template <int W, class Kernel>
void forceBlockW(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                 const Kernel& K, const ForceConsts& c, std::ptrdiff_t i0, std::ptrdiff_t i1,
                 Vector2* acc, Scalar* drho, ForceMax& m) {
    forceRange<W>(a, cells, kind, K, c, i0, i1, acc, drho, m);
}
template <int W, class Kernel>
void wallBlockW(ParticleSet& ps, const PairArrays& a, const CellList& cells, const Kernel& K,
                const boundaries::WallParams& wp, const std::uint32_t* wallIndex,
                std::ptrdiff_t w0, std::ptrdiff_t w1) {
    boundaries::updateGhostWallRange<W>(ps, a, cells, K, wp, wallIndex, w0, w1);
}
#if WCSPH_X86_DISPATCH
template <class Kernel>
__attribute__((target("arch=x86-64-v3"))) void
forceBlockAvx2(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
               const Kernel& K, const ForceConsts& c, std::ptrdiff_t i0, std::ptrdiff_t i1,
               Vector2* acc, Scalar* drho, ForceMax& m) {
    forceRange<4>(a, cells, kind, K, c, i0, i1, acc, drho, m);
}
template <class Kernel>
__attribute__((target("arch=x86-64-v3"))) void
wallBlockAvx2(ParticleSet& ps, const PairArrays& a, const CellList& cells, const Kernel& K,
              const boundaries::WallParams& wp, const std::uint32_t* wallIndex,
              std::ptrdiff_t w0, std::ptrdiff_t w1) {
    boundaries::updateGhostWallRange<4>(ps, a, cells, K, wp, wallIndex, w0, w1);
}
#endif

/// The force and wall loops of one kernel at the vector width of this machine: two plain
/// function pointers, called once per block of particles (not per pair).
template <class Kernel> struct PairLoops {
    using Force = void (*)(const PairArrays&, const CellList&, const ParticleKind*,
                           const Kernel&, const ForceConsts&, std::ptrdiff_t, std::ptrdiff_t,
                           Vector2*, Scalar*, ForceMax&);
    using Wall = void (*)(ParticleSet&, const PairArrays&, const CellList&, const Kernel&,
                          const boundaries::WallParams&, const std::uint32_t*, std::ptrdiff_t,
                          std::ptrdiff_t);
    Force force = &forceBlockW<2, Kernel>;
    Wall wall = &wallBlockW<2, Kernel>;
    int width = 2;

    static PairLoops select() {
        PairLoops l;
        l.width = simdWidth();
        if (l.width == 1) {
            l.force = &forceRangeScalar<Kernel>;
        }
        if (l.width == 4) {
#if WCSPH_X86_DISPATCH
            l.force = &forceBlockAvx2<Kernel>;
            l.wall = &wallBlockAvx2<Kernel>;
#else
            l.force = &forceBlockW<4, Kernel>;
            l.wall = &wallBlockW<4, Kernel>;
#endif
        }
        return l;
    }
};

/// Particles per block of the OpenMP loops: blocks are handed out dynamically, which balances
/// fluid against cheap wall particles and survives a core taken by another process; each
/// particle's result is computed the same way whoever takes its block.
constexpr std::ptrdiff_t forceBlockSize = 128;
constexpr int cellColumns = 4; // CellList xSplit
constexpr std::ptrdiff_t wallBlockSize = 64;

template <class Kernel> class SchemeImpl final : public SchemeImplBase {
public:
    SchemeImpl(const SchemeParams& p, ParticleSet& ps, boundaries::OpenBoundaries* open)
        : ps_(ps), open_(open && open->active() ? open : nullptr), K_(p.h) {
        params = p;
        const Scalar skin = p.skin * p.h;
        // Four columns per cell: each row range spans 2.25 instead of 3 cell widths, 25%
        // fewer candidates for the vector loops (measured: doc/performance.md).
        cells_ = CellList(p.lo, p.hi, K_.support() + skin, cellColumns);
        pp_.eta2 = 0.01 * p.h * p.h;
        pp_.viscCoeff = p.alpha * p.h * p.eos.c0 * p.eos.rho0;
        pp_.diffCoeff =
            p.diffusion == DensityDiffusion::none ? 0.0 : 2.0 * p.delta * p.h * p.eos.c0;
        pp_.hydroCoeff = p.eos.rho0 / (p.eos.c0 * p.eos.c0);
        pp_.g = p.g;
        pp_.hydrostaticDiffusion = p.diffusion == DensityDiffusion::fourtakas;
        wp_.rho0 = p.eos.rho0;
        wp_.c0 = p.eos.c0;
        wp_.g = p.g;
        wp_.slip = p.slip;
        fc_.s2 = K_.support2();
        fc_.eta2 = pp_.eta2;
        fc_.viscCoeff = pp_.viscCoeff;
        fc_.diffCoeff = pp_.diffCoeff;
        if (pp_.hydrostaticDiffusion) {
            fc_.hgx = pp_.hydroCoeff * p.g.x();
            fc_.hgy = pp_.hydroCoeff * p.g.y();
        }
        fc_.gx = p.g.x();
        fc_.gy = p.g.y();
        fc_.h = p.h;
    }

    Scalar stableDeltaT(Scalar time) override {
        double t0 = now();
        binAndSort();
        double t1 = now();
        timers.neighbours += t1 - t0;
        checkState(time);
        updateBoundaries();
        double t2 = now();
        timers.boundaries += t2 - t1;
        Scalar maxAcc = 0, maxVisc = 0, maxSpeed = 0;
        evaluate(acc_, drho_, maxAcc, maxVisc, maxSpeed);
        timers.forces += now() - t2;

        const Scalar h = params.h;
        const Scalar c = std::max(params.eos.c0, 10 * maxSpeed);
        info.dtForce = maxAcc > 0 ? std::sqrt(h / maxAcc) : std::numeric_limits<Scalar>::max();
        info.dtCv = h / (c + maxVisc);
        info.maxSpeed = maxSpeed;
        Scalar dt = params.cfl * std::min(info.dtForce, info.dtCv);
        // Keep the half-step displacement inside the cell skin (the bins are reused).
        if (maxSpeed > 0) {
            dt = std::min(dt, params.skin * h / maxSpeed);
        }
        if (!(dt > params.minDeltaT) || !std::isfinite(dt)) {
            std::ostringstream s;
            s << "time step collapsed at t = " << time << ": deltaT = " << dt
              << " (force limit " << info.dtForce << ", acoustic-viscous limit " << info.dtCv
              << ", max speed " << maxSpeed << " m/s)";
            throw DivergenceError(s.str());
        }
        evaluated_ = true;
        return dt;
    }

    void step(Scalar dt) override {
        if (!evaluated_) {
            throw Error("WcsphScheme::step called without stableDeltaT");
        }
        evaluated_ = false;
        const std::size_t n = ps_.size();
        double t0 = now();
        x0_.resize(n);
        u0_.resize(n);
        rho0_.resize(n);
        const Scalar half = 0.5 * dt;
        const auto sn = static_cast<std::ptrdiff_t>(n);
        const EosParams eos = params.eos;
        // Save the state at t^n, then the predictor.
#pragma omp parallel for schedule(static) if (sn > 2048)
        for (std::ptrdiff_t i = 0; i < sn; ++i) {
            x0_[i] = ps_.position[i];
            u0_[i] = ps_.velocity[i];
            rho0_[i] = ps_.rho[i];
            if (ps_.kind[i] != ParticleKind::fluid) {
                continue;
            }
            ps_.rho[i] = rho0_[i] + half * drho_[i];
            ps_.p[i] = pressure(ps_.rho[i], eos);
            ps_.velocity[i] = u0_[i] + half * acc_[i];
            ps_.position[i] = x0_[i] + half * u0_[i];
        }
        if (params.singleFields) {
            roundFields(ps_);
        }
        if (open_) {
            open_->advect(ps_, x0_, half);
        }
        double t1 = now();
        timers.integration += t1 - t0;
        updateBoundaries();
        double t2 = now();
        timers.boundaries += t2 - t1;
        Scalar maxAcc = 0, maxVisc = 0, maxSpeed = 0;
        evaluate(acc_, drho_, maxAcc, maxVisc, maxSpeed);
        double t3 = now();
        timers.forces += t3 - t2;
        // Corrector.
#pragma omp parallel for schedule(static) if (sn > 2048)
        for (std::ptrdiff_t i = 0; i < sn; ++i) {
            if (ps_.kind[i] != ParticleKind::fluid) {
                continue;
            }
            const Vector2 u1 = u0_[i] + dt * acc_[i];
            ps_.position[i] = x0_[i] + half * (u0_[i] + u1);
            ps_.velocity[i] = u1;
            const Scalar eps = -(drho_[i] / ps_.rho[i]) * dt;
            ps_.rho[i] = rho0_[i] * (2.0 - eps) / (2.0 + eps);
            ps_.p[i] = pressure(ps_.rho[i], eos);
        }
        if (params.singleFields) {
            roundFields(ps_);
        }
        particleSteps += nFluid_;
        if (open_) {
            open_->advect(ps_, x0_, dt);
            open_->transfer(ps_);
        }
        timers.integration += now() - t3;
        ++steps_;
    }

    /// The wall check outside stableDeltaT (before a write): the bins of the last
    /// stableDeltaT are stale once the buffers have created or removed particles, so sort
    /// again first. The counting sort is stable, and the next stableDeltaT sorts the same
    /// positions to the same order, so this changes no result.
    void checkWallsNow(Scalar time) override {
        binAndSort();
        checkWalls(time);
    }

    std::size_t scratchBytes() const override {
        return (x0_.capacity() + u0_.capacity() + acc_.capacity()) * sizeof(Vector2) +
               (rho0_.capacity() + drho_.capacity()) * sizeof(Scalar) + pairs_.bytes() +
               wallIndex_.capacity() * sizeof(std::uint32_t) +
               3 * ps_.size() * sizeof(std::uint32_t); // cell list order and scatter
    }

private:
    void binAndSort() {
        const std::size_t outside = cells_.build(ps_.position);
        (void)outside; // reported by checkState with the particle named
        ps_.permute(cells_.order());
        wallIndex_.clear();
        nFluid_ = 0;
        for (std::size_t i = 0; i < ps_.size(); ++i) {
            if (ps_.kind[i] == ParticleKind::wall) {
                wallIndex_.push_back(static_cast<std::uint32_t>(i));
            }
            nFluid_ += ps_.kind[i] == ParticleKind::fluid;
        }
        const std::size_t n = ps_.size();
        acc_.resize(n);
        drho_.resize(n);
    }

    void updateBoundaries() {
        if (open_) {
            open_->impose(ps_);
        }
        // fieldPrecision single: every particle (buffers just imposed, particles the buffers
        // created or converted, the initial state) is rounded before the walls read it.
        if (params.singleFields) {
            roundFields(ps_);
        }
        // The walls read the fluid and buffer state, the forces read everything: pack all,
        // update the walls from the packed copy, then refresh the walls' entries.
        pairs_.pack(ps_);
        const auto nw = static_cast<std::ptrdiff_t>(wallIndex_.size());
        const std::uint32_t* wi = wallIndex_.data();
#pragma omp parallel for schedule(dynamic) if (nw > 4 * wallBlockSize)
        for (std::ptrdiff_t w = 0; w < nw; w += wallBlockSize) {
            loops_.wall(ps_, pairs_, cells_, K_, wp_, wi, w, std::min(nw, w + wallBlockSize));
        }
        if (params.singleFields) {
            roundFields(ps_, wallIndex_);
        }
        pairs_.repack(ps_, wallIndex_);
    }

    /// Forces on every fluid particle; others get zero. Gather form, one writer per particle;
    /// reads the PairArrays packed by updateBoundaries().
    void evaluate(std::vector<Vector2>& acc, std::vector<Scalar>& drho, Scalar& maxAcc,
                  Scalar& maxVisc, Scalar& maxSpeed) {
        const auto n = static_cast<std::ptrdiff_t>(ps_.size());
        const ParticleKind* kind = ps_.kind.data();
        Vector2* a = acc.data();
        Scalar* d = drho.data();
        double maxA2 = 0, maxV = 0, maxU2 = 0;
        std::uint64_t count = 0;
#pragma omp parallel for schedule(dynamic) reduction(max : maxA2, maxV, maxU2) reduction(+ : count) if (n > 4 * forceBlockSize)
        for (std::ptrdiff_t i = 0; i < n; i += forceBlockSize) {
            ForceMax m;
            loops_.force(pairs_, cells_, kind, K_, fc_, i, std::min(n, i + forceBlockSize), a, d,
                         m);
            maxA2 = std::max(maxA2, m.a2);
            maxV = std::max(maxV, m.visc);
            maxU2 = std::max(maxU2, m.u2);
            count += m.count;
        }
        // Buffer particles move at their imposed speed: they bound the step too.
        const Vector2* u = ps_.velocity.data();
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (kind[i] == ParticleKind::inlet || kind[i] == ParticleKind::outlet) {
                maxU2 = std::max(maxU2, u[i].squaredNorm());
            }
        }
        interactions += count;
        maxAcc = std::sqrt(maxA2);
        maxVisc = maxV;
        maxSpeed = std::sqrt(maxU2);
    }

    /// NaN/Inf, density out of band, particle outside the domain box, fluid across a wall.
    void checkState(Scalar time) {
        const auto n = static_cast<std::ptrdiff_t>(ps_.size());
        const Scalar rho0 = params.eos.rho0;
        const Scalar band = params.densityBand;
        const Vector2 lo = params.lo, hi = params.hi;
        std::ptrdiff_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n > 2048)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            const Vector2& x = ps_.position[i];
            const bool finite = std::isfinite(x.x()) && std::isfinite(x.y()) &&
                                std::isfinite(ps_.velocity[i].x()) &&
                                std::isfinite(ps_.velocity[i].y()) && std::isfinite(ps_.rho[i]);
            const bool inBox = x.x() >= lo.x() && x.x() <= hi.x() && x.y() >= lo.y() &&
                               x.y() <= hi.y();
            const bool inBand = std::abs(ps_.rho[i] / rho0 - 1.0) <= band;
            if (!finite || !inBox || (ps_.kind[i] == ParticleKind::fluid && !inBand)) {
                bad = std::min(bad, i);
            }
        }
        if (bad < n) {
            const std::size_t i = static_cast<std::size_t>(bad);
            const Vector2& x = ps_.position[i];
            std::ostringstream s;
            s.precision(8);
            s << "at t = " << time << ": ";
            if (!(std::isfinite(x.x()) && std::isfinite(x.y()) &&
                  std::isfinite(ps_.velocity[i].x()) && std::isfinite(ps_.velocity[i].y()) &&
                  std::isfinite(ps_.rho[i]))) {
                s << "NaN or Inf in the fields of ";
            } else if (!(x.x() >= lo.x() && x.x() <= hi.x() && x.y() >= lo.y() &&
                         x.y() <= hi.y())) {
                s << "particle left the domain box (" << lo.x() << ", " << lo.y() << ") - ("
                  << hi.x() << ", " << hi.y() << "): ";
            } else {
                s << "density outside the band rho0 (1 +/- " << band << "): ";
            }
            s << describe(ps_, i);
            throw DivergenceError(s.str());
        }
        if (params.wallCheckInterval > 0 && steps_ % params.wallCheckInterval == 0) {
            checkWalls(time);
        }
    }

    /// A fluid particle is across a wall when it lies more than half a spacing behind the
    /// wall surface of its nearest ghost particle (surface point halfway to the mirror node,
    /// normal towards the node). Touching the wall is not crossing it: in a violent impact a
    /// fluid particle can graze the surface (seen: 0.02 dx below it) and be pushed back.
    void checkWalls(Scalar time) {
        const auto n = static_cast<std::ptrdiff_t>(ps_.size());
        const Scalar s2 = K_.support2();
        std::ptrdiff_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n > 2048)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (ps_.kind[i] != ParticleKind::fluid) {
                continue;
            }
            const Vector2 xi = ps_.position[i];
            Scalar best = s2;
            std::uint32_t kBest = 0;
            bool any = false;
            cells_.forEachRowRange(xi, [&](std::uint32_t b, std::uint32_t e) {
                for (std::uint32_t j = b; j < e; ++j) {
                    if (ps_.kind[j] != ParticleKind::wall) {
                        continue;
                    }
                    const Scalar r2 = (xi - ps_.position[j]).squaredNorm();
                    if (r2 < best) {
                        best = r2;
                        kBest = j;
                        any = true;
                    }
                }
            });
            if (any) {
                const Vector2 xk = ps_.position[kBest];
                const Vector2 node = ps_.mirror[kBest];
                const Vector2 surf = 0.5 * (xk + node);
                const Vector2 nrm = (node - xk).normalized();
                if ((xi - surf).dot(nrm) < -0.5 * params.dx) {
                    bad = std::min(bad, i);
                }
            }
        }
        if (bad < n) {
            std::ostringstream s;
            s.precision(8);
            s << "at t = " << time << ": fluid particle crossed a wall: "
              << describe(ps_, static_cast<std::size_t>(bad));
            throw DivergenceError(s.str());
        }
    }

    ParticleSet& ps_;
    boundaries::OpenBoundaries* open_;
    Kernel K_;
    PairParams pp_;
    ForceConsts fc_;
    PairLoops<Kernel> loops_ = PairLoops<Kernel>::select();
    boundaries::WallParams wp_;
    CellList cells_;
    std::vector<std::uint32_t> wallIndex_;
    PairArrays pairs_; // flat copies of the state for the pair loops
    // acc_/drho_: the rates of the last evaluation (at t^n for the predictor, at t^{n+1/2}
    // for the corrector; one buffer each, the predictor has used them before they are reused).
    std::vector<Vector2> x0_, u0_, acc_;
    std::vector<Scalar> rho0_, drho_;
    bool evaluated_ = false;
    std::uint64_t steps_ = 0;
    std::size_t nFluid_ = 0;
};

} // namespace

WcsphScheme::WcsphScheme(const SchemeParams& params, ParticleSet& particles,
                         boundaries::OpenBoundaries* open) {
    switch (params.kernel) {
    case kernels::KernelType::renormalisedGaussian:
        impl_ = std::make_unique<SchemeImpl<kernels::RenormalisedGaussian>>(params, particles, open);
        break;
    case kernels::KernelType::wendlandC2:
        impl_ = std::make_unique<SchemeImpl<kernels::WendlandC2>>(params, particles, open);
        break;
    }
}

WcsphScheme::~WcsphScheme() = default;

Scalar WcsphScheme::stableDeltaT(Scalar time) { return impl_->stableDeltaT(time); }
void WcsphScheme::step(Scalar dt) { impl_->step(dt); }
void WcsphScheme::checkWalls(Scalar time) { impl_->checkWallsNow(time); }
const SchemeParams& WcsphScheme::params() const { return impl_->params; }
const SchemeTimers& WcsphScheme::timers() const { return impl_->timers; }
const StepInfo& WcsphScheme::info() const { return impl_->info; }
std::uint64_t WcsphScheme::interactions() const { return impl_->interactions; }
std::uint64_t WcsphScheme::particleSteps() const { return impl_->particleSteps; }
std::size_t WcsphScheme::scratchBytes() const { return impl_->scratchBytes(); }

} // namespace wcsph::sph
