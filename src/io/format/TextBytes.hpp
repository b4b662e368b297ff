#pragma once
/// \file TextBytes.hpp
/// \brief Naming bytes that do not belong in OpenFOAM text, instead of printing them raw.
///
/// Keywords, numbers and words of dictionaries and ascii field files are ASCII. A UTF-8
/// byte-order mark, a no-break space pasted from a web page or a word processor, or binary
/// bytes would otherwise be shown raw (invisible, or garbage on the terminal). The lexer of
/// dictionaries and the field reader name them: "U+00A0 no-break space after 'dx'",
/// "control character 0x01 (not a text file?)", "byte 0xff (not UTF-8 text)".

#include <cstddef>
#include <string>

namespace wcsph::io {

/// A byte that is neither printable ASCII nor ASCII whitespace (tab, newline, CR, FF, VT).
inline bool isOddByte(unsigned char c) {
    return c >= 0x80 || c == 0x7f ||
           (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v');
}

/// The name of the character starting at s[i] (an odd byte), and its length in bytes:
/// "U+00A0 no-break space", "U+FEFF byte-order mark", "U+00E9", "control character 0x01
/// (not a text file?)", "byte 0xff (not UTF-8 text)".
std::string oddCharName(const std::string& s, std::size_t i, std::size_t* length = nullptr);

/// The first odd byte of 'token' named with where it is: "U+00A0 no-break space after
/// 'dx'", "... before '1011'" or "... in 'a<U+00E9>b'"; "" when the token is plain ASCII.
/// 'token' itself is never echoed raw: the shown neighbours are its ASCII parts.
std::string describeOddBytes(const std::string& token);

/// 'text' with every odd character replaced by <U+XXXX> or <0xNN>, for quoting a token in
/// a message.
std::string printable(const std::string& text);

} // namespace wcsph::io
