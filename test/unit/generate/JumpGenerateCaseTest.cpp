/// Unit tests of jumpGenerate's dictionary handling: defaults, derived states, c0, validation
/// errors with file:line:keyword, and the particleProperties it writes read back.

#include "GenerateDicts.hpp"
#include "JumpGenerateCase.hpp"

#include "core/Error.hpp"
#include "generation/ChannelGeometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <unistd.h>

using namespace wcsph;
using namespace wcsph::jumpGenerate;
using io::Dictionary;
using test::errorOf;
using test::parse;
using test::replaced;

namespace {

const char* fullJump = R"(
type channel;
dx 0.001;
length 1.4;
height 0.05;
jumpPosition 0.7;
upstream { depth 0.01; velocity 0.589; }
downstream { velocity 0.268; }
)";

} // namespace

TEST(JumpGenerateInput, fullJumpDerivedStates) {
    const GenerateInput in = parse(fullJump);
    EXPECT_EQ(in.type, CaseType::channel);
    EXPECT_DOUBLE_EQ(in.channel.length, 1.4);
    EXPECT_EQ(in.channel.nWallLayers, 4);
    EXPECT_EQ(in.channel.inflowLayers, 4);
    EXPECT_EQ(in.channel.outflowLayers, 4);
    // Downstream depth from Belanger, velocity as given.
    EXPECT_FALSE(in.downstreamDepthGiven);
    EXPECT_NEAR(in.channel.downstream.depth, 0.022057, 1e-5);
    EXPECT_DOUBLE_EQ(in.channel.downstream.velocity, 0.268);
    // c0 = 10 x max(U + sqrt(g h)) over both states.
    const double w = std::max(0.589 + std::sqrt(9.81 * 0.01),
                              0.268 + std::sqrt(9.81 * in.channel.downstream.depth));
    EXPECT_NEAR(in.c0, 10 * w, 1e-12);
    EXPECT_NEAR(in.h(), 0.001 * 4.0 / 3.0, 1e-15);
    const ChannelHydraulics hy = channelHydraulics(in);
    EXPECT_NEAR(hy.continuityDepth, 0.01 * 0.589 / 0.268, 1e-15);
    EXPECT_LT(hy.relativeDifference, 0.02);
}

TEST(JumpGenerateInput, continuityVelocityWhenOnlyDepthGiven) {
    const GenerateInput in =
        parse(replaced(fullJump, "downstream { velocity 0.268; }", "downstream { depth 0.02; }"));
    EXPECT_DOUBLE_EQ(in.channel.downstream.depth, 0.02);
    EXPECT_NEAR(in.channel.downstream.velocity, 0.01 * 0.589 / 0.02, 1e-15);
}

TEST(JumpGenerateInput, givenSoundSpeedAndSchemes) {
    const Dictionary gen = Dictionary::parse(std::string(fullJump) + "c0 12;\n", "gen");
    const Dictionary phys = Dictionary::parse(test::physical, "phys");
    const Dictionary schemes = Dictionary::parse("kernel wendlandC2;\nhByDx 2;\n", "schemes");
    const Dictionary control = Dictionary::parse(
        "application wcsphFoam;\nwriteFormat binary;\nwritePrecision 8;\ndeltaT 1e-5;\n", "cd");
    const GenerateInput in = parseInput(gen, phys, &schemes, &control);
    EXPECT_TRUE(in.c0Given);
    EXPECT_DOUBLE_EQ(in.c0, 12);
    EXPECT_DOUBLE_EQ(in.hByDx, 2);
    EXPECT_EQ(in.format, io::WriteFormat::binary);
    EXPECT_EQ(in.precision, 8);
    EXPECT_DOUBLE_EQ(in.deltaT, 1e-5);
}

TEST(JumpGenerateInput, tankWithColumn) {
    const GenerateInput in = parse(R"(
type tank;
dx 0.001;
length 2.5;
depth 0.01;
column { length 0.5; depth 0.02; }
)");
    EXPECT_EQ(in.type, CaseType::tank);
    ASSERT_TRUE(in.tank.column.has_value());
    EXPECT_DOUBLE_EQ(in.tank.column->depth, 0.02);
    EXPECT_NEAR(in.tank.wallHeight, 0.03, 1e-15);
    EXPECT_NEAR(in.c0, 10 * std::sqrt(2 * 9.81 * 0.02), 1e-12);
}

TEST(JumpGenerateInput, errorsNameFileLineAndKeyword) {
    // dx on line 3 of the text (the raw string starts with a newline).
    EXPECT_NE(errorOf(replaced(fullJump, "dx 0.001;", "dx -0.001;"))
                  .find("system/jumpGenerateDict:3: dx:"),
              std::string::npos);
    EXPECT_NE(errorOf(replaced(fullJump, "dx 0.001;", "dx 0;")).find("dx"), std::string::npos);
    EXPECT_NE(errorOf(replaced(fullJump, "velocity 0.589", "velocity -0.5")).find("velocity"),
              std::string::npos);
    // h1 above the walls (at U1 = 1 m/s, Fr1 = 1.3: the inflow stays supercritical).
    EXPECT_NE(errorOf(replaced(fullJump, "depth 0.01; velocity 0.589;",
                               "depth 0.06; velocity 1.0;"))
                  .find("channel height"),
              std::string::npos);
    EXPECT_NE(errorOf(replaced(fullJump, "jumpPosition 0.7", "jumpPosition 1.5"))
                  .find("jumpPosition"),
              std::string::npos);
    EXPECT_NE(errorOf(replaced(fullJump, "length 1.4", "length -1")).find("length"),
              std::string::npos);
    EXPECT_NE(errorOf(std::string(fullJump) + "inflow { layers 0; }\n").find("layers"),
              std::string::npos);
    EXPECT_NE(errorOf(replaced(fullJump, "type channel", "type flume")).find("type"),
              std::string::npos);
    // Unknown keyword, with a suggestion.
    const std::string unknown = errorOf(replaced(fullJump, "jumpPosition", "jumpPositon"));
    EXPECT_NE(unknown.find("jumpPositon"), std::string::npos);
    EXPECT_NE(unknown.find("jumpPosition"), std::string::npos);
    // A tank key in a channel.
    EXPECT_NE(errorOf(std::string(fullJump) + "wallHeight 0.1;\n").find("wallHeight"),
              std::string::npos);
    // Gravity not along -y, and a missing rho0, name physicalProperties.
    EXPECT_NE(errorOf(fullJump, "rho0 1000;\ng (0 9.81);\n").find("constant/physicalProperties"),
              std::string::npos);
    EXPECT_NE(errorOf(fullJump, "g (0 -9.81);\n").find("rho0"), std::string::npos);
    // A depth too small for one lattice row.
    EXPECT_NE(errorOf(replaced(fullJump, "depth 0.01;", "depth 0.0004;")).find("depth"),
              std::string::npos);
    // Both c0 and soundSpeedFactor.
    EXPECT_NE(errorOf(std::string(fullJump) + "c0 10;\nsoundSpeedFactor 10;\n").find("c0"),
              std::string::npos);
    // A dx that would give billions of particles.
    EXPECT_NE(errorOf(replaced(fullJump, "dx 0.001;", "dx 1e-7;")).find("particles"),
              std::string::npos);
}

TEST(JumpGenerateInput, propertiesTextReadsBack) {
    const GenerateInput in = parse(fullJump);
    const ParticleSet ps = generate(in);
    const Dictionary props =
        Dictionary::parse(particlePropertiesText(in, ps), "constant/particleProperties");
    EXPECT_EQ(props.get<std::string>("type"), "channel");
    EXPECT_DOUBLE_EQ(props.get<double>("dx"), 0.001);
    EXPECT_DOUBLE_EQ(props.get<double>("c0"), in.c0); // shortest round-trip text
    EXPECT_EQ(props.get<int>("nWallLayers"), 4);
    const Dictionary& inflow = props.subDict("inflow");
    EXPECT_DOUBLE_EQ(inflow.get<double>("xStart"), -0.004);
    EXPECT_DOUBLE_EQ(inflow.get<double>("xEnd"), 0);
    EXPECT_DOUBLE_EQ(inflow.get<double>("velocity"), 0.589);
    const Dictionary& outflow = props.subDict("outflow");
    EXPECT_DOUBLE_EQ(outflow.get<double>("xStart"), 1.4);
    EXPECT_NEAR(outflow.get<double>("xEnd"), 1.404, 1e-12);
    const Dictionary& domain = props.subDict("domain");
    const Vector2 lo = domain.get<Vector2>("min");
    const Vector2 hi = domain.get<Vector2>("max");
    for (const Vector2& x : ps.position) {
        EXPECT_GT(x.x(), lo.x());
        EXPECT_GT(x.y(), lo.y());
        EXPECT_LT(x.x(), hi.x());
        EXPECT_LT(x.y(), hi.y());
    }
    EXPECT_GE(hi.y(), 3 * in.channel.downstream.depth);
    EXPECT_EQ(props.subDict("particles").get<Label>("total"), static_cast<Label>(ps.size()));
    EXPECT_NEAR(props.get<double>("BelangerDepth"), in.channel.downstream.depth, 1e-15);
}

TEST(JumpGenerateInput, summaryWarnsOnDepthMismatch) {
    const GenerateInput ok = parse(fullJump);
    EXPECT_EQ(summaryText(ok, generate(ok)).find("Warning"), std::string::npos);
    const GenerateInput bad = parse(replaced(fullJump, "velocity 0.268", "velocity 0.2"));
    const std::string s = summaryText(bad, generate(bad));
    EXPECT_NE(s.find("--> wcsph Warning :"), std::string::npos);
    EXPECT_NE(s.find("Fr1 = 1.88"), std::string::npos);
}

TEST(JumpGenerateCase, writesAndRefusesToOverwrite) {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("jumpGenerateCaseTest-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "constant");
    const GenerateInput in = parse(
        replaced(replaced(fullJump, "length 1.4", "length 0.05"), "jumpPosition 0.7",
                 "jumpPosition 0.02"));
    const ParticleSet ps = generate(in);
    writeCase(dir, in, ps, false);
    EXPECT_TRUE(fs::exists(dir / "0" / "particles" / "positions"));
    EXPECT_TRUE(fs::exists(dir / "0" / "uniform" / "time"));
    EXPECT_TRUE(fs::exists(dir / "constant" / "particleProperties"));
    const ParticleSet back = io::readParticles(dir / "0" / "particles");
    EXPECT_EQ(back.size(), ps.size());
    EXPECT_EQ(back.count(ParticleKind::inlet), ps.count(ParticleKind::inlet));
    try {
        writeCase(dir, in, ps, false);
        ADD_FAILURE() << "0/ overwritten without -overwrite";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("-overwrite"), std::string::npos);
    }
    EXPECT_NO_THROW(writeCase(dir, in, ps, true));
    const Dictionary t = Dictionary::read(dir / "0" / "uniform" / "time");
    EXPECT_DOUBLE_EQ(t.get<double>("value"), 0);
    EXPECT_GT(t.get<double>("deltaT"), 0);
    // Later time folders of the old set-up: -overwrite refuses naming them, -clean removes.
    fs::copy(dir / "0", dir / "0.01", fs::copy_options::recursive);
    fs::remove_all(dir / "0.01" / "uniform"); // its uniform/time would say 0
    fs::create_directories(dir / "failed.0.02");
    try {
        writeCase(dir, in, ps, true);
        ADD_FAILURE() << "-overwrite ignored the later time folders";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("later time folders 0.01 failed.0.02 of the old "
                                             "set-up are present"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(fs::exists(dir / "0.01"));
    EXPECT_THROW(writeCase(dir, in, ps, false, true), Error); // -clean needs -overwrite
    testing::internal::CaptureStdout();
    EXPECT_NO_THROW(writeCase(dir, in, ps, true, true));
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_NE(out.find("removed the time folders 0.01 failed.0.02"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir / "0.01"));
    EXPECT_FALSE(fs::exists(dir / "failed.0.02"));
    EXPECT_TRUE(fs::exists(dir / "0" / "particles" / "positions"));
    fs::remove_all(dir);
}

// ---- issue 13: counts in double, layer and physical ranges ----

namespace {
const char* smallTank = R"(
type tank;
dx 0.01;
length 0.1;
depth 0.05;
)";
} // namespace

TEST(JumpGenerateLimits, countsAreCheckedBeforeAnyIntegerConversion) {
    // 3e9 columns overflow an int: refused naming the length, not built as a 1 cm tank.
    const std::string longTank = replaced(smallTank, "length 0.1;", "length 3e7;");
    EXPECT_NE(errorOf(longTank).find("system/jumpGenerateDict:4: length: "), std::string::npos)
        << errorOf(longTank);
    EXPECT_NE(errorOf(longTank).find("more than the limit 5e+07 (check length)"),
              std::string::npos);
    // A depth of 1e300: the depth, not "holds no particle row".
    const std::string deep = replaced(smallTank, "depth 0.05;", "depth 1e300;");
    EXPECT_NE(errorOf(deep).find(":5: depth: "), std::string::npos) << errorOf(deep);
    // A tiny dx: dx, however small (a denormal included), with a finite text.
    for (const char* dx : {"1e-7", "1e-300", "4.9e-324"}) {
        const std::string tiny = replaced(smallTank, "dx 0.01;", std::string("dx ") + dx + ";");
        EXPECT_NE(errorOf(tiny).find(":3: dx: "), std::string::npos) << errorOf(tiny);
        EXPECT_NE(errorOf(tiny).find("(check dx)"), std::string::npos) << errorOf(tiny);
    }
    // A wall height of 1e300 names wallHeight.
    const std::string tall = std::string(smallTank) + "wallHeight 1e300;\n";
    EXPECT_NE(errorOf(tall).find("wallHeight: "), std::string::npos) << errorOf(tall);
    // A 1e12 m channel names its length (the jumpPosition check comes after).
    const std::string longChannel = replaced(fullJump, "length 1.4;", "length 1e12;");
    EXPECT_NE(errorOf(longChannel).find("length: "), std::string::npos) << errorOf(longChannel);
    // The channel height is checked against the cell grid.
    const std::string high = replaced(fullJump, "height 0.05;", "height 1e300;");
    EXPECT_NE(errorOf(high).find("height: 1e+300 m"), std::string::npos) << errorOf(high);
    EXPECT_NE(errorOf(high).find("cells, more than the limit 4e+08"), std::string::npos);
}

TEST(JumpGenerateLimits, layerCountsHaveARange) {
    for (const char* n : {"0", "21", "1000000", "2000000000"}) {
        const std::string g = std::string(smallTank) + "nWallLayers " + n + ";\n";
        EXPECT_NE(errorOf(g).find("nWallLayers: must be between 1 and 20"), std::string::npos)
            << errorOf(g);
        const std::string c = std::string(fullJump) + "inflow { layers " + n + "; }\n";
        EXPECT_NE(errorOf(c).find("layers: must be between 1 and 20"), std::string::npos)
            << errorOf(c);
    }
    EXPECT_EQ(errorOf(std::string(smallTank) + "nWallLayers 20;\n"), "");
}

TEST(JumpGenerateLimits, physicalRanges) {
    EXPECT_NE(errorOf(smallTank, "rho0 1e300;\ng (0 -9.81);\n")
                  .find("rho0: 1e+300 kg/m3 is outside the range 1 .. 100000 kg/m3"),
              std::string::npos);
    EXPECT_NE(errorOf(smallTank, "rho0 1e-300;\ng (0 -9.81);\n").find("rho0: "),
              std::string::npos);
    for (const char* g : {"(0 -1e300)", "(0 -1e-300)"}) {
        const std::string phys = std::string("rho0 1000;\ng ") + g + ";\n";
        EXPECT_NE(errorOf(smallTank, phys).find("m/s2 is outside the range 0.01 .. 1000 m/s2"),
                  std::string::npos)
            << errorOf(smallTank, phys);
    }
    EXPECT_NE(errorOf(smallTank, "rho0 1000;\ng (0 -9.81);\nnu 1e300;\n")
                  .find("nu: 1e+300 m2/s is outside the range 0 .. 1 m2/s"),
              std::string::npos);
    for (const char* f : {"1e300", "1e-300", "0.5"}) {
        const std::string g = std::string(smallTank) + "soundSpeedFactor " + f + ";\n";
        EXPECT_NE(errorOf(g).find("soundSpeedFactor: must be between 1 and 100"),
                  std::string::npos)
            << errorOf(g);
    }
    for (const char* c : {"1e300", "1e-300", "0.5"}) {
        const std::string g = std::string(smallTank) + "c0 " + c + ";\n";
        EXPECT_NE(errorOf(g).find("c0: "), std::string::npos) << errorOf(g);
        EXPECT_NE(errorOf(g).find("is outside the range"), std::string::npos) << errorOf(g);
    }
    // Velocities: above 200 m/s refused; a tiny upstream velocity names the velocity (a
    // subcritical inflow), not the derived depth.
    const std::string fast = replaced(fullJump, "velocity 0.589;", "velocity 1e300;");
    EXPECT_NE(errorOf(fast).find("velocity: 1e+300 m/s is outside the range 0 .. 200 m/s"),
              std::string::npos)
        << errorOf(fast);
    const std::string slow = replaced(fullJump, "velocity 0.589;", "velocity 1e-300;");
    EXPECT_NE(errorOf(slow).find("velocity: U1 = 1e-300 m/s over the depth h1 = 0.01 m gives "
                                 "Fr1 = 3.19275e-300 <= 1"),
              std::string::npos)
        << errorOf(slow);
    const std::string down = replaced(fullJump, "velocity 0.268;", "velocity 1e300;");
    EXPECT_NE(errorOf(down).find("velocity: 1e+300 m/s is outside"), std::string::npos);
    // Laboratory to prototype scale is accepted.
    EXPECT_EQ(errorOf(replaced(replaced(replaced(smallTank, "length 0.1;", "length 1000;"),
                                        "dx 0.01;", "dx 1;"),
                               "depth 0.05;", "depth 5;"),
                      "rho0 13600;\ng (0 -1.62);\nnu 0.01;\n"),
              "");
}

TEST(JumpGenerateLimits, nonFiniteStateIsNeverWritten) {
    ParticleSet ps = generate(parse(smallTank));
    EXPECT_NO_THROW(checkFinite(ps));
    ps.rho[3] = std::numeric_limits<double>::infinity();
    try {
        checkFinite(ps);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("density of particle 3"), std::string::npos)
            << e.what();
    }
}

TEST(JumpGenerateLimits, latticeCountsRefuseBeyondTheLimit) {
    EXPECT_THROW(generation::latticeColumns(3e7, 0.01), Error);
    EXPECT_THROW(generation::latticeRows(1e300, 0.01), Error);
    EXPECT_EQ(generation::latticeColumns(1e4, 0.01), 1000000);
}

// ---- the upstream state by the numbers engineers use (issue 11): depth plus exactly one of
// velocity, froude, discharge; a subcritical inflow refused; height optional ----

namespace {

/// fullJump's channel with the upstream block 'upstream' (one entry per line, from line 8)
/// and the downstream state from Belanger and continuity.
std::string channelWith(const std::string& upstream, bool height = true) {
    return std::string("\ntype channel;\ndx 0.002;\nlength 1.4;\n") +
           (height ? "height 0.05;\n" : "\n") + "jumpPosition 0.7;\nupstream\n{\n" + upstream +
           "}\ndownstream { }\n";
}

const double g = 9.81;

} // namespace

TEST(JumpGenerateUpstream, froudeGivesTheVelocity) {
    const GenerateInput in = parse(channelWith("depth 0.01;\nfroude 1.88;\n"));
    EXPECT_EQ(in.upstreamGiven, generation::UpstreamGiven::froude);
    EXPECT_DOUBLE_EQ(in.channel.upstream.velocity, 1.88 * std::sqrt(g * 0.01));
    const ChannelHydraulics hy = channelHydraulics(in);
    EXPECT_NEAR(hy.fr1, 1.88, 1e-14);
    // Belanger and continuity: the outlet holds the conjugate state exactly.
    EXPECT_NEAR(in.channel.downstream.depth, 0.005 * (std::sqrt(1 + 8 * 1.88 * 1.88) - 1), 1e-15);
    EXPECT_NEAR(hy.relativeDifference, 0, 1e-14);
    // What the solver and jumpSample read carries the derived U1.
    const Dictionary props =
        Dictionary::parse(particlePropertiesText(in, generate(in)), "constant/particleProperties");
    EXPECT_DOUBLE_EQ(props.subDict("inflow").get<double>("velocity"),
                     in.channel.upstream.velocity);
    EXPECT_DOUBLE_EQ(props.subDict("upstream").get<double>("velocity"),
                     in.channel.upstream.velocity);
    EXPECT_NEAR(props.get<double>("Fr1"), 1.88, 1e-14);
    EXPECT_NE(summaryText(in, generate(in)).find("(from froude 1.88)"), std::string::npos);
}

TEST(JumpGenerateUpstream, dischargeGivesTheVelocity) {
    const GenerateInput in = parse(channelWith("depth 0.01;\ndischarge 0.00589;\n"));
    EXPECT_EQ(in.upstreamGiven, generation::UpstreamGiven::discharge);
    EXPECT_DOUBLE_EQ(in.channel.upstream.velocity, 0.00589 / 0.01);
    EXPECT_NEAR(in.channel.upstream.depth * in.channel.upstream.velocity, 0.00589, 1e-17);
    EXPECT_NE(summaryText(in, generate(in)).find("(from discharge 0.00589 m2/s)"),
              std::string::npos);
}

TEST(JumpGenerateUpstream, threeWaysGiveTheSameParticles) {
    const double u1 = 0.589;
    const GenerateInput byU = parse(channelWith("depth 0.01;\nvelocity 0.589;\n"));
    const GenerateInput byFr =
        parse(channelWith("depth 0.01;\nfroude " + formatNumber(u1 / std::sqrt(g * 0.01)) + ";\n"));
    const GenerateInput byQ = parse(channelWith("depth 0.01;\ndischarge 0.00589;\n"));
    const ParticleSet a = generate(byU);
    for (const GenerateInput* in : {&byFr, &byQ}) {
        const ParticleSet b = generate(*in);
        ASSERT_EQ(a.size(), b.size());
        EXPECT_NEAR(in->c0, byU.c0, 1e-12);
        EXPECT_NEAR(in->channel.downstream.depth, byU.channel.downstream.depth, 1e-15);
        double worst = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            worst = std::max({worst, (a.velocity[i] - b.velocity[i]).norm(),
                              std::abs(a.rho[i] - b.rho[i]) / 1000,
                              (a.position[i] - b.position[i]).norm()});
        }
        EXPECT_LT(worst, 1e-12);
    }
}

TEST(JumpGenerateUpstream, noneOrTwoOfTheSpeedsIsAnError) {
    // None: at the 'upstream' line (7).
    EXPECT_NE(errorOf(channelWith("depth 0.01;\n"))
                  .find("system/jumpGenerateDict:7: upstream: give the inflow speed with one of "
                        "velocity (U1 [m/s]), froude"),
              std::string::npos)
        << errorOf(channelWith("depth 0.01;\n"));
    // Two: at the later entry, naming the earlier one and its line.
    const std::string two = errorOf(channelWith("depth 0.01;\nvelocity 0.589;\nfroude 2;\n"));
    EXPECT_NE(two.find("system/jumpGenerateDict:11: froude: give only one of velocity, froude "
                       "and discharge: velocity is given too (line 10)"),
              std::string::npos)
        << two;
    const std::string reversed = errorOf(channelWith("depth 0.01;\ndischarge 0.006;\nvelocity 0.6;\n"));
    EXPECT_NE(reversed.find(":11: velocity: give only one of velocity, froude and discharge: "
                            "discharge is given too (line 10)"),
              std::string::npos)
        << reversed;
    EXPECT_NE(errorOf(channelWith("depth 0.01;\nfroude 2;\ndischarge 0.006;\nvelocity 0.6;\n"))
                  .find(":11: discharge: give only one"),
              std::string::npos);
    // A misspelt one is an unknown keyword, with the suggestion.
    EXPECT_NE(errorOf(channelWith("depth 0.01;\nfroud 2;\n")).find("did you mean 'froude'"),
              std::string::npos);
}

TEST(JumpGenerateUpstream, subcriticalInflowIsRefused) {
    // froude at or below 1: line 10, whatever the depth.
    for (const char* fr : {"1", "0.8"}) {
        const std::string e = errorOf(channelWith(std::string("depth 0.01;\nfroude ") + fr + ";\n"));
        EXPECT_NE(e.find(std::string("system/jumpGenerateDict:10: froude: must be greater than 1 "
                                     "(a supercritical inflow: no jump forms otherwise), found ") +
                         fr),
                  std::string::npos)
            << e;
    }
    EXPECT_NE(errorOf(channelWith("depth 0.01;\nfroude 0;\n"))
                  .find("froude: must be greater than 0, found 0"),
              std::string::npos);
    // velocity below sqrt(g h1) = 0.313 m/s.
    const std::string slow = errorOf(channelWith("depth 0.01;\nvelocity 0.3;\n"));
    EXPECT_NE(slow.find(":10: velocity: U1 = 0.3 m/s over the depth h1 = 0.01 m gives Fr1 = "
                        "0.957826 <= 1: the inflow is subcritical and no jump can form; give a "
                        "velocity above sqrt(g h1) = 0.313209 m/s"),
              std::string::npos)
        << slow;
    // discharge below h1 sqrt(g h1) = 0.00313 m2/s.
    const std::string q = errorOf(channelWith("depth 0.01;\ndischarge 0.003;\n"));
    EXPECT_NE(q.find(":10: discharge: q = 0.003 m2/s (U1 = 0.3 m/s) over the depth h1 = 0.01 m "
                     "gives Fr1 = 0.957826 <= 1"),
              std::string::npos)
        << q;
    EXPECT_NE(q.find("a discharge above h1 sqrt(g h1) = 0.00313209 m2/s"), std::string::npos);
    // Just supercritical is accepted.
    EXPECT_EQ(errorOf(channelWith("depth 0.01;\nfroude 1.01;\n")), "");
}

TEST(JumpGenerateUpstream, derivedVelocityHasTheVelocityRange) {
    const std::string fr = errorOf(channelWith("depth 0.01;\nfroude 1e300;\n"));
    EXPECT_NE(fr.find(":10: froude: gives the inflow velocity U1 = 3.13209e+299 m/s over the "
                      "depth 0.01 m, outside the range 0 .. 200 m/s"),
              std::string::npos)
        << fr;
    EXPECT_NE(errorOf(channelWith("depth 0.01;\ndischarge 1e300;\n"))
                  .find(":10: discharge: gives the inflow velocity U1 = 1e+302 m/s"),
              std::string::npos);
    EXPECT_NE(errorOf(channelWith("depth 0.01;\ndischarge -0.01;\n"))
                  .find(":10: discharge: must be greater than 0, found -0.01"),
              std::string::npos);
}

TEST(JumpGenerateUpstream, defaultHeightFromTheDeeperStateOrTheHead) {
    // Fr1 = 6: h2 = 8 h1 = 0.08 m; 3 h2 = 0.24 m above the head h1 (1 + Fr1^2 / 2) = 0.19 m.
    const GenerateInput six = parse(channelWith("depth 0.01;\nfroude 6;\n", false));
    EXPECT_FALSE(six.heightGiven);
    EXPECT_NEAR(six.channel.downstream.depth, 0.08, 1e-15);
    EXPECT_NEAR(six.channelHeight, 0.24, 1e-12);
    EXPECT_NEAR(generation::channelDomain(six.channel, six.channelHeight).max.y(), 0.24, 1e-12);
    EXPECT_NE(summaryText(six, generate(six)).find("height 0.24 m (default:"), std::string::npos);
    // Fr1 = 8: the head 33 h1 = 0.33 m is above 3 h2 = 0.3246 m; rounded up to dx = 2 mm.
    const GenerateInput eight = parse(channelWith("depth 0.01;\nfroude 8;\n", false));
    EXPECT_NEAR(eight.channelHeight, 0.33, 1e-12);
    // Both above every depth and the undular first-crest bound h1 Fr1^2 (Fr1 = 1.2).
    const GenerateInput undular = parse(channelWith("depth 0.01;\nfroude 1.2;\n", false));
    EXPECT_GT(undular.channelHeight, 0.01 * 1.2 * 1.2);
    EXPECT_GE(undular.channelHeight, 3 * undular.channel.downstream.depth);
    // A height given is kept, and a conjugate depth above it is refused with the hint.
    EXPECT_NEAR(parse(channelWith("depth 0.01;\nfroude 2;\n")).channelHeight, 0.05, 1e-15);
    const std::string low = errorOf(channelWith("depth 0.01;\nfroude 6;\n"));
    EXPECT_NE(low.find(":5: height: downstream depth 0.08 must be below the channel height 0.05 "
                       "(or leave height out"),
              std::string::npos)
        << low;
}

TEST(JumpGenerateUpstream, sweepRangeGeneratesWithoutWarnings) {
    for (double fr : {1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0}) {
        const GenerateInput in =
            parse(channelWith("depth 0.01;\nfroude " + formatNumber(fr) + ";\n", false));
        const ParticleSet ps = generate(in);
        EXPECT_EQ(summaryText(in, ps).find("Warning"), std::string::npos) << fr;
        const generation::Box box = generation::channelDomain(in.channel, in.channelHeight);
        for (const Vector2& x : ps.position) {
            ASSERT_LT(x.y(), box.max.y()) << fr;
        }
        // c0 = 10 (U1 + sqrt(g h1)): the upstream wave speed is the larger for every Fr1 here.
        EXPECT_NEAR(in.c0, 10 * (fr + 1) * std::sqrt(g * 0.01), 1e-12) << fr;
    }
}

// The inflow buffer holds whole rows: an upstream depth that is not a whole number of dx is
// imposed as rows dx, and the user is told by how much (h1 / dx = 7.5 ran 6.7 % deep).
TEST(JumpGenerateUpstream, depthOffTheLatticeIsWarned) {
    auto warned = [](const GenerateInput& in) {
        for (const std::string& w : in.warnings) {
            if (w.find("upstream depth") != std::string::npos) {
                return w;
            }
        }
        return std::string();
    };
    EXPECT_EQ(warned(parse(channelWith("depth 0.01;\nfroude 1.88;\n"))), "");
    const std::string w = warned(parse(channelWith("depth 0.011;\nfroude 1.88;\n")));
    EXPECT_NE(w.find("not a whole number of dx = 0.002"), std::string::npos) << w;
    EXPECT_NE(w.find("5 rows, 0.01 m (-9.09091 %)"), std::string::npos) << w;
}

// outflow { tailgate { } }: the default time scale is the long-wave crossing time of the
// subcritical reach, (L - jumpPosition) / sqrt(g h2); the target mass is the start's fluid
// mass; the particles are those of the case without it. Without it, particleProperties has
// no tailgate.
TEST(JumpGenerateInput, tailgateWritesItsTimeScaleAndTheFluidMass) {
    const std::string coarse = replaced(fullJump, "dx 0.001;", "dx 0.002;");
    const GenerateInput plain = parse(coarse);
    EXPECT_FALSE(plain.tailgate);
    const ParticleSet ps0 = generate(plain);
    EXPECT_FALSE(Dictionary::parse(particlePropertiesText(plain, ps0), "pp")
                     .subDict("outflow")
                     .found("tailgate"));

    const GenerateInput in = parse(coarse + "outflow { tailgate { } }\n");
    ASSERT_TRUE(in.tailgate);
    const double h2 = in.channel.downstream.depth;
    EXPECT_NEAR(in.channel.tailgateTimeScale, (1.4 - 0.7) / std::sqrt(9.81 * h2), 1e-12);
    const ParticleSet ps = generate(in);
    EXPECT_EQ(ps.position, ps0.position);
    double mass = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        mass += ps.kind[i] == ParticleKind::fluid ? ps.mass[i] : 0.0;
    }
    const Dictionary tg = Dictionary::parse(particlePropertiesText(in, ps), "pp")
                              .subDict("outflow")
                              .subDict("tailgate");
    EXPECT_NEAR(tg.get<double>("fluidMass"), mass, 1e-12 * mass);
    EXPECT_DOUBLE_EQ(tg.get<double>("timeScale"), in.channel.tailgateTimeScale);

    const GenerateInput given = parse(coarse + "outflow { tailgate { timeScale 2.5; } }\n");
    EXPECT_DOUBLE_EQ(given.channel.tailgateTimeScale, 2.5);
    EXPECT_NE(errorOf(coarse + "outflow { tailgate { timeScale 0; } }\n")
                  .find("timeScale: must be greater than 0"),
              std::string::npos);
    EXPECT_NE(errorOf(coarse + "outflow { tailgate on; }\n").find("tailgate: must be a dictionary"),
              std::string::npos);
}
