/// \file TimeControlsTest.cpp
/// \brief The controlDict controls read on their own (no case folders needed), and a Time
/// built from them.

#include "io/case/Time.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>

namespace fs = std::filesystem;
using namespace wcsph;
using namespace wcsph::io;

namespace {

Dictionary controlDict(const std::string& extra = "") {
    return Dictionary::parse("startFrom latestTime;\nendTime 2;\ndeltaT 0.001;\n"
                             "writeInterval 0.25;\n" +
                                 extra,
                             "system/controlDict");
}

} // namespace

TEST(TimeControls, ReadWithoutACase) {
    const TimeControls c(controlDict("writeFormat binary;\nwritePrecision 9;\nmaxCo 0.2;\n"
                                     "timeFormat fixed;\ntimePrecision 3;\n"));
    EXPECT_EQ(c.startFrom(), StartFrom::latestTime);
    EXPECT_EQ(c.startTime(), 0.0);
    EXPECT_EQ(c.endTime(), 2.0);
    EXPECT_EQ(c.deltaT(), 0.001);
    EXPECT_TRUE(c.adjustTimeStep());
    EXPECT_TRUE(std::isinf(c.maxDeltaT()));
    EXPECT_EQ(c.maxCo(), 0.2);
    EXPECT_EQ(c.writeControl(), WriteControl::adjustableRunTime);
    EXPECT_EQ(c.writeInterval(), 0.25);
    EXPECT_EQ(c.writeFormat(), WriteFormat::binary);
    EXPECT_EQ(c.fieldOptions("1/particles").precision, 9);
    EXPECT_EQ(c.fieldOptions("1/particles").location, "1/particles");
    EXPECT_EQ(c.nameOf(0.5, 3), "0.500");
    EXPECT_EQ(c.nameOf(0.0, 3), "0");
}

TEST(TimeControls, ErrorsNameTheEntry) {
    try {
        TimeControls c(controlDict("timePrecision 30;\n"));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("system/controlDict:5: timePrecision: must be in "
                                             "1..17, found 30"),
                  std::string::npos)
            << e.what();
    }
    const TimeControls c(controlDict());
    EXPECT_NE(std::string(c.error("endTime", "too late").what())
                  .find("system/controlDict:2: endTime: too late"),
              std::string::npos);
}

TEST(TimeControls, TimeIsBuiltFromThem) {
    const fs::path dir = fs::temp_directory_path() /
                         ("wcsph-timeControls-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "0");
    fs::create_directories(dir / "0.5");
    const TimeControls c(controlDict());
    Time t(dir, c);
    EXPECT_EQ(t.startName(), "0.5"); // latestTime
    EXPECT_EQ(t.value(), 0.5);
    EXPECT_EQ(t.controls().writeInterval(), 0.25);
    EXPECT_EQ(t.adjustDeltaT(0.01), 0.01);
    Time first(dir, Dictionary::parse("startFrom firstTime;\nendTime 2;\ndeltaT 0.001;\n"
                                      "writeInterval 0.25;\n",
                                      "system/controlDict"));
    EXPECT_EQ(first.startName(), "0");
    fs::remove_all(dir);
}

TEST(WriteOptions, FormatNames) {
    WriteFormat f = WriteFormat::ascii;
    EXPECT_TRUE(writeFormatFromName("binary", f));
    EXPECT_EQ(f, WriteFormat::binary);
    EXPECT_FALSE(writeFormatFromName("binery", f));
    EXPECT_EQ(f, WriteFormat::binary); // unchanged
    EXPECT_STREQ(writeFormatName(WriteFormat::ascii), "ascii");
    EXPECT_STREQ(writeFormatName(WriteFormat::binary), "binary");
}
