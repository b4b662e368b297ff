#pragma once
/// \file DamBreakAnalysis.hpp
/// \brief The wet-bed dam-break report: bore front, speed and height against Stoker.
///
/// - Front: the most downstream x where the smoothed depth is at or above
///   h1 + 0.5 (hm - h1), hm from Stoker's solution (lastAbove()).
/// - Speed: slope of a least-squares line through front(t) over the window.
/// - Height: the mean depth over [front - behindFrom, front - behindTo] (the raw profile),
///   averaged over the window: the level behind the front, not its (breaking) crest.

#include "core/Types.hpp"
#include "sampling/DepthProfile.hpp"
#include "sampling/Hydraulics.hpp"
#include "sampling/LeastSquares.hpp"

#include <optional>
#include <vector>

namespace wcsph::sampling {

struct DamBreakParams {
    Scalar h0 = 0.02;          ///< depth behind the gate [m]
    Scalar h1 = 0.01;          ///< still-water depth downstream [m]
    Scalar x0 = 0.5;           ///< gate position [m]
    Scalar g = 9.81;           ///< [m/s2]
    Scalar behindFrom = 0.25;  ///< the height is averaged from front - behindFrom ... [m]
    Scalar behindTo = 0.05;    ///< ... to front - behindTo [m]
    Scalar smoothing = 0.01;   ///< moving-average width of the front search [m]
};

/// Depth profile at one write time.
struct DamBreakSample {
    Scalar t = 0;
    DepthProfile profile;
};

/// h1 + 0.5 (hm - h1).
Scalar frontLevel(const DamBreakParams& params, const StokerSolution& stoker);

/// Bore front of one profile (empty when the depth never reaches the front level).
std::optional<Scalar> boreFront(const DepthProfile& profile, const DamBreakParams& params,
                                const StokerSolution& stoker);

struct DamBreakResult {
    StokerSolution stoker;
    std::size_t samples = 0;
    std::vector<Scalar> times, front; ///< per window time (NaN where not found)
    LinearFit frontFit;               ///< slope = bore speed [m/s]
    Scalar boreHeight = 0;            ///< window mean of the depth behind the front [m]
    std::size_t heightSamples = 0;
};

DamBreakResult analyseDamBreak(const std::vector<DamBreakSample>& window,
                               const DamBreakParams& params);

} // namespace wcsph::sampling
