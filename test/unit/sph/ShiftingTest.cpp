// Particle shifting (sph/physics/ShiftingPair.hpp): the pair sums and the surface rules.

#include "sph/kernels/RenormalisedGaussian.hpp"
#include "sph/physics/ShiftingPair.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace wcsph;

namespace {

constexpr double dx = 0.01;

/// The sums of particle 'i' over every other point of 'pts' (volume dx^2 each).
sph::ShiftingSums<double> sumsAt(const Vector2& xi, const std::vector<Vector2>& pts,
                         const kernels::RenormalisedGaussian& K) {
    sph::ShiftingSums<double> s;
    const double V = dx * dx;
    const double invWdx = 1.0 / K.W(dx * dx);
    for (const Vector2& xj : pts) {
        const Vector2 r = xi - xj;
        const double r2 = r.squaredNorm();
        if (r2 > 0 && r2 < K.support2()) {
            sph::shiftingPair(r.x(), r.y(), K.W(r2) * V, K.F(r2) * V, K.W(r2) * invWdx, 0.2, s);
        }
    }
    return s;
}

/// A square lattice of (2m+1)^2 points around the origin, rows with y >= yMin only.
std::vector<Vector2> lattice(int m, double yMin = -1e9) {
    std::vector<Vector2> pts;
    for (int i = -m; i <= m; ++i) {
        for (int j = -m; j <= m; ++j) {
            if (j * dx >= yMin - 1e-12) {
                pts.emplace_back(i * dx, j * dx);
            }
        }
    }
    return pts;
}

} // namespace

// On a regular lattice with full support nothing moves: the sums cancel by symmetry, and
// the kernel sum is ~1 (the particle inside the water).
TEST(Shifting, RegularLatticeDoesNotMove) {
    const kernels::RenormalisedGaussian K(4.0 / 3.0 * dx);
    const sph::ShiftingSums s = sumsAt(Vector2::Zero(), lattice(8), K);
    EXPECT_NEAR(s.gamma + K.W(0) * dx * dx, 1.0, 0.01);
    const sph::ShiftingParams p;
    const Vector2 d = sph::shiftFrom(s, 1e-6, K.W(0) * dx * dx, 0.1 * dx, p);
    EXPECT_LT(d.norm(), 1e-12 * dx) << d.transpose();
}

// A particle that has closed in on its neighbour below (the bed collapse of a strong jet,
// issue 11) is pushed back up, away from the crowd, not further down.
TEST(Shifting, ParticleCloseToItsNeighbourIsPushedAway) {
    const kernels::RenormalisedGaussian K(4.0 / 3.0 * dx);
    std::vector<Vector2> pts = lattice(8);
    const Vector2 xi(0.0, -0.4 * dx); // 0.6 dx above the row below
    std::erase_if(pts, [](const Vector2& x) { return x.squaredNorm() == 0; });
    const sph::ShiftingSums s = sumsAt(xi, pts, K);
    const sph::ShiftingParams p;
    const Vector2 d = sph::shiftFrom(s, 1e-6, K.W(0) * dx * dx, 0.1 * dx, p);
    EXPECT_GT(d.y(), 0) << d.transpose();
    EXPECT_NEAR(d.x(), 0.0, 1e-12 * dx);
}

// The anti-clumping term: with R > 0 a close pair is pushed apart harder than by the plain
// concentration gradient.
TEST(Shifting, AntiClumpingStrengthensTheCloseRange) {
    const kernels::RenormalisedGaussian K(4.0 / 3.0 * dx);
    const double r = 0.5 * dx, r2 = r * r, V = dx * dx;
    sph::ShiftingSums<double> with, without;
    const double q = K.W(r2) / K.W(dx * dx);
    sph::shiftingPair(r, 0.0, K.W(r2) * V, K.F(r2) * V, q, 0.2, with);
    sph::shiftingPair(r, 0.0, K.W(r2) * V, K.F(r2) * V, q, 0.0, without);
    EXPECT_LT(with.gx, without.gx); // both negative (grad W points to the neighbour)
    EXPECT_EQ(with.cx, without.cx);
}

// On the free surface only the component along the surface is kept, and a splash (a few
// neighbours) does not move at all.
TEST(Shifting, FreeSurfaceRules) {
    const kernels::RenormalisedGaussian K(4.0 / 3.0 * dx);
    const double selfW = K.W(0) * dx * dx;
    const sph::ShiftingParams p;
    // A particle on the top row of a half-space of water: kernel sum about 0.7, between the
    // two thresholds; its shift would point straight out of the water, and is removed.
    std::vector<Vector2> half = lattice(8);
    std::erase_if(half, [](const Vector2& x) { return x.y() > 1e-12 || x.squaredNorm() == 0; });
    const sph::ShiftingSums top = sumsAt(Vector2::Zero(), half, K);
    EXPECT_GT(top.gamma + selfW, p.freeSurface);
    EXPECT_LT(top.gamma + selfW, p.nearSurface);
    EXPECT_GT(std::abs(top.gy), 1e3 * std::abs(top.gx)); // the raw shift is normal
    EXPECT_LT(sph::shiftFrom(top, 1e-6, selfW, 1.0, p).norm(), 1e-12 * 1e-6 * std::abs(top.gy));
    // A splash: one particle with two neighbours.
    const sph::ShiftingSums splash =
        sumsAt(Vector2::Zero(), {Vector2(0.7 * dx, 0), Vector2(0, -0.9 * dx)}, K);
    EXPECT_LT(splash.gamma + selfW, p.freeSurface);
    EXPECT_EQ(sph::shiftFrom(splash, 1e-6, selfW, 1.0, p), Vector2::Zero());
    // Hand-made sums of a particle just below the surface: concentration gradient down into
    // the water, the shift up and sideways; the upward (normal) part is removed.
    sph::ShiftingSums<double> s;
    s.gx = 1;
    s.gy = -2;
    s.cx = 0;
    s.cy = -1;
    s.gamma = 0.8 - selfW;
    const Vector2 d = sph::shiftFrom(s, 1e-6, selfW, 1.0, p);
    EXPECT_NEAR(d.x(), -1e-6, 1e-18);
    EXPECT_NEAR(d.y(), 0.0, 1e-18);
    // Inside the water the whole shift is kept, up to the cap.
    s.gamma = 1.0 - selfW;
    EXPECT_NEAR(sph::shiftFrom(s, 1e-6, selfW, 1.0, p).y(), 2e-6, 1e-18);
    const Vector2 capped = sph::shiftFrom(s, 1.0, selfW, 0.1 * dx, p);
    EXPECT_NEAR(capped.norm(), 0.1 * dx, 1e-15);
}

// The rows under the top row of a half-space of water: their kernel still reaches the
// surface, so their concentration gradient points out of the water (issue 11: with the
// tangential rule on the top row alone the second row moved up every step and the water
// swelled by half a dx in the tank and the dam break). The second row's sum is above the
// surface threshold, so it is the surface band (a surface particle within 1.5 dx, found by
// the scheme's second pass) that removes its normal part; the third row, beyond the band,
// keeps its whole shift, whose outward pull is a tenth of the second row's.
TEST(Shifting, RowsBelowTheSurfaceDoNotMoveOutOfTheWater) {
    const kernels::RenormalisedGaussian K(4.0 / 3.0 * dx);
    const double selfW = K.W(0) * dx * dx;
    const sph::ShiftingParams p;
    std::vector<Vector2> half = lattice(10);
    std::erase_if(half, [](const Vector2& x) { return x.y() > 1e-12; });
    auto sumsOfRow = [&](int row) {
        const Vector2 xi(0.0, -row * dx);
        std::vector<Vector2> others = half;
        std::erase_if(others, [&](const Vector2& x) { return (x - xi).squaredNorm() < 1e-20; });
        return sumsAt(xi, others, K);
    };
    const sph::ShiftingSums second = sumsOfRow(1);
    EXPECT_LT(second.gy, 0); // the raw shift -D gy points up, out of the water
    EXPECT_GT(second.gamma + selfW, p.nearSurface); // not a surface particle by its sum
    EXPECT_GT(sph::shiftFrom(second, 1e-6, selfW, 1.0, p, false).y(), 0);
    const Vector2 d = sph::shiftFrom(second, 1e-6, selfW, 1.0, p, true);
    EXPECT_LT(std::abs(d.y()), 1e-9 * 1e-6 * std::abs(second.gy));
    EXPECT_GT(p.surfaceBand, 1.0); // the second row lies 1 dx under the top row
    const sph::ShiftingSums third = sumsOfRow(2);
    EXPECT_LT(std::abs(third.gy), 0.1 * std::abs(second.gy));
}
