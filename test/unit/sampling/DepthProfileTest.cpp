/// DepthProfile: smoothing, range means, level crossings and crests on synthetic profiles.

#include "sampling/DepthProfile.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace wcsph;
using namespace wcsph::sampling;

namespace {
DepthProfile make(Scalar from, Scalar to, Scalar dx, Scalar (*f)(Scalar)) {
    DepthProfile p;
    p.x = probePositions(from, to, dx);
    for (Scalar x : p.x) {
        p.h.push_back(f(x));
    }
    return p;
}
} // namespace

TEST(DepthProfile, probePositionsCountDespiteRoundOff) {
    const auto xs = probePositions(0, 1.4, 0.002);
    ASSERT_EQ(xs.size(), 701u);
    EXPECT_NEAR(xs.back(), 1.4, 1e-12);
    EXPECT_EQ(probePositions(0.1, 0.1, 0.01).size(), 1u);
    EXPECT_THROW(probePositions(0, 1, 0), Error);
}

TEST(DepthProfile, smoothingKeepsLinearProfilesAndRemovesNoise) {
    const DepthProfile lin = make(0, 1, 0.01, [](Scalar x) { return 0.01 + 0.02 * x; });
    const DepthProfile s = smoothed(lin, 0.05);
    for (std::size_t i = 3; i + 3 < s.size(); ++i) {
        EXPECT_NEAR(s.h[i], lin.h[i], 1e-12);
    }
    // Alternating noise of +-1 mm averages out over an odd number of points.
    DepthProfile noisy = make(0, 1, 0.01, [](Scalar) { return 0.02; });
    for (std::size_t i = 0; i < noisy.size(); ++i) {
        noisy.h[i] += (i % 2 ? 1e-3 : -1e-3);
    }
    const DepthProfile sn = smoothed(noisy, 0.1); // 11 points
    for (std::size_t i = 6; i + 6 < sn.size(); ++i) {
        EXPECT_NEAR(sn.h[i], 0.02, 1e-3 / 11 + 1e-12);
    }
    EXPECT_EQ(smoothed(noisy, 0).h, noisy.h);
}

TEST(DepthProfile, meansAndCrossings) {
    // A ramp from 10 mm (x < 0.5) to 20 mm (x > 0.6).
    const DepthProfile p = make(0, 1, 0.01, [](Scalar x) {
        return x < 0.5 ? 0.01 : x > 0.6 ? 0.02 : 0.01 + 0.1 * (x - 0.5);
    });
    EXPECT_NEAR(meanDepth(p, 0.1, 0.4), 0.01, 1e-12);
    EXPECT_NEAR(meanDepth(p, 0.7, 0.9), 0.02, 1e-12);
    EXPECT_TRUE(std::isnan(meanDepth(p, 2, 3)));
    EXPECT_NEAR(*firstRise(p, 0.015, 0), 0.55, 1e-9);
    EXPECT_NEAR(*firstRise(p, 0.015, 0.7), 0.7, 1e-12); // already above at the start
    EXPECT_FALSE(firstRise(p, 0.03, 0));
    EXPECT_NEAR(*lastAbove(p, 0.015), 1.0, 1e-12);      // above to the end
    EXPECT_NEAR(depthAt(p, 0.555), 0.0155, 1e-12);
    // A bore: 20 mm up to x = 0.3, falling to 10 mm at 0.4.
    const DepthProfile b = make(0, 1, 0.01, [](Scalar x) {
        return x < 0.3 ? 0.02 : x > 0.4 ? 0.01 : 0.02 - 0.1 * (x - 0.3);
    });
    EXPECT_NEAR(*lastAbove(b, 0.015), 0.35, 1e-9);
    EXPECT_FALSE(lastAbove(b, 0.05));
}

TEST(DepthProfile, crestsOfANoisyWaveTrain) {
    // h = 12 mm + 1 mm cos(2 pi x / 0.075), with +-0.1 mm deterministic noise.
    DepthProfile p;
    p.x = probePositions(0, 0.6, 0.001);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Scalar noise = 1e-4 * std::sin(12345.678 * static_cast<Scalar>(i * i));
        p.h.push_back(0.012 + 1e-3 * std::cos(2 * M_PI * p.x[i] / 0.075) + noise);
    }
    const auto crests = findCrests(p, 0.01, 0.6, 5e-4);
    // Crests at k * 0.075 for k = 1..8 (x = 0 is outside the range, 0.6 is at its end and
    // never confirmed by a fall).
    ASSERT_EQ(crests.size(), 7u);
    for (std::size_t k = 0; k < crests.size(); ++k) {
        EXPECT_NEAR(crests[k].x, 0.075 * static_cast<Scalar>(k + 1), 0.004);
        EXPECT_NEAR(crests[k].h, 0.013, 2e-4);
    }
    // A monotonic rise has no crest.
    DepthProfile rise;
    rise.x = probePositions(0, 1, 0.01);
    for (Scalar x : rise.x) {
        rise.h.push_back(0.01 + 0.01 * x);
    }
    EXPECT_TRUE(findCrests(rise, 0, 1, 1e-4).empty());
}

TEST(DepthProfile, crestPositionIsNotQuantisedToTheProbeSpacing) {
    // One crest of a smooth wave moved by a quarter of the 2 mm probe spacing at a time:
    // the found crest follows it to a small fraction of the spacing, not in 2 mm steps.
    const Scalar spacing = 0.002, lambda = 0.08;
    for (int k = 0; k < 8; ++k) {
        const Scalar xc = 0.5 + 0.25 * spacing * k;
        DepthProfile p;
        p.x = probePositions(0.4, 0.6, spacing);
        for (Scalar x : p.x) {
            p.h.push_back(0.012 + 1e-3 * std::cos(2 * M_PI * (x - xc) / lambda));
        }
        const auto crests = findCrests(p, 0.45, 0.56, 5e-4); // the next crest is at 0.58+
        ASSERT_EQ(crests.size(), 1u) << "k = " << k;
        EXPECT_NEAR(crests[0].x, xc, 0.02 * spacing) << "k = " << k;
        EXPECT_NEAR(crests[0].h, 0.013, 2e-6) << "k = " << k;
    }
}

TEST(DepthProfile, meanProfile) {
    const DepthProfile a = make(0, 1, 0.1, [](Scalar) { return 0.01; });
    const DepthProfile b = make(0, 1, 0.1, [](Scalar) { return 0.03; });
    const DepthProfile m = meanProfile({a, b});
    for (Scalar h : m.h) {
        EXPECT_NEAR(h, 0.02, 1e-15);
    }
    EXPECT_THROW(meanProfile({a, make(0, 1, 0.2, [](Scalar) { return 0.0; })}), Error);
}
