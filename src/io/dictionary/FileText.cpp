/// \file FileText.cpp
/// \brief Reading a dictionary file's text, with the size limit and the binary-file check.

#include "io/dictionary/DictionaryImpl.hpp"

#include <algorithm>
#include "io/format/RegularFile.hpp"

namespace wcsph::io::detail {

bool readFileText(const std::string& path, std::string& text, const std::string& file,
                  int line, const std::string& key) {
    // Only a regular file is read, and no more of it than the limit: a named pipe would
    // block in open(), /dev/zero would be read without end (io/format/RegularFile.hpp).
    FileRead r = readRegularFile(path, maxFileSize);
    if (r.status == FileStatus::missing) {
        return false;
    }
    if (r.status == FileStatus::notRegular) {
        throw InputError(path, 0, "", r.problem);
    }
    if (r.status == FileStatus::tooLarge) {
        throw InputError(file, line, key,
                         "file '" + path + "' is larger than " + sizeInWords(maxFileSize) +
                             " (" + std::to_string(r.size) + " bytes)");
    }
    text = std::move(r.text);
    // A binary file given for a dictionary (a field file, an image, a copy gone wrong)
    // would otherwise be reported through its raw bytes, garbage on the terminal: name the
    // first control character instead. Tabs, form feeds and CR (DOS files) are text.
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') ||
            c == 0x7f) {
            static const char* hex = "0123456789abcdef";
            const std::string code = std::string("0x") + hex[c >> 4] + hex[c & 15];
            const auto end = text.begin() + static_cast<std::ptrdiff_t>(i);
            const int at = 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
            throw InputError(path, at, "",
                             "not a text file (control character " + code + " at byte " +
                                 std::to_string(i) + "): expected an OpenFOAM dictionary");
        }
    }
    return true;
}

} // namespace wcsph::io::detail
