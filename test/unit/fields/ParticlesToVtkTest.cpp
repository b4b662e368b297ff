/// End-to-end test of the particlesToVTK application on a small hand-made case.

#include "io/case/Time.hpp"
#include "io/case/TimeFolder.hpp"
#include "io/fields/ParticleFields.hpp"
#include "io/fields/VtkWriter.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace wcsph;
using namespace wcsph::io;

namespace {

class ParticlesToVtk : public testing::Test {
protected:
    void SetUp() override {
        case_ = fs::temp_directory_path() /
                ("wcsph-p2v-" + std::to_string(getpid()) + "-" +
                 testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(case_);
        fs::create_directories(case_ / "system");
        std::ofstream(case_ / "system" / "controlDict")
            << "endTime 1;\ndeltaT 0.05;\nwriteControl adjustableRunTime;\nwriteInterval 0.1;\n"
               "writeFormat binary;\n";
    }
    void TearDown() override { fs::remove_all(case_); }

    static ParticleSet particles(std::size_t n, double shift) {
        ParticleSet ps;
        for (std::size_t i = 0; i < n; ++i) {
            ps.add(Vector2(0.01 * i + shift, 0.02), Vector2(1, 0), 1000, 0, 0.1,
                   ParticleKind::fluid, static_cast<Label>(i));
        }
        return ps;
    }

    /// Run particlesToVTK with 'args' in the case; returns the exit status.
    int run(const std::string& args) const {
        const std::string cmd = std::string(PARTICLES_TO_VTK) + " -case '" + case_.string() +
                                "' " + args + " > '" + (case_ / "log").string() + "' 2>&1";
        const int rc = std::system(cmd.c_str());
        return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    }

    std::string log() const {
        std::ifstream is(case_ / "log");
        std::stringstream ss;
        ss << is.rdbuf();
        return ss.str();
    }

    /// 0/ (ascii, no uniform/time) and two written times with uniform/time.
    void makeTimes() {
        writeParticles(case_ / "0" / "particles", particles(10, 0), FieldWriteOptions{});
        Time t(case_, Dictionary::read(case_ / "system" / "controlDict"));
        for (int w = 0; w < 2; ++w) {
            while (!t.writeTime() || t.timeIndex() == 0) {
                t.advance(t.adjustDeltaT(0.03));
            }
            TimeFolder tf(case_, t.timeName());
            writeParticles(tf.path() / "particles", particles(10 + w, 0.1 * (w + 1)),
                           t.fieldOptions(t.timeName() + "/particles"));
            t.writeUniformTime(tf.path());
            tf.commit();
            t.advance(t.adjustDeltaT(0.03));
        }
    }

    fs::path case_;
};

} // namespace

TEST_F(ParticlesToVtk, WritesEveryTimeAndTheCollection) {
    makeTimes();
    ASSERT_EQ(run(""), 0) << log();
    EXPECT_NE(log().find("\nEnd\n"), std::string::npos) << log();
    // Files are named by the time index of uniform/time (0/ has none: index 0).
    EXPECT_TRUE(fs::exists(case_ / "VTK" / "particles_000000.vtp"));
    EXPECT_TRUE(fs::exists(case_ / "VTK" / "particles_000004.vtp")) << log(); // 0.03 x3 + 0.01
    PvdCollection pvd(case_ / "VTK" / "particles.pvd");
    ASSERT_EQ(pvd.dataSets().size(), 3u);
    EXPECT_EQ(pvd.dataSets()[0].time, 0.0);
    EXPECT_EQ(pvd.dataSets()[1].time, 0.1);
    EXPECT_EQ(pvd.dataSets()[2].time, 2 * 0.1);
    for (const auto& d : pvd.dataSets()) {
        EXPECT_TRUE(fs::exists(case_ / "VTK" / d.file)) << d.file;
    }

    // Again for the latest time only: the collection keeps the others, no duplicates.
    ASSERT_EQ(run("-latestTime"), 0) << log();
    EXPECT_EQ(PvdCollection(case_ / "VTK" / "particles.pvd").dataSets().size(), 3u);
    ASSERT_EQ(run("-time 0.1 -noZero"), 0) << log();
    EXPECT_EQ(PvdCollection(case_ / "VTK" / "particles.pvd").dataSets().size(), 3u);
}

TEST_F(ParticlesToVtk, Errors) {
    EXPECT_EQ(run("-bogus"), 1);
    EXPECT_NE(log().find("Invalid option: -bogus"), std::string::npos) << log();
    EXPECT_EQ(run(""), 1); // no time folders
    EXPECT_NE(log().find("no time folders selected"), std::string::npos) << log();
    makeTimes();
    // A broken field file names the file.
    std::ofstream(case_ / "0" / "particles" / "rho") << "garbage";
    EXPECT_EQ(run("-time 0"), 1);
    EXPECT_NE(log().find("0/particles/rho:1: missing FoamFile header"), std::string::npos)
        << log();
    EXPECT_FALSE(fs::exists(case_ / "VTK")); // nothing written into the case
}

TEST_F(ParticlesToVtk, ParaViewReadsTheFiles) {
    // Optional: only where ParaView's Python is installed (apt-get install python3-paraview).
    if (std::system("command -v pvpython > /dev/null 2>&1") != 0) {
        GTEST_SKIP() << "pvpython not installed";
    }
    makeTimes();
    ASSERT_EQ(run(""), 0) << log();
    std::ofstream(case_ / "check.py")
        << "import sys\n"
           "from paraview.simple import OpenDataFile, UpdatePipeline\n"
           "r = OpenDataFile(sys.argv[1])\n"
           "print('reader', r.GetXMLName())\n"
           "print('times', ' '.join('%g' % t for t in r.TimestepValues))\n"
           "UpdatePipeline(time=r.TimestepValues[-1], proxy=r)\n"
           "i = r.GetDataInformation()\n"
           "print('points', i.GetNumberOfPoints(), 'cells', i.GetNumberOfCells())\n"
           "print('arrays', ' '.join(sorted(r.PointData.keys())))\n"
           "print('x', '%g %g' % r.GetDataInformation().GetBounds()[0:2])\n";
    const std::string cmd = "pvpython '" + (case_ / "check.py").string() + "' '" +
                            (case_ / "VTK" / "particles.pvd").string() + "' > '" +
                            (case_ / "pv.log").string() + "' 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream is(case_ / "pv.log");
    std::stringstream ss;
    ss << is.rdbuf();
    const std::string out = ss.str();
    EXPECT_NE(out.find("reader PVDReader"), std::string::npos) << out;
    EXPECT_NE(out.find("times 0 0.1 0.2"), std::string::npos) << out;
    EXPECT_NE(out.find("points 11 cells 11"), std::string::npos) << out; // one vertex each
    EXPECT_NE(out.find("arrays U id kind mass p rho"), std::string::npos) << out;
    EXPECT_NE(out.find("x 0.2 0.3"), std::string::npos) << out;
}
