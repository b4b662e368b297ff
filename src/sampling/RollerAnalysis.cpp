#include "sampling/RollerAnalysis.hpp"

#include "core/Error.hpp"
#include "sampling/Hydraulics.hpp"

#include <cmath>
#include <limits>
#include <optional>

namespace wcsph::sampling {

namespace {
constexpr Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();

/// The last crossing of 'level' going upstream from the probe before 'start': the first
/// probe k < start (with x >= from) where h <= level, interpolated towards k + 1.
std::optional<Scalar> lastBelowBefore(const DepthProfile& s, std::size_t start, Scalar level,
                                      Scalar from) {
    for (std::size_t k = start; k-- > 0;) {
        if (s.x[k] < from) {
            break;
        }
        if (s.h[k] <= level) {
            const Scalar h0 = s.h[k], h1 = s.h[k + 1];
            if (h1 == h0) {
                return s.x[k];
            }
            return s.x[k] + (level - h0) / (h1 - h0) * (s.x[k + 1] - s.x[k]);
        }
    }
    return std::nullopt;
}

/// Index of the first probe at or past x.
std::size_t firstProbeAt(const DepthProfile& s, Scalar x) {
    std::size_t i = 0;
    while (i < s.size() && s.x[i] < x) {
        ++i;
    }
    return i;
}
} // namespace

const char* regimeName(Regime r) {
    switch (r) {
    case Regime::none:
        return "none";
    case Regime::undular:
        return "undular";
    case Regime::breaking:
        return "breaking";
    }
    return "?";
}

RollerResult analyseRoller(const DepthProfile& mean, const std::vector<Scalar>& u,
                           const RollerParams& p) {
    if (u.size() != mean.size()) {
        throw Error("analyseRoller: surface velocity and profile differ in length");
    }
    RollerResult r;
    r.toe = r.halfRise = r.levelEnd = r.levelLength = r.velocityEnd = r.velocityLength = nan;
    r.jumpEnd = r.jumpLength = r.minSurfaceVelocity = nan;
    r.hager.length = r.hager.rms = nan;
    r.hager.at.fill(nan);
    if (!(std::isfinite(p.h1) && std::isfinite(p.h2) && p.h2 > p.h1) || mean.size() < 2) {
        return r;
    }
    const auto level = [&](Scalar f) { return p.h1 + f * (p.h2 - p.h1); };
    const DepthProfile s = smoothed(mean, p.smoothing);
    const auto half = firstRise(s, level(0.5), p.toeSearchFrom);
    if (!half) {
        return r;
    }
    r.halfRise = *half;
    const std::size_t iHalf = firstProbeAt(s, *half);
    const auto x10 = lastBelowBefore(s, iHalf, level(0.1), p.toeSearchFrom);
    const auto x30 = lastBelowBefore(s, iHalf, level(0.3), p.toeSearchFrom);
    if (!x10 || !x30) {
        return r; // the surface is above 10 % of the rise from the search start: no toe
    }
    r.toe = *x10 - 0.5 * (*x30 - *x10);

    // Surface backflow and the velocity roller end.
    std::optional<std::size_t> lastReverse;
    for (std::size_t i = 0; i < mean.size(); ++i) {
        if (mean.x[i] < r.toe || mean.x[i] > p.searchTo || !std::isfinite(u[i])) {
            continue;
        }
        if (!(u[i] >= r.minSurfaceVelocity)) { // also takes the first value over NaN
            r.minSurfaceVelocity = u[i];
        }
        if (u[i] <= 0) {
            lastReverse = i;
        }
    }
    r.backflow = lastReverse.has_value();
    if (r.backflow) {
        const std::size_t i = *lastReverse;
        r.velocityEnd = mean.x[i];
        if (i + 1 < mean.size() && std::isfinite(u[i + 1]) && u[i + 1] > 0) {
            r.velocityEnd += -u[i] / (u[i + 1] - u[i]) * (mean.x[i + 1] - mean.x[i]);
        }
    }

    // A wave train: a crest above h2 that the surface falls from again.
    for (const Crest& c : findCrests(s, r.toe, p.searchTo, p.crestProminence)) {
        if (c.h > p.h2) {
            r.crest = true;
            r.firstCrest = c;
            break;
        }
    }
    r.regime = r.backflow ? Regime::breaking : r.crest ? Regime::undular : Regime::none;

    if (const auto end = firstRise(s, p.jumpLevel * p.h2, r.toe)) {
        r.jumpEnd = *end;
        r.jumpLength = *end - r.toe;
    }
    if (r.regime != Regime::breaking) {
        r.velocityEnd = nan;
        return r;
    }
    r.velocityLength = r.velocityEnd - r.toe;
    if (const auto end = firstRise(s, p.rollerLevel * p.h2, r.toe)) {
        r.levelEnd = *end;
        r.levelLength = *end - r.toe;
    }

    // Hager's profile, normalised by the level roller length, on the unsmoothed mean.
    const Scalar Lr = r.levelLength;
    if (std::isfinite(Lr) && Lr > 0) {
        r.hager.length = Lr;
        Scalar ss = 0;
        for (const NormalisedPoint& q : normalisedProfile(mean, r.toe, Lr, p.h1, p.h2, 0, 1)) {
            ss += (q.F - q.hager) * (q.F - q.hager);
            ++r.hager.points;
        }
        r.hager.rms = r.hager.points > 0 ? std::sqrt(ss / static_cast<Scalar>(r.hager.points))
                                         : nan;
        for (std::size_t k = 0; k < hagerPoints.size(); ++k) {
            r.hager.at[k] =
                (depthAt(mean, r.toe + hagerPoints[k] * Lr) - p.h1) / (p.h2 - p.h1);
        }
    }
    return r;
}

std::vector<NormalisedPoint> normalisedProfile(const DepthProfile& mean, Scalar toe,
                                               Scalar length, Scalar h1, Scalar h2,
                                               Scalar Xfrom, Scalar Xto) {
    std::vector<NormalisedPoint> out;
    if (!(length > 0) || !std::isfinite(toe) || !(h2 != h1)) {
        return out;
    }
    for (std::size_t i = 0; i < mean.size(); ++i) {
        const Scalar X = (mean.x[i] - toe) / length;
        if (X >= Xfrom && X <= Xto) {
            // Upstream of the toe Hager's surface is the inflow depth: F = 0.
            out.push_back({X, (mean.h[i] - h1) / (h2 - h1), X < 0 ? 0.0 : hagerProfile(X)});
        }
    }
    return out;
}

} // namespace wcsph::sampling
