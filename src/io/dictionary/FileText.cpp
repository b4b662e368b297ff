/// \file FileText.cpp
/// \brief Reading a dictionary file's text, with the size limit and the binary-file check.

#include "io/dictionary/DictionaryImpl.hpp"

#include <algorithm>
#include <fstream>

namespace wcsph::io::detail {

bool readFileText(const std::string& path, std::string& text, const std::string& file,
                  int line, const std::string& key) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return false;
    }
    // Read in chunks up to the limit: a size reported by the file system (or none, for
    // /proc files) is not trusted.
    text.clear();
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, static_cast<std::size_t>(in.gcount()));
        if (text.size() > maxFileSize) {
            throw InputError(file, line, key,
                             "file '" + path + "' is larger than " +
                                 std::to_string(maxFileSize >> 20) + " MiB");
        }
    }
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
