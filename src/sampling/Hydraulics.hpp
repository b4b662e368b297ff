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
/// Relative head loss of a jump (E1 - E2)/E1 = (Y - 1)^3 / (2 Y (2 + Fr1^2)), Y = h2/h1:
/// (h2 - h1)^3/(4 h1 h2) over E1 = h1 (1 + Fr1^2/2). Exact for conjugate depths (1D
/// momentum and energy; validation-and-scale.md A.1): 9.1 % at Fr1 = 2, 25.7 % at 3.
Scalar headLossRatio(Scalar Y, Scalar Fr1);
/// Roller length of Hager, Bremen & Kawagoshi (1990): Lr = h1 (-12 + 160 tanh(Fr1/20)),
/// for Fr1 >= 2.5 (negative below Fr1 = 1.5: the formula does not apply there).
Scalar rollerLengthHager(Scalar h1, Scalar Fr1);
/// Roller length of Wang & Chanson (2015): Lr = 6 h1 (Fr1 - 1), for 3.8 < Fr1 < 10.
Scalar rollerLengthWangChanson(Scalar h1, Scalar Fr1);
/// Jump length of Silvester (1964): Lj = 9.75 h1 (Fr1 - 1)^1.01 (recalled, [M] in
/// validation-and-scale.md; NaN for Fr1 < 1).
Scalar jumpLengthSilvester(Scalar h1, Scalar Fr1);
/// Hager's mean surface profile in the roller, (eta - h1)/(h2 - h1) = tanh(1.5 x/Lr).
Scalar hagerProfile(Scalar xOverLr);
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
