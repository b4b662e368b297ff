#pragma once
/// \file GeometrySpecs.hpp
/// \brief The plain specs of the generated cases (a channel, a tank with an optional
/// dam-break column) and the box of the solver's cell grid. Lengths [m], velocities [m/s].

#include "core/Types.hpp"

#include <optional>
#include <string>
#include <vector>

namespace wcsph::generation {

/// Fluid and EOS constants shared by both generators.
struct HydrostaticParams {
    Scalar rho0 = 1000; ///< reference density [kg/m3]
    Scalar g = 9.81;    ///< |g| [m/s2], gravity along -y
    Scalar c0 = 10;     ///< numerical sound speed [m/s]
};

/// A uniform open-channel state: depth [m] and horizontal velocity [m/s].
struct FlowState {
    Scalar depth = 0;
    Scalar velocity = 0;
};

/// A named solid block on (or above) the bed: its outline, closed, in absolute coordinates.
struct BlockSpec {
    std::string name;
    std::vector<Vector2> outline;
};

/// A vertical sluice gate: a plate from bed + opening upwards at x (its upstream face), of
/// the given thickness; the reservoir upstream of it is fed by the inflow buffer.
struct GateSpec {
    Scalar x = 0;         ///< upstream face [m]
    Scalar opening = 0;   ///< height of the lip above the bed [m]
    Scalar thickness = 0; ///< [m]
    /// The flat underside of the lip from x [m]; beyond it the downstream underside rises
    /// at 45 degrees (a bevelled gate; >= thickness: a square lip, the default).
    Scalar lipWidth = 1e300;
    /// Cc, the contraction coefficient the initial jet and the default discharge assume.
    Scalar contraction = 0.61;
};

/// The bed and structures of a basin (jumpGenerateDict bed, blocks, gate); empty: the flat
/// bed at y = 0 of the plain channel and tank.
struct BasinSpec {
    std::vector<Vector2> bed; ///< polyline, x non-decreasing; extended level at both ends
    std::vector<BlockSpec> blocks;
    std::optional<GateSpec> gate;
    bool active() const { return !bed.empty() || !blocks.empty() || gate.has_value(); }
};

/// A flat open channel: bed, inflow buffer, fluid in two states, outflow buffer.
struct ChannelSpec {
    Scalar dx = 0.001;        ///< lattice spacing [m]
    Scalar length = 1.4;      ///< fluid domain length L [m]; rounded to a whole number of dx
    Scalar jumpPosition = 0.7; ///< x of the initial depth step [m]
    FlowState upstream;       ///< (h1, U1), also the inflow buffer state
    FlowState downstream;     ///< (h2, U2), also the outflow buffer state
    int nWallLayers = 4;
    int inflowLayers = 4;
    int outflowLayers = 4;
    /// The outflow's tailgate (doc/jumpGenerate.md "Tailgate"): > 0 is its time scale [s],
    /// the outflow velocity then holds the fluid mass at its initial value; 0 = off (U2 fixed).
    Scalar tailgateTimeScale = 0;
    /// The inflow's variable height (doc/jumpGenerate.md "Variable-height inflow"): > 0 is the
    /// length [m] of the band downstream of the buffer whose water depth sets the inflow's
    /// level, the discharge h1 U1 then imposed alone; 0 = off (depth and velocity imposed).
    Scalar inflowLevelBand = 0;
    HydrostaticParams fluid;
    BasinSpec basin; ///< bed and structures; with a gate, 'upstream' is the reservoir
    /// With a gate: the jet state between the gate and jumpPosition (the contracted depth).
    FlowState jet;
    Scalar top = 0; ///< the channel top for the grid and the gate [m] (basins)
};

/// A column of still water held at x < length at the start of a dam-break run.
struct DamColumn {
    Scalar length = 0; ///< [m], measured from the left wall
    Scalar depth = 0;  ///< h0 [m]
};

struct TankSpec {
    Scalar dx = 0.0025;   ///< lattice spacing [m]
    Scalar length = 0.2;  ///< inner length L [m]; rounded to a whole number of dx
    Scalar depth = 0.1;   ///< still-water depth H (h1 of a dam break) [m]
    Scalar wallHeight = 0; ///< side-wall height [m]; <= 0: defaultWallHeight()
    std::optional<DamColumn> column;
    int nWallLayers = 4;
    HydrostaticParams fluid;
    /// Bed and blocks (no gate); with them 'depth' and the column's depth are water levels
    /// above y = 0.
    BasinSpec basin;
};

/// An axis-aligned box [min, max].
struct Box {
    Vector2 min = Vector2::Zero();
    Vector2 max = Vector2::Zero();
};

} // namespace wcsph::generation
