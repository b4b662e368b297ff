#pragma once
/// \file Lexer.hpp
/// \brief The tokenizer of OpenFOAM dictionary syntax (internal to the library).

#include "io/dictionary/Token.hpp"

#include <deque>
#include <string>

namespace wcsph::io::detail {

/// Incremental tokenizer, so that the parser can name the keyword it is reading when a
/// token is malformed. Comments are skipped; #includeFunc-like lines become one Directive
/// token (the rest of the line in Token::rest). Throws InputError on an unterminated string,
/// comment, ${...} or #{ block, on a word with unbalanced '(', and on a control character
/// outside comments and #{ blocks.
class Lexer {
public:
    Lexer(const std::string& text, std::string fileName);

    /// The k-th next token without consuming it (type End at the end of the input).
    const Token& peek(std::size_t k = 0);
    Token next();
    /// Line of the last consumed token (1 before the first).
    int line() const { return lastLine_; }
    /// Offset one past the last consumed token (0 before the first): where a reader of a
    /// body that is not a dictionary takes over.
    std::size_t consumedEnd() const { return lastEnd_; }
    /// Keyword named in lexical errors (the entry being read), may be empty.
    void setContext(const std::string& keyword) { context_ = keyword; }
    const std::string& fileName() const { return fileName_; }

private:
    Token scan();     ///< scanToken() with Token::end set
    Token scanToken();
    void checkText(char c, int line) const;
    /// The byte at pos_ inside a word: a control or non-ASCII character is an error that
    /// names it ("U+00A0 no-break space after 'dx'"); 'before' is the word read so far.
    void checkWordByte(int line, const std::string& before) const;
    void skipSpaceAndComments();
    [[noreturn]] void fail(int line, const std::string& message) const;
    char at(std::size_t i) const { return i < text_.size() ? text_[i] : '\0'; }

    const std::string& text_;
    std::string fileName_;
    std::string context_;
    std::size_t pos_ = 0;
    int lineNo_ = 1;
    int lastLine_ = 1;
    std::size_t lastEnd_ = 0;
    std::deque<Token> ahead_;
};

} // namespace wcsph::io::detail
