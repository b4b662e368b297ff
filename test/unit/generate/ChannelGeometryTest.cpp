/// Unit tests of generation/ChannelGeometry: the lattice, counts, hydrostatics, ids, mirrors.

#include "generation/ChannelGeometry.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace wcsph;
using namespace wcsph::generation;

namespace {

/// A small channel: 20 columns, h1 = 5 rows, h2 = 8 rows, step after 10 columns.
ChannelSpec smallChannel() {
    ChannelSpec s;
    s.dx = 0.001;
    s.length = 0.02;
    s.jumpPosition = 0.01;
    s.upstream = {0.005, 0.5};
    s.downstream = {0.008, 0.3125};
    s.fluid = {1000, 9.81, 10};
    return s;
}

TankSpec smallTank() {
    TankSpec t;
    t.dx = 0.01;
    t.length = 0.1;
    t.depth = 0.05;
    t.fluid = {1000, 9.81, 7};
    return t;
}

/// Rank of a kind in the id order walls, inlet, fluid, outlet.
int rank(ParticleKind k) {
    switch (k) {
    case ParticleKind::wall: return 0;
    case ParticleKind::inlet: return 1;
    case ParticleKind::fluid: return 2;
    case ParticleKind::outlet: return 3;
    }
    return -1;
}

bool onLattice(double v, double dx) {
    const double s = v / dx - 0.5;
    return std::abs(s - std::round(s)) < 1e-9;
}

double minDistance(const ParticleSet& ps) {
    double m = 1e300;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        for (std::size_t j = i + 1; j < ps.size(); ++j) {
            m = std::min(m, (ps.position[i] - ps.position[j]).norm());
        }
    }
    return m;
}

} // namespace

TEST(Lattice, rowsAndColumns) {
    EXPECT_EQ(latticeRows(0.01, 0.001), 10);
    EXPECT_EQ(latticeRows(0.0105, 0.001), 10);  // (10 + 0.5) dx is not below the depth
    EXPECT_EQ(latticeRows(0.01051, 0.001), 11);
    EXPECT_EQ(latticeRows(0.0004, 0.001), 0);
    EXPECT_EQ(latticeRows(0.0006, 0.001), 1);
    EXPECT_EQ(latticeColumns(1.4, 0.001), 1400);
    EXPECT_EQ(latticeColumns(0.2, 0.0025), 80);
}

TEST(Hydraulics, belangerAndFroude) {
    const double g = 9.81;
    EXPECT_NEAR(froudeNumber(0.589, 0.01, g), 1.88052, 1e-4);
    // Fr1 = 1: no jump, h2 = h1.
    EXPECT_NEAR(belangerDepth(0.01, std::sqrt(g * 0.01), g), 0.01, 1e-15);
    EXPECT_NEAR(belangerDepth(0.01, 0.589, g), 0.022057, 1e-5);
    EXPECT_NEAR(belangerDepth(0.01, 0.36, g), 0.012007, 1e-5);
    // Momentum balance of the jump: q^2/(g h1) + h1^2/2 = q^2/(g h2) + h2^2/2.
    const double h1 = 0.01, u1 = 0.589, q = h1 * u1, h2 = belangerDepth(h1, u1, g);
    EXPECT_NEAR(q * q / (g * h1) + h1 * h1 / 2, q * q / (g * h2) + h2 * h2 / 2, 1e-12);
    // The larger of the two states wins, whichever it is.
    EXPECT_NEAR(channelWaveSpeed({0.01, 0.589}, {0.022, 0.268}, g),
                0.589 + std::sqrt(g * 0.01), 1e-12);
    EXPECT_NEAR(channelWaveSpeed({0.01, 0.1}, {0.05, 0.02}, g), 0.02 + std::sqrt(g * 0.05),
                1e-12);
    EXPECT_NEAR(tankWaveSpeed(0.01, DamColumn{0.5, 0.02}, g), std::sqrt(2 * g * 0.02), 1e-12);
    EXPECT_NEAR(tankWaveSpeed(0.1, std::nullopt, g), std::sqrt(g * 0.1), 1e-12);
}

TEST(Channel, countsPerKind) {
    const ParticleSet ps = generateChannel(smallChannel());
    ps.checkConsistent("test");
    EXPECT_EQ(ps.count(ParticleKind::fluid), 10u * 5u + 10u * 8u);
    EXPECT_EQ(ps.count(ParticleKind::inlet), 4u * 5u);
    EXPECT_EQ(ps.count(ParticleKind::outlet), 4u * 8u);
    // 4 rows under fluid, both buffers and 4 extra columns beyond each buffer end.
    EXPECT_EQ(ps.count(ParticleKind::wall), 4u * (20u + 4u + 4u + 8u));
    EXPECT_EQ(ps.size(), 130u + 20u + 32u + 144u);
}

TEST(Channel, layersFollowTheSpec) {
    ChannelSpec s = smallChannel();
    s.nWallLayers = 2;
    s.inflowLayers = 3;
    s.outflowLayers = 5;
    const ParticleSet ps = generateChannel(s);
    EXPECT_EQ(ps.count(ParticleKind::inlet), 3u * 5u);
    EXPECT_EQ(ps.count(ParticleKind::outlet), 5u * 8u);
    EXPECT_EQ(ps.count(ParticleKind::wall), 2u * (20u + 3u + 5u + 4u));
}

TEST(Channel, spacingExactAndRegionsRight) {
    const ChannelSpec s = smallChannel();
    const ParticleSet ps = generateChannel(s);
    const double L = 0.02;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const Vector2& x = ps.position[i];
        EXPECT_TRUE(onLattice(x.x(), s.dx)) << i;
        EXPECT_TRUE(onLattice(std::abs(x.y()), s.dx)) << i;
        switch (ps.kind[i]) {
        case ParticleKind::fluid:
            EXPECT_GT(x.x(), 0);
            EXPECT_LT(x.x(), L);
            EXPECT_GT(x.y(), 0);
            EXPECT_LT(x.y(), x.x() < s.jumpPosition ? s.upstream.depth : s.downstream.depth);
            EXPECT_DOUBLE_EQ(ps.velocity[i].x(), x.x() < s.jumpPosition ? s.upstream.velocity
                                                                        : s.downstream.velocity);
            break;
        case ParticleKind::inlet:
            EXPECT_LT(x.x(), 0);
            EXPECT_GT(x.x(), -4 * s.dx);
            EXPECT_LT(x.y(), s.upstream.depth);
            EXPECT_DOUBLE_EQ(ps.velocity[i].x(), s.upstream.velocity);
            break;
        case ParticleKind::outlet:
            EXPECT_GT(x.x(), L);
            EXPECT_LT(x.x(), L + 4 * s.dx);
            EXPECT_LT(x.y(), s.downstream.depth);
            EXPECT_DOUBLE_EQ(ps.velocity[i].x(), s.downstream.velocity);
            break;
        case ParticleKind::wall:
            EXPECT_LT(x.y(), 0);
            EXPECT_GT(x.y(), -4 * s.dx);
            EXPECT_GT(x.x(), -8 * s.dx);
            EXPECT_LT(x.x(), L + 8 * s.dx);
            EXPECT_EQ(ps.velocity[i], Vector2::Zero());
            break;
        }
        EXPECT_DOUBLE_EQ(ps.velocity[i].y(), 0);
    }
    // Nearest neighbours exactly one dx apart: no overlap, no gap at the buffer ends.
    EXPECT_NEAR(minDistance(ps), s.dx, 1e-12);
}

TEST(Channel, hydrostaticDensityAndMass) {
    const ChannelSpec s = smallChannel();
    const ParticleSet ps = generateChannel(s);
    const auto& f = s.fluid;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const Vector2& x = ps.position[i];
        const double depth = x.x() < s.jumpPosition ? s.upstream.depth : s.downstream.depth;
        const double p = f.rho0 * f.g * (depth - x.y()); // also below the bed for ghosts
        EXPECT_NEAR(ps.p[i], p, 1e-12 * f.rho0 * f.g * depth) << i;
        EXPECT_NEAR(ps.rho[i], f.rho0 + p / (f.c0 * f.c0), 1e-12 * f.rho0) << i;
        EXPECT_NEAR(ps.mass[i], ps.rho[i] * s.dx * s.dx, 1e-15 * ps.mass[i]) << i;
        EXPECT_GT(ps.p[i], 0);
    }
}

TEST(Channel, idsUniqueAndOrderedByKind) {
    const ParticleSet ps = generateChannel(smallChannel());
    for (std::size_t i = 0; i < ps.size(); ++i) {
        EXPECT_EQ(ps.id[i], static_cast<Label>(i));
        if (i > 0) {
            EXPECT_LE(rank(ps.kind[i - 1]), rank(ps.kind[i])) << i;
        }
    }
    // Deterministic: a second call gives the same set, bit for bit.
    const ParticleSet again = generateChannel(smallChannel());
    EXPECT_EQ(again.position, ps.position);
    EXPECT_EQ(again.rho, ps.rho);
}

TEST(Channel, bedMirrorsAreImagesAcrossTheBed) {
    const ParticleSet ps = generateChannel(smallChannel());
    std::size_t walls = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != ParticleKind::wall) {
            EXPECT_EQ(ps.mirror[i], Vector2::Zero());
            continue;
        }
        ++walls;
        EXPECT_DOUBLE_EQ(ps.mirror[i].x(), ps.position[i].x());
        EXPECT_DOUBLE_EQ(ps.mirror[i].y(), -ps.position[i].y());
    }
    EXPECT_GT(walls, 0u);
}

TEST(Channel, domainHoldsEveryParticleWithMargin) {
    const ChannelSpec s = smallChannel();
    const ParticleSet ps = generateChannel(s);
    const Box box = channelDomain(s, 0.03);
    double xmin = 1e9, xmax = -1e9, ymin = 1e9;
    for (const Vector2& x : ps.position) {
        xmin = std::min(xmin, x.x());
        xmax = std::max(xmax, x.x());
        ymin = std::min(ymin, x.y());
    }
    EXPECT_NEAR(box.min.x(), xmin - s.dx, 1e-15);
    EXPECT_NEAR(box.max.x(), xmax + s.dx, 1e-15);
    EXPECT_NEAR(box.min.y(), ymin - s.dx, 1e-15);
    EXPECT_DOUBLE_EQ(box.max.y(), 0.03);
    EXPECT_DOUBLE_EQ(channelDomain(s, 0).max.y(), 3 * s.downstream.depth);
    EXPECT_DOUBLE_EQ(channelDomain(s, 0.0305).max.y(), 0.031); // up to a whole dx
}

TEST(Channel, rejectsInconsistentSpecs) {
    ChannelSpec s = smallChannel();
    s.dx = -0.001;
    EXPECT_THROW(generateChannel(s), Error);
    s = smallChannel();
    s.jumpPosition = 0.03;
    EXPECT_THROW(generateChannel(s), Error);
    s = smallChannel();
    s.upstream.depth = 0.0004; // below dx/2: no row
    EXPECT_THROW(generateChannel(s), Error);
    s = smallChannel();
    s.inflowLayers = 0;
    EXPECT_THROW(generateChannel(s), Error);
}

TEST(Tank, countsAndDefaultWallHeight) {
    const TankSpec t = smallTank();
    EXPECT_NEAR(defaultWallHeight(t), 0.08, 1e-15); // 1.5 * 0.05 = 0.075 -> 8 dx
    const ParticleSet ps = generateTank(t);
    EXPECT_EQ(ps.count(ParticleKind::fluid), 10u * 5u);
    // bottom with corners: 4 x (10 + 8); side walls: 8 rows x 4 layers x 2 sides.
    EXPECT_EQ(ps.count(ParticleKind::wall), 4u * 18u + 8u * 8u);
    EXPECT_EQ(ps.count(ParticleKind::inlet) + ps.count(ParticleKind::outlet), 0u);
    EXPECT_NEAR(minDistance(ps), t.dx, 1e-12);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        EXPECT_EQ(ps.id[i], static_cast<Label>(i));
        EXPECT_EQ(ps.velocity[i], Vector2::Zero());
        if (i > 0) {
            EXPECT_LE(rank(ps.kind[i - 1]), rank(ps.kind[i]));
        }
    }
}

TEST(Tank, mirrorsThroughWallsAndCorners) {
    const TankSpec t = smallTank();
    const ParticleSet ps = generateTank(t);
    const double L = t.length;
    int corners = 0, left = 0, right = 0, bottom = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != ParticleKind::wall) {
            continue;
        }
        const Vector2 x = ps.position[i];
        const Vector2 m = ps.mirror[i];
        Vector2 expect = x;
        if (x.x() < 0) {
            expect.x() = -x.x();
        } else if (x.x() > L) {
            expect.x() = 2 * L - x.x();
        }
        if (x.y() < 0) {
            expect.y() = -x.y();
        }
        EXPECT_NEAR((m - expect).norm(), 0, 1e-15) << "wall particle at " << x.transpose();
        // The mirror lies in the fluid region.
        EXPECT_GT(m.x(), 0);
        EXPECT_LT(m.x(), L);
        EXPECT_GT(m.y(), 0);
        const bool side = x.x() < 0 || x.x() > L;
        corners += side && x.y() < 0;
        left += x.x() < 0 && x.y() > 0;
        right += x.x() > L && x.y() > 0;
        bottom += !side;
    }
    EXPECT_EQ(corners, 2 * 16);
    EXPECT_EQ(left, 32);
    EXPECT_EQ(right, 32);
    EXPECT_EQ(bottom, 40);
    // One explicit corner: (-a, -b) -> (a, b), (L + a, -b) -> (L - a, b).
    bool foundLeft = false, foundRight = false;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if ((ps.position[i] - Vector2(-0.025, -0.015)).norm() < 1e-12) {
            EXPECT_NEAR((ps.mirror[i] - Vector2(0.025, 0.015)).norm(), 0, 1e-15);
            foundLeft = true;
        }
        if ((ps.position[i] - Vector2(L + 0.035, -0.005)).norm() < 1e-12) {
            EXPECT_NEAR((ps.mirror[i] - Vector2(L - 0.035, 0.005)).norm(), 0, 1e-15);
            foundRight = true;
        }
    }
    EXPECT_TRUE(foundLeft);
    EXPECT_TRUE(foundRight);
}

TEST(Tank, hydrostaticStateAndDryWallsClipped) {
    const TankSpec t = smallTank();
    const ParticleSet ps = generateTank(t);
    const auto& f = t.fluid;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const double p = std::max(0.0, f.rho0 * f.g * (t.depth - ps.position[i].y()));
        EXPECT_NEAR(ps.p[i], p, 1e-9) << i;
        EXPECT_NEAR(ps.rho[i], f.rho0 + p / (f.c0 * f.c0), 1e-12 * f.rho0) << i;
    }
}

TEST(Tank, damBreakColumn) {
    TankSpec t = smallTank();
    t.depth = 0.02;
    t.column = DamColumn{0.03, 0.05};
    const ParticleSet ps = generateTank(t);
    // 3 columns of 5 rows (x < 0.03), 7 columns of 2 rows.
    EXPECT_EQ(ps.count(ParticleKind::fluid), 3u * 5u + 7u * 2u);
    // Wall height from the column depth: 1.5 * 0.05 -> 0.08.
    EXPECT_EQ(ps.count(ParticleKind::wall), 4u * 18u + 8u * 8u);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != ParticleKind::fluid) {
            continue;
        }
        const Vector2 x = ps.position[i];
        const double depth = x.x() < 0.03 ? 0.05 : 0.02;
        EXPECT_LT(x.y(), depth);
        EXPECT_NEAR(ps.p[i], t.fluid.rho0 * t.fluid.g * (depth - x.y()), 1e-9);
    }
    t.column->length = 0.2; // beyond the tank
    EXPECT_THROW(generateTank(t), Error);
}
