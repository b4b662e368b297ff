/// jumpSample's case handling on synthetic cases written to a temporary folder: settings
/// and their errors, the averaging window, the outputs, and the report's targets (a jump that
/// passes, a drowned one, lost particles, a tank at rest and a moving one, a dam break).

#include "JumpSampleCase.hpp"
#include "Plots.hpp"
#include "SampleSettings.hpp"
#include "SyntheticParticles.hpp"

#include "core/Error.hpp"
#include "io/fields/ParticleFields.hpp"
#include "sampling/Hydraulics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>

#include <unistd.h>

using namespace wcsph;
using namespace wcsph::jumpSample;
namespace fs = std::filesystem;
using io::Dictionary;

namespace {

constexpr Scalar g = 9.81;

const char* channelProps = R"(
type channel; dx 0.002; rho0 1000; c0 20; g (0 -9.81); nWallLayers 4;
length 1.4; jumpPosition 0.7;
domain { min (-0.016 -0.01); max (1.416 0.07); }
inflow { xStart -0.008; xEnd 0; depth 0.01; velocity 0.589; layers 4; }
outflow { xStart 1.4; xEnd 1.408; depth 0.022061; velocity 0.267; layers 4; }
upstream { depth 0.01; velocity 0.589; }
downstream { depth 0.022061; velocity 0.267; }
Fr1 1.88053; BelangerDepth 0.0220605; continuityDepth 0.0220599;
)";

const char* tankProps = R"(
type tank; dx 0.005; rho0 1000; c0 10; g (0 -9.81); nWallLayers 4;
length 0.2; depth 0.1; wallHeight 0.15;
domain { min (-0.025 -0.025); max (0.225 0.16); }
)";

const char* damProps = R"(
type tank; dx 0.002; rho0 1000; c0 10; g (0 -9.81); nWallLayers 4;
length 2.5; depth 0.01; wallHeight 0.03;
column { length 0.5; depth 0.02; }
domain { min (-0.01 -0.01); max (2.51 0.06); }
)";

SampleSettings parse(const std::string& dict, const std::string& props) {
    return parseSettings(Dictionary::parse(dict, "system/jumpSampleDict"),
                         Dictionary::parse(props, "constant/particleProperties"));
}

std::string errorOf(const std::string& dict, const std::string& props) {
    try {
        parse(dict, props);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// A temporary case folder, removed at the end of the test.
class TempCase {
public:
    explicit TempCase(const std::string& name)
        : dir_(fs::temp_directory_path() /
               ("jumpSampleTest-" + name + "-" + std::to_string(getpid()))) {
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "system");
        fs::create_directories(dir_ / "constant");
    }
    ~TempCase() { fs::remove_all(dir_); }
    const fs::path& dir() const { return dir_; }

    void write(const std::string& file, const std::string& text) const {
        fs::create_directories((dir_ / file).parent_path());
        std::ofstream(dir_ / file) << text;
    }
    void writeTime(const std::string& name, const ParticleSet& ps) const {
        io::FieldWriteOptions opt;
        opt.precision = 12;
        opt.location = name + "/particles";
        io::writeParticles(dir_ / name / "particles", ps, opt);
        times_.emplace_back(std::stod(name), name);
    }
    RunOptions options() const {
        RunOptions o;
        o.caseDir = dir_;
        o.times = times_;
        o.plots = false;
        return o;
    }

private:
    fs::path dir_;
    mutable std::vector<std::pair<Scalar, std::string>> times_;
};

/// A lattice jump: h1 = 10 mm at U1 for x < xToe, 22 mm (11 rows of 2 mm) at q / 0.022 after.
ParticleSet latticeJump(Scalar xToe) {
    const Scalar q = 0.01 * 0.589;
    return test::latticeColumn(
        0, 1.4, 0.002, [xToe](Scalar x) { return x < xToe ? 0.01 : 0.022; },
        [xToe, q](Scalar x) { return x < xToe ? 0.589 : q / 0.022; });
}

RunResult runQuiet(const SampleSettings& s, const RunOptions& o) {
    std::ostringstream log;
    return run(s, o, log);
}

/// The keys of reportValues.dat that the Froude-sweep script reads (issue 11).
const char* const requiredKeys[] = {
    "caseName", "Fr1Imposed", "Fr1Measured", "h1Imposed", "h1Measured", "h2Belanger",
    "h2Measured", "h2Error", "h1Error", "toeMean", "toeOverL", "toeDriftOverU1", "qOutError",
    "rollerLengthLevel", "rollerLengthVelocity", "rollerLengthHager", "rollerLengthWangChanson",
    "jumpLength", "profileRmsHager", "headLossRatioMeasured", "headLossRatioExactMeasured",
    "headLossRatioExactBelanger", "regime", "toeRms", "toeFrequency", "surfaceFluctuation",
    "densityNoiseSubcritical", "densityNoiseRoller", "minBedDistanceDx", "h1VolumeDepth",
    "h2VolumeDepth", "h2VolumeError", "h2PressureDepth", "h2PressureError",
    "tailgateVelocityOverU2", "targetsPassed",
    "targetsTotal"};

/// reportValues.dat as a map; fails the test on a line that is not exactly "key value" or
/// on a key given twice.
std::map<std::string, std::string> readValues(const fs::path& file) {
    std::map<std::string, std::string> v;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string key, value, extra;
        ls >> key >> value;
        EXPECT_FALSE(key.empty() || value.empty() || (ls >> extra)) << "line: " << line;
        EXPECT_EQ(v.count(key), 0u) << "key twice: " << key;
        v[key] = value;
    }
    return v;
}

bool hasLine(const sampling::Report& r, const std::string& start) {
    for (const std::string& l : r.targetLines()) {
        if (l.rfind(start, 0) == 0) {
            return true;
        }
    }
    return false;
}

} // namespace

// ---- settings ----

TEST(JumpSampleSettings, defaultsFromParticleProperties) {
    const SampleSettings s = parse("", channelProps);
    EXPECT_EQ(s.type, ReportType::jump);
    EXPECT_DOUBLE_EQ(s.jump.h1, 0.01);
    EXPECT_DOUBLE_EQ(s.jump.U1, 0.589);
    EXPECT_DOUBLE_EQ(s.jump.h2, 0.0220605);
    EXPECT_FALSE(s.jump.undular); // Fr1 = 1.88
    EXPECT_NEAR(s.jump.upstream.from, 0.07, 1e-12);
    EXPECT_NEAR(s.jump.downstream.to, 1.33, 1e-12);
    EXPECT_NEAR(s.g, 9.81, 1e-12);
    EXPECT_NEAR(s.yMax, 0.07, 1e-12);
    EXPECT_EQ(s.sections.size(), 9u);
    EXPECT_EQ(s.averaging.mode, Averaging::Mode::lastFraction);
    EXPECT_DOUBLE_EQ(s.averaging.fraction, 0.25);
    EXPECT_EQ(parse("", tankProps).type, ReportType::tank);
    EXPECT_EQ(parse("", tankProps).averaging.mode, Averaging::Mode::lastTime);
    const SampleSettings d = parse("", damProps);
    EXPECT_EQ(d.type, ReportType::damBreak);
    EXPECT_DOUBLE_EQ(d.damBreak.h0, 0.02);
    EXPECT_DOUBLE_EQ(d.damBreak.h1, 0.01);
    EXPECT_DOUBLE_EQ(d.damBreak.x0, 0.5);
    // The bore height from 12.5 h0 to 2.5 h0 behind the front, the front smoothed over h1.
    EXPECT_NEAR(d.damBreak.behindFrom, 0.25, 1e-12);
    EXPECT_NEAR(d.damBreak.behindTo, 0.05, 1e-12);
    EXPECT_NEAR(d.damBreak.smoothing, 0.01, 1e-12);
    EXPECT_NEAR(parse("damBreak { h0 0.04; }", damProps).damBreak.behindFrom, 0.5, 1e-12);
}

TEST(JumpSampleSettings, rangesDefaultFromTheCaseGeometry) {
    // The tutorial's flume: L = 1.4, jump at 0.7, h1 = 10 mm, h2 = 22.06 mm, dx = 2 mm.
    const SampleSettings t = parse("", channelProps);
    EXPECT_NEAR(t.jump.upstream.from, 0.07, 1e-12);        // 0.05 L
    EXPECT_NEAR(t.jump.upstream.to, 0.35, 1e-12);          // min(0.25 L, jumpPosition / 2)
    EXPECT_NEAR(t.jump.downstream.from, 1.05, 1e-12);      // max(0.75 L, 0.7 + 8 h2 = 0.876)
    EXPECT_NEAR(t.jump.downstream.to, 1.33, 1e-12);        // 0.95 L
    EXPECT_NEAR(t.inflowSection, 0.02, 1e-12);             // 10 dx
    EXPECT_NEAR(t.outflowSection, 1.38, 1e-12);            // L - 10 dx
    EXPECT_NEAR(t.sectionWidth, 0.02, 1e-12);              // 10 dx
    EXPECT_NEAR(t.jump.smoothing, 0.01, 1e-12);            // max(4 dx, h1)
    EXPECT_NEAR(t.jump.surfaceLayer, 0.004, 1e-12);        // 2 dx
    EXPECT_NEAR(t.jump.crestProminence, 0.25 * (0.0220605 - 0.01), 1e-12);
    EXPECT_NEAR(t.sections.front(), 0.14, 1e-12);          // L/10 .. 9L/10
    EXPECT_NEAR(t.sections.back(), 1.26, 1e-12);
    EXPECT_DOUBLE_EQ(t.jump.jumpLevel, 0.99);

    // A user's edit of jumpGenerateDict alone: h1 15 mm, Fr1 2.5, L 2.1 m, jump at 1.05 m,
    // dx 3 mm (doc/validation.md): every range follows.
    const std::string edited = R"(
type channel; dx 0.003; rho0 1000; c0 20; g (0 -9.81); nWallLayers 4;
length 2.1; jumpPosition 1.05;
domain { min (-0.024 -0.015); max (2.124 0.1); }
inflow { xStart -0.012; xEnd 0; depth 0.015; velocity 0.959; layers 4; }
outflow { xStart 2.1; xEnd 2.112; depth 0.0461; velocity 0.312; layers 4; }
BelangerDepth 0.0461;
)";
    const SampleSettings e = parse("", edited);
    EXPECT_NEAR(e.jump.upstream.from, 0.105, 1e-12);
    EXPECT_NEAR(e.jump.upstream.to, 0.525, 1e-12);
    EXPECT_NEAR(e.jump.downstream.from, 1.575, 1e-12);
    EXPECT_NEAR(e.jump.downstream.to, 1.995, 1e-12);
    EXPECT_NEAR(e.outflowSection, 2.07, 1e-12);
    EXPECT_NEAR(e.jump.smoothing, 0.015, 1e-12);
    EXPECT_NEAR(e.jump.surfaceLayer, 0.006, 1e-12);
    // A long jump (Fr1 = 6, h2 = 8 h1) in the 1.4 m flume: the downstream range starts 8 h2
    // past the jump, but keeps 0.1 L before 0.95 L (the report's NOTE flags the overlap).
    EXPECT_NEAR(defaultDownstream(1.4, 0.7, 0.05).from, 1.1, 1e-12);
    EXPECT_NEAR(defaultDownstream(1.4, 0.7, 0.08).from, 1.19, 1e-12);
    // A jump placed near the inlet: the upstream range ends half-way to it, 2 h1 at least.
    EXPECT_NEAR(defaultUpstream(1.4, 0.3, 0.01).to, 0.15, 1e-12);
    EXPECT_NEAR(defaultUpstream(1.4, 0.1, 0.01).to, 0.09, 1e-12);
    // Without jumpPosition (an older particleProperties): the middle of the flume.
    EXPECT_NEAR(parse("", std::string(channelProps).replace(
                              std::string(channelProps).find("jumpPosition 0.7;"), 17, ""))
                    .jump.jumpPosition,
                0.7, 1e-12);

    // Explicit values win.
    const SampleSettings x =
        parse("upstream { to 0.3; }\ndownstream { from 1.1; }\njump { surfaceLayer 0.002; }",
              channelProps);
    EXPECT_NEAR(x.jump.upstream.from, 0.07, 1e-12);
    EXPECT_NEAR(x.jump.upstream.to, 0.3, 1e-12);
    EXPECT_NEAR(x.jump.downstream.from, 1.1, 1e-12);
    EXPECT_NEAR(x.jump.downstream.to, 1.33, 1e-12);
    EXPECT_NEAR(x.jump.surfaceLayer, 0.002, 1e-12);
}

TEST(JumpSampleSettings, dictionaryKeys) {
    const SampleSettings s = parse(R"(
report jump;
sections (0.2 0.4 0.7);
averaging { startTime 12; endTime 16; }
upstream { from 0.05; to 0.3; }
downstream { from 1.1; to 1.35; }
profile { spacing 0.004; smoothing 0.02; }
discharge { inflow 0.03; outflow 1.3; width 0.01; }
jump { type undular; crestProminence 0.001; }
plots { fields (2 8 16); profiles 2; }
)",
                                   channelProps);
    EXPECT_EQ(s.sections.size(), 3u);
    EXPECT_EQ(s.averaging.mode, Averaging::Mode::interval);
    EXPECT_DOUBLE_EQ(s.averaging.startTime, 12);
    EXPECT_DOUBLE_EQ(s.jump.upstream.to, 0.3);
    EXPECT_DOUBLE_EQ(s.profileSpacing, 0.004);
    EXPECT_DOUBLE_EQ(s.jump.smoothing, 0.02);
    EXPECT_DOUBLE_EQ(s.inflowSection, 0.03);
    EXPECT_TRUE(s.jump.undular);
    EXPECT_DOUBLE_EQ(s.jump.crestProminence, 0.001);
    EXPECT_EQ(s.plots.fieldTimes.size(), 3u);
    EXPECT_EQ(s.plots.profiles, 2);
    EXPECT_FALSE(parse("plots no;", channelProps).plots.enabled);
}

TEST(JumpSampleSettings, errorsNameFileLineAndKeyword) {
    EXPECT_NE(errorOf("\nsection (0.2);", channelProps)
                  .find("system/jumpSampleDict:2: section: unknown keyword (did you mean "
                        "'sections'?)"),
              std::string::npos)
        << errorOf("\nsection (0.2);", channelProps);
    EXPECT_NE(errorOf("upstream { from 0.3; to 0.1; }", channelProps).find("to > from"),
              std::string::npos);
    EXPECT_NE(errorOf("averaging { lastFraction 0.25; startTime 2; }", channelProps)
                  .find("give one of"),
              std::string::npos);
    EXPECT_NE(errorOf("averaging { lastFraction 1.5; }", channelProps).find("lastFraction"),
              std::string::npos);
    EXPECT_NE(errorOf("report foo;", channelProps).find("report"), std::string::npos);
    EXPECT_NE(errorOf("report tank;", channelProps).find("needs a tank case"),
              std::string::npos);
    EXPECT_NE(errorOf("damBreak { h0 0.02; }", channelProps).find("belongs to"),
              std::string::npos);
    EXPECT_NE(errorOf("sections (0.2 1.5);", channelProps).find("outside the fluid domain"),
              std::string::npos);
    EXPECT_NE(errorOf("jump { tpye full; }", channelProps).find("did you mean 'type'"),
              std::string::npos);
    EXPECT_NE(errorOf("damBreak { h0 0.005; }", damProps).find("h0 > h1"), std::string::npos);
    // Issue 11's keys.
    EXPECT_NE(errorOf("\njump { surfaceLayer -0.002; }", channelProps)
                  .find("system/jumpSampleDict:2: surfaceLayer: must be positive, found -0.002"),
              std::string::npos)
        << errorOf("\njump { surfaceLayer -0.002; }", channelProps);
    EXPECT_NE(errorOf("jump { surfaceLayer 0.05; }", channelProps)
                  .find("surfaceLayer: 0.05 is deeper than Belanger's h2"),
              std::string::npos);
    EXPECT_NE(errorOf("\n\njump { jumpLevel 2; }", channelProps)
                  .find("system/jumpSampleDict:3: jumpLevel: must be between 0.5 and 1.5, found 2"),
              std::string::npos)
        << errorOf("\n\njump { jumpLevel 2; }", channelProps);
    EXPECT_NE(errorOf("jump { rollerLevel 0; }", channelProps)
                  .find("rollerLevel: must be between 0.5 and 1.5, found 0"),
              std::string::npos);
}

TEST(JumpSampleSettings, averagingWindow) {
    std::vector<Scalar> t;
    for (int k = 0; k <= 160; ++k) {
        t.push_back(0.1 * k);
    }
    Averaging a;
    a.fraction = 0.25;
    const auto w = windowIndices(a, t);
    EXPECT_EQ(w.size(), 41u);
    EXPECT_NEAR(t[w.front()], 12, 1e-9);
    a.mode = Averaging::Mode::interval;
    a.startTime = 2;
    a.endTime = 3;
    EXPECT_EQ(windowIndices(a, t).size(), 11u);
    a.mode = Averaging::Mode::lastTime;
    EXPECT_EQ(windowIndices(a, t), std::vector<std::size_t>{160});
    a.mode = Averaging::Mode::interval;
    a.startTime = 20;
    a.endTime = 30;
    EXPECT_THROW(windowIndices(a, t), InputError);
}

// ---- whole runs on synthetic cases ----

TEST(JumpSampleRun, latticeJumpPassesAndWritesItsFiles) {
    TempCase c("jump");
    c.write("constant/particleProperties", channelProps);
    const ParticleSet ps = latticeJump(0.7);
    c.writeTime("1", ps);
    c.writeTime("2", ps);
    const SampleSettings s =
        parse("sections (0.2 0.7 1.2);\naveraging { lastFraction 1; }", channelProps);
    const RunResult r = runQuiet(s, c.options());
    EXPECT_TRUE(r.report.allPassed()) << r.report.text();
    // Issue 4's six targets, then issue 11's bed distance, appended.
    EXPECT_EQ(r.report.checks(), 7u);
    EXPECT_EQ(r.report.targetLines().back().rfind(
                  "PASS  closest fluid particle to the bed above 0.25 dx", 0),
              0u)
        << r.report.text();
    const fs::path out = c.dir() / "postProcessing" / "jumpSample";
    for (const char* f : {"report.dat", "depthProbes.dat", "toe.dat", "1/surface.dat",
                          "2/surface.dat", "reportValues.dat", "meanSurface.dat",
                          "rollerProfile.dat"}) {
        EXPECT_TRUE(fs::exists(out / f)) << f;
    }
    std::ifstream probes(out / "depthProbes.dat");
    std::string line;
    std::getline(probes, line);
    EXPECT_EQ(line, "# Probe 0 (0.2)");
    std::getline(probes, line);
    std::getline(probes, line);
    std::getline(probes, line);
    EXPECT_EQ(line, "# Time h0 h1 h2");
    double t = 0, h0 = 0, h1 = 0, h2 = 0;
    probes >> t >> h0 >> h1 >> h2;
    EXPECT_EQ(t, 1);
    EXPECT_NEAR(h0, 0.01, 1e-4);
    EXPECT_NEAR(h2, 0.022, 1e-4);
    const std::string text = r.report.text();
    EXPECT_NE(text.find("resolution h1/dx"), std::string::npos);
    EXPECT_NE(text.find("PASS  downstream depth within 3% of Belanger h2"), std::string::npos);

    // reportValues.dat: every key the Froude-sweep script reads, once each, one word each.
    const std::map<std::string, std::string> v = readValues(out / "reportValues.dat");
    for (const char* key : requiredKeys) {
        EXPECT_EQ(v.count(key), 1u) << key;
    }
    EXPECT_EQ(v.at("caseName"), c.dir().filename().string());
    EXPECT_NEAR(std::stod(v.at("h2Measured")), 0.022, 1e-4);
    EXPECT_NEAR(std::stod(v.at("h1Measured")), 0.01, 1e-4);
    EXPECT_NEAR(std::stod(v.at("Fr1Imposed")), 1.88053, 1e-5);
    EXPECT_NEAR(std::stod(v.at("toeOverL")), 0.5, 0.01);
    EXPECT_NEAR(std::stod(v.at("minBedDistanceDx")), 0.5, 1e-9); // the lattice's first row
    // The volume depths of a lattice are its depths (its particles fill dx^2 each).
    EXPECT_NEAR(std::stod(v.at("h2VolumeDepth")), 0.022, 1e-4);
    EXPECT_NEAR(std::stod(v.at("h1VolumeDepth")), 0.01, 1e-4);
    // Its hydrostatic pressures (from the local depth) give the depth back as the pressure
    // depth: SUM p V over the rows is the midpoint rule of rho0 g h^2 / 2.
    EXPECT_NEAR(std::stod(v.at("h2PressureDepth")), 0.022, 1e-4);
    EXPECT_EQ(v.at("tailgateVelocityOverU2"), "nan"); // no uniform/buffers with one
    EXPECT_NEAR(std::stod(v.at("rollerLengthHager")), 0.01 * (-12 + 160 * std::tanh(1.88053 / 20)),
                1e-6);
    // A step with a forward surface velocity everywhere: no roller, no wave train.
    EXPECT_EQ(v.at("regime"), "none");
    EXPECT_EQ(v.at("rollerLengthLevel"), "nan");
    EXPECT_EQ(v.at("densityNoiseRoller"), "nan");
    EXPECT_EQ(v.at("targetsPassed"), "7");
    EXPECT_EQ(v.at("targetsTotal"), "7");
    // Two times only: too few for a toe frequency.
    EXPECT_EQ(v.at("toeFrequency"), "nan");
    EXPECT_LT(std::stod(v.at("densityNoiseSubcritical")), 0.01); // hydrostatic lattice
    EXPECT_EQ(text.find("NOTE:"), std::string::npos) << text;
}

TEST(JumpSampleRun, bedDistanceTargetFailsBelowAQuarterSpacing) {
    TempCase c("bed");
    c.write("constant/particleProperties", channelProps);
    const ParticleSet ps = latticeJump(0.7);
    c.writeTime("1", ps);
    ParticleSet low = ps;
    for (std::size_t j = 0; j < low.size(); ++j) {
        if (low.kind[j] == ParticleKind::fluid && std::abs(low.position[j].x() - 1.001) < 1e-6 &&
            low.position[j].y() < 0.002) {
            low.position[j].y() = 0.1 * 0.002; // 0.1 dx above the bed
        }
    }
    c.writeTime("2", low);
    c.writeTime("3", ps);
    const RunResult r =
        runQuiet(parse("averaging { lastFraction 1; }", channelProps), c.options());
    EXPECT_TRUE(hasLine(r.report, "FAIL  closest fluid particle to the bed above 0.25 dx"))
        << r.report.text();
    EXPECT_NE(r.report.text().find("closest fluid to the bed      0.1 "), std::string::npos)
        << r.report.text();
    const auto v = readValues(c.dir() / "postProcessing/jumpSample/reportValues.dat");
    EXPECT_NEAR(std::stod(v.at("minBedDistanceDx")), 0.1, 1e-9);
    EXPECT_EQ(v.at("minBedDistanceTime"), "2");
}

TEST(JumpSampleRun, notesWhenARangeHoldsTheJump) {
    TempCase c("notes");
    c.write("constant/particleProperties", channelProps);
    // Toe at 0.2 m: inside the default upstream range 0.07 .. 0.35 m.
    c.writeTime("1", latticeJump(0.2));
    const RunResult up = runQuiet(parse("", channelProps), c.options());
    EXPECT_NE(up.report.text().find("NOTE: the upstream range x = 0.07 .. 0.35 m reaches the toe"),
              std::string::npos)
        << up.report.text();
    EXPECT_EQ(up.report.text().find("NOTE: the downstream range"), std::string::npos);
    // Toe at 1.2 m: inside the default downstream range 1.05 .. 1.33 m.
    TempCase d("notes2");
    d.write("constant/particleProperties", channelProps);
    d.writeTime("1", latticeJump(1.2));
    const RunResult down = runQuiet(parse("", channelProps), d.options());
    EXPECT_NE(down.report.text().find("NOTE: the downstream range x = 1.05 .. 1.33 m overlaps the "
                                      "jump"),
              std::string::npos)
        << down.report.text();
    EXPECT_EQ(down.report.text().find("NOTE: the upstream range"), std::string::npos);
}

TEST(JumpSampleRun, drownedJumpAndLostParticlesFail) {
    TempCase c("drowned");
    c.write("constant/particleProperties", channelProps);
    c.writeTime("1", latticeJump(0.1));
    c.writeTime("2", latticeJump(0.1));
    c.write("2/uniform/buffers", "created 10; removed 4; backflow 3; massIn 0; massOut 0;\n");
    const RunResult r = runQuiet(parse("", channelProps), c.options());
    EXPECT_FALSE(r.report.allPassed());
    EXPECT_TRUE(hasLine(r.report, "FAIL  toe inside the middle half")) << r.report.text();
    EXPECT_TRUE(hasLine(r.report, "FAIL  upstream depth within 3% of h1")) << r.report.text();
    EXPECT_TRUE(hasLine(r.report, "FAIL  no particle lost")) << r.report.text();
    EXPECT_TRUE(hasLine(r.report, "PASS  downstream depth")) << r.report.text();
}

TEST(JumpSampleRun, tankAtRestPassesMovingTankFails) {
    TempCase c("tank");
    c.write("constant/particleProperties", tankProps);
    const ParticleSet still = test::latticeColumn(0, 0.2, 0.005, 0.1, 0.0);
    c.writeTime("0", still);
    ParticleSet moving = still;
    for (auto& u : moving.velocity) {
        u = {0.02 * std::sqrt(g * 0.1), 0};
    }
    c.writeTime("1", still);
    const SampleSettings s = parse("report tank;", tankProps);
    const RunResult r = runQuiet(s, c.options());
    EXPECT_TRUE(r.report.allPassed()) << r.report.text();
    EXPECT_EQ(r.report.checks(), 3u);
    EXPECT_TRUE(fs::exists(c.dir() / "postProcessing/jumpSample/tank.dat"));
    EXPECT_NE(r.report.text().find("extrapolated"), std::string::npos);

    c.writeTime("2", moving);
    const RunResult m = runQuiet(s, c.options());
    EXPECT_TRUE(hasLine(m.report, "FAIL  RMS velocity below 1%")) << m.report.text();
    EXPECT_TRUE(hasLine(m.report, "PASS  free surface within dx of H")) << m.report.text();
}

TEST(JumpSampleRun, damBreakAgainstStoker) {
    // Lattice rows of 2 mm hold a bore of 14 mm (7 rows) exactly, so choose the h0 whose
    // Stoker depth hm is 14 mm (bisection), and move the front at that solution's speed S.
    Scalar lo = 0.0141, hi = 0.05;
    for (int it = 0; it < 100; ++it) {
        const Scalar mid = 0.5 * (lo + hi);
        (sampling::stoker(mid, 0.01, g).hm < 0.014 ? lo : hi) = mid;
    }
    const Scalar h0 = 0.5 * (lo + hi);
    const auto st = sampling::stoker(h0, 0.01, g);
    ASSERT_NEAR(st.hm, 0.014, 1e-9);
    TempCase c("dam");
    c.write("constant/particleProperties", damProps);
    for (int k = 0; k <= 4; ++k) {
        const Scalar t = 1 + 0.25 * k;
        const Scalar front = 0.5 + st.S * t;
        const ParticleSet ps = test::latticeColumn(
            0, 2.5, 0.002, [front](Scalar x) { return x < front ? 0.014 : 0.01; },
            [](Scalar) { return 0.0; });
        std::ostringstream name;
        name << t;
        c.writeTime(name.str(), ps);
    }
    std::ostringstream dict;
    dict << std::setprecision(17) << "averaging { lastFraction 1; }\ndamBreak { h0 " << h0
         << "; }\n";
    const RunResult r = runQuiet(parse(dict.str(), damProps), c.options());
    EXPECT_TRUE(r.report.allPassed()) << r.report.text();
    EXPECT_EQ(r.report.checks(), 2u);
    EXPECT_TRUE(fs::exists(c.dir() / "postProcessing/jumpSample/front.dat"));
    // Against the case's own h0 = 0.02 (hm = 14.54 mm, S = 0.4183 m/s) both targets fail.
    const RunResult wrong = runQuiet(parse("averaging { lastFraction 1; }", damProps),
                                     c.options());
    EXPECT_TRUE(hasLine(wrong.report, "FAIL  bore speed within 3% of Stoker S"))
        << wrong.report.text();
    EXPECT_TRUE(hasLine(wrong.report, "FAIL  bore height within 3% of Stoker hm"))
        << wrong.report.text();
}

TEST(JumpSampleRun, plotsWithGnuplot) {
    if (!haveGnuplot()) {
        GTEST_SKIP() << "gnuplot not installed";
    }
    TempCase c("plots");
    c.write("constant/particleProperties", tankProps);
    c.writeTime("0", test::latticeColumn(0, 0.2, 0.005, 0.1, 0.0));
    RunOptions o = c.options();
    o.plots = true;
    const RunResult r = runQuiet(parse("report tank;", tankProps), o);
    const fs::path out = c.dir() / "postProcessing/jumpSample";
    EXPECT_EQ(r.pngs.size(), 3u);
    for (const char* f : {"surfaceProfile.png", "U_0.png", "rho_0.png", "plots.gp"}) {
        EXPECT_TRUE(fs::exists(out / f)) << f;
    }
    EXPECT_FALSE(fs::exists(out / "surfaceProfile.png.tmp"));
}

TEST(JumpSampleSettings, probeCountIsBounded) {
    for (const char* sp : {"1e-9", "1e-300"}) {
        const std::string e =
            errorOf(std::string("profile { spacing ") + sp + "; }", channelProps);
        EXPECT_NE(e.find("spacing: " + std::string(sp == std::string("1e-9") ? "1e-09" : sp)),
                  std::string::npos)
            << e;
        EXPECT_NE(e.find("probes, more than the limit 1e+06"), std::string::npos) << e;
    }
    EXPECT_NE(errorOf("profile { spacing 1e300; }", channelProps).find("is longer than the profile"),
              std::string::npos);
    EXPECT_NE(errorOf("profile { spacing 1e-5; }", channelProps).find("is below dx/100"),
              std::string::npos)
        << errorOf("profile { spacing 1e-5; }", channelProps);
    EXPECT_THROW(sampling::probePositions(0, 1, 1e-300), Error);
}
