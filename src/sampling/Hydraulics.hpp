#pragma once
/// \file Hydraulics.hpp
/// \brief Open-channel hydraulics for the reports (physics.md section 6 and 9).

#include "core/Types.hpp"

namespace wcsph::sampling {

/// Fr = U / sqrt(g h).
Scalar froude(Scalar U, Scalar h, Scalar g);
/// Belanger's conjugate depth h2 = h1/2 (sqrt(1 + 8 Fr1^2) - 1).
Scalar belanger(Scalar h1, Scalar Fr1);
/// Head loss of a jump (h2 - h1)^3 / (4 h1 h2).
Scalar jumpHeadLoss(Scalar h1, Scalar h2);
/// Specific energy h + U^2 / (2 g).
Scalar specificEnergy(Scalar h, Scalar U, Scalar g);
/// Critical depth (q^2/g)^(1/3).
Scalar criticalDepth(Scalar q, Scalar g);
/// Wavelength of stationary waves on depth h moving at U (linear theory):
/// U^2 = (g/k) tanh(k h). Returns 0 if Fr = U/sqrt(gh) >= 1 (no stationary wave).
Scalar stationaryWavelength(Scalar U, Scalar h, Scalar g);

/// Stoker's wet-bed dam-break solution: depth h0 released onto h1 (< h0).
struct StokerSolution {
    Scalar hm = 0; ///< depth between rarefaction and bore [m]
    Scalar um = 0; ///< velocity there [m/s]
    Scalar S = 0;  ///< bore speed [m/s]
};
StokerSolution stoker(Scalar h0, Scalar h1, Scalar g);

} // namespace wcsph::sampling
