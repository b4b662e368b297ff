#include "io/case/TimeFolder.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace wcsph::io;

namespace {

class TimeFolderTest : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("wcsph-tf-" + std::to_string(getpid()) + "-" +
                testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    static std::string slurp(const fs::path& f) {
        std::ifstream is(f);
        std::ostringstream ss;
        ss << is.rdbuf();
        return ss.str();
    }
    std::vector<std::string> entries() const {
        std::vector<std::string> v;
        for (const auto& e : fs::directory_iterator(dir_)) {
            v.push_back(e.path().filename().string());
        }
        std::sort(v.begin(), v.end());
        return v;
    }
    /// The pid of a process that has exited (so its temporaries are stale).
    static long deadPid() {
        const pid_t pid = fork();
        if (pid == 0) {
            _exit(0);
        }
        waitpid(pid, nullptr, 0);
        return pid;
    }

    fs::path dir_;
};

} // namespace

TEST_F(TimeFolderTest, WritesUnderHiddenNameThenCommits) {
    {
        TimeFolder tf(dir_, "0.1");
        EXPECT_EQ(tf.path(), dir_ / (".0.1.tmp-" + std::to_string(getpid())));
        EXPECT_EQ(tf.finalPath(), dir_ / "0.1");
        EXPECT_TRUE(fs::is_directory(tf.path()));
        std::ofstream(tf.path() / "a") << "new";
        EXPECT_FALSE(fs::exists(dir_ / "0.1"));
        tf.commit();
        EXPECT_THROW(tf.commit(), wcsph::Error);
    }
    EXPECT_EQ(entries(), std::vector<std::string>{"0.1"});
    EXPECT_EQ(slurp(dir_ / "0.1" / "a"), "new");
}

TEST_F(TimeFolderTest, CommitReplacesAnExistingFolderWhole) {
    fs::create_directories(dir_ / "0.1" / "particles");
    std::ofstream(dir_ / "0.1" / "old") << "old";
    std::ofstream(dir_ / "0.1" / "a") << "old";
    {
        TimeFolder tf(dir_, "0.1");
        std::ofstream(tf.path() / "a") << "new";
        tf.commit();
    }
    EXPECT_EQ(entries(), std::vector<std::string>{"0.1"});
    EXPECT_EQ(slurp(dir_ / "0.1" / "a"), "new");
    EXPECT_FALSE(fs::exists(dir_ / "0.1" / "old")); // no mix of old and new files
}

TEST_F(TimeFolderTest, DestructorRemovesUncommitted) {
    try {
        TimeFolder tf(dir_, "0.2");
        std::ofstream(tf.path() / "a") << "partial";
        throw std::runtime_error("write failed");
    } catch (const std::runtime_error&) {
    }
    EXPECT_TRUE(entries().empty());
}

TEST_F(TimeFolderTest, RemoveStale) {
    const std::string dead = std::to_string(deadPid());
    const std::string alive = std::to_string(getpid());
    fs::create_directories(dir_ / (".0.3.tmp-" + dead) / "particles");
    fs::create_directories(dir_ / (".0.4.tmp-" + alive)); // in use by a live process
    // Killed inside commit(): the old copy of 0.5 is the only complete one -> restored.
    fs::create_directories(dir_ / (".0.5.old-" + dead));
    std::ofstream(dir_ / (".0.5.old-" + dead) / "a") << "complete";
    // Killed inside commit() after the rename: the old copy is a leftover -> removed.
    fs::create_directories(dir_ / "0.6");
    fs::create_directories(dir_ / (".0.6.old-" + dead));
    fs::create_directories(dir_ / ".hidden"); // not ours: untouched
    fs::create_directories(dir_ / "0");
    TimeFolder::removeStale(dir_);
    const std::vector<std::string> expected = {".0.4.tmp-" + alive, ".hidden", "0", "0.5", "0.6"};
    EXPECT_EQ(entries(), expected);
    EXPECT_EQ(slurp(dir_ / "0.5" / "a"), "complete");
    TimeFolder::removeStale(dir_ / "missing"); // no case: nothing to do, no error
}

TEST_F(TimeFolderTest, InvalidName) {
    EXPECT_THROW(TimeFolder(dir_, ""), wcsph::Error);
    EXPECT_THROW(TimeFolder(dir_, "a/b"), wcsph::Error);
}

TEST_F(TimeFolderTest, WriteFileAtomic) {
    writeFileAtomic(dir_ / "f", "first");
    writeFileAtomic(dir_ / "f", "second");
    EXPECT_EQ(slurp(dir_ / "f"), "second");
    EXPECT_THROW(writeFileAtomic(dir_ / "f",
                                 [](std::ostream& os) {
                                     os << "half";
                                     throw wcsph::Error("writer failed");
                                 }),
                 wcsph::Error);
    EXPECT_EQ(slurp(dir_ / "f"), "second"); // untouched
    EXPECT_EQ(entries(), std::vector<std::string>{"f"}); // temporary removed
    EXPECT_THROW(writeFileAtomic(dir_ / "no" / "such" / "f", "x"), wcsph::Error);
}
