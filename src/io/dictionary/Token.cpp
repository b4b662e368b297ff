/// \file Token.cpp
/// \brief How tokens are written back: source text, quoting, joining.

#include "io/dictionary/Token.hpp"

namespace wcsph::io::detail {

std::string quoteString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
        }
        out += c;
    }
    return out + "\"";
}

bool isPlainWord(const std::string& word) {
    if (word.empty() || word[0] == '$' || word[0] == '#') {
        return false;
    }
    for (std::size_t i = 0; i < word.size(); ++i) {
        const char c = word[i];
        if (isSpaceChar(c) || isPunctChar(c) || c == '"' || c == '\0') {
            return false;
        }
        if (c == '/' && i + 1 < word.size() && (word[i + 1] == '/' || word[i + 1] == '*')) {
            return false;
        }
    }
    return true;
}

std::string Token::source() const {
    switch (type) {
    case TokenType::String:
        return quoteString(text);
    case TokenType::Variable:
        return "$" + text;
    case TokenType::Verbatim:
        return "#{" + text + "#}";
    case TokenType::End:
        return "";
    default:
        return text;
    }
}

std::string Token::quoted() const {
    if (type == TokenType::End) {
        return "end of file";
    }
    std::string s(1, '\'');
    s += source();
    s += '\'';
    return s;
}

std::string joinTokens(const std::vector<Token>& tokens, std::size_t begin, std::size_t end) {
    std::string out;
    bool noSpace = true;
    for (std::size_t i = begin; i < end && i < tokens.size(); ++i) {
        const Token& t = tokens[i];
        const bool closing = t.isPunct(')') || t.isPunct(']') || t.isPunct(';');
        if (!noSpace && !closing) {
            out += ' ';
        }
        out += t.source();
        noSpace = t.isPunct('(') || t.isPunct('[');
    }
    return out;
}
bool isUnsignedInteger(const Token& t) {
    if (t.type != TokenType::Word || t.text.empty() || t.text.size() > 18) {
        return false;
    }
    for (char c : t.text) {
        if (c < '0' || c > '9') {
            return false;
        }
    }
    return true;
}

} // namespace wcsph::io::detail
