#pragma once
/// \file FlowMeasures.hpp
/// \brief Integral measures of a particle set: discharge through a section, RMS velocity,
/// bed pressure, particles below the bed. Walls are never counted.

#include "core/Types.hpp"
#include "sampling/Floor.hpp"
#include "particles/ParticleSet.hpp"

namespace wcsph::sampling {

/// Discharge per unit width [m2/s] at the section x, as a Hann-weighted band average:
/// q = SUM u_j V_j w(x_j - x) over the fluid, inlet and outlet particles, with
/// V_j = m_j / rho_j and w(s) = (1 + cos(2 pi s / width)) / width for |s| < width/2
/// (integral 1). For a lattice flow of depth h and velocity U this is h U exactly at any x
/// when the width is a whole number (>= 2) of spacings. Unlike a box band, whose sum jumps by
/// u V / width each time a particle enters or leaves it (3 % of q for a 5 dx band at
/// h2 = 6 dx: the outflow-section values were quantised in those steps), a particle enters
/// the weighted sum with zero weight, so a disordered flow gives a smooth, unbiased series.
Scalar sectionDischarge(const ParticleSet& ps, Scalar x, Scalar width);

/// Discharge per unit width [m2/s] averaged over the range [from, to) (box weight):
/// SUM u_j V_j / (to - from); for a long range, the particles entering and leaving it are
/// a small share.
Scalar rangeDischarge(const ParticleSet& ps, Scalar from, Scalar to);

/// Volume per unit width [m2] of the non-wall particles with from <= x < to.
Scalar bandVolume(const ParticleSet& ps, Scalar from, Scalar to);

/// The section of a reach from the particles themselves (fluid particles with from <= x <
/// to): the volume depth SUM V_j / (to - from) [m] and the pressure force SUM p_j V_j /
/// (to - from) [N/m], the integral of p over the depth, per metre of width.
struct ReachSection {
    Scalar volumeDepth = 0;
    Scalar pressureForce = 0;
    Scalar momentumFlux = 0; ///< SUM m_j u_j^2 / (to - from): the integral of rho u^2 [N/m]
};
ReachSection reachSection(const ParticleSet& ps, Scalar from, Scalar to);

/// Root mean square of |U| over the fluid particles [m/s] (0 when there are none).
Scalar rmsVelocity(const ParticleSet& ps);

/// Pressure at the bed extrapolated from the lowest row of fluid particles [Pa]: the mean
/// of p + rho0 g (y - bedY) over the fluid particles with y < yLowest + rowWidth/2, where
/// yLowest is the lowest fluid particle. For a hydrostatic column of depth H this is
/// rho0 g H (the lowest row sits half a spacing above the bed). Only particles with
/// xFrom <= x <= xTo are used. NaN when there are none.
Scalar bedPressure(const ParticleSet& ps, Scalar rho0, Scalar g, Scalar rowWidth,
                   Scalar bedY, Scalar xFrom, Scalar xTo);

/// Fluid particles (kind fluid) below the bed level: particles that crossed the wall.
std::size_t countBelowBed(const ParticleSet& ps, Scalar bedY);
/// Fluid particles (kind fluid) below the bed or inside a solid of the floor.
std::size_t countBehindWalls(const ParticleSet& ps, const Floor& floor);

} // namespace wcsph::sampling
