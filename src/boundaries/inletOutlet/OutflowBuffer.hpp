#pragma once
/// \file OutflowBuffer.hpp
/// \brief The outflow buffer of Federico et al. (2012) (SPHinXsys' DisposerOutflowDeletion).
///
/// x in [xStart, xEnd) downstream: a fluid particle that crosses xStart becomes an outlet
/// particle; outlet particles move with the imposed velocity (U2, 0) and carry the
/// hydrostatic pressure of the local level eta (the highest outlet particle + dx/2), and
/// are removed when they pass xEnd.

#include "boundaries/inletOutlet/BufferZone.hpp"
#include "particles/ParticleSet.hpp"

#include <vector>

namespace wcsph::boundaries {

class OutflowBuffer {
public:
    OutflowBuffer() = default;
    explicit OutflowBuffer(const OpenBoundaryParams& p) : p_(p) {}

    bool active() const { return p_.outflow.active; }
    /// Level of the water in the buffer [m]: highest outlet particle + dx/2 (the initial
    /// level while there is none).
    Scalar level(const ParticleSet& ps) const;
    /// Velocity, density and pressure of the outlet particles.
    void impose(ParticleSet& ps) const;
    /// Outlet particles from x0 by dt at the imposed velocity.
    void advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const;
    /// Fluid particle i past xStart turns outlet; returns whether it did.
    bool capture(ParticleSet& ps, std::size_t i, BufferCounters& c) const;
    /// Whether an outlet particle at x has passed the end (it is removed).
    bool passed(Scalar x) const { return x >= p_.outflow.xEnd; }

private:
    OpenBoundaryParams p_;
};

} // namespace wcsph::boundaries
