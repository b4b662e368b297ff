#include "io/case/Time.hpp"

#include "core/Error.hpp"
#include "io/case/TimeFolder.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>

namespace fs = std::filesystem;
using namespace wcsph;
using namespace wcsph::io;

namespace {

class TimeTest : public testing::Test {
protected:
    void SetUp() override {
        case_ = fs::temp_directory_path() /
                ("wcsph-time-" + std::to_string(getpid()) + "-" +
                 testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(case_);
        fs::create_directories(case_ / "system");
        fs::create_directories(case_ / "0");
    }
    void TearDown() override { fs::remove_all(case_); }

    /// Write system/controlDict from 'entries' (after a FoamFile header of 9 lines, so
    /// the first entry is on line 10) and read it.
    Dictionary control(const std::string& entries) const {
        const fs::path file = case_ / "system" / "controlDict";
        std::ofstream(file) << "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                               "    class dictionary;\n    object controlDict;\n}\n"
                               "// * * * //\n\n"
                            << entries;
        return Dictionary::read(file);
    }

    /// A valid controlDict: the defaults below with 'over' replacing or adding entries
    /// (added ones follow, in order, from line 16 on).
    static std::string basic(std::vector<std::pair<std::string, std::string>> over = {}) {
        std::vector<std::pair<std::string, std::string>> entries = {
            {"startFrom", "startTime"},      {"startTime", "0"},      {"endTime", "1"},
            {"deltaT", "0.001"}, {"writeControl", "adjustableRunTime"}, {"writeInterval", "0.1"}};
        for (const auto& [k, v] : over) {
            const auto it = std::find_if(entries.begin(), entries.end(),
                                         [&](const auto& e) { return e.first == k; });
            if (it != entries.end()) {
                it->second = v;
            } else {
                entries.emplace_back(k, v);
            }
        }
        std::string s;
        for (const auto& [k, v] : entries) {
            s += k + " " + v + (v.back() == '}' ? "\n" : ";\n");
        }
        return s;
    }

    template <class F>
    static std::string errorOf(F fn) {
        try {
            fn();
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }

    fs::path case_;
};

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof(double)) == 0;
}

} // namespace

TEST_F(TimeTest, AdjustableRunTimeHitsWriteTimesExactly) {
    Time t(case_, control("startTime 0;\nendTime 2;\ndeltaT 0.001;\n"
                          "writeControl adjustableRunTime;\nwriteInterval 0.1;\n"));
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> dist(1e-3, 3.7e-2);
    std::vector<double> writes;
    std::vector<std::string> names;
    long steps = 0;
    while (t.running()) {
        const double dtStable = dist(rng);
        const double dt = t.adjustDeltaT(dtStable);
        ASSERT_GT(dt, 0);
        ASSERT_LE(dt, dtStable);
        t.advance(dt);
        ++steps;
        if (t.writeTime()) {
            writes.push_back(t.value());
            names.push_back(t.timeName());
        }
        ASSERT_LT(steps, 100000);
    }
    ASSERT_EQ(writes.size(), 20u);
    for (int k = 1; k <= 20; ++k) {
        // k * writeInterval from the integer k, bit for bit (no accumulated round-off).
        EXPECT_TRUE(sameBits(writes[k - 1], k * 0.1)) << k << " " << writes[k - 1];
        std::ostringstream os;
        os << k * 0.1;
        EXPECT_EQ(names[k - 1], os.str());
    }
    EXPECT_EQ(t.value(), 2.0);
    EXPECT_EQ(t.timeIndex(), steps);
    EXPECT_EQ(names[2], "0.3");
    EXPECT_EQ(names[19], "2");
}

TEST_F(TimeTest, SliverRule) {
    Time t(case_, control("startTime 0;\nendTime 10;\ndeltaT 0.45;\n"
                          "writeControl adjustable;\nwriteInterval 1;\n"));
    EXPECT_DOUBLE_EQ(t.adjustDeltaT(0.45), 0.45); // r = 1 >= 1.5 dt
    t.advance(0.45);
    // r = 0.55 < 1.5 * 0.45 but > 0.45: two halves instead of 0.45 + a 0.1 sliver
    EXPECT_DOUBLE_EQ(t.adjustDeltaT(0.45), 0.275);
    t.advance(t.adjustDeltaT(0.45));
    EXPECT_FALSE(t.writeTime());
    EXPECT_DOUBLE_EQ(t.adjustDeltaT(0.45), 0.275); // the rest, clipped
    t.advance(t.adjustDeltaT(0.45));
    EXPECT_TRUE(t.writeTime());
    EXPECT_EQ(t.value(), 1.0);
    EXPECT_EQ(t.timeName(), "1");
    EXPECT_DOUBLE_EQ(t.adjustDeltaT(0.6), 0.6); // r = 1 >= 1.5 * 0.6
    EXPECT_DOUBLE_EQ(t.adjustDeltaT(0.7), 0.5); // r = 1 < 1.5 * 0.7: halves
    EXPECT_DOUBLE_EQ(t.adjustDeltaT(2.0), 1.0); // clipped to the write time
    EXPECT_DOUBLE_EQ(t.adjustDeltaT(0.1), 0.1);
}

TEST_F(TimeTest, EndTimeIsHitAndWrittenWithAnyWriteControl) {
    Time t(case_, control("startTime 0;\nendTime 0.25;\ndeltaT 0.1;\nwriteControl runTime;\n"
                          "writeInterval 1;\nadjustTimeStep no;\n"));
    int writes = 0;
    while (t.running()) {
        t.advance(t.adjustDeltaT(123.0)); // adjustTimeStep off: the controlDict deltaT
        writes += t.writeTime() ? 1 : 0;
    }
    EXPECT_EQ(t.value(), 0.25);
    EXPECT_EQ(writes, 1);
    EXPECT_EQ(t.timeIndex(), 3); // 0.1, 0.2, then 0.25 (clipped to endTime)
}

TEST_F(TimeTest, RunTimeWritesOnCrossingWithoutClipping) {
    Time t(case_, control("startTime 0;\nendTime 1;\ndeltaT 0.03;\nwriteControl runTime;\n"
                          "writeInterval 0.1;\n"));
    std::vector<double> writes;
    while (t.running()) {
        t.advance(t.adjustDeltaT(0.03));
        if (t.writeTime()) {
            writes.push_back(t.value());
        }
    }
    ASSERT_EQ(writes.size(), 10u);
    EXPECT_NEAR(writes[0], 0.12, 1e-12); // first step past 0.1
    EXPECT_EQ(writes.back(), 1.0);
}

TEST_F(TimeTest, TimeStepControl) {
    Time t(case_, control("startTime 0;\nendTime 1;\ndeltaT 0.1;\nwriteControl timeStep;\n"
                          "writeInterval 3;\n"));
    std::vector<Label> writes;
    while (t.running()) {
        t.advance(t.adjustDeltaT(0.1));
        if (t.writeTime()) {
            writes.push_back(t.timeIndex());
        }
    }
    EXPECT_EQ(writes, (std::vector<Label>{3, 6, 9, 10})); // and endTime
    EXPECT_EQ(t.value(), 1.0);
    EXPECT_NE(errorOf([&] {
                  Time(case_, control("endTime 1;\ndeltaT 0.1;\nwriteControl timeStep;\n"
                                      "writeInterval 2.5;\n"));
              }).find("controlDict:13: writeInterval: with writeControl timeStep"),
              std::string::npos);
}

TEST_F(TimeTest, TimeNames) {
    Time t(case_, control(basic()));
    EXPECT_EQ(t.nameOf(0.05), "0.05");
    EXPECT_EQ(t.nameOf(0.1), "0.1");
    EXPECT_EQ(t.nameOf(1e-05), "1e-05");
    EXPECT_EQ(t.nameOf(10), "10");
    EXPECT_EQ(t.nameOf(0), "0");
    EXPECT_EQ(t.nameOf(-0.0), "0");
    EXPECT_EQ(t.nameOf(0.1 + 0.2), "0.3");
    EXPECT_EQ(t.nameOf(1.0 / 3.0), "0.333333");
    EXPECT_EQ(t.timeName(), "0");
    Time f(case_, control(basic({{"timeFormat", "fixed"}, {"timePrecision", "3"}})));
    EXPECT_EQ(f.nameOf(0.05), "0.050");
    Time s(case_, control(basic({{"timeFormat", "scientific"}, {"timePrecision", "2"}})));
    EXPECT_EQ(s.nameOf(0.05), "5.00e-02");
}

TEST_F(TimeTest, TimePrecisionGrowsWhenNamesWouldCollide) {
    Time t(case_, control("endTime 1;\ndeltaT 1e-7;\nwriteControl timeStep;\nwriteInterval 1;\n"
                          "timePrecision 3;\n"));
    t.advance(0.5);
    EXPECT_EQ(t.timeName(), "0.5");
    t.advance(1e-4); // 0.5001 with 3 digits would be "0.5" again
    EXPECT_TRUE(t.writeTime());
    EXPECT_EQ(t.timeName(), "0.5001");
    EXPECT_EQ(t.timePrecision(), 4);
}

TEST_F(TimeTest, StartFolderSelection) {
    for (const char* d : {"0.5", "1", "constant", ".1.5.tmp-1", "failed.2", "2abc"}) {
        fs::create_directories(case_ / d);
    }
    std::ofstream(case_ / "3") << "a file, not a folder";
    const auto times = Time::listTimes(case_);
    ASSERT_EQ(times.size(), 3u);
    EXPECT_EQ(times[0].second, "0");
    EXPECT_EQ(times[1].second, "0.5");
    EXPECT_EQ(times[2].second, "1");

    EXPECT_EQ(
        Time(case_, control(basic({{"endTime", "2"}, {"startFrom", "latestTime"}}))).startName(),
        "1");
    EXPECT_EQ(Time(case_, control(basic({{"endTime", "2"}})), true).startName(), "1");
    EXPECT_EQ(Time(case_, control(basic({{"startFrom", "firstTime"}}))).startName(), "0");
    const Time half(case_, control("startFrom startTime;\nstartTime 0.5;\nendTime 2;\n"
                                   "deltaT 0.01;\nwriteInterval 0.1;\n"));
    EXPECT_EQ(half.startName(), "0.5");
    EXPECT_EQ(half.value(), 0.5);
    EXPECT_EQ(half.timeIndex(), 0);
    EXPECT_EQ(half.deltaT(), 0.01);
    EXPECT_EQ(half.startPath(), case_ / "0.5");
}

TEST_F(TimeTest, MissingStartFolder) {
    const std::string e = errorOf([&] {
        Time(case_, control("startFrom startTime;\nstartTime 0.5;\nendTime 2;\ndeltaT 0.1;\n"
                            "writeInterval 0.1;\n"));
    });
    EXPECT_NE(e.find("controlDict:11: startTime: no time folder '0.5' in case " +
                     case_.string()),
              std::string::npos)
        << e;
    fs::remove_all(case_ / "0");
    const std::string e2 =
        errorOf([&] { Time(case_, control(basic({{"startFrom", "latestTime"}}))); });
    EXPECT_NE(e2.find("startFrom: no time folder in case"), std::string::npos) << e2;
}

TEST_F(TimeTest, UniformTimeRoundTripIsExact) {
    Time t(case_, control(basic({{"endTime", "5"}})));
    t.advance(0.1);
    t.advance(0.2); // value 0.30000000000000004, deltaT 0.2, deltaT0 0.1
    t.advance(1.0 / 3.0);
    const TimeState written = t.state();
    fs::create_directories(case_ / "x");
    t.writeUniformTime(case_ / "x");
    TimeState back;
    ASSERT_TRUE(Time::readUniformTime(case_ / "x", back));
    EXPECT_TRUE(sameBits(back.value, written.value));
    EXPECT_TRUE(sameBits(back.deltaT, written.deltaT));
    EXPECT_TRUE(sameBits(back.deltaT0, written.deltaT0));
    EXPECT_EQ(back.index, 3);
    EXPECT_EQ(back.name, t.timeName());

    std::ifstream is(case_ / "x" / "uniform" / "time");
    std::stringstream ss;
    ss << is.rdbuf();
    EXPECT_NE(ss.str().find("class       dictionary;"), std::string::npos) << ss.str();
    EXPECT_NE(ss.str().find("object      time;"), std::string::npos) << ss.str();
    std::ostringstream value;
    value << "value           " << std::setprecision(17) << written.value << ";\n";
    EXPECT_NE(ss.str().find(value.str()), std::string::npos) << ss.str();
    TimeState none;
    EXPECT_FALSE(Time::readUniformTime(case_ / "0", none));
}

TEST_F(TimeTest, RestartContinuesExactly) {
    // Run 0 -> 0.5 writing every 0.2 with awkward steps, then restart from the latest folder.
    Time t(case_, control(basic({{"endTime", "0.5"}, {"writeInterval", "0.2"}})));
    while (t.running()) {
        t.advance(t.adjustDeltaT(0.0701));
        if (t.writeTime()) {
            TimeFolder tf(case_, t.timeName());
            t.writeUniformTime(tf.path());
            tf.commit();
        }
    }
    const TimeState end = t.state();
    Time r(case_, control(basic(
                      {{"endTime", "1"}, {"writeInterval", "0.2"}, {"startFrom", "latestTime"}})));
    EXPECT_EQ(r.startName(), "0.5");
    EXPECT_TRUE(sameBits(r.value(), end.value));
    EXPECT_EQ(r.timeIndex(), end.index);
    EXPECT_TRUE(sameBits(r.deltaT(), end.deltaT));
    // The next write time is 0.6 = 3 * 0.2, not 0.5 + 0.2.
    EXPECT_TRUE(sameBits(r.nextWriteTime(), 3 * 0.2));
}

TEST_F(TimeTest, PurgeWriteKeepsTheNewest) {
    Time t(case_, control(basic({{"endTime", "0.6"}, {"purgeWrite", "2"}})));
    while (t.running()) {
        t.advance(t.adjustDeltaT(0.05));
        if (t.writeTime()) {
            fs::create_directories(case_ / t.timeName());
            t.purge();
        }
    }
    const auto times = Time::listTimes(case_);
    std::vector<std::string> names;
    for (const auto& x : times) {
        names.push_back(x.second);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"0", "0.5", "0.6"}));
}

TEST_F(TimeTest, RequestWriteNowStopsAfterTheStep) {
    Time t(case_, control(basic()));
    t.advance(t.adjustDeltaT(0.01));
    EXPECT_FALSE(t.writeTime());
    t.requestWriteNow();
    EXPECT_TRUE(t.writeTime()); // this step is written
    EXPECT_FALSE(t.running());

    Time u(case_, control(basic()));
    u.requestWriteNow(); // before the step: the step in flight is written
    u.advance(0.01);
    EXPECT_TRUE(u.writeTime());
    EXPECT_FALSE(u.running());
}

TEST_F(TimeTest, StopAt) {
    Time w(case_, control(basic({{"stopAt", "writeNow"}})));
    w.advance(0.01);
    EXPECT_TRUE(w.writeTime());
    EXPECT_FALSE(w.running());
    Time n(case_, control(basic({{"stopAt", "noWriteNow"}, {"endTime", "0.01"}})));
    n.advance(0.01);
    EXPECT_FALSE(n.writeTime());
    EXPECT_FALSE(n.running());
    Time x(case_, control(basic({{"stopAt", "nextWrite"}})));
    while (x.running()) {
        x.advance(x.adjustDeltaT(0.03));
    }
    EXPECT_EQ(x.value(), 0.1);
}

TEST_F(TimeTest, SettingsAreRead) {
    Time t(case_, control(basic({{"writeFormat", "binary"},
                                 {"writePrecision", "12"},
                                 {"purgeWrite", "3"},
                                 {"maxCo", "0.25"},
                                 {"maxDeltaT", "0.002"},
                                 {"adjustTimeStep", "yes"},
                                 {"application", "wcsphFoam"},
                                 {"runTimeModifiable", "true"},
                                 {"writeCompression", "off"},
                                 {"libs", "(a b)"},
                                 {"functions", "{ }"}})));
    EXPECT_EQ(t.writeFormat(), WriteFormat::binary);
    EXPECT_EQ(t.writePrecision(), 12);
    EXPECT_EQ(t.purgeWrite(), 3);
    EXPECT_EQ(t.maxCo(), 0.25);
    EXPECT_EQ(t.adjustDeltaT(1.0), 0.002); // maxDeltaT
    EXPECT_EQ(t.fieldOptions("0.1/particles").format, WriteFormat::binary);
    EXPECT_EQ(t.fieldOptions("0.1/particles").precision, 12);
    EXPECT_EQ(t.fieldOptions("0.1/particles").location, "0.1/particles");
    EXPECT_EQ(t.endTime(), 1.0);
    EXPECT_EQ(t.initialDeltaT(), 0.001);
    EXPECT_EQ(t.writeControl(), WriteControl::adjustableRunTime);
    EXPECT_EQ(Time(case_, control(basic())).maxCo(), -1);
}

TEST_F(TimeTest, Errors) {
    const auto err = [&](const std::string& entries) {
        return errorOf([&] { Time(case_, control(entries)); });
    };
    // Line numbers: the first entry of basic() is on line 10, endTime on 12.
    std::string e = err("startFrom startTime;\nstartTime 0;\nendTime 0;\ndeltaT 0.1;\n"
                        "writeInterval 0.1;\n");
    EXPECT_NE(e.find("controlDict:12: endTime: endTime 0 must be greater than the start time 0"),
              std::string::npos)
        << e;
    e = err("endTime 1;\ndeltaT 0.1;\nwriteInterval 0;\n");
    EXPECT_NE(e.find("controlDict:12: writeInterval: must be positive, found 0"),
              std::string::npos)
        << e;
    e = err("endTime 1;\ndeltaT -0.1;\nwriteInterval 1;\n");
    EXPECT_NE(e.find("controlDict:11: deltaT: must be positive"), std::string::npos) << e;
    e = err(basic({{"endTme", "3"}}));
    EXPECT_NE(e.find("controlDict:16: endTme: unknown keyword (did you mean 'endTime'?)"),
              std::string::npos)
        << e;
    e = err("endTime 1;\ndeltaT 0.1;\nwriteInterval 1;\nwriteControl bogus;\n");
    EXPECT_NE(e.find("controlDict:13: writeControl:"), std::string::npos) << e;
    EXPECT_NE(e.find("adjustableRunTime adjustable runTime timeStep clockTime cpuTime"),
              std::string::npos)
        << e;
    e = err(basic({{"maxCo", "1.5"}}));
    EXPECT_NE(e.find("maxCo: the CFL number must be in (0, 1], found 1.5 (CFL above 1"),
              std::string::npos)
        << e;
    e = err(basic({{"writePrecision", "18"}}));
    EXPECT_NE(e.find("writePrecision: must be in 1..17"), std::string::npos) << e;
    e = err(basic({{"purgeWrite", "-1"}}));
    EXPECT_NE(e.find("purgeWrite: must be >= 0"), std::string::npos) << e;
    e = err(basic({{"startFrom", "latest"}}));
    EXPECT_NE(e.find("startFrom:"), std::string::npos) << e;
    EXPECT_NE(e.find("latestTime"), std::string::npos) << e;
    e = err(basic({{"writeCompression", "on"}}));
    EXPECT_NE(e.find("writeCompression: compressed fields are not supported"), std::string::npos)
        << e;
    e = err("deltaT 0.1;\nwriteInterval 1;\n");
    EXPECT_NE(e.find("endTime"), std::string::npos) << e;
}

TEST_F(TimeTest, CollapsedTimeStepIsADivergence) {
    Time t(case_, control(basic()));
    EXPECT_THROW(t.adjustDeltaT(0), DivergenceError);
    EXPECT_THROW(t.adjustDeltaT(std::nan("")), DivergenceError);
    EXPECT_THROW(t.advance(-1), DivergenceError);
}

// ---------------------------------------------------------------- issue 13

TEST_F(TimeTest, RunLengthIsBoundedAtStartUp) {
    std::string e = errorOf([&] { Time(case_, control(basic({{"writeInterval", "1e-300"}}))); });
    EXPECT_NE(e.find("writeInterval: 1e-300 s would write about 1e+300 time folders from 0 to "
                     "endTime 1, more than the limit 1e+05"),
              std::string::npos) << e;
    e = errorOf([&] { Time(case_, control(basic({{"maxDeltaT", "1e-300"}}))); });
    EXPECT_NE(e.find("maxDeltaT: 1e-300 s gives at least 1e+300 time steps"), std::string::npos) << e;
    e = errorOf([&] {
        Time(case_, control(basic({{"deltaT", "1e-12"}, {"adjustTimeStep", "no"}})));
    });
    EXPECT_NE(e.find("deltaT: a fixed deltaT of 1e-12 s needs about 1e+12 time steps"),
              std::string::npos) << e;
    e = errorOf([&] {
        Time(case_, control(basic({{"writeControl", "timeStep"}, {"writeInterval", "1e300"}})));
    });
    EXPECT_NE(e.find("writeInterval: 1e+300 time steps is more than the limit"), std::string::npos) << e;
    e = errorOf([&] { Time(case_, control(basic({{"maxCo", "1e-300"}}))); });
    EXPECT_NE(e.find("maxCo: the CFL number must be in 0.01 .. 1, found 1e-300"), std::string::npos) << e;
    e = errorOf([&] { Time(case_, control(basic({{"endTime", "1e300"}}))); });
    EXPECT_NE(e.find("endTime: the run from 0 to 1e+300 s would write about 1e+301 time folders "
                     "at writeInterval 0.1 s, more than the limit 1e+05"),
              std::string::npos) << e;
    EXPECT_NO_THROW(Time(case_, control(basic({{"writeInterval", "1e-5"}}))));
}

TEST_F(TimeTest, FolderNameMustMatchUniformTime) {
    fs::create_directories(case_ / "0.5" / "uniform");
    std::ofstream(case_ / "0.5" / "uniform" / "time")
        << "FoamFile\n{\n    format ascii;\n    class dictionary;\n    object time;\n}\n"
           "value 0.02;\nname \"0.02\";\nindex 2;\ndeltaT 0.01;\n";
    const std::string e = errorOf([&] { Time::listTimes(case_); });
    EXPECT_NE(e.find("0.5/uniform/time:7: value: 0.02 does not match the folder name '0.5'"),
              std::string::npos) << e;
    fs::rename(case_ / "0.5", case_ / "0.02");
    EXPECT_EQ(Time::listTimes(case_).size(), 2u); // 0 and 0.02
}

TEST_F(TimeTest, UnusedEntriesAreChecked) {
    const std::string e = errorOf([&] {
        Time(case_, control(basic({{"startFrom", "latestTime"}, {"startTime", "word"}})));
    });
    EXPECT_NE(e.find("startTime: expected a number, found 'word'"), std::string::npos) << e;
}

TEST_F(TimeTest, RunTimeModifiableAppliesValidEditsAndKeepsOldOnInvalid) {
    Time t(case_, control(basic({{"runTimeModifiable", "yes"}, {"endTime", "40"}})));
    const fs::path file = case_ / "system" / "controlDict";
    const auto rewrite = [&](const std::string& entries, int ageSeconds) {
        control(entries);
        fs::last_write_time(file, fs::file_time_type::clock::now() + std::chrono::seconds(ageSeconds));
        std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    };
    rewrite(basic({{"runTimeModifiable", "yes"}, {"endTime", "8"}}), 5);
    EXPECT_TRUE(t.readIfModified());
    EXPECT_EQ(t.endTime(), 8);
    rewrite(basic({{"runTimeModifiable", "yes"}, {"writeInterval", "-5"}}), 10);
    EXPECT_FALSE(t.readIfModified()); // one error line, old values kept
    EXPECT_EQ(t.endTime(), 8);
    EXPECT_EQ(t.writeInterval(), 0.1);
}
