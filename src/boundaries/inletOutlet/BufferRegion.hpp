#pragma once
/// \file BufferRegion.hpp
/// \brief What the inflow and the outflow buffer share: their particles (one kind) move
/// rigidly at the imposed velocity and carry a hydrostatic state below a level.

#include "boundaries/inletOutlet/BufferZone.hpp"
#include "particles/ParticleSet.hpp"

#include <vector>

namespace wcsph::boundaries {

class BufferRegion {
public:
    bool active() const { return zone_.active; }
    /// Particles of the buffer's kind from x0 by dt at the imposed velocity.
    void advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const;

protected:
    BufferRegion(const OpenBoundaryParams& p, const BufferZone& zone, ParticleKind kind)
        : p_(p), zone_(zone), kind_(kind) {}

    /// Imposed velocity and p = rho0 g (level - y) (not below 0 if clampAtZero), rho = rho(p),
    /// on the particles of the buffer's kind.
    void imposeHydrostatic(ParticleSet& ps, Scalar level, bool clampAtZero) const;

    OpenBoundaryParams p_;
    BufferZone zone_;
    ParticleKind kind_ = ParticleKind::inlet;
};

} // namespace wcsph::boundaries
