/// FreeSurface: the 0.5 level of the kernel fluid fraction on synthetic particle sets with a
/// known surface: a hydrostatic column, a sloping surface, a dry region, a droplet.

#include "SyntheticParticles.hpp"

#include "sampling/FreeSurface.hpp"

#include <gtest/gtest.h>

using namespace wcsph;
using namespace wcsph::sampling;

namespace {
SurfaceParams params(Scalar dx) {
    SurfaceParams p;
    p.dx = dx;
    p.yMax = 1;
    return p;
}
} // namespace

TEST(FreeSurface, hydrostaticColumnReadsItsDepth) {
    const Scalar dx = 0.001, H = 0.02;
    const ParticleSet ps = test::latticeColumn(0, 0.1, dx, H);
    // Away from the column ends (one kernel support, 4 dx) the lattice is a half-plane.
    const std::vector<Scalar> xs = {0.01, 0.0333, 0.05, 0.0705, 0.09};
    const std::vector<Scalar> h = surfaceDepths(ps, xs, params(dx));
    for (std::size_t i = 0; i < xs.size(); ++i) {
        EXPECT_NEAR(h[i], H, 0.02 * dx) << "x = " << xs[i];
    }
}

TEST(FreeSurface, wallsAreNotCountedAndBulkFractionIsOne) {
    const Scalar dx = 0.002;
    const ParticleSet withWalls = test::latticeColumn(0, 0.2, dx, 0.05, 0, 4);
    const ParticleSet noWalls = test::latticeColumn(0, 0.2, dx, 0.05, 0, 0);
    const std::vector<Scalar> xs = {0.1};
    EXPECT_DOUBLE_EQ(surfaceDepths(withWalls, xs, params(dx))[0],
                     surfaceDepths(noWalls, xs, params(dx))[0]);
    EXPECT_NEAR(fluidFraction(withWalls, {0.1, 0.025}, params(dx)), 1.0, 1e-3);
    EXPECT_NEAR(fluidFraction(withWalls, {0.1, 0.2}, params(dx)), 0.0, 1e-12);
}

TEST(FreeSurface, slopingSurfaceFollowsTheSlope) {
    const Scalar dx = 0.001;
    // Depth from 10 mm to 20 mm over 0.2 m: each column is a whole number of rows, so the
    // lattice surface is a staircase within half a spacing of the line.
    const auto depth = [](Scalar x) { return 0.01 + 0.05 * x; };
    const ParticleSet ps = test::latticeColumn(0, 0.2, dx, depth, [](Scalar) { return 0.0; });
    std::vector<Scalar> xs;
    for (Scalar x = 0.02; x < 0.18; x += 0.0071) {
        xs.push_back(x);
    }
    const std::vector<Scalar> h = surfaceDepths(ps, xs, params(dx));
    for (std::size_t i = 0; i < xs.size(); ++i) {
        EXPECT_NEAR(h[i], depth(xs[i]), 0.5 * dx) << "x = " << xs[i];
    }
    // And it rises: the mean slope from a least-squares view, crudely the end difference.
    EXPECT_NEAR((h.back() - h.front()) / (xs.back() - xs.front()), 0.05, 0.01);
}

TEST(FreeSurface, dryRegionReadsZero) {
    const Scalar dx = 0.001, H = 0.01;
    const ParticleSet ps = test::latticeColumn(0, 0.03, dx, H);
    const std::vector<Scalar> h = surfaceDepths(ps, {0.015, 0.05, 0.5}, params(dx));
    EXPECT_NEAR(h[0], H, 0.02 * dx);
    EXPECT_EQ(h[1], 0.0); // more than a support beyond the last column
    EXPECT_EQ(h[2], 0.0); // no particle near at all
}

TEST(FreeSurface, dropletsAreIgnored) {
    const Scalar dx = 0.001, H = 0.015;
    ParticleSet ps = test::latticeColumn(0, 0.1, dx, H);
    const Scalar m = 1000 * dx * dx;
    // A droplet 6 dx above the surface, and one over a dry bed at x = 0.2.
    ps.add({0.05, H + 6 * dx}, {0, 0}, 1000, 0, m, ParticleKind::fluid, 100000);
    ps.add({0.2, 3 * dx}, {0, 0}, 1000, 0, m, ParticleKind::fluid, 100001);
    const std::vector<Scalar> h = surfaceDepths(ps, {0.05, 0.2}, params(dx));
    EXPECT_NEAR(h[0], H, 0.02 * dx);
    EXPECT_EQ(h[1], 0.0);
}

TEST(FreeSurface, sideWallsMirrorTheFluid) {
    const Scalar dx = 0.002, H = 0.04, L = 0.1;
    const ParticleSet ps = test::latticeColumn(0, L, dx, H);
    SurfaceParams p = params(dx);
    const std::vector<Scalar> xs = {0, 0.001, 0.004, 0.05, 0.097, L};
    // Without walls the column ends read low (half the kernel sees no fluid) ...
    const std::vector<Scalar> open = surfaceDepths(ps, xs, p);
    EXPECT_LT(open.front(), 0.5 * H);
    EXPECT_LT(open.back(), 0.5 * H);
    // ... with the walls at 0 and L mirroring the fluid the surface is flat up to them.
    p.wallLeft = 0;
    p.wallRight = L;
    const std::vector<Scalar> closed = surfaceDepths(ps, xs, p);
    for (std::size_t i = 0; i < xs.size(); ++i) {
        EXPECT_NEAR(closed[i], H, 0.02 * dx) << "x = " << xs[i];
    }
}

// A basin's floor (issue 12): depths are measured from the top of a block standing on the
// bed, and fluid inside the block or under a sloped bed counts as behind a wall.
TEST(FreeSurface, depthsAreMeasuredFromTheFloor) {
    const Scalar dx = 0.001, H = 0.03;
    Floor floor;
    floor.solids.push_back({Vector2(0.05, 0), Vector2(0.07, 0), Vector2(0.07, 0.01),
                            Vector2(0.05, 0.01)});
    EXPECT_DOUBLE_EQ(floor.at(0.06), 0.01);
    EXPECT_DOUBLE_EQ(floor.at(0.04), 0.0);
    EXPECT_TRUE(floor.behind(Vector2(0.06, 0.005)));
    EXPECT_FALSE(floor.behind(Vector2(0.06, 0.011)));
    EXPECT_FALSE(floor.behind(Vector2(0.04, 0.005)));
    // Water to the level H everywhere outside the block.
    ParticleSet ps = test::latticeColumn(0, 0.12, dx, H);
    std::vector<std::uint8_t> remove(ps.size(), 0);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        remove[i] = ps.kind[i] == ParticleKind::fluid && floor.behind(ps.position[i]);
    }
    ps.removeIf(remove);
    SurfaceParams p = params(dx);
    p.floor = floor;
    const std::vector<Scalar> d = surfaceDepths(ps, {0.03, 0.06, 0.09}, p);
    EXPECT_NEAR(d[0], H, 0.05 * dx);
    EXPECT_NEAR(d[1], H - 0.01, 0.05 * dx); // from the block's top
    EXPECT_NEAR(d[2], H, 0.05 * dx);
    // A floating solid (a gate's plate) is no floor, but fluid inside it is behind a wall.
    Floor gate;
    gate.solids.push_back({Vector2(0.05, 0.02), Vector2(0.06, 0.02), Vector2(0.06, 0.1),
                           Vector2(0.05, 0.1)});
    EXPECT_DOUBLE_EQ(gate.at(0.055), 0.0);
    EXPECT_TRUE(gate.behind(Vector2(0.055, 0.05)));
    // A bed polyline: the level under it and a point below it.
    Floor slope;
    slope.bed = {Vector2(0, 0), Vector2(0.1, 0.05)};
    EXPECT_DOUBLE_EQ(slope.at(0.05), 0.025);
    EXPECT_TRUE(slope.behind(Vector2(0.05, 0.02)));
    EXPECT_FALSE(slope.behind(Vector2(0.05, 0.03)));
}
