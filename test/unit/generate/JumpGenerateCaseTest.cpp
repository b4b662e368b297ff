/// Unit tests of jumpGenerate's dictionary handling: defaults, derived states, c0, validation
/// errors with file:line:keyword, and the particleProperties it writes read back.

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

namespace {

const char* physical = "rho0 1000;\ng (0 -9.81 0);\nnu 1e-06;\n";

const char* fullJump = R"(
type channel;
dx 0.001;
length 1.4;
height 0.05;
jumpPosition 0.7;
upstream { depth 0.01; velocity 0.589; }
downstream { velocity 0.268; }
)";

GenerateInput parse(const std::string& gen, const std::string& phys = physical) {
    return parseInput(Dictionary::parse(gen, "system/jumpGenerateDict"),
                      Dictionary::parse(phys, "constant/physicalProperties"), nullptr, nullptr);
}

/// The message of the InputError thrown by parsing 'gen' (empty when none).
std::string errorOf(const std::string& gen, const std::string& phys = physical) {
    try {
        parse(gen, phys);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto pos = s.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return s.replace(pos, from.size(), to);
}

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
    const Dictionary phys = Dictionary::parse(physical, "phys");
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
    EXPECT_NE(errorOf(replaced(fullJump, "depth 0.01;", "depth 0.06;")).find("channel height"),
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
    // Velocities: above 200 m/s refused; a tiny upstream velocity names the velocity, not
    // the derived depth.
    const std::string fast = replaced(fullJump, "velocity 0.589;", "velocity 1e300;");
    EXPECT_NE(errorOf(fast).find("velocity: 1e+300 m/s is outside the range 0 .. 200 m/s"),
              std::string::npos)
        << errorOf(fast);
    const std::string slow = replaced(fullJump, "velocity 0.589;", "velocity 1e-300;");
    EXPECT_NE(errorOf(slow).find("velocity: 1e-300 m/s over the depth"), std::string::npos)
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
