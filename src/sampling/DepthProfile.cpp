#include "sampling/DepthProfile.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wcsph::sampling {

std::vector<Scalar> probePositions(Scalar from, Scalar to, Scalar spacing) {
    if (!(spacing > 0) || !(to >= from)) {
        throw Error("probePositions: needs spacing > 0 and to >= from");
    }
    // Counted in double first: a spacing of 1e-300 must not overflow the cast.
    if (!((to - from) / spacing <= 1e8)) {
        throw Error("probePositions: more than 1e8 probes");
    }
    // Count by rounding, so that 0..1.4 by 0.002 gives 701 points despite round-off.
    const auto n = static_cast<std::size_t>(std::floor((to - from) / spacing + 1e-9)) + 1;
    std::vector<Scalar> xs(n);
    for (std::size_t i = 0; i < n; ++i) {
        xs[i] = from + static_cast<Scalar>(i) * spacing;
    }
    return xs;
}

DepthProfile smoothed(const DepthProfile& profile, Scalar width) {
    if (!(width > 0) || profile.size() < 2) {
        return profile;
    }
    DepthProfile out;
    out.x = profile.x;
    out.h.resize(profile.size());
    const Scalar half = 0.5 * width * (1 + 1e-12);
    // Two-pointer window over the sorted x with a running sum: O(n).
    std::size_t lo = 0, hi = 0;
    Scalar sum = 0;
    for (std::size_t i = 0; i < profile.size(); ++i) {
        const Scalar xi = profile.x[i];
        while (hi < profile.size() && profile.x[hi] <= xi + half) {
            sum += profile.h[hi++];
        }
        while (profile.x[lo] < xi - half) {
            sum -= profile.h[lo++];
        }
        out.h[i] = sum / static_cast<Scalar>(hi - lo);
    }
    return out;
}

Scalar meanDepth(const DepthProfile& profile, Scalar from, Scalar to) {
    Scalar sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < profile.size(); ++i) {
        if (profile.x[i] >= from && profile.x[i] <= to) {
            sum += profile.h[i];
            ++n;
        }
    }
    return n > 0 ? sum / static_cast<Scalar>(n) : std::numeric_limits<Scalar>::quiet_NaN();
}

namespace {
/// x where the segment (x0, h0)-(x1, h1) crosses 'level'.
Scalar crossing(Scalar x0, Scalar h0, Scalar x1, Scalar h1, Scalar level) {
    if (h1 == h0) {
        return x0;
    }
    return x0 + (level - h0) / (h1 - h0) * (x1 - x0);
}
} // namespace

std::optional<Scalar> firstRise(const DepthProfile& profile, Scalar level, Scalar from) {
    std::size_t i = 0;
    while (i < profile.size() && profile.x[i] < from) {
        ++i;
    }
    if (i == profile.size()) {
        return std::nullopt;
    }
    if (profile.h[i] >= level) {
        return profile.x[i];
    }
    for (++i; i < profile.size(); ++i) {
        if (profile.h[i] >= level) {
            return crossing(profile.x[i - 1], profile.h[i - 1], profile.x[i], profile.h[i],
                            level);
        }
    }
    return std::nullopt;
}

std::optional<Scalar> lastAbove(const DepthProfile& profile, Scalar level) {
    for (std::size_t k = profile.size(); k-- > 0;) {
        if (profile.h[k] >= level) {
            if (k + 1 == profile.size()) {
                return profile.x[k];
            }
            return crossing(profile.x[k], profile.h[k], profile.x[k + 1], profile.h[k + 1],
                            level);
        }
    }
    return std::nullopt;
}

std::vector<Crest> findCrests(const DepthProfile& profile, Scalar from, Scalar to,
                              Scalar prominence) {
    std::vector<Crest> crests;
    // Vertex of the parabola through the probes i-1, i, i+1 (equal spacing assumed by the
    // probe positions; falls back to the probe itself at the ends or on a flat top).
    const auto refine = [&](std::size_t i) {
        Crest c{profile.x[i], profile.h[i]};
        if (i == 0 || i + 1 >= profile.size()) {
            return c;
        }
        const Scalar hm = profile.h[i - 1], h0 = profile.h[i], hp = profile.h[i + 1];
        const Scalar curv = hm - 2 * h0 + hp;
        if (!(curv < 0)) {
            return c;
        }
        const Scalar s = 0.5 * (hm - hp) / curv; // in (-0.5, 0.5] for a local maximum
        const Scalar spacing = 0.5 * (profile.x[i + 1] - profile.x[i - 1]);
        c.x = profile.x[i] + s * spacing;
        c.h = h0 - 0.25 * (hm - hp) * s;
        return c;
    };
    // Start by seeking a trough, so that a range that begins on a falling limb does not
    // count its first point as a crest: a crest needs a rise and a fall of 'prominence'.
    bool seekingCrest = false;
    bool started = false;
    std::size_t best = 0; // probe of the running maximum while seeking a crest
    Scalar trough = 0;    // running minimum while seeking the rise after a crest
    for (std::size_t i = 0; i < profile.size(); ++i) {
        const Scalar x = profile.x[i], h = profile.h[i];
        if (x < from || x > to) {
            continue;
        }
        if (!started) {
            trough = h;
            started = true;
            continue;
        }
        if (seekingCrest) {
            if (h > profile.h[best]) {
                best = i;
            } else if (profile.h[best] - h >= prominence) {
                crests.push_back(refine(best));
                seekingCrest = false;
                trough = h;
            }
        } else {
            if (h < trough) {
                trough = h;
            } else if (h - trough >= prominence) {
                seekingCrest = true;
                best = i;
            }
        }
    }
    return crests;
}

Scalar depthAt(const DepthProfile& profile, Scalar x) {
    if (profile.size() == 0) {
        return std::numeric_limits<Scalar>::quiet_NaN();
    }
    if (x <= profile.x.front()) {
        return profile.h.front();
    }
    if (x >= profile.x.back()) {
        return profile.h.back();
    }
    const auto it = std::upper_bound(profile.x.begin(), profile.x.end(), x);
    const std::size_t i = static_cast<std::size_t>(it - profile.x.begin());
    const Scalar t = (x - profile.x[i - 1]) / (profile.x[i] - profile.x[i - 1]);
    return profile.h[i - 1] + t * (profile.h[i] - profile.h[i - 1]);
}

DepthProfile meanProfile(const std::vector<DepthProfile>& profiles) {
    DepthProfile mean;
    if (profiles.empty()) {
        return mean;
    }
    mean.x = profiles.front().x;
    mean.h.assign(mean.x.size(), 0);
    for (const DepthProfile& p : profiles) {
        if (p.size() != mean.size()) {
            throw Error("meanProfile: profiles on different probe points");
        }
        for (std::size_t i = 0; i < p.size(); ++i) {
            mean.h[i] += p.h[i];
        }
    }
    for (Scalar& h : mean.h) {
        h /= static_cast<Scalar>(profiles.size());
    }
    return mean;
}

} // namespace wcsph::sampling
