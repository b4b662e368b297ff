/// \file TextBytes.cpp
/// \brief Names of odd bytes in text (see TextBytes.hpp).

#include "io/format/TextBytes.hpp"

#include <cstdio>

namespace wcsph::io {

namespace {

std::string hex2(unsigned char c) {
    static const char* hex = "0123456789abcdef";
    return std::string("0x") + hex[c >> 4] + hex[c & 15];
}

/// Decode one UTF-8 sequence at s[i]; 0 if it is not valid UTF-8.
std::size_t decodeUtf8(const std::string& s, std::size_t i, unsigned& cp) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    if (b0 >= 0xc2 && b0 <= 0xdf) {
        n = 2;
        cp = b0 & 0x1fu;
    } else if (b0 >= 0xe0 && b0 <= 0xef) {
        n = 3;
        cp = b0 & 0x0fu;
    } else if (b0 >= 0xf0 && b0 <= 0xf4) {
        n = 4;
        cp = b0 & 0x07u;
    } else {
        return 0;
    }
    if (i + n > s.size()) {
        return 0;
    }
    for (std::size_t k = 1; k < n; ++k) {
        const auto b = static_cast<unsigned char>(s[i + k]);
        if ((b & 0xc0) != 0x80) {
            return 0;
        }
        cp = (cp << 6) | (b & 0x3fu);
    }
    if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10ffff)) ||
        (cp >= 0xd800 && cp <= 0xdfff)) {
        return 0;
    }
    return n;
}

std::string codePoint(unsigned cp) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "U+%04X", cp);
    return buf;
}

const char* unicodeName(unsigned cp) {
    switch (cp) {
    case 0x00a0: return "no-break space";
    case 0x00ad: return "soft hyphen";
    case 0x2002: return "en space";
    case 0x2003: return "em space";
    case 0x2009: return "thin space";
    case 0x200b: return "zero-width space";
    case 0x200c: return "zero-width non-joiner";
    case 0x200d: return "zero-width joiner";
    case 0x2010: return "hyphen";
    case 0x2013: return "en dash";
    case 0x2014: return "em dash";
    case 0x2018: return "left single quotation mark";
    case 0x2019: return "right single quotation mark";
    case 0x201c: return "left double quotation mark";
    case 0x201d: return "right double quotation mark";
    case 0x202f: return "narrow no-break space";
    case 0x2212: return "minus sign";
    case 0x3000: return "ideographic space";
    case 0xfeff: return "byte-order mark";
    default: return nullptr;
    }
}

} // namespace

std::string oddCharName(const std::string& s, std::size_t i, std::size_t* length) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (length) {
        *length = 1;
    }
    if (c < 0x80) {
        return "control character " + hex2(c) + " (not a text file?)";
    }
    unsigned cp = 0;
    const std::size_t n = decodeUtf8(s, i, cp);
    if (n == 0) {
        return "byte " + hex2(c) + " (not UTF-8 text)";
    }
    if (length) {
        *length = n;
    }
    std::string name = codePoint(cp);
    if (const char* u = unicodeName(cp)) {
        name += std::string(" ") + u;
    }
    return name;
}

std::string printable(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (!isOddByte(c)) {
            out += text[i++];
            continue;
        }
        std::size_t n = 1;
        unsigned cp = 0;
        if (c >= 0x80 && (n = decodeUtf8(text, i, cp)) > 0) {
            out += "<" + codePoint(cp) + ">";
        } else {
            n = 1;
            out += "<" + hex2(c) + ">";
        }
        i += n;
    }
    return out;
}

std::string describeOddBytes(const std::string& token) {
    std::size_t i = 0;
    while (i < token.size() && !isOddByte(static_cast<unsigned char>(token[i]))) {
        ++i;
    }
    if (i == token.size()) {
        return "";
    }
    std::size_t n = 1;
    const std::string name = oddCharName(token, i, &n);
    if (static_cast<unsigned char>(token[i]) < 0x80) {
        return name; // a control character: the text is binary, its neighbours say nothing
    }
    const std::string before = printable(token.substr(0, i));
    const std::string after = printable(token.substr(i + n));
    if (!before.empty()) {
        return name + " after '" + before + "'";
    }
    if (!after.empty()) {
        return name + " before '" + after + "'";
    }
    return name;
}

} // namespace wcsph::io
