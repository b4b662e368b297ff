/// The jump report's structure measures on synthetic data with known answers: roller and
/// jump lengths and Hager's profile on a tanh surface, the regime of a roller, a wave train
/// and a plain step, the head-loss ratio, the toe's oscillation, the pressure noise of a
/// hydrostatic and a perturbed lattice, the top-layer velocity, the closest fluid particle
/// to the bed, and reportValues.dat's text.

#include "SyntheticParticles.hpp"

#include "sampling/FreeSurface.hpp"
#include "sampling/Hydraulics.hpp"
#include "sampling/Oscillation.hpp"
#include "sampling/Report.hpp"
#include "sampling/RollerAnalysis.hpp"
#include "sampling/SurfaceStatistics.hpp"
#include "sampling/WallDistance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

using namespace wcsph;
using namespace wcsph::sampling;

namespace {

constexpr Scalar g = 9.81;
constexpr Scalar h1 = 0.01, h2 = 0.022, x0 = 0.5, Lr = 0.05;

/// Hager's surface: h1 upstream of x0, h1 + (h2 - h1) tanh(1.5 (x - x0)/Lr) after it.
DepthProfile hagerSurface() {
    DepthProfile p;
    p.x = probePositions(0, 1, 0.0005);
    for (Scalar x : p.x) {
        p.h.push_back(x < x0 ? h1 : h1 + (h2 - h1) * std::tanh(1.5 * (x - x0) / Lr));
    }
    return p;
}

/// Surface velocity U1 upstream, then linear through zero at x0 + Lr (backflow in the
/// roller), U2 = 0.3 m/s beyond x0 + 2 Lr.
std::vector<Scalar> rollerVelocity(const DepthProfile& p) {
    std::vector<Scalar> u;
    for (Scalar x : p.x) {
        u.push_back(x < x0 ? 0.6 : std::min(0.3, 0.3 * (x - x0 - Lr) / Lr));
    }
    return u;
}

RollerParams params() {
    RollerParams rp;
    rp.h1 = h1;
    rp.h2 = h2;
    rp.searchTo = 0.95;
    rp.smoothing = 0;
    rp.crestProminence = 0.25 * (h2 - h1);
    return rp;
}

} // namespace

// ---- hydraulics ----

TEST(Structure, headLossRatioAndLiteratureLengths) {
    // Fr1 = 3: Y = (sqrt(73) - 1)/2 = 3.7720019; (Y - 1)^3 = 21.300047, 2 Y (2 + 9) =
    // 82.984041, ratio 0.2566764 (validation-and-scale.md: 25.7 %).
    const Scalar Y = 3.7720019;
    EXPECT_NEAR(headLossRatio(Y, 3), 0.2566764, 1e-6);
    // It is (h2 - h1)^3/(4 h1 h2) over E1 = h1 (1 + Fr1^2 / 2) for conjugate depths.
    const Scalar U1 = 0.589, hh2 = belanger(h1, froude(U1, h1, g));
    EXPECT_NEAR(headLossRatio(hh2 / h1, froude(U1, h1, g)),
                jumpHeadLoss(h1, hh2) / specificEnergy(h1, U1, g), 1e-12);
    EXPECT_NEAR(headLossRatio(1.0, 2.0), 0, 1e-15);
    // Hager: 0.01 (-12 + 160 tanh(0.15)) = 0.01 (-12 + 23.82157) = 0.1182157 m (11.8 h1).
    EXPECT_NEAR(rollerLengthHager(0.01, 3), 0.1182157, 1e-6);
    EXPECT_NEAR(rollerLengthWangChanson(0.01, 3), 0.12, 1e-12);
    // Silvester: 9.75 h1 2^1.01 = 0.0975 * 2.013911 = 0.1963563 m.
    EXPECT_NEAR(jumpLengthSilvester(0.01, 3), 0.1963563, 1e-6);
    EXPECT_TRUE(std::isnan(jumpLengthSilvester(0.01, 0.9)));
    EXPECT_NEAR(hagerProfile(0.5), 0.635149, 1e-6);
}

// ---- roller, jump length, Hager's profile, regime ----

TEST(Structure, tanhSurfaceGivesItsRollerLengthBackAndNoProfileError) {
    const DepthProfile p = hagerSurface();
    RollerParams rp = params();
    // The level where Hager's profile stands at x = Lr: then the level end is x0 + Lr.
    rp.rollerLevel = (h1 + (h2 - h1) * std::tanh(1.5)) / h2;
    const RollerResult r = analyseRoller(p, rollerVelocity(p), rp);
    EXPECT_EQ(r.regime, Regime::breaking);
    // The tangent through the 10 % and 30 % points meets h1 0.003 Lr upstream of x0.
    EXPECT_NEAR(r.toe, x0 - 0.0031 * Lr, 0.001 * Lr);
    EXPECT_NEAR(r.levelLength, Lr, 0.005 * Lr);
    EXPECT_NEAR(r.velocityLength, Lr, 0.005 * Lr);
    EXPECT_NEAR(r.velocityEnd, x0 + Lr, 1e-9);
    EXPECT_LT(r.minSurfaceVelocity, 0);
    EXPECT_LT(r.hager.rms, 0.005);
    EXPECT_GT(r.hager.points, 90u); // 100 probes of 0.5 mm over Lr = 50 mm
    for (std::size_t k = 0; k < hagerPoints.size(); ++k) {
        EXPECT_NEAR(r.hager.at[k], std::tanh(1.5 * hagerPoints[k]), 0.006) << k;
    }
    // The jump end: (0.99 h2 - h1)/(h2 - h1) = 0.98167 = tanh(1.5 X), X = 1.5623.
    EXPECT_NEAR(r.jumpLength, 1.5623 * Lr, 0.01 * Lr);

    // With the default level 0.95 h2: (0.95 h2 - h1)/(h2 - h1) = tanh(1.5 X), X = 1.01311.
    rp.rollerLevel = 0.95;
    const RollerResult d = analyseRoller(p, rollerVelocity(p), rp);
    EXPECT_NEAR(d.levelLength, 1.01311 * Lr, 0.005 * Lr);
}

TEST(Structure, aProfileUnlikeHagersHasAProfileError) {
    // A linear ramp from h1 to h2 over Lr: F = X, against tanh(1.5 X): RMS 0.0938 over [0, 1].
    DepthProfile p;
    p.x = probePositions(0, 1, 0.0005);
    for (Scalar x : p.x) {
        p.h.push_back(h1 + (h2 - h1) * std::clamp((x - x0) / Lr, 0.0, 1.0));
    }
    RollerParams rp = params();
    rp.rollerLevel = 1.0 - 1e-9;
    const RollerResult r = analyseRoller(p, rollerVelocity(p), rp);
    ASSERT_EQ(r.regime, Regime::breaking);
    EXPECT_NEAR(r.toe, x0, 1e-6);
    EXPECT_NEAR(r.levelLength, Lr, 1e-3 * Lr);
    EXPECT_NEAR(r.hager.rms, 0.0938, 0.002);
    EXPECT_NEAR(r.hager.at[1], 0.5, 1e-3);
}

TEST(Structure, regimeOfAWaveTrainARollerAndAStep) {
    // Undular: h2 - (h2 - h1) exp(-s/0.2) cos(2 pi s / 0.065), s = x - x0, with a positive
    // surface velocity everywhere: crests above h2, each followed by a trough.
    const Scalar u2 = 0.012;
    DepthProfile wave;
    wave.x = probePositions(0, 1, 0.001);
    for (Scalar x : wave.x) {
        const Scalar s = std::max(0.0, x - x0);
        wave.h.push_back(u2 - (u2 - h1) * std::exp(-s / 0.2) *
                                  std::cos(2 * std::numbers::pi * s / 0.065));
    }
    RollerParams rp = params();
    rp.h2 = u2;
    rp.crestProminence = 0.25 * (u2 - h1);
    const std::vector<Scalar> forward(wave.size(), 0.3);
    const RollerResult w = analyseRoller(wave, forward, rp);
    EXPECT_EQ(w.regime, Regime::undular);
    EXPECT_TRUE(w.crest);
    EXPECT_NEAR(w.firstCrest.x, x0 + 0.0325, 0.002); // half a wavelength past the start
    EXPECT_FALSE(w.backflow);
    EXPECT_TRUE(std::isnan(w.levelLength)); // no roller
    EXPECT_TRUE(std::isnan(w.hager.rms));
    EXPECT_STREQ(regimeName(w.regime), "undular");

    // The same surface with a backflow at its front is a roller.
    std::vector<Scalar> back = forward;
    for (std::size_t i = 0; i < wave.size(); ++i) {
        if (wave.x[i] > x0 + 0.005 && wave.x[i] < x0 + 0.015) {
            back[i] = -0.05;
        }
    }
    EXPECT_EQ(analyseRoller(wave, back, rp).regime, Regime::breaking);

    // A monotonic rise without backflow: neither.
    const DepthProfile tanh = hagerSurface();
    const RollerResult step = analyseRoller(tanh, std::vector<Scalar>(tanh.size(), 0.3),
                                            params());
    EXPECT_EQ(step.regime, Regime::none);
    EXPECT_FALSE(step.crest);
    EXPECT_TRUE(std::isfinite(step.toe));
    // No rise at all: no toe.
    DepthProfile flat = tanh;
    flat.h.assign(flat.size(), h1);
    EXPECT_TRUE(std::isnan(analyseRoller(flat, rollerVelocity(flat), params()).toe));
}

// ---- toe oscillation ----

TEST(Structure, sinusoidalToeGivesItsFrequencyAndRms) {
    // toe(t) = 0.7 + 0.002 t + A sin(2 pi f t + 0.3): the drift is removed first.
    const Scalar A = 0.003, f = 1.3;
    std::vector<Scalar> t, x;
    for (int k = 0; k < 200; ++k) {
        t.push_back(10 + 0.02 * k);
        x.push_back(0.7 + 0.002 * t.back() + A * std::sin(2 * std::numbers::pi * f * t.back() + 0.3));
    }
    const Oscillation o = analyseOscillation(t, x);
    EXPECT_EQ(o.n, 200u);
    EXPECT_NEAR(o.rms, A / std::sqrt(2.0), 0.01 * A);
    EXPECT_NEAR(o.frequency, f, 0.01);
    EXPECT_NEAR(o.nyquist, 25, 1e-9);
    EXPECT_NEAR(o.resolution, 0.25, 1e-9);
    // Off the 1/T grid as well.
    for (Scalar& xi : x) {
        xi = 0;
    }
    for (std::size_t k = 0; k < t.size(); ++k) {
        x[k] = A * std::sin(2 * std::numbers::pi * 3.37 * t[k]);
    }
    EXPECT_NEAR(analyseOscillation(t, x).frequency, 3.37, 0.01);
    // A gap (no toe) is skipped; too few samples give an rms but no frequency.
    x[5] = std::numeric_limits<Scalar>::quiet_NaN();
    EXPECT_EQ(analyseOscillation(t, x).n, 199u);
    const Oscillation few = analyseOscillation({0, 0.5, 1, 1.5, 2}, {0, 1, 0, 1, 0});
    EXPECT_TRUE(std::isfinite(few.rms));
    EXPECT_TRUE(std::isnan(few.frequency));
    EXPECT_NEAR(few.nyquist, 1, 1e-12);
    EXPECT_TRUE(std::isnan(analyseOscillation({1}, {0.5}).rms));
}

// ---- binned particle quantities ----

TEST(Structure, hydrostaticLatticeHasNoPressureNoiseAndAPerturbedOneItsRms) {
    const Scalar dx = 0.002, d = 0.022;
    ParticleSet ps = test::latticeColumn(0, 0.4, dx, d, 0.2);
    DepthProfile exact;
    exact.x = probePositions(0.01, 0.39, dx);
    exact.h.assign(exact.size(), d);
    const Scalar pRef = 1000 * g * h1;
    const XRange all{0, 0.4};
    EXPECT_LT(pooledRms(pressureDeviationSums(ps, exact, 1000, g, pRef, Floor{}), exact.x, all), 1e-12);
    // The measured surface is within 0.02 dx of d: the noise stays below 0.01 rho0 g h1.
    SurfaceParams sp;
    sp.dx = dx;
    DepthProfile measured;
    measured.x = exact.x;
    measured.h = surfaceDepths(ps, measured.x, sp);
    EXPECT_LT(pooledRms(pressureDeviationSums(ps, measured, 1000, g, pRef, Floor{}), measured.x, all),
              0.01);
    // +-0.05 rho0 g h1 on alternate fluid particles: RMS 0.05.
    ParticleSet noisy = ps;
    int sign = 1;
    for (std::size_t j = 0; j < noisy.size(); ++j) {
        if (noisy.kind[j] == ParticleKind::fluid) {
            noisy.p[j] += sign * 0.05 * pRef;
            sign = -sign;
        }
    }
    const BinnedSums b0 = pressureDeviationSums(ps, exact, 1000, g, pRef, Floor{});
    const BinnedSums b1 = pressureDeviationSums(noisy, exact, 1000, g, pRef, Floor{});
    EXPECT_NEAR(pooledRms(b1, exact.x, all), 0.05, 1e-9);
    EXPECT_NEAR(pooledRms(b1, exact.x, {0.1, 0.2}), 0.05, 0.003); // a sub-range
    // The window mean of the per-time RMS: (0 + 0.05) / 2.
    EXPECT_NEAR(meanPooledRms({b0, b1}, exact.x, all), 0.025, 1e-9);
    EXPECT_TRUE(std::isnan(pooledRms(b1, exact.x, {0.5, 0.6}))); // no particle there
}

TEST(Structure, topLayerVelocityAndPooling) {
    // u = -0.1 m/s in the two top rows, +0.5 below: the top layer of 2 dx reads -0.1.
    const Scalar dx = 0.002, d = 0.02;
    ParticleSet ps = test::latticeColumn(0, 0.2, dx, d, 0.5);
    for (std::size_t j = 0; j < ps.size(); ++j) {
        if (ps.kind[j] == ParticleKind::fluid && ps.position[j].y() > d - 2 * dx) {
            ps.velocity[j].x() = -0.1;
        }
    }
    DepthProfile surface;
    surface.x = probePositions(0.021, 0.179, dx); // one lattice column per bin
    surface.h.assign(surface.size(), d);
    const BinnedSums top = surfaceVelocitySums(ps, surface, 2 * dx, Floor{});
    for (Scalar u : pooledMean(top, surface.x, 2 * dx)) {
        EXPECT_NEAR(u, -0.1, 1e-12);
    }
    const BinnedSums deeper = surfaceVelocitySums(ps, surface, 4 * dx, Floor{});
    EXPECT_NEAR(pooledMean(deeper, surface.x, 0)[10], 0.2, 1e-12); // (2 (-0.1) + 2 (0.5))/4
    // Pooling weighs bins by their counts, and an empty bin reads NaN.
    BinnedSums b(3);
    b.sum = {1, 0, 9};
    b.count = {1, 0, 3};
    const std::vector<Scalar> xs = {0, 1, 2};
    EXPECT_NEAR(pooledMean(b, xs, 2.5)[1], 2.5, 1e-12); // (1 + 9) / (1 + 3)
    EXPECT_TRUE(std::isnan(pooledMean(b, xs, 0)[1]));
    EXPECT_EQ(probeBin(xs, 1.49), 1);
    EXPECT_EQ(probeBin(xs, 2.6), -1);
}

TEST(Structure, surfaceWindowMeanAndRms) {
    DepthProfile a, b;
    a.x = b.x = {0, 1};
    a.h = {1, 2};
    b.h = {3, 2};
    const SurfaceWindow w = surfaceWindow({a, b});
    EXPECT_DOUBLE_EQ(w.mean.h[0], 2);
    EXPECT_DOUBLE_EQ(w.rms[0], 1);
    EXPECT_DOUBLE_EQ(w.rms[1], 0);
    EXPECT_EQ(rangeArgMax(w.rms, w.mean.x, {0, 1}), 0);
    EXPECT_DOUBLE_EQ(rangeMean(w.rms, w.mean.x, {0, 1}), 0.5);
}

// ---- bed distance ----

TEST(Structure, closestFluidParticleToTheBed) {
    const Scalar dx = 0.002;
    ParticleSet ps = test::latticeColumn(0, 0.1, dx, 0.01, 0.3);
    // The first row of a lattice sits at 0.5 dx, as at a hydrostatic start.
    EXPECT_NEAR(closestFluidToWall(ps, 4 * dx).distance / dx, 0.5, 1e-12);
    std::size_t first = 0;
    while (ps.kind[first] != ParticleKind::fluid) {
        ++first;
    }
    ps.position[first].y() = 0.1 * dx;
    WallDistance w = closestFluidToWall(ps, 4 * dx);
    EXPECT_NEAR(w.distance / dx, 0.1, 1e-12);
    EXPECT_EQ(w.particle, first);
    ps.position[first].y() = -0.2 * dx; // behind the bed surface: negative, as the solver says
    EXPECT_NEAR(closestFluidToWall(ps, 4 * dx).distance / dx, -0.2, 1e-12);
    // Buffer particles do not count (the solver checks kind fluid only).
    ps.position[first].y() = 0.5 * dx;
    ps.add({0.05, 0.05 * dx}, {0.3, 0}, 1000, 0, 1000 * dx * dx, ParticleKind::inlet, 99999);
    EXPECT_NEAR(closestFluidToWall(ps, 4 * dx).distance / dx, 0.5, 1e-12);
    // No fluid particle near a wall: +infinity.
    ParticleSet far;
    far.add({0, 1}, {0, 0}, 1000, 0, 1, ParticleKind::fluid, 0);
    far.add({0, -0.001}, {0, 0}, 1000, 0, 1, ParticleKind::wall, 1, {0, 0.001});
    EXPECT_TRUE(std::isinf(closestFluidToWall(far, 4 * dx).distance));
}

// ---- reportValues.dat ----

TEST(Structure, reportValuesText) {
    ReportValues v;
    v.set("caseName", std::string("my case"));
    v.set("h2Measured", 0.0221);
    v.set("rollerLengthLevel", std::numeric_limits<Scalar>::quiet_NaN());
    v.set("minBedDistanceDx", std::numeric_limits<Scalar>::infinity());
    v.set("h2Measured", 0.0222); // replaced, keeps its place
    EXPECT_EQ(v.text(), "caseName my_case\nh2Measured 0.0222\nrollerLengthLevel nan\n"
                        "minBedDistanceDx nan\n");
    EXPECT_EQ(v.get("rollerLengthLevel"), "nan");
    EXPECT_EQ(v.get("missing"), "");
}
