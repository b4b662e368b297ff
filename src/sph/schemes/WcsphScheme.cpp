#include "sph/schemes/WcsphScheme.hpp"

#include "core/Error.hpp"
#include "particles/CellList.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace wcsph::sph {

class SchemeImplBase {
public:
    virtual ~SchemeImplBase() = default;
    virtual Scalar stableDeltaT(Scalar time) = 0;
    virtual void step(Scalar dt) = 0;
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

template <class Kernel> class SchemeImpl final : public SchemeImplBase {
public:
    SchemeImpl(const SchemeParams& p, ParticleSet& ps, boundaries::OpenBoundaries* open)
        : ps_(ps), open_(open && open->active() ? open : nullptr), K_(p.h) {
        params = p;
        const Scalar skin = p.skin * p.h;
        cells_ = CellList(p.lo, p.hi, K_.support() + skin);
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
        evaluate(accN_, drhoN_, maxAcc, maxVisc, maxSpeed);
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
            ps_.rho[i] = rho0_[i] + half * drhoN_[i];
            ps_.p[i] = pressure(ps_.rho[i], eos);
            ps_.velocity[i] = u0_[i] + half * accN_[i];
            ps_.position[i] = x0_[i] + half * u0_[i];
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
        evaluate(accH_, drhoH_, maxAcc, maxVisc, maxSpeed);
        double t3 = now();
        timers.forces += t3 - t2;
        // Corrector.
#pragma omp parallel for schedule(static) if (sn > 2048)
        for (std::ptrdiff_t i = 0; i < sn; ++i) {
            if (ps_.kind[i] != ParticleKind::fluid) {
                continue;
            }
            const Vector2 u1 = u0_[i] + dt * accH_[i];
            ps_.position[i] = x0_[i] + half * (u0_[i] + u1);
            ps_.velocity[i] = u1;
            const Scalar eps = -(drhoH_[i] / ps_.rho[i]) * dt;
            ps_.rho[i] = rho0_[i] * (2.0 - eps) / (2.0 + eps);
            ps_.p[i] = pressure(ps_.rho[i], eos);
        }
        particleSteps += nFluid_;
        if (open_) {
            open_->advect(ps_, x0_, dt);
            open_->transfer(ps_);
        }
        timers.integration += now() - t3;
        ++steps_;
    }

    std::size_t scratchBytes() const override {
        return (x0_.capacity() + u0_.capacity() + accN_.capacity() + accH_.capacity()) *
                   sizeof(Vector2) +
               (rho0_.capacity() + drhoN_.capacity() + drhoH_.capacity()) * sizeof(Scalar) +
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
        accN_.resize(n);
        accH_.resize(n);
        drhoN_.resize(n);
        drhoH_.resize(n);
    }

    void updateBoundaries() {
        if (open_) {
            open_->impose(ps_);
        }
        boundaries::updateGhostWalls(ps_, cells_, K_, wp_, wallIndex_);
    }

    /// Forces on every fluid particle; others get zero. Gather form, one writer per particle.
    void evaluate(std::vector<Vector2>& acc, std::vector<Scalar>& drho, Scalar& maxAcc,
                  Scalar& maxVisc, Scalar& maxSpeed) {
        const auto n = static_cast<std::ptrdiff_t>(ps_.size());
        const Vector2* x = ps_.position.data();
        const Vector2* u = ps_.velocity.data();
        const Scalar* rho = ps_.rho.data();
        const Scalar* p = ps_.p.data();
        const Scalar* m = ps_.mass.data();
        const ParticleKind* kind = ps_.kind.data();
        const Kernel K = K_;
        const PairParams pp = pp_;
        const Scalar s2 = K.support2();
        const Scalar h = params.h;
        const Vector2 g = params.g;
        Scalar maxA2 = 0, maxV = 0, maxU2 = 0;
        std::uint64_t count = 0;
#pragma omp parallel for schedule(static) reduction(max : maxA2, maxV, maxU2) reduction(+ : count) if (n > 2048)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (kind[i] != ParticleKind::fluid) {
                acc[i].setZero();
                drho[i] = 0;
                continue;
            }
            const Vector2 xi = x[i];
            const Vector2 ui = u[i];
            const Scalar rhoI = rho[i];
            const Scalar pI = p[i];
            Vector2 aP = Vector2::Zero();
            Vector2 aV = Vector2::Zero();
            Scalar div = 0, diff = 0, piMax = 0;
            std::uint64_t c = 0;
            cells_.forEachRowRange(xi, [&](std::uint32_t b, std::uint32_t e) {
                for (std::uint32_t j = b; j < e; ++j) {
                    const Vector2 rIJ = xi - x[j];
                    const Scalar r2 = rIJ.squaredNorm();
                    if (r2 >= s2 || r2 == 0) {
                        continue;
                    }
                    ++c;
                    const Scalar F = K.F(r2);
                    const Vector2 gradW = rIJ * F;
                    const Scalar Vj = m[j] / rho[j];
                    const Vector2 uIJ = ui - u[j];
                    div += continuityTerm(uIJ, gradW, Vj);
                    aP += pressureTerm(pI, p[j], gradW, Vj);
                    const Scalar piIJ = viscousPi(uIJ, rIJ, r2, pp.eta2);
                    aV += (piIJ * Vj) * gradW;
                    piMax = std::max(piMax, std::abs(piIJ));
                    diff += diffusionTerm(rhoI, rho[j], rIJ, r2, F, Vj, pp);
                }
            });
            const Scalar invRho = 1.0 / rhoI;
            const Vector2 a = invRho * (aP + pp.viscCoeff * aV) + g;
            acc[i] = a;
            drho[i] = rhoI * div + diff;
            maxA2 = std::max(maxA2, a.squaredNorm());
            maxV = std::max(maxV, h * piMax);
            maxU2 = std::max(maxU2, ui.squaredNorm());
            count += c;
        }
        // Buffer particles move at their imposed speed: they bound the step too.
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
    boundaries::WallParams wp_;
    CellList cells_;
    std::vector<std::uint32_t> wallIndex_;
    std::vector<Vector2> x0_, u0_, accN_, accH_;
    std::vector<Scalar> rho0_, drhoN_, drhoH_;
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
const SchemeParams& WcsphScheme::params() const { return impl_->params; }
const SchemeTimers& WcsphScheme::timers() const { return impl_->timers; }
const StepInfo& WcsphScheme::info() const { return impl_->info; }
std::uint64_t WcsphScheme::interactions() const { return impl_->interactions; }
std::uint64_t WcsphScheme::particleSteps() const { return impl_->particleSteps; }
std::size_t WcsphScheme::scratchBytes() const { return impl_->scratchBytes(); }

} // namespace wcsph::sph
