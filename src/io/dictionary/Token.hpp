#pragma once
/// \file Token.hpp
/// \brief A token of OpenFOAM dictionary syntax and how it is written (internal to the library).

#include <string>
#include <vector>

namespace wcsph::io::detail {

enum class TokenType {
    Word,      ///< keyword, number, switch, bare word (numbers stay text until get<T>)
    String,    ///< "quoted string", text without the quotes, escapes resolved
    Punct,     ///< one of ; { } ( ) [ ]
    Variable,  ///< $name or ${name}; text is the name without '$' and braces
    Directive, ///< #include, #remove, ...; text includes the '#'
    Verbatim,  ///< #{ ... #} code block; text is the content between the markers
    End,       ///< end of input
};

struct Token {
    TokenType type = TokenType::Word;
    std::string text;
    int line = 0;
    /// Offset one past the token in the lexed text (where a reader of a non-dictionary body,
    /// such as a field file after its FoamFile header, takes over).
    std::size_t end = 0;
    /// For #includeFunc and similar: the rest of the line, which the parser ignores.
    std::string rest;

    bool isPunct(char c) const {
        return type == TokenType::Punct && text.size() == 1 && text[0] == c;
    }
    /// The token as written in a dictionary file (strings quoted and escaped).
    std::string source() const;
    /// The token as quoted in an error message: 'x', or "end of file".
    std::string quoted() const;
};

inline bool isSpaceChar(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

inline bool isPunctChar(char c) {
    return c == ';' || c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']';
}

/// True if 'word' can be written unquoted as a keyword or word value.
bool isPlainWord(const std::string& word);
/// Quote a string for a dictionary file, escaping '"' and '\'.
std::string quoteString(const std::string& s);
/// A plain unsigned integer word of at most 18 digits: the size prefix N of a list N( ... ).
bool isUnsignedInteger(const Token& t);
/// Join tokens with single spaces, no space inside brackets: "(0.36 0)", "[0 2 -1 0 0 0 0] 1e-06".
std::string joinTokens(const std::vector<Token>& tokens, std::size_t begin, std::size_t end);

} // namespace wcsph::io::detail
