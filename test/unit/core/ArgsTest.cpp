#include "core/Args.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

using wcsph::Args;

namespace {

/// argv storage that outlives the Args object.
struct CommandLine {
    explicit CommandLine(std::vector<std::string> words) : words_(std::move(words)) {
        for (auto& w : words_) {
            ptrs_.push_back(w.data());
        }
        ptrs_.push_back(nullptr);
    }
    int argc() const { return static_cast<int>(words_.size()); }
    char** argv() { return ptrs_.data(); }

    std::vector<std::string> words_;
    std::vector<char*> ptrs_;
};

struct Parsed {
    int rc;
    std::string out;
    std::string err;
};

Parsed parse(Args& args) {
    std::ostringstream out;
    std::ostringstream err;
    const int rc = args.parse(out, err);
    return {rc, out.str(), err.str()};
}

} // namespace

TEST(Args, HelpListsOptionsAndDescription) {
    CommandLine cl({"particlesToVTK", "-help"});
    Args args(cl.argc(), cl.argv(), "particlesToVTK", "Write VTK files of the particles");
    args.addTimeOptions();
    args.addOption("-threads", "N", "number of threads");
    const Parsed p = parse(args);
    EXPECT_EQ(p.rc, 0);
    EXPECT_TRUE(p.err.empty());
    EXPECT_EQ(p.out.rfind("Usage: particlesToVTK [OPTIONS]\nOptions:\n", 0), 0u) << p.out;
    EXPECT_NE(p.out.find("\n  -case <dir>  "), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("\n  -time <ranges>"), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("\n  -latestTime "), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("\n  -threads <N>"), std::string::npos) << p.out;
    // The description comes after the options.
    EXPECT_GT(p.out.find("Write VTK files of the particles"), p.out.find("-threads"));
}

TEST(Args, HelpExitsZero) {
    CommandLine cl({"app", "-help"});
    Args args(cl.argc(), cl.argv(), "app", "An application");
    EXPECT_EXIT(args.parse(), testing::ExitedWithCode(0), "");
}

TEST(Args, InvalidOption) {
    CommandLine cl({"blockMesh", "-bogus"});
    Args args(cl.argc(), cl.argv(), "blockMesh", "d");
    const Parsed p = parse(args);
    EXPECT_EQ(p.rc, 1);
    EXPECT_EQ(p.err, "Invalid option: -bogus\nSee 'blockMesh -help' for usage\n");
    EXPECT_TRUE(p.out.empty());
}

TEST(Args, InvalidOptionExitsOneOnStderr) {
    CommandLine cl({"app", "-bogus"});
    Args args(cl.argc(), cl.argv(), "app", "d");
    EXPECT_EXIT(args.parse(), testing::ExitedWithCode(1), "Invalid option: -bogus");
}

TEST(Args, TimeOptionsOnlyWhenAdded) {
    CommandLine cl({"app", "-latestTime"});
    Args args(cl.argc(), cl.argv(), "app", "d");
    EXPECT_EQ(parse(args).rc, 1);
}

TEST(Args, MissingArgumentNamesTheOption) {
    CommandLine cl({"app", "-case"});
    Args args(cl.argc(), cl.argv(), "app", "d");
    const Parsed p = parse(args);
    EXPECT_EQ(p.rc, 1);
    EXPECT_NE(p.err.find("-case"), std::string::npos) << p.err;
    EXPECT_NE(p.err.find("requires an argument"), std::string::npos) << p.err;
}

TEST(Args, StrayArgumentIsAnError) {
    CommandLine cl({"app", "foo"});
    Args args(cl.argc(), cl.argv(), "app", "d");
    const Parsed p = parse(args);
    EXPECT_EQ(p.rc, 1);
    EXPECT_NE(p.err.find("foo"), std::string::npos);
}

TEST(Args, ValuesAndDefaults) {
    CommandLine cl({"app", "-case", "/tmp/myCase/", "-threads", "2", "-overwrite"});
    Args args(cl.argc(), cl.argv(), "app", "d");
    args.addOption("-threads", "N", "threads");
    args.addBool("-overwrite", "overwrite");
    args.addBool("-quiet", "quiet");
    ASSERT_EQ(parse(args).rc, -1);
    EXPECT_EQ(args.caseDir(), std::filesystem::path("/tmp/myCase"));
    EXPECT_EQ(args.get("-threads"), "2");
    EXPECT_TRUE(args.found("-overwrite"));
    EXPECT_FALSE(args.found("-quiet"));
    EXPECT_EQ(args.getOrDefault("-quiet", "no"), "no");
    EXPECT_THROW(args.get("-quiet"), wcsph::Error);
    EXPECT_EQ(args.commandLine(), "app -case /tmp/myCase/ -threads 2 -overwrite");
}

TEST(Args, DefaultCaseIsCurrentDirectory) {
    CommandLine cl({"app"});
    Args args(cl.argc(), cl.argv(), "app", "d");
    ASSERT_EQ(parse(args).rc, -1);
    EXPECT_EQ(args.caseDir(), std::filesystem::current_path());
}

TEST(Args, CommandLineQuotesSpaces) {
    CommandLine cl({"app", "-time", ":1,2 3:"});
    Args args(cl.argc(), cl.argv(), "app", "d");
    args.addTimeOptions();
    ASSERT_EQ(parse(args).rc, -1);
    EXPECT_EQ(args.commandLine(), "app -time ':1,2 3:'");
}

TEST(Args, TimeRanges) {
    EXPECT_TRUE(Args::inTimeRanges("0.5:0.6", 0.5));
    EXPECT_TRUE(Args::inTimeRanges("0.5:0.6", 0.55));
    EXPECT_TRUE(Args::inTimeRanges("0.5:0.6", 0.6));
    EXPECT_FALSE(Args::inTimeRanges("0.5:0.6", 0.61));
    EXPECT_FALSE(Args::inTimeRanges("0.5:0.6", 0.4));
    // ':1,2 3:' = everything up to 1, exactly 2, and from 3 on.
    const std::string r = ":1,2 3:";
    EXPECT_TRUE(Args::inTimeRanges(r, 0));
    EXPECT_TRUE(Args::inTimeRanges(r, 1));
    EXPECT_FALSE(Args::inTimeRanges(r, 1.5));
    EXPECT_TRUE(Args::inTimeRanges(r, 2));
    EXPECT_FALSE(Args::inTimeRanges(r, 2.5));
    EXPECT_TRUE(Args::inTimeRanges(r, 3));
    EXPECT_TRUE(Args::inTimeRanges(r, 1e6));
    // A single time matches its folder even when the exact value carries round-off.
    EXPECT_TRUE(Args::inTimeRanges("0.3", 0.1 + 0.2));
    EXPECT_FALSE(Args::inTimeRanges("0.3", 0.3001));
}

TEST(Args, BadTimeRanges) {
    EXPECT_THROW(Args::checkTimeRanges("abc"), wcsph::Error);
    EXPECT_THROW(Args::checkTimeRanges("1:2:3"), wcsph::Error);
    EXPECT_THROW(Args::checkTimeRanges(":"), wcsph::Error);
    EXPECT_THROW(Args::checkTimeRanges(""), wcsph::Error);
    EXPECT_THROW(Args::checkTimeRanges("nan"), wcsph::Error);
    EXPECT_NO_THROW(Args::checkTimeRanges(" 0.5:0.6 , 1e-3 "));

    CommandLine cl({"app", "-time", "0.5:x"});
    Args args(cl.argc(), cl.argv(), "app", "d");
    args.addTimeOptions();
    const Parsed p = parse(args);
    EXPECT_EQ(p.rc, 1);
    EXPECT_NE(p.err.find("'0.5:x'"), std::string::npos) << p.err;
}

TEST(Args, SelectTimes) {
    const std::vector<std::pair<double, std::string>> all = {
        {0, "0"}, {0.5, "0.5"}, {1, "1"}, {1.5, "1.5"}};
    const auto names = [](const std::vector<std::pair<double, std::string>>& v) {
        std::string s;
        for (const auto& t : v) {
            s += t.second + " ";
        }
        return s;
    };
    const auto select = [&](std::vector<std::string> words) {
        CommandLine cl(std::move(words));
        Args args(cl.argc(), cl.argv(), "app", "d");
        args.addTimeOptions();
        EXPECT_EQ(parse(args).rc, -1);
        return names(args.selectTimes(all));
    };
    EXPECT_EQ(select({"app"}), "0 0.5 1 1.5 ");
    EXPECT_EQ(select({"app", "-noZero"}), "0.5 1 1.5 ");
    EXPECT_EQ(select({"app", "-latestTime"}), "1.5 ");
    EXPECT_EQ(select({"app", "-time", "0.5:1"}), "0.5 1 ");
    EXPECT_EQ(select({"app", "-time", ":0.5", "-noZero"}), "0.5 ");
    EXPECT_EQ(select({"app", "-time", "0", "-latestTime"}), "0 1.5 ");
}

TEST(Args, BannerNamesCaseAndThreads) {
    CommandLine cl({"app", "-case", "/tmp/someCase"});
    Args args(cl.argc(), cl.argv(), "app", "d");
    ASSERT_EQ(parse(args).rc, -1);
    testing::internal::CaptureStdout();
    wcsph::printBanner(args);
    const std::string out = testing::internal::GetCapturedStdout();
    for (const char* key : {"Build", "Exec", "Date", "Time", "Host", "PID", "Case", "nThreads"}) {
        EXPECT_NE(out.find(std::string("\n") + key), std::string::npos) << key << "\n" << out;
    }
    EXPECT_NE(out.find("Exec     : app -case /tmp/someCase\n"), std::string::npos) << out;
    EXPECT_NE(out.find("Case     : /tmp/someCase\n"), std::string::npos) << out;
    EXPECT_NE(out.find("// * * * *"), std::string::npos);
}
