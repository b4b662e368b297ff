#pragma once
/// \file TimeStepCriteria.hpp
/// \brief The stable time step: CFL times the smaller of the force and the acoustic-viscous
/// criteria (Monaghan 1992), kept inside the cell skin.

#include "core/Types.hpp"

namespace wcsph::sph {

/// What the force evaluation found, for the criteria.
struct ForceExtremes {
    Scalar maxAcc = 0;   ///< max |a| over fluid [m/s2]
    Scalar maxVisc = 0;  ///< max h |pi_ij| over fluid pairs [m/s]
    Scalar maxSpeed = 0; ///< max |u| over fluid and buffers [m/s]
};

/// What the last criteria gave.
struct StepInfo {
    Scalar dtForce = 0;   ///< sqrt(h / max|a|)
    Scalar dtCv = 0;      ///< h / (c + max h|pi|)
    Scalar maxSpeed = 0;  ///< max |u| over fluid [m/s]
};

struct TimeStepCriteria {
    Scalar h = 0;        ///< smoothing length [m]
    Scalar c0 = 10;      ///< numerical sound speed [m/s]
    Scalar cfl = 0.2;    ///< CFL number
    Scalar skin = 0.1;   ///< Verlet skin of the cells, fraction of h
    Scalar minDeltaT = 0; ///< a step below this stops the run

    /// The stable step; fills 'info'. Throws DivergenceError (naming 'time') if the step
    /// collapsed below minDeltaT or is not finite.
    Scalar deltaT(const ForceExtremes& f, Scalar time, StepInfo& info) const;
};

} // namespace wcsph::sph
