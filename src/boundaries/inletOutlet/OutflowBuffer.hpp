#pragma once
/// \file OutflowBuffer.hpp
/// \brief The outflow buffer of Federico et al. (2012) (SPHinXsys' DisposerOutflowDeletion).
///
/// x in [xStart, xEnd) downstream: a fluid particle that crosses xStart becomes an outlet
/// particle; outlet particles move with the imposed velocity (U2, 0) and carry the
/// hydrostatic pressure of the local level eta (the highest outlet particle + dx/2), and
/// are removed when they pass xEnd.
///
/// The fluid profile (`outflow { profile fluid; }`): a uniform outlet velocity meets the
/// profile of the flow that arrives, and a strong jump's wall jet still runs along the bed
/// there (at Fr1 = 3.5, h1/4: 0.48 m/s at the bed, 0.03 m/s at the surface, 0.3 L upstream
/// of the outlet). The buffer then brakes the jet, an upstream force on the flume's water
/// that a real tailwater does not exert. With the profile, each outlet particle moves at
/// U u(y) / u_mean, u(y) the mean horizontal velocity of the fluid in the last `band`
/// spacings before xStart in its 2 dx height bin, u_mean their depth mean: the discharge
/// is still U times the level, the shape is the flow's own.

#include "boundaries/inletOutlet/BufferRegion.hpp"

namespace wcsph::boundaries {

class OutflowBuffer : public BufferRegion {
public:
    explicit OutflowBuffer(const OpenBoundaryParams& p);

    /// Fluid particle i past xStart turns outlet; returns whether it did.
    bool capture(ParticleSet& ps, std::size_t i, BufferCounters& c) const;
    /// Whether an outlet particle at x has passed the end (it is removed).
    bool passed(Scalar x) const { return x >= zone_.xEnd; }

    /// Velocity, density and pressure (not below 0, under the level) of the outlet particles;
    /// with the fluid profile, the velocity of each is scaled by profile() at its height.
    void impose(ParticleSet& ps) const;
    /// Outlet particles from x0 by dt, each at its own imposed velocity.
    void advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const;
    /// Level of the water in the buffer [m]: highest outlet particle + dx/2 (the initial
    /// level while there is none).
    Scalar level(const ParticleSet& ps) const;

    /// The velocity the outlet particles move with [m/s] (U2, or the tailgate's).
    Scalar velocity() const { return zone_.velocity; }
    void setVelocity(Scalar u) { zone_.velocity = u; }
};

} // namespace wcsph::boundaries
