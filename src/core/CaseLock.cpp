#include "core/CaseLock.hpp"

#include "core/Error.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace wcsph {

CaseLock::CaseLock(const std::filesystem::path& caseDir, const std::string& appName) {
    const std::string dir = caseDir.empty() ? "." : caseDir.string();
    fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0) {
        // A missing or unreadable case is reported by the first file read, with its name.
        return;
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        ::close(fd_);
        fd_ = -1;
        if (err == EWOULDBLOCK) {
            const long pid = holderPid(caseDir);
            throw Error(dir + ": another " + appName +
                        (pid > 0 ? " (pid " + std::to_string(pid) + ")" : "") +
                        " is already running on this case (it holds the case lock); wait for it "
                        "to end, or stop it, first");
        }
        // Locks not supported by the file system: run unlocked rather than refuse.
    }
}

CaseLock::~CaseLock() {
    if (fd_ >= 0) {
        ::close(fd_); // releases the flock
    }
}

long CaseLock::holderPid(const std::filesystem::path& dir) {
    struct stat st {};
    if (::stat(dir.empty() ? "." : dir.c_str(), &st) != 0) {
        return 0;
    }
    std::ifstream in("/proc/locks");
    std::string line;
    // "1: FLOCK  ADVISORY  WRITE 1234 08:01:5678 0 EOF"
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string num, type, mode, rw, pid, dev;
        if (!(ls >> num >> type)) {
            continue;
        }
        if (type == "->") { // a waiter: "1: -> FLOCK ..."
            continue;
        }
        if (!(ls >> mode >> rw >> pid >> dev) || type != "FLOCK") {
            continue;
        }
        unsigned maj = 0, min = 0;
        unsigned long long ino = 0;
        if (std::sscanf(dev.c_str(), "%x:%x:%llu", &maj, &min, &ino) != 3) {
            continue;
        }
        if (ino == static_cast<unsigned long long>(st.st_ino) && maj == major(st.st_dev) &&
            min == minor(st.st_dev)) {
            try {
                return std::stol(pid);
            } catch (...) {
                return 0;
            }
        }
    }
    return 0;
}

} // namespace wcsph
