#pragma once
/// \file OutflowBuffer.hpp
/// \brief The outflow buffer of Federico et al. (2012) (SPHinXsys' DisposerOutflowDeletion).
///
/// x in [xStart, xEnd) downstream: a fluid particle that crosses xStart becomes an outlet
/// particle; outlet particles move with the imposed velocity (U2, 0) and carry the
/// hydrostatic pressure of the local level eta (the highest outlet particle + dx/2), and
/// are removed when they pass xEnd.

#include "boundaries/inletOutlet/BufferRegion.hpp"

namespace wcsph::boundaries {

class OutflowBuffer : public BufferRegion {
public:
    explicit OutflowBuffer(const OpenBoundaryParams& p);

    /// Fluid particle i past xStart turns outlet; returns whether it did.
    bool capture(ParticleSet& ps, std::size_t i, BufferCounters& c) const;
    /// Whether an outlet particle at x has passed the end (it is removed).
    bool passed(Scalar x) const { return x >= zone_.xEnd; }

    /// Velocity, density and pressure (not below 0, under the level) of the outlet particles.
    void impose(ParticleSet& ps) const { imposeHydrostatic(ps, level(ps), true); }
    /// Level of the water in the buffer [m]: highest outlet particle + dx/2 (the initial
    /// level while there is none).
    Scalar level(const ParticleSet& ps) const;

    /// The velocity the outlet particles move with [m/s] (U2, or the tailgate's).
    Scalar velocity() const { return zone_.velocity; }
    void setVelocity(Scalar u) { zone_.velocity = u; }
};

} // namespace wcsph::boundaries
