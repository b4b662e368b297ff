#include "sampling/DamBreakAnalysis.hpp"

#include <cmath>
#include <limits>

namespace wcsph::sampling {

Scalar frontLevel(const DamBreakParams& params, const StokerSolution& stoker) {
    return params.h1 + 0.5 * (stoker.hm - params.h1);
}

std::optional<Scalar> boreFront(const DepthProfile& profile, const DamBreakParams& params,
                                const StokerSolution& stoker) {
    return lastAbove(smoothed(profile, params.smoothing), frontLevel(params, stoker));
}

DamBreakResult analyseDamBreak(const std::vector<DamBreakSample>& window,
                               const DamBreakParams& params) {
    DamBreakResult r;
    r.stoker = stoker(params.h0, params.h1, params.g);
    r.samples = window.size();
    Scalar sum = 0;
    for (const DamBreakSample& s : window) {
        r.times.push_back(s.t);
        const auto front = boreFront(s.profile, params, r.stoker);
        r.front.push_back(front ? *front : std::numeric_limits<Scalar>::quiet_NaN());
        if (front) {
            const Scalar h = meanDepth(s.profile, *front - params.behindFrom,
                                       *front - params.behindTo);
            if (std::isfinite(h)) {
                sum += h;
                ++r.heightSamples;
            }
        }
    }
    r.frontFit = fitLine(r.times, r.front);
    r.boreHeight = r.heightSamples > 0 ? sum / static_cast<Scalar>(r.heightSamples)
                                       : std::numeric_limits<Scalar>::quiet_NaN();
    return r;
}

} // namespace wcsph::sampling
