#pragma once
/// \file BufferZone.hpp
/// \brief Parameters and counters of the inflow and outflow buffers.

#include "core/Types.hpp"
#include "sph/physics/EquationOfState.hpp"

namespace wcsph::boundaries {

struct BufferZone {
    bool active = false;
    Scalar xStart = 0; ///< upstream end of the buffer [m]
    Scalar xEnd = 0;   ///< downstream end [m]
    Scalar depth = 0;  ///< imposed depth (inflow) or initial level (outflow) [m]
    Scalar velocity = 0; ///< imposed horizontal velocity [m/s]
    int layers = 4;
    Scalar bedY = 0; ///< the bed level under the buffer [m] (a basin's bed may differ per end)
};

/// A subcritical inflow that imposes its discharge and takes its level from the water
/// downstream of it (OpenFOAM's variableHeightFlowRateInletVelocity). A buffer that imposes
/// both its depth and its velocity over-specifies a subcritical inlet: a structure that
/// passes the discharge at another head (a gate, a sill) then leaves a drop or a bore at the
/// buffer. Here each new column of the buffer gets as many lattice rows as the water just
/// downstream is deep (its volume depth over the first 'band' metres), and the rows move at
/// U = flowRate / (rows dx), so the buffer releases exactly flowRate whatever the level.
struct VariableHeightInflow {
    bool active = false;
    Scalar flowRate = 0; ///< q [m2/s] imposed
    Scalar bandStart = 0; ///< [m] the level is the volume depth of the fluid in
    Scalar bandEnd = 0;   ///<     bandStart <= x < bandEnd, downstream of the buffer
    Scalar maxDepth = 0;  ///< [m] the rows stop below it (the domain box's top)
};

/// The outflow's tailgate: the outflow velocity that holds the fluid mass at a target, as a
/// laboratory tailgate is set until the jump stays where it is wanted. With the velocity U2
/// fixed, the tailwater settles at h2 = q / U2 whatever the jet brings to the toe; any
/// momentum the jet loses on its way (numerical viscosity, shifting) then leaves the
/// tailwater too deep for it, and the toe walks upstream until it drowns the inlet. Holding
/// the mass instead lets the tailwater find the jet's own conjugate depth, and the toe
/// stays where the mass puts it.
///   U = U2 + (M - targetMass) / (rho0 depth timeScale), clamped to 0 .. maxFactor U2,
/// with M the fluid mass; proportional only, so a restart needs no state beyond M.
struct Tailgate {
    bool active = false;
    Scalar timeScale = 0;  ///< [s]: the mass error relaxes with it
    Scalar targetMass = 0; ///< [kg/m] the fluid mass held (the start's)
    Scalar maxFactor = 3;  ///< the velocity stays below maxFactor U2
};

struct OpenBoundaryParams {
    BufferZone inflow;
    BufferZone outflow;
    VariableHeightInflow variableHeight; ///< the inflow's level from the flow (inactive: fixed)
    Tailgate tailgate; ///< the outflow velocity from the fluid mass (inactive: U2 fixed)
    Scalar dx = 0;
    Scalar rho0 = 1000;
    Scalar c0 = 10;
    Scalar g = 9.81; ///< |g|, gravity along -y

    sph::EosParams eos() const { return {rho0, c0}; }
};

/// Counters of the particle traffic, for the bookkeeping check and the discharge report.
struct BufferCounters {
    Label entered = 0;   ///< inlet particles turned fluid
    Label created = 0;   ///< inlet particles created
    Label toOutlet = 0;  ///< fluid particles turned outlet
    Label removed = 0;   ///< outlet particles deleted
    Scalar massIn = 0;   ///< mass turned fluid at the inflow [kg/m]
    Scalar massOut = 0;  ///< mass removed at the outflow [kg/m]
    Label backflow = 0;  ///< fluid particles that went back upstream into the inflow buffer
};

} // namespace wcsph::boundaries
