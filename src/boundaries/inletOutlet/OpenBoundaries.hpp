#pragma once
/// \file OpenBoundaries.hpp
/// \brief The inflow and outflow buffers of Federico et al. (2012) together: what the
/// scheme calls at each stage, the particle traffic counters and the id counter (restart
/// state). The buffers themselves are InflowBuffer and OutflowBuffer.

#include "boundaries/inletOutlet/BufferZone.hpp"
#include "boundaries/inletOutlet/InflowBuffer.hpp"
#include "boundaries/inletOutlet/OutflowBuffer.hpp"
#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"

#include <cstdint>
#include <vector>

namespace wcsph::boundaries {

class OpenBoundaries {
public:
    OpenBoundaries() : OpenBoundaries(OpenBoundaryParams{}) {}
    explicit OpenBoundaries(const OpenBoundaryParams& params)
        : p_(params), inflow_(params), outflow_(params) {}

    bool active() const { return inflow_.active() || outflow_.active(); }
    const OpenBoundaryParams& params() const { return p_; }

    /// Impose velocity, density and pressure on buffer particles (before each evaluation).
    void impose(ParticleSet& ps) const;
    /// Move buffer particles by dt with their imposed velocity, from x0.
    void advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const;
    /// After the corrector, in one pass in index order: inlet -> fluid + refill,
    /// fluid -> outlet, outlet past the end removed; fluid that flowed back into the inflow
    /// buffer is removed and counted.
    void transfer(ParticleSet& ps);

    /// The tailgate (when there is one): the outflow velocity from the fluid mass M [kg/m],
    /// summed over every processor; returns the velocity set.
    Scalar controlOutflow(Scalar fluidMass);
    bool hasTailgate() const { return p_.tailgate.active && outflow_.active(); }
    /// The variable-height inflow (when there is one): the rows and velocity of the next
    /// inflow columns from the water depth measured downstream of the buffer [m] (the volume
    /// depth over params().variableHeight.bandStart .. bandEnd, summed over every processor).
    void controlInflow(Scalar waterDepth) { inflow_.setLevel(waterDepth); }
    bool hasVariableInflow() const { return p_.variableHeight.active && inflow_.active(); }
    /// The inflow's depth and velocity now (the imposed ones without a variable height).
    Scalar inflowDepth() const { return inflow_.depth(); }
    Scalar inflowVelocity() const { return inflow_.velocity(); }
    /// The velocity of the outlet particles now [m/s].
    Scalar outflowVelocity() const { return outflow_.velocity(); }

    const BufferCounters& counters() const { return counters_; }
    BufferCounters& counters() { return counters_; }
    Label nextId() const { return inflow_.nextId(); }
    void setNextId(Label id) { inflow_.setNextId(id); }

private:
    OpenBoundaryParams p_;
    InflowBuffer inflow_;
    OutflowBuffer outflow_;
    BufferCounters counters_;
    std::vector<std::uint8_t> remove_;
};

} // namespace wcsph::boundaries
