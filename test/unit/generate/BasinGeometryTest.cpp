/// Unit tests of the basin geometry (issue 12): the wetted boundary of overlapping solids,
/// mirror points on slopes and at corners, patch ids, the flat polyline against the plain
/// channel, and jumpGenerateDict's refusals of geometry it cannot build.

#include "GenerateDicts.hpp"
#include "JumpGenerateCase.hpp"

#include "core/Error.hpp"
#include "generation/BasinGeometry.hpp"
#include "generation/BasinInput.hpp"
#include "generation/ChannelGeometry.hpp"
#include "generation/SolidGeometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace wcsph;
using namespace wcsph::generation;
using io::Dictionary;
using test::errorOf;
using test::parse;
using test::replaced;

namespace {

const char* sillChannel = R"(
type channel;
dx 0.002;
length 1.2;
height 0.08;
jumpPosition 0.45;
upstream { depth 0.01; froude 3; }
downstream { depth 0.032; }
blocks { endSill { type rectangle; x 0.66; width 0.016; height 0.01; } }
)";

const char* slopeTank = R"(
type tank;
dx 0.0025;
length 0.4;
depth 0.1;
wallHeight 0.15;
bed ((0 0) (0.15 0) (0.25 0.05) (0.4 0.05));
blocks { block { type rectangle; x 0.05; width 0.03; height 0.02; } }
)";

/// The index of the particle at x (within 1e-12), or size() when none.
std::size_t at(const ParticleSet& ps, const Vector2& x) {
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if ((ps.position[i] - x).norm() < 1e-12) {
            return i;
        }
    }
    return ps.size();
}

} // namespace

TEST(SolidGeometry, blockOnTheBedDropsTheSharedFaces) {
    SolidGeometry g;
    const int bed = g.addPatch("bed");
    const int block = g.addPatch("block");
    SolidPolygon b;
    b.points = {Vector2(-1, -1), Vector2(2, -1), Vector2(2, 0), Vector2(-1, 0)};
    b.edgeDry = {true, true, false, true};
    b.patch = bed;
    g.addSolid(b, "bed");
    SolidPolygon k;
    k.points = {Vector2(0.5, 0), Vector2(0.6, 0), Vector2(0.6, 0.1), Vector2(0.5, 0.1)};
    k.patch = block;
    g.addSolid(k, "block");
    g.finalise();
    // The bed's top in two pieces either side of the block, the block's three free faces.
    int bedPieces = 0, blockFaces = 0;
    for (const WallSegment& w : g.segments()) {
        if (w.patch == bed) {
            ++bedPieces;
            EXPECT_NEAR(w.normal.y(), 1, 1e-15);
            EXPECT_TRUE(w.b.x() <= 0.5 + 1e-12 || w.a.x() >= 0.6 - 1e-12)
                << "bed under the block is no wall: " << w.a.x() << " .. " << w.b.x();
        } else {
            ++blockFaces;
            EXPECT_GT(w.a.y() + w.b.y(), 0) << "the block's base is no wall";
        }
    }
    EXPECT_EQ(bedPieces, 2);
    EXPECT_EQ(blockFaces, 3);
    EXPECT_TRUE(g.inside(Vector2(0.55, 0.05)));
    EXPECT_TRUE(g.inside(Vector2(0.55, -0.05)));
    EXPECT_FALSE(g.inside(Vector2(0.45, 0.05)));
    EXPECT_NEAR(g.signedDistance(Vector2(0.45, 0.05)), 0.05, 1e-12);
    EXPECT_NEAR(g.signedDistance(Vector2(0.55, 0.09)), -0.01, 1e-12);
    // Behind the block's foot, the nearest wall point is the corner itself.
    const NearestWall w = g.nearest(Vector2(0.52, -0.01));
    EXPECT_TRUE(w.vertex);
    EXPECT_NEAR((w.point - Vector2(0.5, 0)).norm(), 0, 1e-12);
}

TEST(SolidGeometry, refusesBrokenOutlines) {
    SolidGeometry g;
    const int p = g.addPatch("x");
    SolidPolygon bow;
    bow.points = {Vector2(0, 0), Vector2(1, 1), Vector2(1, 0), Vector2(0, 1)};
    bow.patch = p;
    EXPECT_THROW(g.addSolid(bow, "bow tie"), Error);
    SolidPolygon two;
    two.points = {Vector2(0, 0), Vector2(1, 1)};
    two.patch = p;
    EXPECT_THROW(g.addSolid(two, "two points"), Error);
    SolidPolygon flat;
    flat.points = {Vector2(0, 0), Vector2(1, 0), Vector2(2, 0)};
    flat.patch = p;
    EXPECT_THROW(g.addSolid(flat, "no area"), Error);
}

TEST(BasinGeometry, flatPolylineIsThePlainChannelBitForBit) {
    const auto plain = parse(replaced(sillChannel, "blocks { endSill { type rectangle; x 0.66; "
                                                   "width 0.016; height 0.01; } }",
                                      ""));
    const auto poly = parse(replaced(sillChannel, "blocks { endSill { type rectangle; x 0.66; "
                                                  "width 0.016; height 0.01; } }",
                                     "bed ((0 0) (1.2 0));"));
    ASSERT_FALSE(hasBasin(plain));
    ASSERT_TRUE(hasBasin(poly));
    const ParticleSet a = generate(plain);
    const GeneratedParticles b = generatePatches(poly);
    ASSERT_EQ(a.size(), b.particles.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a.position[i], b.particles.position[i]) << i;
        ASSERT_EQ(a.mirror[i], b.particles.mirror[i]) << i;
        ASSERT_EQ(a.kind[i], b.particles.kind[i]) << i;
        ASSERT_EQ(a.p[i], b.particles.p[i]) << i;
        ASSERT_EQ(a.mass[i], b.particles.mass[i]) << i;
    }
    ASSERT_EQ(b.patches.size(), 1u);
    EXPECT_EQ(b.patches[0].name, "bed");
    EXPECT_EQ(b.patches[0].count, static_cast<Label>(a.count(ParticleKind::wall)));
}

TEST(BasinGeometry, slopeMirrorsAcrossTheSlopeAndPatchesAreContiguous) {
    const auto in = parse(slopeTank);
    const GeneratedParticles g = generatePatches(in);
    const ParticleSet& ps = g.particles;
    // Patches: bed, leftWall, rightWall, block, in id order, covering every ghost.
    ASSERT_EQ(g.patches.size(), 4u);
    EXPECT_EQ(g.patches[3].name, "block");
    Label next = 0;
    for (const PatchRange& r : g.patches) {
        EXPECT_EQ(r.first, next);
        EXPECT_GT(r.count, 0) << r.name;
        next += r.count;
    }
    EXPECT_EQ(next, static_cast<Label>(ps.count(ParticleKind::wall)));
    const Vector2 n = Vector2(-1, 2).normalized(); // the 1:2 slope's normal into the water
    int onSlope = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != ParticleKind::wall) {
            // No fluid below the bed or inside the block.
            EXPECT_FALSE(ps.position[i].y() < bedLevel(in.tank.basin.bed, ps.position[i].x()));
            continue;
        }
        const Vector2 x = ps.position[i], m = ps.mirror[i];
        const Label id = ps.id[i];
        // Ghosts of the slope: image perpendicular through the slope line y = (x - 0.15)/2.
        if (x.x() > 0.17 && x.x() < 0.23 && id < g.patches[1].first) {
            const Vector2 mid = 0.5 * (x + m);
            EXPECT_NEAR(mid.y(), 0.5 * (mid.x() - 0.15), 1e-12);
            const Vector2 d = (m - x).normalized();
            EXPECT_NEAR(d.dot(n), 1, 1e-12);
            ++onSlope;
        }
        // Every ghost lies within 4 dx of its wall point and inside the solid.
        EXPECT_LT(0.5 * (m - x).norm(), 4 * in.tank.dx);
    }
    EXPECT_GT(onSlope, 40);
    // The block: the ghost under its top face mirrors up; the one beside its face sideways.
    const std::size_t top = at(ps, Vector2(0.06625, 0.01875));
    ASSERT_LT(top, ps.size());
    EXPECT_NEAR(ps.mirror[top].x(), 0.06625, 1e-12);
    EXPECT_NEAR(ps.mirror[top].y(), 0.02125, 1e-12);
    EXPECT_GE(ps.id[top], g.patches[3].first);
    const std::size_t side = at(ps, Vector2(0.05125, 0.01125));
    ASSERT_LT(side, ps.size());
    EXPECT_NEAR(ps.mirror[side].x(), 0.04875, 1e-12);
    EXPECT_NEAR(ps.mirror[side].y(), 0.01125, 1e-12);
    // Below the bed beside the block's foot: through the foot (0.05, 0).
    const std::size_t foot = at(ps, Vector2(0.05125, -0.00125));
    ASSERT_LT(foot, ps.size());
    EXPECT_NEAR(ps.mirror[foot].x(), 0.04875, 1e-12);
    EXPECT_NEAR(ps.mirror[foot].y(), 0.00125, 1e-12);
    // The tank's bottom corner: through (0, 0), as the plain tank.
    const std::size_t corner = at(ps, Vector2(-0.00125, -0.00375));
    ASSERT_LT(corner, ps.size());
    EXPECT_NEAR(ps.mirror[corner].x(), 0.00125, 1e-12);
    EXPECT_NEAR(ps.mirror[corner].y(), 0.00375, 1e-12);
    // Hydrostatic start from the level: p = rho0 g (H - y) at the fluid nodes.
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::fluid) {
            ASSERT_NEAR(ps.p[i], 1000 * 9.81 * (0.1 - ps.position[i].y()), 1e-9);
        }
    }
}

TEST(BasinGeometry, solidsRoundTripThroughParticleProperties) {
    const auto in = parse(sillChannel);
    const SolidGeometry g = channelSolids(in.channel);
    Dictionary props;
    props.setDict("solids", solidsDict(g));
    const auto back = readSolids(Dictionary::parse(props.toString(), "particleProperties"));
    ASSERT_TRUE(back);
    ASSERT_EQ(back->segments().size(), g.segments().size());
    for (std::size_t k = 0; k < g.segments().size(); ++k) {
        EXPECT_NEAR((back->segments()[k].a - g.segments()[k].a).norm(), 0, 1e-12);
        EXPECT_NEAR((back->segments()[k].b - g.segments()[k].b).norm(), 0, 1e-12);
    }
    EXPECT_NEAR(back->signedDistance(Vector2(0.668, 0.012)), 0.002, 1e-12);
    EXPECT_LT(back->signedDistance(Vector2(0.668, 0.008)), 0);
}

TEST(BasinGeometry, gateJetAndReservoir) {
    const std::string gate = R"(
type channel;
dx 0.002;
length 1.5;
height 0.1;
jumpPosition 0.6;
upstream { depth 0.06; }
gate { x 0.3; opening 0.02; thickness 0.016; }
)";
    const auto in = parse(gate);
    const auto& c = in.channel;
    ASSERT_TRUE(c.basin.gate);
    // The energy equation with hc = 0.61 a: q^2 = 2 g hc^2 (h0 - hc) / (1 - (hc/h0)^2).
    const Scalar hc = 0.61 * 0.02, h0 = 0.06;
    const Scalar q = std::sqrt(2 * 9.81 * hc * hc * (h0 - hc) / (1 - (hc / h0) * (hc / h0)));
    EXPECT_NEAR(c.upstream.velocity * h0, q, 1e-12);
    EXPECT_NEAR(c.jet.depth, hc, 1e-15);
    EXPECT_NEAR(c.jet.velocity, q / hc, 1e-12);
    // The free jump starts from the jet: Belanger's depth of (hc, q / hc).
    EXPECT_NEAR(c.downstream.depth, belangerDepth(hc, q / hc, 9.81), 1e-12);
    const GeneratedParticles g = generatePatches(in);
    ASSERT_EQ(g.patches.back().name, "gate");
    EXPECT_GT(g.patches.back().count, 0);
    // No water in the gate, none above the jet downstream of it at the start.
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        const Vector2 x = g.particles.position[i];
        if (g.particles.kind[i] == ParticleKind::fluid) {
            EXPECT_FALSE(x.x() > 0.3 && x.x() < 0.316 && x.y() > 0.02) << x.transpose();
            if (x.x() > 0.316 && x.x() < 0.6) {
                EXPECT_LT(x.y(), hc);
            }
        }
    }
}

TEST(BasinInput, refusesGeometryItCannotBuild) {
    struct Case {
        std::string from, to, key, what;
    };
    const std::string blocks =
        "blocks { endSill { type rectangle; x 0.66; width 0.016; height 0.01; } }";
    const std::vector<Case> cases = {
        {blocks, "bed ((0 0) (0.5 0) (0.4 0.01) (1.2 0.01));", "bed", "overhang"},
        {blocks, "bed ((0 0) (0.5 0) (0.5 -0.01) (0.5 0) (1.2 0));", "bed", "vertical step"},
        {blocks, "bed ((0 0));", "bed", "at least two"},
        {blocks, "bed ((0 0) (1e300 0));", "bed", "far outside the flume"},
        {blocks, "bed ((0 0) (0.5 0) (0.5 -1e300) (1.2 -1e300));", "bed", "far outside"},
        {blocks, "bed ((-0.05 0) (0 -0.01) (1.2 -0.01));", "bed", "level under the inflow"},
        {blocks, "bed ((0 0) (1.18 0) (1.25 0.01));", "bed", "level under the outflow"},
        {blocks, "bed ((0 0) (0.8 0) (0.8 0.05) (0.9 0.05) (0.9 0) (1.2 0));", "bed",
         "water below the bed"},
        {"x 0.66;", "x 1.3;", "endSill", "outside the flume"},
        {"type rectangle;", "type cylinder;", "type", "unknown block type"},
        {"height 0.01;", "height -0.01;", "height", "positive"},
        {"width 0.016;", "width 1e-300;", "endSill", "no area"},
        {"endSill {", "bed {", "bed", "reserved"},
        {blocks, "blocks { b { type polygon; points ((0.6 0) (0.7 0.01) (0.7 0) (0.6 0.01)); } }",
         "points", "crosses itself"},
        {blocks, "blocks { b { type polygon; points ((0.6 -0.02) (0.7 -0.02) (0.7 0.01)); } }", "b",
         "below the bed"},
        {blocks, "blocks 3;", "blocks", "sub-dictionary"},
        {blocks, "gate { x 0.2; opening -0.01; }", "opening", "below the bed"},
        {blocks, "gate { x 0.2; opening 0.002; }", "opening", "particle row"},
        {blocks, "gate { x 0.5; opening 0.02; }", "jumpPosition", "downstream of it"},
        {blocks, "gate { x 0.001; opening 0.02; }", "x", "inside the flume"},
        {blocks, "gate { x 0.2; opening 0.02; thickness 0.016; lipWidth 0.02; }", "lipWidth",
         "flat lip"},
        {"depth 0.01; froude 3;", "depth 0.01;", "upstream", "one of velocity"},
    };
    for (const Case& c : cases) {
        const std::string msg = errorOf(replaced(sillChannel, c.from, c.to));
        EXPECT_NE(msg.find("system/jumpGenerateDict:"), std::string::npos) << c.to << ": " << msg;
        EXPECT_NE(msg.find(c.key), std::string::npos) << c.to << ": " << msg;
        EXPECT_NE(msg.find(c.what), std::string::npos) << c.to << ": " << msg;
    }
    // Tanks: no gate; water below the bed everywhere; a bed above the side walls.
    const std::string noGate = errorOf(std::string(slopeTank) + "gate { x 0.2; opening 0.01; }\n");
    EXPECT_NE(noGate.find("tank has no inflow"), std::string::npos) << noGate;
    const std::string dry =
        errorOf(replaced(slopeTank, "((0 0) (0.15 0) (0.25 0.05) (0.4 0.05))", "((0 0.12) (0.4 0.12))"));
    EXPECT_NE(dry.find("depth"), std::string::npos) << dry;
    EXPECT_NE(dry.find("below the bed everywhere"), std::string::npos) << dry;
    const std::string high = errorOf(replaced(slopeTank, "(0.4 0.05)", "(0.3 0.05) (0.3 0.16) (0.4 0.16)"));
    EXPECT_NE(high.find("above the side walls"), std::string::npos) << high;
}

TEST(BasinInput, blocksStandOnALoweredBed) {
    // A drop of 10 mm, then a sill and a polygon baffle on the lower bed (a held-out user
    // geometry that a check measuring from y = 0 refused).
    const std::string drop = replaced(
        sillChannel, "blocks { endSill { type rectangle; x 0.66; width 0.016; height 0.01; } }",
        "bed ((0 0) (0.3 0) (0.32 -0.01) (1.2 -0.01));\n"
        "blocks { chute { type sill; x 0.5; height 0.004; crest 0.006; upstreamSlope 1; }\n"
        "         baffle { type polygon; points ((0.9 -0.01) (0.916 -0.01) (0.916 0) (0.9 0.004)); } }");
    const auto in = parse(drop);
    ASSERT_EQ(in.channel.basin.blocks.size(), 2u);
    const auto& chute = in.channel.basin.blocks[0].outline;
    EXPECT_NEAR(chute.front().y(), -0.01, 1e-15); // its base on the lower bed
    const GeneratedParticles g = generatePatches(in);
    ASSERT_EQ(g.patches.size(), 3u);
    EXPECT_GT(g.patches[1].count, 0);
    EXPECT_GT(g.patches[2].count, 0);
    // No fluid below the lower bed or inside a block.
    const SolidGeometry solids = channelSolids(in.channel);
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        if (g.particles.kind[i] == ParticleKind::fluid) {
            ASSERT_GE(solids.signedDistance(g.particles.position[i]), 0)
                << g.particles.position[i].transpose();
        }
    }
}

TEST(BasinInput, thinBlockIsWarnedAbout) {
    const auto in = parse(replaced(sillChannel, "width 0.016", "width 0.006"));
    bool warned = false;
    for (const auto& w : in.warnings) {
        warned = warned || w.find("Thin structures") != std::string::npos;
    }
    EXPECT_TRUE(warned);
}
