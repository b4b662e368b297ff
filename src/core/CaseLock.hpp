#pragma once
/// \file CaseLock.hpp
/// \brief An exclusive advisory lock on a case folder for the length of a solver run, so that
/// two wcsphFoam never run side by side on one case (they would write the same time folders).
///
///   CaseLock lock(casePath, "wcsphFoam");   // throws wcsph::Error when another holds it:
///       // "<case>: another wcsphFoam (pid 1234) is already running on this case (it holds
///       //  the case lock); ..."
///
/// The lock is flock(LOCK_EX | LOCK_NB) on the case directory itself: no file is written into
/// the case (a refused run leaves it as it was, a read-only case can be locked), and the
/// kernel releases it when the process ends however it ends (exit, signal, kill -9): never a
/// stale lock. The holder's pid is looked up in /proc/locks for the message.

#include <filesystem>
#include <string>

namespace wcsph {

class CaseLock {
public:
    CaseLock(const std::filesystem::path& caseDir, const std::string& appName);
    ~CaseLock();
    CaseLock(const CaseLock&) = delete;
    CaseLock& operator=(const CaseLock&) = delete;

    /// The pid holding an flock on 'dir', or 0 when none is found (or /proc/locks is absent).
    static long holderPid(const std::filesystem::path& dir);

private:
    int fd_ = -1;
};

} // namespace wcsph
