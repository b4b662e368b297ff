#include "io/case/TimeFolder.hpp"

#include "core/Error.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sys/types.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace wcsph::io {

namespace {

std::string pidString() {
    return std::to_string(static_cast<long>(getpid()));
}

/// Exchange two existing paths atomically (Linux renameat2). False where unsupported.
bool exchangePaths(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
    return renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
    (void)a;
    (void)b;
    return false;
#endif
}

/// Parse ".<name>.<tag>-<pid>"; false when 'file' is not of that form.
bool parseTemporary(const std::string& file, const std::string& tag, std::string& name,
                    long& pid) {
    if (file.size() < 2 || file[0] != '.') {
        return false;
    }
    const std::string marker = "." + tag + "-";
    const auto at = file.rfind(marker);
    if (at == std::string::npos || at < 1) {
        return false;
    }
    const std::string digits = file.substr(at + marker.size());
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
        return false;
    }
    name = file.substr(1, at - 1);
    pid = std::stol(digits);
    return !name.empty();
}

bool processAlive(long pid) {
    return kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

} // namespace

TimeFolder::TimeFolder(const fs::path& caseDir, const std::string& name)
    : tmp_(caseDir / ("." + name + ".tmp-" + pidString())), final_(caseDir / name) {
    if (name.empty() || name.find('/') != std::string::npos) {
        throw Error("TimeFolder: invalid time name '" + name + "'");
    }
    std::error_code ec;
    fs::remove_all(tmp_, ec); // a leftover of this very process (an earlier failed write)
    fs::create_directories(tmp_, ec);
    if (ec) {
        throw Error(tmp_.string() + ": cannot create directory: " + ec.message());
    }
}

TimeFolder::~TimeFolder() {
    if (!committed_) {
        std::error_code ec;
        fs::remove_all(tmp_, ec);
    }
}

void TimeFolder::commit() {
    if (committed_) {
        throw Error(final_.string() + ": time folder committed twice");
    }
    std::error_code ec;
    if (fs::exists(final_)) {
        // Swap the complete new folder with the old one in one step, then drop the old
        // one: the name never points to nothing, nor to a half-written folder.
        if (!exchangePaths(tmp_, final_)) {
            // Fallback: move the old folder aside; only a complete (hidden) copy exists
            // during the two renames, and removeStale() restores it after a crash.
            const std::string name = final_.filename().string();
            const fs::path old = final_.parent_path() / ("." + name + ".old-" + pidString());
            fs::remove_all(old, ec);
            fs::rename(final_, old, ec);
            if (ec) {
                throw Error(final_.string() + ": cannot move the old folder aside: " +
                            ec.message());
            }
            fs::rename(tmp_, final_, ec);
            if (ec) {
                std::error_code ec2;
                fs::rename(old, final_, ec2);
                throw Error(final_.string() + ": cannot rename " + tmp_.string() + ": " +
                            ec.message());
            }
            committed_ = true;
            fs::remove_all(old, ec);
            return;
        }
        committed_ = true;
        fs::remove_all(tmp_, ec); // now holds the old folder
        return;
    }
    fs::rename(tmp_, final_, ec);
    if (ec) {
        throw Error(final_.string() + ": cannot rename " + tmp_.string() + ": " + ec.message());
    }
    committed_ = true;
}

void TimeFolder::removeStale(const fs::path& caseDir) {
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec)) {
        return;
    }
    std::vector<fs::path> tmps;
    std::vector<std::pair<fs::path, std::string>> olds;
    for (const auto& entry : fs::directory_iterator(caseDir, ec)) {
        const std::string file = entry.path().filename().string();
        std::string name;
        long pid = 0;
        if (parseTemporary(file, "tmp", name, pid) && !processAlive(pid)) {
            tmps.push_back(entry.path());
        } else if (parseTemporary(file, "old", name, pid) && !processAlive(pid)) {
            olds.emplace_back(entry.path(), name);
        }
    }
    for (const auto& [old, name] : olds) {
        const fs::path final = caseDir / name;
        if (!fs::exists(final)) {
            fs::rename(old, final, ec);
        } else {
            fs::remove_all(old, ec);
        }
    }
    for (const auto& t : tmps) {
        fs::remove_all(t, ec);
    }
}

void writeFileAtomic(const fs::path& file, const std::function<void(std::ostream&)>& writer) {
    const fs::path tmp = file.parent_path() / (file.filename().string() + ".tmp-" + pidString());
    try {
        {
            std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
            if (!os) {
                throw Error(file.string() + ": cannot open file for writing");
            }
            writer(os);
            os.close();
            if (!os) {
                throw Error(file.string() + ": error while writing the file (disk full?)");
            }
        }
        std::error_code ec;
        fs::rename(tmp, file, ec);
        if (ec) {
            throw Error(file.string() + ": cannot rename " + tmp.string() + ": " + ec.message());
        }
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
}

void writeFileAtomic(const fs::path& file, const std::string& text) {
    writeFileAtomic(file, [&](std::ostream& os) { os.write(text.data(),
                                                           static_cast<std::streamsize>(text.size())); });
}

} // namespace wcsph::io
