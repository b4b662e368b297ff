#pragma once
/// \file InflowBuffer.hpp
/// \brief The inflow buffer of Federico et al. (2012) (SPHinXsys' EmitterInflowInjection).
///
/// x in [xStart, xEnd) upstream of the fluid: 'layers' columns of inlet particles on the
/// lattice below the imposed depth h1. They move rigidly with the imposed velocity U1 and
/// carry the hydrostatic pressure and density of depth h1, p = rho0 g (h1 - y), rho = rho(p).
/// When one crosses xEnd it becomes a fluid particle (keeping U1, rho, p) and a new inlet
/// particle is created 'layers' dx upstream at the same y, so the lattice of the buffer
/// stays complete and the discharge h1 U1 enters smoothly. New ids come from a counter that
/// is part of the restart state; new particles are appended in the order of the particles
/// they replace (deterministic).

#include "boundaries/inletOutlet/BufferRegion.hpp"

namespace wcsph::boundaries {

class InflowBuffer : public BufferRegion {
public:
    explicit InflowBuffer(const OpenBoundaryParams& p)
        : BufferRegion(p, p.inflow, ParticleKind::inlet) {}

    /// Velocity, density and pressure of the inlet particles.
    void impose(ParticleSet& ps) const { imposeHydrostatic(ps, zone_.bedY + zone_.depth, false); }
    /// Inlet particle i past xEnd: it turns fluid and a new inlet particle refills its row.
    /// Returns whether it did.
    bool release(ParticleSet& ps, std::size_t i, BufferCounters& c);
    /// Whether a fluid particle at x has flowed back into the buffer (it must go: the
    /// buffer imposes the inflow state).
    bool holdsBackflow(Scalar x) const { return zone_.active && x < zone_.xEnd; }

    Label nextId() const { return nextId_; }
    void setNextId(Label id) { nextId_ = id; }

private:
    Label nextId_ = 0;
};

} // namespace wcsph::boundaries
