#pragma once
/// \file WcsphScheme.hpp
/// \brief The WCSPH scheme: one symplectic step of the whole particle set.
///
/// A step, as the code reads (WcsphScheme.cpp, SchemeImpl::step):
///   stableDeltaT():  bin and sort by cell -> buffers impose state -> walls mirror the fluid
///                    -> forces at t^n (continuity, momentum, viscosity, diffusion)
///                    -> dt from the CFL and force criteria
///   step(dt):        predictor (dt/2) -> buffers and walls at t^{n+1/2} -> forces
///                    -> corrector (dt) -> buffer transfers (create/convert/remove)
/// Two force evaluations per step (Leimkuhler's two-stage symplectic scheme as in
/// DualSPHysics, physics.md 4.1). Gather form: every particle sums over its own neighbours and
/// writes only itself, so OpenMP threads never race and the result does not depend on the
/// thread count.

#include "boundaries/inletOutlet/OpenBoundaries.hpp"
#include "boundaries/walls/GhostWalls.hpp"
#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/kernels/Kernels.hpp"
#include "sph/physics/Physics.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace wcsph::sph {

struct SchemeParams {
    kernels::KernelType kernel = kernels::KernelType::renormalisedGaussian;
    Scalar dx = 0.001;           ///< particle spacing [m]
    Scalar h = 0.001 * 4 / 3.0;  ///< smoothing length [m]
    EosParams eos;               ///< rho0 [kg/m3], c0 [m/s]
    Vector2 g = Vector2(0, -9.81);
    Scalar alpha = 0.02;         ///< artificial viscosity
    DensityDiffusion diffusion = DensityDiffusion::fourtakas;
    Scalar delta = 0.1;          ///< density-diffusion coefficient
    Scalar cfl = 0.2;            ///< CFL number
    boundaries::WallSlip slip = boundaries::WallSlip::freeSlip;
    Vector2 lo = Vector2(-1, -1); ///< domain box (cell grid) [m]
    Vector2 hi = Vector2(1, 1);
    Scalar densityBand = 0.1;    ///< |rho/rho0 - 1| above this stops the run
    Scalar skin = 0.1;           ///< Verlet skin of the cells, fraction of h
    Scalar minDeltaT = 0;        ///< a step below this stops the run (time step collapse)
    int wallCheckInterval = 50;  ///< steps between checks for fluid that crossed a wall
    /// sphSchemes 'fieldPrecision single': velocity, rho and p of every particle are rounded
    /// to float each time the scheme, the walls or the buffers write them, so the state
    /// evolves as if those fields were stored in single precision (positions stay double;
    /// the arithmetic stays double). false (fieldPrecision double): bitwise the plain scheme.
    bool singleFields = false;
};

/// Wall-clock seconds spent in each part of the step.
struct SchemeTimers {
    double neighbours = 0;
    double forces = 0;
    double boundaries = 0;
    double integration = 0;
};

/// What the last stableDeltaT() found.
struct StepInfo {
    Scalar dtForce = 0;   ///< sqrt(h / max|a|)
    Scalar dtCv = 0;      ///< h / (c + max h|pi|)
    Scalar maxSpeed = 0;  ///< max |u| over fluid [m/s]
};

class SchemeImplBase;

class WcsphScheme {
public:
    WcsphScheme(const SchemeParams& params, ParticleSet& particles,
                boundaries::OpenBoundaries* open = nullptr);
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

    const SchemeParams& params() const;
    const SchemeTimers& timers() const;
    const StepInfo& info() const;
    /// Neighbour interactions (one particle seeing one neighbour in one evaluation).
    std::uint64_t interactions() const;
    /// Fluid particle-steps done.
    std::uint64_t particleSteps() const;
    /// Bytes of the scheme's own scratch arrays.
    std::size_t scratchBytes() const;

private:
    std::unique_ptr<SchemeImplBase> impl_;
};

} // namespace wcsph::sph
