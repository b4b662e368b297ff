#pragma once
/// \file RollerAnalysis.hpp
/// \brief The jump's structure from the window-mean surface: toe, roller length by two
/// definitions, jump length, regime (undular or breaking) and the roller profile against
/// Hager's tanh law. The rules, their sources and ranges are in doc/jumpSample.md
/// ("Structure of the jump"); in short, with levels at fractions f of the measured depths,
/// level(f) = h1 + f (h2 - h1), on the mean surface smoothed by 'smoothing':
///
/// - toe: the rising limb's tangent through its 10 % and 30 % points (the last crossings of
///   level(0.1) and level(0.3) upstream of the first rise to level(0.5) past toeSearchFrom),
///   extended down to h1: toe = x10 - (x30 - x10) / 2. A threshold alone would place the
///   toe of Hager's own profile 0.07 Lr (10 %) downstream of its start; the tangent puts it
///   within 0.003 Lr.
/// - roller end (level): the first x past the toe where the surface reaches
///   rollerLevel * h2;
/// - roller end (velocity): the last x in [toe, searchTo] where the mean surface velocity
///   (top layer, pooled over the window and the smoothing width) is <= 0, interpolated to
///   its zero crossing;
/// - jump end: the first x past the toe where the surface reaches jumpLevel * h2;
/// - regime: breaking when the mean surface velocity is <= 0 somewhere in [toe, searchTo]
///   (a surface roller); else undular when the surface has a crest above h2 followed by a
///   fall of crestProminence (a wave train); else none. No toe: none.
/// The roller lengths and the Hager comparison are NaN unless the regime is breaking.

#include "core/Types.hpp"
#include "sampling/DepthProfile.hpp"

#include <array>
#include <vector>

namespace wcsph::sampling {

enum class Regime { none, undular, breaking };

/// "none" | "undular" | "breaking".
const char* regimeName(Regime r);

struct RollerParams {
    Scalar h1 = 0;              ///< measured upstream depth [m]
    Scalar h2 = 0;              ///< measured downstream depth [m]
    Scalar toeSearchFrom = 0;   ///< x where the search for the rise starts [m]
    Scalar searchTo = 0;        ///< end of the roller, crest and backflow searches [m]
    Scalar smoothing = 0;       ///< moving-average width of the feature searches [m]
    Scalar rollerLevel = 0.95;  ///< roller end (level) at this fraction of h2
    Scalar jumpLevel = 0.99;    ///< jump end at this fraction of h2
    Scalar crestProminence = 0; ///< hysteresis of the crest search [m]
};

/// Hager's X values of the report: x / Lr = 0.25, 0.5, 0.75, 1.
inline constexpr std::array<Scalar, 4> hagerPoints = {0.25, 0.5, 0.75, 1.0};

struct HagerComparison {
    Scalar length = 0; ///< the Lr that normalises x (level definition) [m]
    std::size_t points = 0; ///< probes with 0 <= X <= 1
    Scalar rms = 0;    ///< RMS over them of F(X) - tanh(1.5 X)
    std::array<Scalar, 4> at{}; ///< F at hagerPoints
};

struct RollerResult {
    Scalar toe = 0;            ///< mean-surface toe [m] (NaN: none)
    Scalar halfRise = 0;       ///< first rise to level(0.5) [m]
    Scalar levelEnd = 0, levelLength = 0;       ///< roller by the level [m]
    Scalar velocityEnd = 0, velocityLength = 0; ///< roller by the surface velocity [m]
    Scalar jumpEnd = 0, jumpLength = 0;         ///< jump end and length [m]
    bool backflow = false;     ///< mean surface velocity <= 0 past the toe
    Scalar minSurfaceVelocity = 0; ///< smallest mean surface velocity past the toe [m/s]
    bool crest = false;        ///< a crest above h2, followed by a trough
    Crest firstCrest;          ///< the first crest past the toe (when crest)
    Regime regime = Regime::none;
    HagerComparison hager;
};

/// meanSurface: the window-mean (unsmoothed) depths; surfaceVelocity: the mean top-layer
/// x-velocity at the same probes (already pooled over the smoothing width; NaN where no
/// particle was found).
RollerResult analyseRoller(const DepthProfile& meanSurface,
                           const std::vector<Scalar>& surfaceVelocity, const RollerParams& p);

/// A point of the normalised profile: X = (x - toe)/Lr, F = (eta - h1)/(h2 - h1) of the
/// mean surface, and Hager's tanh(1.5 X).
struct NormalisedPoint {
    Scalar X = 0, F = 0, hager = 0;
};

/// The probes of the mean surface with X in [Xfrom, Xto].
std::vector<NormalisedPoint> normalisedProfile(const DepthProfile& meanSurface, Scalar toe,
                                               Scalar length, Scalar h1, Scalar h2,
                                               Scalar Xfrom, Scalar Xto);

} // namespace wcsph::sampling
