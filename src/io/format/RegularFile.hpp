#pragma once
/// \file RegularFile.hpp
/// \brief Reading an input file that must be a regular file, bounded in size.
///
/// Every reader of a case file (dictionaries, #include targets, field files, uniform/time)
/// goes through readRegularFile: a named pipe must not block the application in open(), a
/// character device (/dev/zero, /dev/urandom) must not be read without end, a directory or
/// a socket is named as such. The file is opened O_RDONLY | O_NONBLOCK | O_CLOEXEC, checked
/// with fstat (the checked object is the one read: no race between a stat and the open),
/// and at most min(st_size, limit) bytes are read.

#include <cstddef>
#include <filesystem>
#include <string>

namespace wcsph::io {

enum class FileStatus {
    ok,         ///< read; 'text' holds the file
    missing,    ///< cannot be opened (no such file, no permission)
    notRegular, ///< a directory, named pipe, device or socket
    tooLarge,   ///< larger than the limit
};

struct FileRead {
    FileStatus status = FileStatus::missing;
    std::string text;
    /// For a status other than ok: what is wrong, ready for a message, e.g. "not a regular
    /// file (a named pipe)", "is a directory", "cannot open file: Permission denied",
    /// "file is larger than 64 MiB (70000000 bytes)".
    std::string problem;
    std::size_t size = 0; ///< st_size of the file (ok and tooLarge)
};

/// Read 'path' whole when it is a regular file of at most 'limit' bytes.
FileRead readRegularFile(const std::filesystem::path& path, std::size_t limit);

/// "a named pipe", "a character device", "a block device", "a socket", "a directory" ...
/// for the st_mode of a non-regular file.
std::string fileKindName(unsigned mode);

/// A size limit in words: "64 MiB", "4 GiB", or bytes.
std::string sizeInWords(std::size_t bytes);

} // namespace wcsph::io
