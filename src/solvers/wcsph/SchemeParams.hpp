#pragma once
/// \file SchemeParams.hpp
/// \brief What the WCSPH scheme is built from (read from sphSchemes and
/// physicalProperties by the solver application), and what it measures.

#include "boundaries/walls/GhostWalls.hpp"
#include "core/Types.hpp"
#include "sph/kernels/KernelType.hpp"
#include "sph/physics/EquationOfState.hpp"
#include "sph/physics/FluidPair.hpp"
#include "sph/physics/ShiftingPair.hpp"

#include <functional>

namespace wcsph::solvers {

/// sphSchemes densityRelaxation: the density of every fluid particle whose kernel support
/// is full relaxes towards its summation density (SummationDensity.hpp), so that a particle
/// field looser than its volumes say loses pressure and closes up. Off by default.
struct DensityRelaxation {
    Scalar time = 0;       ///< relaxation time [s]; 0: off
    Scalar period = 0;     ///< [s] between relaxations (each by period / time); 0: time / 50
    Scalar edgeFull = 0.005; ///< SummationDensity's edge below this: the full relaxation
    Scalar edgeNone = 0.03;  ///< ... above this: none (linear between; the third row
                             ///< under a flat surface reads 0.017, the fourth 6e-4)
    bool active() const { return time > 0; }
    Scalar step() const { return period > 0 ? period : time / 50; }
};

struct SchemeParams {
    kernels::KernelType kernel = kernels::KernelType::renormalisedGaussian;
    Scalar dx = 0.001;           ///< particle spacing [m]
    Scalar h = 0.001 * 4 / 3.0;  ///< smoothing length [m]
    sph::EosParams eos;          ///< rho0 [kg/m3], c0 [m/s]
    Vector2 g = Vector2(0, -9.81);
    Scalar alpha = 0.02;         ///< artificial viscosity
    sph::DensityDiffusion diffusion = sph::DensityDiffusion::fourtakas;
    Scalar delta = 0.1;          ///< density-diffusion coefficient
    Scalar cfl = 0.2;            ///< CFL number
    boundaries::WallSlip slip = boundaries::WallSlip::freeSlip;
    /// sphSchemes walls { separation yes; }: the walls push and never pull (ghost pressure
    /// not below 0, dry ghosts without volume, no negative fluid pressure on wall pairs;
    /// boundaries/walls/GhostWalls.hpp). false: the paper's ghost walls, bitwise.
    bool wallSeparation = false;
    Vector2 lo = Vector2(-1, -1); ///< domain box (cell grid) [m]
    Vector2 hi = Vector2(1, 1);
    /// |rho/rho0 - 1| above this stops the run. 0.2, not 0.1: with c0 = 10 max(|U| + sqrt(g h))
    /// the water-hammer compression of a head-on impact at closing speed dU is dU / c0, and
    /// the roller of a strong jump throws particles back onto the jet at up to twice U1; a
    /// Fr1 = 3 jump reached 1100 kg/m3 in one such particle (its neighbours 1020) and then
    /// ran on (doc/validation.md, "Strong jets"). Real divergence passes 0.2 within steps.
    Scalar densityBand = 0.2;
    Scalar skin = 0.1;           ///< Verlet skin of the cells, fraction of h
    Scalar minDeltaT = 0;        ///< a step below this stops the run (time step collapse)
    int wallCheckInterval = 50;  ///< steps between checks for fluid that crossed a wall
    /// sphSchemes 'fieldPrecision single': velocity, rho and p stored as float
    /// (sph/integration/FieldPrecision.hpp); false: bitwise the plain scheme.
    bool singleFields = false;
    /// sphSchemes 'pairPrecision single' (the default): the AVX2 force and wall loops run 8
    /// float lanes (relative positions and pair terms in float, sums and rates in double),
    /// 1.6 to 1.8 times faster than 'double', the 4-double loops, with the same jump and tank
    /// figures (doc/performance.md, "Float pair loop"). CPUs without AVX2 run the double loops
    /// either way.
    bool singlePairs = true;
    /// sphSchemes 'pairLoop symmetric': with singlePairs on AVX2, the force loop evaluates
    /// each pair once and applies it to both particles (SymmetricForces.hpp); 'gather' (or
    /// without AVX2, or with double pairs): each particle sums all its neighbours.
    bool symmetricPairs = true;
    /// sphSchemes shifting: particle shifting after the corrector (off by default).
    sph::ShiftingParams shifting;
    DensityRelaxation relaxation;
    /// The exact signed distance to the walls (negative inside a solid) of a basin's
    /// geometry (constant/particleProperties solids); empty: the wall check measures
    /// against the ghosts' own wall points (StateCheck.hpp).
    std::function<Scalar(const Vector2&)> wallDistance;
};

/// Wall-clock seconds spent in each part of the step.
struct SchemeTimers {
    double neighbours = 0;
    double forces = 0;
    double boundaries = 0; ///< buffers, wall update, packing, state checks
    double walls = 0;      ///< the ghost-wall update alone (part of 'boundaries')
    double integration = 0;
    double shifting = 0;
    double relaxation = 0; ///< sphSchemes densityRelaxation: the summation density pass
    double exchange = 0; ///< parallel runs: halo and migration messages, reductions
};

} // namespace wcsph::solvers
