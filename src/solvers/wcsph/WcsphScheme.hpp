#pragma once
/// \file WcsphScheme.hpp
/// \brief The WCSPH solver: one symplectic step of the whole particle set, as a library
/// class with its steps as methods (OpenFOAM-dev's applications/modules idea).
///
/// A step, as WcsphScheme.cpp reads:
///   stableDeltaT():  sort by cell -> check the state -> buffers impose their state, walls
///                    mirror the fluid -> forces at t^n -> dt from the CFL and force criteria
///   step(dt):        predictor (dt/2) -> walls and buffers at t^{n+1/2} -> forces
///                    -> corrector (dt) -> buffer transfers (create/convert/remove)
/// Two force evaluations per step (Leimkuhler's two-stage symplectic scheme as in
/// DualSPHysics, physics.md 4.1). Gather form: every particle sums over its own neighbours and
/// writes only itself, so OpenMP threads never race and the result does not depend on the
/// thread count. Within a cell the particles are ordered by id, so that every sum runs over
/// the same neighbours in the same order whatever the history of the arrays: a run split over
/// processors (DomainExchange.hpp) gives the serial run's result bit for bit.

#include "boundaries/inletOutlet/OpenBoundaries.hpp"
#include "core/Types.hpp"
#include "solvers/wcsph/DomainExchange.hpp"
#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "solvers/wcsph/SchemeParams.hpp"
#include "solvers/wcsph/StateCheck.hpp"
#include "sph/integration/FieldPrecision.hpp"
#include "sph/integration/ParticleRates.hpp"
#include "sph/integration/SymplecticIntegrator.hpp"
#include "sph/integration/TimeStepCriteria.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace wcsph::solvers {

using sph::StepInfo;
class PairLoops;
struct PatchForce;

class WcsphScheme {
public:
    /// exchange: the domain decomposition of a parallel run (null: serial). 'particles'
    /// then holds this processor's own particles between steps.
    WcsphScheme(const SchemeParams& params, ParticleSet& particles,
                boundaries::OpenBoundaries* open = nullptr, DomainExchange* exchange = nullptr);
    ~WcsphScheme();
    WcsphScheme(const WcsphScheme&) = delete;
    WcsphScheme& operator=(const WcsphScheme&) = delete;

    /// First force evaluation of the step at the current state; returns CFL * min criteria.
    /// Throws DivergenceError (with 'time' in the message) if the state is broken.
    Scalar stableDeltaT(Scalar time);
    /// Complete the step begun by stableDeltaT().
    void step(Scalar dt);
    /// Throws DivergenceError if a fluid particle lies behind a wall. Run every
    /// wallCheckInterval steps by stableDeltaT(); the solver also calls it before it writes
    /// a time folder, so that no written state holds a particle across a wall. Sorts the
    /// particles by cell first (as the next stableDeltaT would: no result changes).
    void checkWalls(Scalar time);

    const SchemeParams& params() const { return params_; }
    const SchemeTimers& timers() const { return timers_; }
    const StepInfo& info() const { return info_; }
    /// Neighbour interactions (one particle seeing one neighbour in one evaluation).
    std::uint64_t interactions() const { return interactions_; }
    /// The smallest distance of a fluid particle to a wall surface seen by the wall checks
    /// (every wallCheckInterval steps and before every write), in dx; +infinity before the
    /// first check or without walls.
    Scalar minWallDistance() const { return minWallDistance_; }
    /// Fluid particle-steps done.
    std::uint64_t particleSteps() const { return particleSteps_; }
    /// Bytes of the scheme's own scratch arrays.
    std::size_t scratchBytes() const;
    /// The width of the halo a decomposition must hold [m]: five cell sizes (a cell is the
    /// support plus the skin). Owned particles read neighbours within about 1.25 cells;
    /// the ghosts they read, their mirror nodes' neighbours within 1.25 more; shifting
    /// chains three passes.
    static Scalar haloWidth(const SchemeParams& params);
    /// The forces on the wall patches at the state of the last stableDeltaT() (call it
    /// between stableDeltaT and step): patch p of a wall particle is patchOf(its id), -1 for
    /// none; nPatches entries, summed over all processors (collective in parallel runs).
    std::vector<PatchForce> wallForces(const std::function<int(Label)>& patchOf, int nPatches);
    /// Parallel runs: particle-steps, interactions and the closest wall distance summed or
    /// reduced over all processors (collective; call it on every processor, once, before the
    /// summary). Serial runs: nothing to do.
    void reduceTotals();
    /// The fluid mass [kg/m] the tailgate last saw (all processors), NaN before or without it.
    Scalar fluidMass() const { return fluidMass_; }

private:
    void sortByCell();
    void checkState(Scalar time);
    void imposeBoundaries();
    sph::ForceExtremes computeForces();
    void predictor(Scalar dt);
    void corrector(Scalar dt);
    void shiftParticles();
    void relaxDensity(Scalar dt);
    void checkWallsNow(Scalar time);
    void transferBuffers();
    /// The tailgate: the outflow velocity from the fluid mass (collective in parallel runs).
    void controlTailgate();
    /// The variable-height inflow: its rows from the water depth downstream (collective).
    void controlInflow();
    template <class F> Scalar ownedFluidSum(Scalar unit, F&& f);
    /// Run f on every processor; if it threw on any, throw on all (collective), so that no
    /// processor waits for a message from one that stopped.
    template <class F> void collectively(F&& f);

    SchemeParams params_;
    ParticleSet& ps_;
    boundaries::OpenBoundaries* open_; ///< null: no buffers
    DomainExchange* exchange_;         ///< null: serial
    std::vector<ParticleKind> forceKind_; ///< kinds with halo copies as walls (no rates)
    std::vector<std::uint8_t> wallDry_;   ///< wall separation: per wall of wallIndex_, dry node
    std::unique_ptr<PairLoops> loops_;
    CellList cells_;
    std::vector<std::uint32_t> wallIndex_; ///< the wall particles, in the sorted order
    PairArrays pairs_;                     ///< flat copies of the state for the pair loops
    sph::ParticleRates rates_;             ///< of the last force evaluation
    sph::SymplecticIntegrator integrator_;
    sph::FieldPrecision precision_;
    sph::TimeStepCriteria criteria_;
    StateCheck check_;
    SchemeTimers timers_;
    StepInfo info_;
    std::uint64_t interactions_ = 0;
    std::uint64_t particleSteps_ = 0;
    std::uint64_t steps_ = 0;
    std::size_t nFluid_ = 0;
    std::vector<Scalar> rhoSum_, edge_; ///< densityRelaxation: SummationDensity's output
    Scalar time_ = 0; ///< the time of the step's start (stableDeltaT's)
    std::vector<Vector2> shift_; ///< particle shifting of the last step [m]
    std::vector<Scalar> shiftDivergence_; ///< div of shift_ (correctDensity), else empty
    Scalar minWallDistance_ = std::numeric_limits<Scalar>::infinity();
    Scalar fluidMass_ = std::numeric_limits<Scalar>::quiet_NaN();
    bool evaluated_ = false; ///< stableDeltaT ran, step may follow
};

} // namespace wcsph::solvers
