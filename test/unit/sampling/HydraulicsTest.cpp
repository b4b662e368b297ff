/// Hydraulics against hand-computed values and the numbers of physics.md 6.2 and 9.

#include "sampling/Hydraulics.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace wcsph;
using namespace wcsph::sampling;

namespace {
constexpr Scalar g = 9.81;
}

TEST(Hydraulics, froudeAndBelanger) {
    // Fr1 = 0.589 / sqrt(9.81 * 0.01) = 0.589 / 0.313209 = 1.88053
    EXPECT_NEAR(froude(0.589, 0.01, g), 1.88053, 1e-5);
    EXPECT_NEAR(froude(0.36, 0.01, g), 1.14939, 1e-5);
    // h2/h1 = (sqrt(1 + 8 Fr1^2) - 1)/2: 2.2061 (full jump), 1.2006 (undular jump).
    EXPECT_NEAR(belanger(0.01, froude(0.589, 0.01, g)), 0.022061, 1e-6);
    EXPECT_NEAR(belanger(0.01, froude(0.36, 0.01, g)), 0.012006, 1e-6);
    // Fr1 = 1: no jump, h2 = h1; Fr1 = 3: h2/h1 = (sqrt(73) - 1)/2 = 3.772002.
    EXPECT_DOUBLE_EQ(belanger(0.01, 1.0), 0.01);
    EXPECT_NEAR(belanger(1.0, 3.0), 3.772002, 1e-6);
}

TEST(Hydraulics, energyLossMatchesSpecificEnergies) {
    // physics.md 6.2: dE = 1.988 mm (full jump), 0.0168 mm (undular), E1 = 27.682 mm.
    EXPECT_NEAR(jumpHeadLoss(0.01, 0.022061), 1.988e-3, 1e-6);
    EXPECT_NEAR(jumpHeadLoss(0.01, 0.012006), 1.68e-5, 1e-7);
    EXPECT_NEAR(specificEnergy(0.01, 0.589, g), 0.027682, 1e-6);
    // For conjugate depths E1 - E2 (same q) equals (h2 - h1)^3 / (4 h1 h2) exactly.
    for (Scalar U1 : {0.36, 0.589, 1.2}) {
        const Scalar h1 = 0.01, q = h1 * U1;
        const Scalar h2 = belanger(h1, froude(U1, h1, g));
        const Scalar dE = specificEnergy(h1, U1, g) - specificEnergy(h2, q / h2, g);
        EXPECT_NEAR(dE, jumpHeadLoss(h1, h2), 1e-12) << "U1 = " << U1;
    }
    // dc = (q^2/g)^(1/3) = (3.46921e-5 / 9.81)^(1/3) = 15.235 mm (physics.md: 15.24 mm).
    EXPECT_NEAR(criticalDepth(5.89e-3, g), 0.0152354, 1e-7);
}

TEST(Hydraulics, stationaryWavelengths) {
    // physics.md 6.2: 75.8 mm on h2 = 12.006 mm at U2 = 0.2998 m/s, 45.9 mm on 22.061 mm at
    // 0.2670 m/s.
    EXPECT_NEAR(stationaryWavelength(0.2998, 0.012006, g), 0.0758, 1e-4);
    EXPECT_NEAR(stationaryWavelength(0.2670, 0.022061, g), 0.0459, 1e-4);
    // The dispersion relation itself: U^2 = (g/k) tanh(k h).
    const Scalar lambda = stationaryWavelength(0.25, 0.02, g), k = 2 * M_PI / lambda;
    EXPECT_NEAR(0.25 * 0.25, g / k * std::tanh(k * 0.02), 1e-12);
    // Supercritical: no stationary wave.
    EXPECT_EQ(stationaryWavelength(0.589, 0.01, g), 0.0);
}

TEST(Hydraulics, stokerWetDamBreak) {
    // physics.md 9: h0 = 0.02, h1 = 0.01: hm = 14.54 mm, um = 0.1306 m/s, S = 0.4183 m/s.
    const StokerSolution s = stoker(0.02, 0.01, g);
    EXPECT_NEAR(s.hm, 0.01454, 5e-6);
    EXPECT_NEAR(s.um, 0.1306, 5e-5);
    EXPECT_NEAR(s.S, 0.4183, 5e-5);
    // Its own equations: mass across the bore and the rarefaction invariant.
    EXPECT_NEAR(s.S * (s.hm - 0.01), s.hm * s.um, 1e-12);
    EXPECT_NEAR(s.um + 2 * std::sqrt(g * s.hm), 2 * std::sqrt(g * 0.02), 1e-10);
    EXPECT_THROW(stoker(0.01, 0.02, g), Error);
}
