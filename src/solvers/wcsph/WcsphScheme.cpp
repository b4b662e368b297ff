#include "solvers/wcsph/WcsphScheme.hpp"

#include "core/Error.hpp"
#include "solvers/wcsph/PairLoops.hpp"
#include "solvers/wcsph/ScopedTimer.hpp"

#include <exception>

#include <algorithm>
#include <cmath>

namespace wcsph::solvers {

namespace {

/// Four columns per cell: each row range spans 2.25 instead of 3 cell widths, 25% fewer
/// candidates for the vector loops (measured: doc/performance.md).
constexpr int cellColumns = 4;

} // namespace

WcsphScheme::WcsphScheme(const SchemeParams& p, ParticleSet& ps,
                         boundaries::OpenBoundaries* open, DomainExchange* exchange)
    : params_(p), ps_(ps), open_(open && open->active() ? open : nullptr), exchange_(exchange),
      loops_(makePairLoops(p)),
      cells_(p.lo, p.hi, loops_->support() + p.skin * p.h, cellColumns), integrator_(p.eos),
      precision_(p.singleFields), criteria_{p.h, p.eos.c0, p.cfl, p.skin, p.minDeltaT},
      check_({p.lo, p.hi, p.eos.rho0, p.densityBand, p.dx, loops_->support2(), p.wallDistance}) {
    pairs_.single = p.singlePairs;
    pairs_.rhoRef = p.eos.rho0;
}

WcsphScheme::~WcsphScheme() = default;

template <class F> void WcsphScheme::collectively(F&& f) {
    if (!exchange_) {
        f();
        return;
    }
    std::exception_ptr failure;
    try {
        f();
    } catch (const DivergenceError&) {
        failure = std::current_exception();
    }
    const bool any = exchange_->anyAll(failure != nullptr);
    if (failure) {
        std::rethrow_exception(failure);
    }
    if (any) {
        throw DivergenceError("with another processor (see the message that names the particle)");
    }
}

Scalar WcsphScheme::haloWidth(const SchemeParams& p) {
    return 5.0 * (makePairLoops(p)->support() + p.skin * p.h);
}


std::vector<PatchForce> WcsphScheme::wallForces(const std::function<int(Label)>& patchOf,
                                                int nPatches) {
    if (!evaluated_) {
        throw Error("WcsphScheme::wallForces: call stableDeltaT() first");
    }
    std::vector<int> patchOfWall(wallIndex_.size());
    for (std::size_t w = 0; w < wallIndex_.size(); ++w) {
        patchOfWall[w] = patchOf(ps_.id[wallIndex_[w]]);
    }
    std::vector<PatchForce> out(static_cast<std::size_t>(nPatches));
    loops_->wallForces(pairs_, cells_, forceKind_.empty() ? ps_.kind.data() : forceKind_.data(),
                       wallIndex_, patchOfWall, out);
    if (exchange_) {
        // Each fluid particle is owned by one processor (halo copies count as walls).
        std::vector<double> v;
        for (const PatchForce& f : out) {
            v.insert(v.end(), {f.pressure.x(), f.pressure.y(), f.viscous.x(), f.viscous.y()});
        }
        const ScopedTimer timer(timers_.exchange);
        exchange_->sumAll(v.data(), static_cast<int>(v.size()));
        for (std::size_t p = 0; p < out.size(); ++p) {
            out[p].pressure = Vector2(v[4 * p], v[4 * p + 1]);
            out[p].viscous = Vector2(v[4 * p + 2], v[4 * p + 3]);
        }
    }
    return out;
}

void WcsphScheme::reduceTotals() {
    if (!exchange_) {
        return;
    }
    double sums[2] = {static_cast<double>(particleSteps_), static_cast<double>(interactions_)};
    exchange_->sumAll(sums, 2);
    particleSteps_ = static_cast<std::uint64_t>(sums[0]);
    interactions_ = static_cast<std::uint64_t>(sums[1]);
    minWallDistance_ = exchange_->minAll(minWallDistance_);
}

Scalar WcsphScheme::stableDeltaT(Scalar time) {
    time_ = time;
    if (exchange_) {
        const ScopedTimer timer(timers_.exchange);
        exchange_->beginStep(ps_);
    }
    sortByCell();
    collectively([&] { checkState(time); });
    controlTailgate();
    controlInflow();
    imposeBoundaries();
    sph::ForceExtremes rates = computeForces(); // at t^n
    if (exchange_) {
        // One step for all: the criteria from the extremes over every processor.
        const ScopedTimer timer(timers_.exchange);
        double m[3] = {rates.maxAcc, rates.maxVisc, rates.maxSpeed};
        exchange_->maxAll(m, 3);
        rates = {m[0], m[1], m[2]};
    }
    const Scalar dt = criteria_.deltaT(rates, time, info_);
    evaluated_ = true;
    return dt;
}

void WcsphScheme::step(Scalar dt) {
    if (!evaluated_) {
        throw Error("WcsphScheme::step called without stableDeltaT");
    }
    evaluated_ = false;
    predictor(dt);       // fluid and buffers to t^{n+1/2}, with the rates at t^n
    if (exchange_) {
        const ScopedTimer timer(timers_.exchange);
        exchange_->refreshHalo(ps_); // the halo copies at their owners' t^{n+1/2}
    }
    imposeBoundaries();  // buffers and walls at t^{n+1/2}
    computeForces();     // rates at t^{n+1/2}
    corrector(dt);       // fluid and buffers from t^n to t^{n+1}
    shiftParticles();    // particle shifting, when sphSchemes asks for it
    relaxDensity(dt);    // the density towards the summation density, when asked for
    transferBuffers();   // inlet -> fluid -> outlet: create, convert, remove
    ++steps_;
}

/// The wall check outside stableDeltaT (before a write): the bins of the last stableDeltaT
/// are stale once the buffers have created or removed particles, so sort again first. The
/// counting sort is stable, and the next stableDeltaT sorts the same positions to the same
/// order, so this changes no result.
void WcsphScheme::checkWalls(Scalar time) {
    if (exchange_) {
        // The nearest wall particle of a fluid particle next to a slab's end may belong to
        // the neighbour: check with the halo, as stableDeltaT's checks do.
        {
            const ScopedTimer timer(timers_.exchange);
            exchange_->beginStep(ps_);
        }
        sortByCell();
        collectively([&] { checkWallsNow(time); });
        const ScopedTimer timer(timers_.exchange);
        exchange_->dropHalo(ps_);
        return;
    }
    sortByCell();
    checkWallsNow(time);
}

void WcsphScheme::checkWallsNow(Scalar time) {
    minWallDistance_ = std::min(minWallDistance_, check_.checkWalls(ps_, cells_, time));
}

/// The mass is summed in fixed point (units of 2^-24 of rho0 dx^2, exact in a double up to
/// 5e8 particles): integer sums do not depend on the order, so a run split over processors
/// sets the serial run's velocity bit for bit.
void WcsphScheme::controlTailgate() {
    if (!open_ || !open_->hasTailgate()) {
        return;
    }
    fluidMass_ = ownedFluidSum(params_.eos.rho0 * params_.dx * params_.dx * 0x1p-24,
                               [&](std::size_t i) { return ps_.mass[i]; });
    open_->controlOutflow(fluidMass_);
}

/// SUM f(i) over the fluid particles this processor owns (not its halo copies), over every
/// processor, in fixed point (units of 'unit'): integer sums do not depend on the order,
/// so a decomposed run gives the serial run's sum bit for bit.
template <class F> Scalar WcsphScheme::ownedFluidSum(Scalar unit, F&& f) {
    const std::vector<std::uint8_t>* halo =
        exchange_ && !exchange_->halo().empty() ? &exchange_->halo() : nullptr;
    std::int64_t sum = 0;
    for (std::size_t i = 0; i < ps_.size(); ++i) {
        if (ps_.kind[i] == ParticleKind::fluid && !(halo && (*halo)[i])) {
            sum += std::llround(f(i) / unit);
        }
    }
    double total = static_cast<double>(sum);
    if (exchange_) {
        const ScopedTimer t(timers_.exchange);
        exchange_->sumAll(&total, 1);
    }
    return total * unit;
}

/// The volume depth of the fluid in the band (units of 2^-24 dx^2, as the tailgate's mass).
void WcsphScheme::controlInflow() {
    if (!open_ || !open_->hasVariableInflow()) {
        return;
    }
    const boundaries::VariableHeightInflow& v = open_->params().variableHeight;
    const Scalar volume = ownedFluidSum(params_.dx * params_.dx * 0x1p-24, [&](std::size_t i) {
        const Scalar x = ps_.position[i].x();
        return x >= v.bandStart && x < v.bandEnd ? ps_.mass[i] / ps_.rho[i] : 0.0;
    });
    open_->controlInflow(volume / (v.bandEnd - v.bandStart));
}

/// Bin the particles, put them in cell order, list the walls.
void WcsphScheme::sortByCell() {
    const ScopedTimer timer(timers_.neighbours);
    const std::size_t outside = cells_.build(ps_.position);
    (void)outside; // reported by checkState with the particle named
    cells_.orderCellsBy(ps_.id);
    ps_.permute(cells_.order());
    if (exchange_) {
        exchange_->permuted(cells_.order());
    }
    const std::vector<std::uint8_t>* halo =
        exchange_ && !exchange_->halo().empty() ? &exchange_->halo() : nullptr;
    wallIndex_.clear();
    nFluid_ = 0;
    for (std::size_t i = 0; i < ps_.size(); ++i) {
        if (ps_.kind[i] == ParticleKind::wall) {
            wallIndex_.push_back(static_cast<std::uint32_t>(i));
        }
        nFluid_ += ps_.kind[i] == ParticleKind::fluid && !(halo && (*halo)[i]);
    }
    // The force loop gives rates to fluid particles only: a halo copy is made a wall for
    // it, so that it costs nothing and no extreme of the step comes from a copy whose
    // neighbourhood this processor does not hold in full.
    if (halo) {
        forceKind_ = ps_.kind;
        for (std::size_t i = 0; i < ps_.size(); ++i) {
            if ((*halo)[i]) {
                forceKind_[i] = ParticleKind::wall;
            }
        }
    } else {
        forceKind_.clear();
    }
    rates_.resize(ps_.size());
}

void WcsphScheme::checkState(Scalar time) {
    const ScopedTimer timer(timers_.boundaries);
    check_.checkState(ps_, time);
    if (params_.wallCheckInterval > 0 && steps_ % params_.wallCheckInterval == 0) {
        checkWallsNow(time);
    }
}

/// Buffers impose their state, then the walls mirror the fluid and buffers: pack all, update
/// the walls from the packed copy, then refresh the walls' entries for the forces.
void WcsphScheme::imposeBoundaries() {
    const ScopedTimer timer(timers_.boundaries);
    if (open_) {
        open_->impose(ps_);
    }
    // Every particle (buffers just imposed, the fluid just integrated, particles the buffers
    // created or converted, the initial state) at the field precision before the walls
    // read it.
    precision_.store(ps_);
    pairs_.pack(ps_);
    std::uint8_t* dry = nullptr;
    if (params_.wallSeparation) {
        wallDry_.resize(wallIndex_.size());
        dry = wallDry_.data();
    }
    {
        const ScopedTimer walls(timers_.walls);
        loops_->walls(ps_, pairs_, cells_, wallIndex_, dry);
    }
    precision_.store(ps_, wallIndex_);
    pairs_.repack(ps_, wallIndex_, dry);
}

/// Rates of every fluid particle from the state packed by imposeBoundaries(); others get
/// zero.
sph::ForceExtremes WcsphScheme::computeForces() {
    const ScopedTimer timer(timers_.forces);
    const ForceMax m = loops_->forces(pairs_, cells_,
                                      forceKind_.empty() ? ps_.kind.data() : forceKind_.data(),
                                      rates_);
    if (params_.wallSeparation) {
        loops_->removeWallTension(pairs_, cells_,
                                  forceKind_.empty() ? ps_.kind.data() : forceKind_.data(),
                                  ps_.kind.data(), rates_);
    }
    // Buffer particles move at their imposed speed: they bound the step too.
    double maxU2 = m.u2;
    for (std::size_t i = 0; i < ps_.size(); ++i) {
        if (ps_.kind[i] == ParticleKind::inlet || ps_.kind[i] == ParticleKind::outlet) {
            maxU2 = std::max(maxU2, ps_.velocity[i].squaredNorm());
        }
    }
    interactions_ += m.count;
    return {std::sqrt(m.a2), m.visc, std::sqrt(maxU2)};
}

void WcsphScheme::predictor(Scalar dt) {
    const ScopedTimer timer(timers_.integration);
    integrator_.predict(ps_, rates_, dt);
    if (open_) {
        open_->advect(ps_, integrator_.positionAtStart(), 0.5 * dt);
    }
}

void WcsphScheme::corrector(Scalar dt) {
    const ScopedTimer timer(timers_.integration);
    integrator_.correct(ps_, rates_, dt);
    if (open_) {
        open_->advect(ps_, integrator_.positionAtStart(), dt);
    }
    particleSteps_ += nFluid_;
}

/// Particle shifting after the corrector (sph/physics/ShiftingPair.hpp): the positions at
/// t^{n+1} are packed once more, and every fluid particle moves by its shift. The bins of
/// t^n still hold every neighbour within the support: a step moves no particle farther than
/// the cell skin (TimeStepCriteria). Ma is taken from the largest speed at t^n.
void WcsphScheme::shiftParticles() {
    if (!params_.shifting.active) {
        return;
    }
    if (exchange_) {
        const ScopedTimer timer(timers_.exchange);
        exchange_->refreshHalo(ps_); // the shifts read the neighbours at t^{n+1}
    }
    const ScopedTimer timer(timers_.shifting);
    pairs_.packPositions(ps_); // the shifting passes read positions and volumes only
    loops_->shifts(pairs_, cells_, ps_.kind.data(), info_.maxSpeed, shift_, shiftDivergence_);
    for (std::size_t i = 0; i < ps_.size(); ++i) {
        ps_.position[i] += shift_[i];
    }
    // The density of the volume the shift gives each particle (and the pressure of it), so
    // that spreading particles lowers their pressure instead of raising the free surface.
    // A spread never takes a particle into tension (below rho0, or below its own density if
    // already there): under tension the continuity equation is what pushes clumping particles
    // apart again, by raising their density as they converge; shifting undoes the
    // convergence, and a correction undoing the density rise as well left nothing to stop the
    // tensile instability (a Fr1 = 3 jet blew up near the bed at 0.57 s and 0.90 s).
    if (!shiftDivergence_.empty()) {
        const Scalar rho0 = params_.eos.rho0;
        for (std::size_t i = 0; i < ps_.size(); ++i) {
            if (ps_.kind[i] == ParticleKind::fluid) {
                const Scalar rho = ps_.rho[i];
                Scalar r = rho * (1.0 - shiftDivergence_[i]);
                if (r < rho && !params_.shifting.allowTension) {
                    r = std::max(r, std::min(rho, rho0));
                }
                ps_.rho[i] = r;
                ps_.p[i] = sph::pressure(r, params_.eos);
            }
        }
    }
}

/// sphSchemes densityRelaxation (SummationDensity.hpp): once per period of simulated time,
/// the density of each fluid particle whose support is full moves by period / time of the
/// way to its summation density, with the pressure of it. Continuous in effect (the period
/// is a fiftieth of the relaxation time by default, tens of steps) at a fraction of the cost
/// of a pass every step; the periods are counted from t = 0, so a restart relaxes at the same
/// times as an uninterrupted run. Particles near a free surface (a support that is not full)
/// keep the continuity equation's density: their summation density misses the air's share.
void WcsphScheme::relaxDensity(Scalar dt) {
    const DensityRelaxation& r = params_.relaxation;
    if (!r.active()) {
        return;
    }
    const Scalar period = r.step();
    if (std::floor((time_ + dt) / period) <= std::floor(time_ / period)) {
        return;
    }
    if (exchange_) {
        const ScopedTimer timer(timers_.exchange);
        exchange_->refreshHalo(ps_); // the neighbours at t^{n+1}, after the shift
    }
    const ScopedTimer timer(timers_.relaxation);
    pairs_.pack(ps_);
    loops_->summationDensity(pairs_, cells_, ps_.kind.data(), rhoSum_, edge_);
    const Scalar beta = std::min<Scalar>(1, period / r.time);
    const Scalar span = r.edgeNone - r.edgeFull;
    for (std::size_t i = 0; i < ps_.size(); ++i) {
        if (ps_.kind[i] != ParticleKind::fluid) {
            continue;
        }
        const Scalar e = edge_[i];
        const Scalar w = e <= r.edgeFull ? 1.0 : (e >= r.edgeNone ? 0.0 : (r.edgeNone - e) / span);
        if (w > 0) {
            ps_.rho[i] += w * beta * (rhoSum_[i] - ps_.rho[i]);
            ps_.p[i] = sph::pressure(ps_.rho[i], params_.eos);
        }
    }
}

/// The transfers copy the imposed (stored) state of buffer particles; the fluid is stored
/// at the field precision here, at the end of the step, as the writers see it.
void WcsphScheme::transferBuffers() {
    if (exchange_) {
        const ScopedTimer timer(timers_.exchange);
        exchange_->dropHalo(ps_); // the transfers act on this processor's own particles
    }
    const ScopedTimer timer(timers_.integration);
    if (open_) {
        open_->transfer(ps_);
    }
    precision_.store(ps_);
}

std::size_t WcsphScheme::scratchBytes() const {
    return integrator_.bytes() + rates_.bytes() + pairs_.bytes() +
           wallIndex_.capacity() * sizeof(std::uint32_t) +
           3 * ps_.size() * sizeof(std::uint32_t); // cell list order and scatter
}

} // namespace wcsph::solvers
