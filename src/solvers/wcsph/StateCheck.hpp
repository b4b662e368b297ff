#pragma once
/// \file StateCheck.hpp
/// \brief The divergence checks of the scheme: they stop a broken run in its first step
/// with the particle named (DivergenceError, with 'time' in the message).

#include "core/Types.hpp"
#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"

#include <functional>

namespace wcsph::solvers {

struct StateCheckParams {
    Vector2 lo, hi;       ///< domain box [m]
    Scalar rho0 = 1000;   ///< [kg/m3]
    Scalar densityBand = 0.2; ///< |rho/rho0 - 1| above this fails (fluid)
    Scalar dx = 0.001;    ///< particle spacing [m]
    Scalar support2 = 0;  ///< kernel support^2: the wall search radius [m2]
    /// Exact signed wall distance (SchemeParams::wallDistance); empty: the ghosts' rule.
    std::function<Scalar(const Vector2&)> wallDistance;
};

class StateCheck {
public:
    explicit StateCheck(const StateCheckParams& p) : p_(p) {}
    /// NaN/Inf, particle outside the domain box, fluid density out of band.
    void checkState(const ParticleSet& ps, Scalar time) const;
    /// A fluid particle is across a wall when it lies more than half a spacing behind the
    /// wall surface of its nearest ghost particle (surface point halfway to the mirror node,
    /// normal towards the node) among the ghosts whose surface point lies within 0.75 spacing
    /// of the particle's foot on that surface (it faces them: beside a block, the ghosts of
    /// the top face do not count). Touching the wall is not crossing it: in a violent impact a
    /// fluid particle can graze the surface (seen: 0.02 dx below it) and be pushed back.
    /// 'cells' must describe the current order of 'ps'.
    /// With an exact wall geometry (wallDistance), the particle is across when it lies more
    /// than half a spacing inside a solid, and its distance is the exact one.
    /// Returns the smallest distance of a fluid particle to the wall surface of its
    /// nearest ghost, in dx (the first row of a hydrostatic start is at 0.5 dx; negative:
    /// behind the surface), or +infinity when no fluid particle is near a wall.
    Scalar checkWalls(const ParticleSet& ps, const CellList& cells, Scalar time) const;

private:
    StateCheckParams p_;
};

} // namespace wcsph::solvers
