#pragma once
/// \file FlowMeasures.hpp
/// \brief Integral measures of a particle set: discharge through a section, RMS velocity,
/// bed pressure, particles below the bed. Walls are never counted.

#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"

namespace wcsph::sampling {

/// Discharge per unit width [m2/s] through the band [x - width/2, x + width/2):
/// q = SUM u_j V_j / width over the fluid, inlet and outlet particles in the band, with
/// V_j = m_j / rho_j. For a lattice flow of depth h and velocity U, and a width that is a
/// whole number of spacings, this is h U exactly: the band holds width/dx columns of
/// h/dx particles of volume dx^2.
Scalar sectionDischarge(const ParticleSet& ps, Scalar x, Scalar width);

/// Volume per unit width [m2] of the non-wall particles with from <= x < to.
Scalar bandVolume(const ParticleSet& ps, Scalar from, Scalar to);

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

} // namespace wcsph::sampling
