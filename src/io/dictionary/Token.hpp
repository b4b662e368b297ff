#pragma once
/// \file Token.hpp
/// \brief Tokens of OpenFOAM dictionary syntax and the tokenizer (internal to the library).

#include <deque>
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

/// Incremental tokenizer, so that the parser can name the keyword it is reading when a
/// token is malformed. Comments are skipped; #includeFunc-like lines become one Directive
/// token (the rest of the line in Token::rest). Throws InputError on an unterminated string,
/// comment, ${...} or #{ block, and on a word with unbalanced '('.
class Lexer {
public:
    Lexer(const std::string& text, std::string fileName);

    /// The k-th next token without consuming it (type End at the end of the input).
    const Token& peek(std::size_t k = 0);
    Token next();
    /// Line of the last consumed token (1 before the first).
    int line() const { return lastLine_; }
    /// Keyword named in lexical errors (the entry being read), may be empty.
    void setContext(const std::string& keyword) { context_ = keyword; }
    const std::string& fileName() const { return fileName_; }

private:
    Token scan();
    void skipSpaceAndComments();
    [[noreturn]] void fail(int line, const std::string& message) const;
    char at(std::size_t i) const { return i < text_.size() ? text_[i] : '\0'; }

    const std::string& text_;
    std::string fileName_;
    std::string context_;
    std::size_t pos_ = 0;
    int lineNo_ = 1;
    int lastLine_ = 1;
    std::deque<Token> ahead_;
};

/// True if 'word' can be written unquoted as a keyword or word value.
bool isPlainWord(const std::string& word);
/// Quote a string for a dictionary file, escaping '"' and '\'.
std::string quoteString(const std::string& s);
/// Join tokens with single spaces, no space inside brackets: "(0.36 0)", "[0 2 -1 0 0 0 0] 1e-06".
std::string joinTokens(const std::vector<Token>& tokens, std::size_t begin, std::size_t end);

} // namespace wcsph::io::detail
