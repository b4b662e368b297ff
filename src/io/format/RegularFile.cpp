/// \file RegularFile.cpp
/// \brief readRegularFile: open non-blocking, fstat, refuse non-regular files, bounded read.

#include "io/format/RegularFile.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace wcsph::io {

std::string fileKindName(unsigned mode) {
    if (S_ISDIR(mode)) {
        return "a directory";
    }
    if (S_ISFIFO(mode)) {
        return "a named pipe";
    }
    if (S_ISCHR(mode)) {
        return "a character device";
    }
    if (S_ISBLK(mode)) {
        return "a block device";
    }
    if (S_ISSOCK(mode)) {
        return "a socket";
    }
    return "not a plain file";
}

std::string sizeInWords(std::size_t bytes) {
    if (bytes >= (std::size_t(1) << 30) && bytes % (std::size_t(1) << 30) == 0) {
        return std::to_string(bytes >> 30) + " GiB";
    }
    if (bytes >= (std::size_t(1) << 20) && bytes % (std::size_t(1) << 20) == 0) {
        return std::to_string(bytes >> 20) + " MiB";
    }
    return std::to_string(bytes) + " bytes";
}

namespace {

struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) {
            ::close(fd);
        }
    }
};

} // namespace

FileRead readRegularFile(const std::filesystem::path& path, std::size_t limit) {
    FileRead r;
    Fd f;
    // O_NONBLOCK: open() of a named pipe without a writer returns at once instead of
    // waiting for one; fstat then refuses it.
    f.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (f.fd < 0) {
        const int e = errno;
        struct stat st {};
        if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
            r.status = FileStatus::notRegular;
            r.problem = S_ISDIR(st.st_mode) ? "is a directory"
                                            : "not a regular file (" + fileKindName(st.st_mode) + ")";
            return r;
        }
        r.status = FileStatus::missing;
        r.problem = e == ENOENT ? "cannot open file" : std::string("cannot open file: ") + std::strerror(e);
        return r;
    }
    struct stat st {};
    if (::fstat(f.fd, &st) != 0) {
        r.status = FileStatus::missing;
        r.problem = std::string("cannot open file: ") + std::strerror(errno);
        return r;
    }
    if (!S_ISREG(st.st_mode)) {
        r.status = FileStatus::notRegular;
        r.problem = S_ISDIR(st.st_mode) ? "is a directory"
                                        : "not a regular file (" + fileKindName(st.st_mode) + ")";
        return r;
    }
    const auto size = static_cast<std::size_t>(st.st_size < 0 ? 0 : st.st_size);
    r.size = size;
    if (size > limit) {
        r.status = FileStatus::tooLarge;
        r.problem = "file is larger than " + sizeInWords(limit) + " (" + std::to_string(size) +
                    " bytes)";
        return r;
    }
    r.text.resize(size);
    std::size_t got = 0;
    while (got < size) {
        const ssize_t n = ::read(f.fd, r.text.data() + got, size - got);
        if (n < 0) {
            if (errno == EINTR || errno == EAGAIN) {
                continue;
            }
            r.status = FileStatus::missing;
            r.problem = std::string("cannot read file: ") + std::strerror(errno);
            r.text.clear();
            return r;
        }
        if (n == 0) {
            break; // truncated while reading: what is there is the file
        }
        got += static_cast<std::size_t>(n);
    }
    r.text.resize(got);
    r.status = FileStatus::ok;
    return r;
}

} // namespace wcsph::io
