#pragma once
/// \file DepthProfile.hpp
/// \brief A depth profile h(x) on probe points, and the features the reports read off it:
/// range means, level crossings (jump toe, bore front, roller end) and wave crests.
///
/// SPH surfaces are noisy at the scale of a particle spacing, so every feature search runs on
/// a smoothed copy (smoothed(), a centred moving average) and every threshold is a depth
/// level crossed by linear interpolation between probe points, never a single noisy sample.

#include "core/Types.hpp"

#include <optional>
#include <vector>

namespace wcsph::sampling {

/// Depths h[i] [m] at increasing positions x[i] [m].
struct DepthProfile {
    std::vector<Scalar> x;
    std::vector<Scalar> h;

    std::size_t size() const { return x.size(); }
};

/// A closed x range [from, to] [m].
struct XRange {
    Scalar from = 0;
    Scalar to = 0;
    bool contains(Scalar x) const { return x >= from && x <= to; }
};

/// A wave crest of a profile: position and depth [m].
struct Crest {
    Scalar x = 0;
    Scalar h = 0;
};

/// Probe positions from..to (both included when 'to' is a whole number of steps away).
std::vector<Scalar> probePositions(Scalar from, Scalar to, Scalar spacing);

/// Centred moving average over a window of 'width' [m] (points with |x_j - x_i| <= width/2;
/// the window shrinks at the ends). width <= 0 returns the profile unchanged.
DepthProfile smoothed(const DepthProfile& profile, Scalar width);

/// Mean depth over the probe points with from <= x <= to (NaN when there are none).
Scalar meanDepth(const DepthProfile& profile, Scalar from, Scalar to);

/// First x >= from where h rises to 'level' or above (interpolated between the last point
/// below and the first point at or above it; 'from' itself when the profile starts there
/// already at or above the level). Empty when the level is never reached.
std::optional<Scalar> firstRise(const DepthProfile& profile, Scalar level, Scalar from);

/// Most downstream x where h >= level, i.e. the front of a bore running in +x: the crossing
/// between the last point at or above the level and the next point below it (the last x
/// when the profile ends above it). Empty when h never reaches the level.
std::optional<Scalar> lastAbove(const DepthProfile& profile, Scalar level);

/// Crests of the profile between from and to, by hysteresis: a local maximum counts when the
/// depth has risen by 'prominence' from the trough before it (or from the depth at 'from')
/// and then fallen 'prominence' below it. Robust to noise smaller than the prominence; a
/// range that starts on a falling limb does not report its first point as a crest.
/// The crest is placed at the vertex of the parabola through the highest probe and its two
/// neighbours, so that its position is not quantised to the probe spacing (a crest moving by
/// less than one spacing would otherwise jump between probes and bias a drift fit).
std::vector<Crest> findCrests(const DepthProfile& profile, Scalar from, Scalar to,
                              Scalar prominence);

/// Linear interpolation of h at x (clamped to the end values outside the profile).
Scalar depthAt(const DepthProfile& profile, Scalar x);

/// Point-wise mean of profiles sampled on the same x (empty input: empty profile).
DepthProfile meanProfile(const std::vector<DepthProfile>& profiles);

} // namespace wcsph::sampling
