/// Unit tests of core/Application: one error ladder and one set of exit codes for every
/// application; argument errors get the FATAL banner; -threads is checked before the body.

#include "core/Application.hpp"
#include "core/CaseLock.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <string>
#include <vector>

using namespace wcsph;

namespace {

/// argv storage that outlives the Application.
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

struct Outcome {
    int rc;
    std::string out;
    std::string err;
    bool ran;
};

/// Run an application "app" with the words after the name and the given body.
Outcome runApp(std::vector<std::string> words, const Application::Body& body,
               bool threads = false) {
    words.insert(words.begin(), "app");
    CommandLine cl(std::move(words));
    Application app(cl.argc(), cl.argv(), "app", "A test application");
    app.args().addBool("-flag", "a flag");
    if (threads) {
        app.addThreadsOption();
    }
    bool ran = false;
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    const int rc = app.run([&](const Args& args) {
        ran = true;
        return body(args);
    });
    const std::string err = testing::internal::GetCapturedStderr();
    const std::string out = testing::internal::GetCapturedStdout();
    return {rc, out, err, ran};
}

int succeed(const Args&) { return exitSuccess; }

} // namespace

TEST(Application, SuccessPrintsTheBannerFirst) {
    const Outcome o = runApp({"-flag"}, succeed);
    EXPECT_EQ(o.rc, 0);
    EXPECT_TRUE(o.ran);
    EXPECT_NE(o.out.find("Exec     : app -flag"), std::string::npos) << o.out;
    EXPECT_TRUE(o.err.empty()) << o.err;
}

TEST(Application, HelpPrintsUsageAndSkipsTheBody) {
    const Outcome o = runApp({"-help"}, succeed);
    EXPECT_EQ(o.rc, 0);
    EXPECT_FALSE(o.ran);
    EXPECT_EQ(o.out.rfind("Usage: app [OPTIONS]", 0), 0u) << o.out;
}

TEST(Application, InputErrorExitsOneWithTheFatalBanner) {
    const Outcome o = runApp({}, [](const Args&) -> int {
        throw InputError("system/controlDict", 12, "endTime", "expected a number, found 'x'");
    });
    EXPECT_EQ(o.rc, exitFailure);
    EXPECT_EQ(o.err, "\n--> wcsph FATAL ERROR:\n"
                     "system/controlDict:12: endTime: expected a number, found 'x'\n\n"
                     "wcsph exiting\n");
}

TEST(Application, DivergenceExitsOne) {
    const Outcome o = runApp({}, [](const Args&) -> int {
        throw DivergenceError("at t = 0.1: NaN");
    });
    EXPECT_EQ(o.rc, 1);
    EXPECT_NE(o.err.find("--> wcsph FATAL ERROR:\nat t = 0.1: NaN"), std::string::npos);
}

TEST(Application, InternalErrorExitsTwo) {
    const Outcome o = runApp({}, [](const Args&) -> int { throw std::logic_error("a bug"); });
    EXPECT_EQ(o.rc, exitInternal);
    EXPECT_NE(o.err.find("--> wcsph FATAL ERROR (internal):\na bug"), std::string::npos);
}

TEST(Application, ArgumentErrorsGetTheSameBanner) {
    for (const std::vector<std::string>& words :
         {std::vector<std::string>{"-bogus"}, {"stray"}, {"-case"}}) {
        const Outcome o = runApp(words, succeed);
        EXPECT_EQ(o.rc, 1) << words[0];
        EXPECT_FALSE(o.ran);
        EXPECT_EQ(o.err.rfind("\n--> wcsph FATAL ERROR:\n", 0), 0u) << o.err;
        EXPECT_NE(o.err.find("See 'app -help' for usage"), std::string::npos) << o.err;
        EXPECT_EQ(o.out.find("Exec"), std::string::npos) << "no banner before a bad command line";
    }
    EXPECT_NE(runApp({"-bogus"}, succeed).err.find("Invalid option: -bogus"), std::string::npos);
}

TEST(Application, ThreadsAreChecked) {
    for (const char* bad : {"many", "0", "-2", "4x", ""}) {
        const Outcome o = runApp({"-threads", bad}, succeed, true);
        EXPECT_EQ(o.rc, 1) << bad;
        EXPECT_NE(o.err.find(std::string("-threads: expected a positive integer, found '") +
                             bad + "'"),
                  std::string::npos)
            << o.err;
    }
    EXPECT_EQ(runApp({"-threads", "1"}, succeed, true).rc, 0);
    // Not declared: an unknown option like any other.
    EXPECT_NE(runApp({"-threads", "1"}, succeed).err.find("Invalid option: -threads"),
              std::string::npos);
}

TEST(Application, BodyStatusIsReturned) {
    EXPECT_EQ(runApp({}, [](const Args&) { return exitFailure; }).rc, 1);
}

TEST(CasePath, AsTheUserGaveIt) {
    const auto casePathOf = [](std::vector<std::string> words) {
        words.insert(words.begin(), "app");
        CommandLine cl(std::move(words));
        Args args(cl.argc(), cl.argv(), "app", "d");
        args.parseOrThrow();
        return args.casePath();
    };
    EXPECT_EQ(casePathOf({}), std::filesystem::path("."));
    EXPECT_EQ(casePathOf({"-case", "runs/jump/"}), std::filesystem::path("runs/jump"));
    EXPECT_EQ(casePathOf({"-case", "./runs//jump"}), std::filesystem::path("runs/jump"));
    EXPECT_EQ(casePathOf({"-case", "/tmp/c"}), std::filesystem::path("/tmp/c"));
    EXPECT_EQ(caseFile(".", "system/controlDict"), std::filesystem::path("system/controlDict"));
    EXPECT_EQ(caseFile("runs/jump", "0/particles"), std::filesystem::path("runs/jump/0/particles"));
}

TEST(TimeRanges, ReversedRangeIsAnError) {
    EXPECT_THROW(Args::checkTimeRanges("1:0.5"), Error);
    EXPECT_NO_THROW(Args::checkTimeRanges("0.5:0.5"));
}

// ---- issue 13 ----

TEST(Application, ThreadsAreBounded) {
    const Outcome o = runApp({"-threads", "1000000000"}, succeed, true);
    EXPECT_EQ(o.rc, 1);
    EXPECT_NE(o.err.find("-threads: 1000000000 is more than the limit 1024"), std::string::npos)
        << o.err;
    EXPECT_EQ(runApp({"-threads", "1024"}, succeed, true).rc, 0);
}

TEST(Application, CaseThatIsAFileIsAnArgumentError) {
    const Outcome o = runApp({"-case", "/etc/hostname"}, succeed);
    EXPECT_EQ(o.rc, 1);
    EXPECT_FALSE(o.ran);
    EXPECT_NE(o.err.find("-case: '/etc/hostname' is not a directory"), std::string::npos)
        << o.err;
}

TEST(Application, FilesystemErrorsExitOne) {
    const Outcome o = runApp({}, [](const Args&) -> int {
        throw std::filesystem::filesystem_error(
            "create", "VTK", std::make_error_code(std::errc::permission_denied));
    });
    EXPECT_EQ(o.rc, 1);
    EXPECT_EQ(o.err.find("internal"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("VTK: Permission denied (is the case folder read-only?)"),
              std::string::npos)
        << o.err;
}

TEST(Application, TemporaryNamesAreHidden) {
    EXPECT_EQ(Application::userMessage("./.0.01.tmp-1234: cannot create directory"),
              "./0.01: cannot create directory");
    EXPECT_EQ(Application::userMessage("case/.0.tmp-7: x; .time.old-99 y"), "case/0: x; time y");
    EXPECT_EQ(Application::userMessage("plain 0.01 text"), "plain 0.01 text");
}

TEST(TimeRanges, ReversedRangeIsNamed) {
    try {
        Args::checkTimeRanges("1:0");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("-time: reversed range '1:0' (1 > 0)"),
                  std::string::npos)
            << e.what();
    }
}

TEST(CaseLock, SecondLockOnTheCaseIsRefusedAndReleased) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("caseLockTest-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    {
        const CaseLock first(dir, "wcsphFoam");
        try {
            const CaseLock second(dir, "wcsphFoam");
            ADD_FAILURE() << "second lock taken";
        } catch (const Error& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("another wcsphFoam (pid " + std::to_string(::getpid()) +
                             ") is already running on this case"),
                      std::string::npos)
                << m;
        }
        EXPECT_TRUE(fs::is_empty(dir)) << "the lock writes nothing into the case";
    }
    EXPECT_NO_THROW(CaseLock again(dir, "wcsphFoam")); // released with the first
    fs::remove_all(dir);
}
