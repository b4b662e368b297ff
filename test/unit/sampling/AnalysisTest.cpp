/// The report's building blocks: least-squares fits, discharge and tank measures on lattice
/// flows, toe detection and drift on a synthetic series of jump profiles, the undular wave
/// train, the dam-break front, and the PASS/FAIL report text.

#include "SyntheticParticles.hpp"

#include "sampling/DamBreakAnalysis.hpp"
#include "sampling/FlowMeasures.hpp"
#include "sampling/Hydraulics.hpp"
#include "sampling/JumpAnalysis.hpp"
#include "sampling/LeastSquares.hpp"
#include "sampling/Report.hpp"
#include "sampling/TankAnalysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace wcsph;
using namespace wcsph::sampling;

namespace {
constexpr Scalar g = 9.81;
constexpr Scalar NaN = std::numeric_limits<Scalar>::quiet_NaN();

/// Deterministic noise in [-1, 1].
Scalar noise(std::size_t i) { return std::sin(7919.123 * static_cast<Scalar>(i * i + 1)); }

/// A jump profile: h1 upstream, h2 downstream, a tanh front of half-width w at xToe.
DepthProfile jumpProfile(Scalar h1, Scalar h2, Scalar xToe, Scalar w, Scalar noiseAmp,
                         std::size_t seed) {
    DepthProfile p;
    p.x = probePositions(0, 1.4, 0.001);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Scalar s = 0.5 * (1 + std::tanh((p.x[i] - xToe) / w));
        p.h.push_back(h1 + (h2 - h1) * s + noiseAmp * noise(i + 7 * seed));
    }
    return p;
}
} // namespace

// ---- least squares ----

TEST(LeastSquares, exactLineNaNGapsAndDegenerateInput) {
    const std::vector<Scalar> t = {0, 1, 2, 3, 4};
    const LinearFit f = fitLine(t, {2, 5, NaN, 11, 14});
    EXPECT_EQ(f.n, 4u);
    EXPECT_NEAR(f.slope, 3, 1e-12);
    EXPECT_NEAR(f.intercept, 2, 1e-12);
    EXPECT_NEAR(f.slopeError, 0, 1e-9);
    const LinearFit noisy = fitLine(t, {0, 1.1, 1.9, 3.1, 3.9});
    EXPECT_NEAR(noisy.slope, 0.98, 1e-12); // sum (t - 2)(y - 2) / sum (t - 2)^2 = 9.8 / 10
    EXPECT_GT(noisy.slopeError, 0);
    EXPECT_FALSE(fitLine({1, 2}, {NaN, 3}).valid());
    EXPECT_FALSE(fitLine({1, 1, 1}, {1, 2, 3}).valid()); // all t equal: no slope
}

// ---- flow measures ----

TEST(FlowMeasures, dischargeOfAUniformLatticeFlowIsHU) {
    const Scalar dx = 0.001, h1 = 0.01, U1 = 0.36;
    ParticleSet ps = test::latticeColumn(0, 0.2, dx, h1, U1);
    // Walls moving would not count.
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (ps.kind[j] == ParticleKind::wall) {
            ps.velocity[j] = {5, 0};
        }
    }
    for (Scalar x : {0.05, 0.1003, 0.15}) {
        EXPECT_NEAR(sectionDischarge(ps, x, 0.01), h1 * U1, 1e-12 * h1 * U1) << x;
    }
    EXPECT_NEAR(sectionDischarge(ps, 0.1, 0.1), h1 * U1, 1e-12);
    EXPECT_NEAR(rangeDischarge(ps, 0.05, 0.15), h1 * U1, 1e-12);
    EXPECT_NEAR(bandVolume(ps, 0.05, 0.15), 0.1 * h1, 1e-15);
}

TEST(FlowMeasures, sectionDischargeIsContinuousAsAParticleCrossesTheBandEdge) {
    // A box band would jump by u V / width (here 3.6 % of q) when a particle enters it; the
    // weighted section sees the particle come in with zero weight.
    const Scalar dx = 0.002, h1 = 0.01, U1 = 0.36, width = 0.01, x0 = 0.1;
    ParticleSet ps = test::latticeColumn(0, 0.2, dx, h1, U1);
    std::size_t moving = 0;
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (ps.kind[j] == ParticleKind::fluid) {
            moving = j;
            break;
        }
    }
    const Scalar jump = U1 * ps.mass[moving] / ps.rho[moving] / width;
    Scalar previous = NaN;
    for (int k = -10; k <= 10; ++k) {
        ps.position[moving].x() = x0 - 0.5 * width + 1e-5 * k; // across the upstream edge
        const Scalar q = sectionDischarge(ps, x0, width);
        if (std::isfinite(previous)) {
            EXPECT_LT(std::abs(q - previous), 1e-3 * jump) << k;
        }
        previous = q;
    }
}

TEST(FlowMeasures, rmsVelocityBedPressureAndBelowBed) {
    const Scalar dx = 0.0025, H = 0.1;
    ParticleSet ps = test::latticeColumn(0, 0.2, dx, H, 0.0);
    EXPECT_EQ(rmsVelocity(ps), 0.0);
    // Hydrostatic p = rho0 g (H - y): the lowest row extrapolates to rho0 g H.
    EXPECT_NEAR(bedPressure(ps, 1000, g, dx, 0, -1, 1), 1000 * g * H, 1e-9);
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (ps.kind[j] == ParticleKind::fluid) {
            ps.velocity[j] = {0.03, -0.04};
        }
    }
    EXPECT_NEAR(rmsVelocity(ps), 0.05, 1e-13);
    EXPECT_EQ(countBelowBed(ps, 0), 0u); // walls below the bed do not count
    ps.position[ps.size() - 1].y() = -0.001;
    EXPECT_EQ(countBelowBed(ps, 0), 1u);
}

TEST(TankAnalysis, latticeTankAtRestPassesItsChecks) {
    TankParams tp;
    tp.depth = 0.1;
    tp.length = 0.2;
    tp.dx = 0.005;
    const ParticleSet ps = test::latticeColumn(0, tp.length, tp.dx, tp.depth, 0.0);
    const TankMeasures m = measureTank(ps, tp);
    EXPECT_EQ(m.rmsVelocity, 0.0);
    EXPECT_NEAR(m.bedPressure, 1000 * g * 0.1, 1e-9);
    EXPECT_LT(m.maxSurfaceError, 0.05 * tp.dx);
    EXPECT_NEAR(m.meanDepth, 0.1, 0.05 * tp.dx);
    // Probes over the whole tank (the side walls mirror the fluid), or keep a margin.
    EXPECT_NEAR(tankProbes(tp).front(), 0, 1e-12);
    EXPECT_NEAR(tankProbes(tp).back(), tp.length, 1e-12);
    tp.margin = 0.01;
    EXPECT_NEAR(tankProbes(tp).front(), 0.01, 1e-12);
    EXPECT_NEAR(tankProbes(tp).back(), tp.length - 0.01, 1e-12);
}

// ---- the jump ----

namespace {
JumpParams fullJumpParams() {
    JumpParams p;
    p.h1 = 0.01;
    p.U1 = 0.589;
    p.g = g;
    p.h2 = belanger(p.h1, froude(p.U1, p.h1, g));
    p.length = 1.4;
    p.upstream = {0.05, 0.3};
    p.downstream = {1.1, 1.35};
    p.smoothing = 0.005;
    return p;
}
} // namespace

TEST(JumpAnalysis, toeDriftFromASeriesOfNoisyProfiles) {
    const JumpParams p = fullJumpParams();
    const Scalar q = p.h1 * p.U1, w = 0.02;
    std::vector<JumpSample> window;
    for (int k = 0; k <= 40; ++k) {
        const Scalar t = 12 + 0.1 * k;
        JumpSample s;
        s.t = t;
        s.profile = jumpProfile(p.h1, p.h2, 0.7 + 0.002 * (t - 12), w, 1e-4, k);
        s.qIn = s.qUpstream = s.qOut = q;
        window.push_back(s);
    }
    const JumpResult r = analyseJump(window, p);
    EXPECT_EQ(r.samples, 41u);
    EXPECT_EQ(r.toeFound, 41u);
    EXPECT_NEAR(r.h1, p.h1, 2e-5);
    EXPECT_NEAR(r.h2, p.h2, 2e-5);
    // The toe level h1 + (h2 - h1)/2 is crossed where tanh = 0: at xToe(t) = 0.7 + 0.002 (t - 12).
    EXPECT_NEAR(r.toeMean, 0.704, 5e-4);
    EXPECT_NEAR(r.toeFit.slope, 0.002, 1e-4);
    EXPECT_NEAR(r.toeFit.intercept + 12 * r.toeFit.slope, 0.7, 5e-4);
    // Roller end at 0.95 h2: tanh(z) = 2 (0.95 h2 - h1)/(h2 - h1) - 1, Lr = w z.
    const Scalar z = std::atanh(2 * (0.95 * p.h2 - p.h1) / (p.h2 - p.h1) - 1);
    EXPECT_EQ(r.rollerFound, 41u);
    EXPECT_NEAR(r.rollerLength, w * z, 2e-3);
    // Measured Froude and Belanger from the measured state; energy loss of conjugate depths.
    EXPECT_NEAR(r.Fr1, froude(p.U1, p.h1, g), 0.01);
    EXPECT_NEAR(r.h2FromMeasured, p.h2, 1e-4);
    EXPECT_NEAR(r.energyLossNominal, jumpHeadLoss(p.h1, p.h2), 1e-15);
    EXPECT_NEAR(r.energyLoss, r.energyLossTheory, 5e-5);
    EXPECT_TRUE(std::isnan(r.wavelength));
}

TEST(JumpAnalysis, stationaryToeAndWashedOutJump) {
    const JumpParams p = fullJumpParams();
    std::vector<JumpSample> still, washed;
    for (int k = 0; k < 10; ++k) {
        still.push_back({Scalar(k), jumpProfile(p.h1, p.h2, 0.7, 0.02, 1e-4, k), 0, 0, 0});
        washed.push_back({Scalar(k), jumpProfile(p.h1, p.h1, 0.7, 0.02, 1e-4, k), 0, 0, 0});
    }
    const JumpResult r = analyseJump(still, p);
    EXPECT_NEAR(r.toeFit.slope, 0, 1e-4);
    ASSERT_TRUE(jumpToe(still.front().profile, p));
    EXPECT_NEAR(*jumpToe(still.front().profile, p), 0.7, 5e-4);
    const JumpResult w = analyseJump(washed, p);
    EXPECT_EQ(w.toeFound, 0u);
    EXPECT_TRUE(std::isnan(w.toeMean));
    EXPECT_FALSE(w.toeFit.valid());
    EXPECT_FALSE(jumpToe(washed.front().profile, p));
}

// A weak jump (Fr1 = 1.5, auto gives undular below 1.7) whose surface rises smoothly, with
// no crest: the undular analysis finds no toe; with autoType it falls back to the full
// jump's first rise and finds it at every time, where the jump is. A real wave train keeps
// its undular analysis.
TEST(JumpAnalysis, autoTypeFallsBackToTheRiseWithoutACrest) {
    JumpParams p = fullJumpParams();
    p.U1 = 1.5 * std::sqrt(g * p.h1);
    p.h2 = belanger(p.h1, froude(p.U1, p.h1, g));
    p.undular = true;
    p.crestProminence = 0.25 * (p.h2 - p.h1);
    std::vector<JumpSample> smooth;
    for (int k = 0; k < 6; ++k) {
        smooth.push_back({Scalar(k), jumpProfile(p.h1, p.h2, 0.6, 0.03, 1e-4, k), 0, 0, 0});
    }
    const JumpResult undular = analyseJump(smooth, p);
    EXPECT_EQ(undular.toeFound, 0u);
    JumpParams fixed = p; // jump.type undular: no fallback
    bool fellBack = true;
    const JumpResult kept = analyseJumpAuto(smooth, fixed, fellBack);
    EXPECT_FALSE(fellBack);
    EXPECT_TRUE(fixed.undular);
    EXPECT_EQ(kept.toeFound, 0u);
    JumpParams autoP = p;
    autoP.autoType = true;
    std::size_t crests = 99;
    const JumpResult r = analyseJumpAuto(smooth, autoP, fellBack, &crests);
    EXPECT_TRUE(fellBack);
    EXPECT_EQ(crests, 0u);
    EXPECT_FALSE(autoP.undular);
    EXPECT_EQ(r.toeFound, smooth.size());
    EXPECT_NEAR(r.toeMean, 0.6, 2e-3);
    EXPECT_TRUE(std::isnan(r.crestX));
}

TEST(JumpAnalysis, undularWaveTrain) {
    JumpParams p = fullJumpParams();
    p.U1 = 0.36;
    p.h2 = belanger(p.h1, froude(p.U1, p.h1, g));
    p.undular = true;
    p.crestProminence = 0.25 * (p.h2 - p.h1);
    p.smoothing = 0.01;
    const Scalar lambda = 0.0758, a = 1.2e-3, x0 = 0.6;
    std::vector<JumpSample> window;
    for (int k = 0; k < 5; ++k) {
        JumpSample s;
        s.t = k;
        s.profile.x = probePositions(0, 1.4, 0.001);
        for (std::size_t i = 0; i < s.profile.size(); ++i) {
            const Scalar x = s.profile.x[i];
            const Scalar ramp = 0.5 * (1 + std::tanh((x - x0) / 0.01));
            // Crests at x0 + lambda/2 + n lambda.
            const Scalar wave = -a * ramp * std::cos(2 * M_PI * (x - x0) / lambda);
            s.profile.h.push_back(p.h1 + (p.h2 - p.h1) * ramp + wave +
                                  5e-5 * noise(i + 11 * k));
        }
        window.push_back(s);
    }
    const JumpResult r = analyseJump(window, p);
    EXPECT_EQ(r.toeFound, 5u);
    EXPECT_NEAR(r.crestX, x0 + 0.5 * lambda, 0.004);
    // Smoothing over 10 mm takes sinc(pi w / lambda) = 0.97 of the amplitude.
    EXPECT_NEAR(r.crestAmplitude, a, 0.1 * a);
    EXPECT_NEAR(r.wavelength, lambda, 0.01 * lambda);
    EXPECT_GE(r.wavelengthFound, 5u);
    EXPECT_NEAR(r.wavelengthTheory, 0.0758, 2e-4);
    EXPECT_NEAR(r.crestEstimate, p.h1 * std::pow(froude(p.U1, p.h1, g), 2), 1e-15);
    EXPECT_TRUE(std::isnan(r.rollerLength));
    // With jump.type auto the wave train keeps its undular analysis.
    JumpParams autoP = p;
    autoP.autoType = true;
    bool fellBack = true;
    std::size_t crests = 0;
    const JumpResult a2 = analyseJumpAuto(window, autoP, fellBack, &crests);
    EXPECT_FALSE(fellBack);
    EXPECT_EQ(crests, 5u);
    EXPECT_TRUE(autoP.undular);
    EXPECT_EQ(a2.crestX, r.crestX);
}

// ---- the dam break ----

TEST(DamBreakAnalysis, boreSpeedAndHeightOfAStokerProfile) {
    DamBreakParams p;
    p.h0 = 0.02;
    p.h1 = 0.01;
    p.x0 = 0.5;
    p.smoothing = 0.005;
    const StokerSolution st = stoker(p.h0, p.h1, g);
    std::vector<DamBreakSample> window;
    for (int k = 0; k <= 10; ++k) {
        const Scalar t = 1.5 + 0.1 * k;
        DamBreakSample s;
        s.t = t;
        s.profile.x = probePositions(0, 2.5, 0.001);
        const Scalar front = p.x0 + st.S * t;
        for (std::size_t i = 0; i < s.profile.size(); ++i) {
            const Scalar x = s.profile.x[i];
            const Scalar ramp = 0.5 * (1 - std::tanh((x - front) / 0.01));
            s.profile.h.push_back(p.h1 + (st.hm - p.h1) * ramp + 1e-4 * noise(i + 3 * k));
        }
        window.push_back(s);
    }
    const DamBreakResult r = analyseDamBreak(window, p);
    EXPECT_NEAR(r.frontFit.slope, st.S, 0.002 * st.S);
    EXPECT_NEAR(r.boreHeight, st.hm, 5e-5);
    EXPECT_EQ(r.heightSamples, 11u);
    EXPECT_NEAR(r.front.back(), p.x0 + st.S * 2.5, 1e-3);
    EXPECT_NEAR(frontLevel(p, st), 0.5 * (p.h1 + st.hm), 1e-15);
}

// ---- the report text ----

TEST(Report, passFailLinesAndSummary) {
    Report r("test report");
    r.section("Depths");
    r.value("h1 measured", 0.0101, "m", "a note");
    r.value("missing", NaN, "m");
    EXPECT_TRUE(r.check("h1 within 3%", within(0.0101, 0.01, 0.03), compare(0.0101, 0.01, "m")));
    EXPECT_FALSE(r.check("h2 within 3%", within(0.025, 0.022, 0.03), compare(0.025, 0.022, "m")));
    EXPECT_FALSE(within(NaN, 0.01, 0.03));
    EXPECT_FALSE(within(0.01, 0, 0.03));
    EXPECT_EQ(r.checks(), 2u);
    EXPECT_EQ(r.failures(), 1u);
    EXPECT_FALSE(r.allPassed());
    const std::string text = r.text();
    EXPECT_NE(text.find("PASS  h1 within 3%"), std::string::npos) << text;
    EXPECT_NE(text.find("FAIL  h2 within 3%"), std::string::npos) << text;
    EXPECT_NE(text.find("(+1.00%)"), std::string::npos) << text;
    EXPECT_NE(text.find("n/a"), std::string::npos) << text;
    EXPECT_NE(text.find("1 of 2 targets passed: 1 FAILED"), std::string::npos) << text;
    EXPECT_EQ(percent(-0.0123), "-1.23%");
}
