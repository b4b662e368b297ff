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

struct OpenBoundaryParams {
    BufferZone inflow;
    BufferZone outflow;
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
