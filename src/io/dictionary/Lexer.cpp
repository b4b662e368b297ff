/// \file Lexer.cpp
/// \brief The tokenizer: comments skipped, strings unescaped, macros and directives marked.

#include "io/dictionary/Lexer.hpp"

#include "core/Error.hpp"
#include "io/format/TextBytes.hpp"

#include <cctype>

namespace wcsph::io::detail {

namespace {

bool isLetter(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
}

/// Directives whose arguments run to the end of the line and are not OpenFOAM tokens
/// (function-object calls such as `#includeFunc singleGraph(start=(0 0 0), end=(1 0 0))`).
bool isLineDirective(const std::string& name) {
    return name == "#includeFunc" || name == "#includeFunctionObject" ||
           name == "#includeModel";
}

/// Bytes that are neither text nor whitespace: a binary file, or a copy gone wrong.
bool isControlChar(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && !isSpaceChar(c)) || u == 0x7f;
}

std::string hexCode(char c) {
    static const char* hex = "0123456789abcdef";
    const auto u = static_cast<unsigned char>(c);
    return std::string("0x") + hex[u >> 4] + hex[u & 15];
}

} // namespace

Lexer::Lexer(const std::string& text, std::string fileName)
    : text_(text), fileName_(std::move(fileName)) {
    // Editors on Windows may save UTF-8 with a byte-order mark; shown raw it is invisible
    // and the first keyword looks unknown for no visible reason.
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) {
        throw InputError(fileName_, 1, "",
                         "byte-order mark (U+FEFF) at the start of the file: save it as "
                         "UTF-8 without BOM (or plain ASCII)");
    }
}

void Lexer::checkWordByte(int line, const std::string& before) const {
    // Keywords, numbers and words are ASCII. A no-break space or another non-ASCII
    // character is named, never printed raw (it would look like a plain space).
    const auto u = static_cast<unsigned char>(text_[pos_]);
    if (u < 0x80) {
        checkText(text_[pos_], line);
        return;
    }
    std::size_t n = 1;
    std::string message = io::oddCharName(text_, pos_, &n);
    if (!before.empty()) {
        message += " after '" + io::printable(before) + "'";
    } else {
        std::string after;
        for (std::size_t i = pos_ + n; i < text_.size() && after.size() < 40; ++i) {
            const char a = text_[i];
            if (isSpaceChar(a) || isPunctChar(a) || a == '"' || io::isOddByte(static_cast<unsigned char>(a))) {
                break;
            }
            after += a;
        }
        if (!after.empty()) {
            message += " before '" + after + "'";
        }
    }
    message += " (keywords, numbers and words must be ASCII)";
    throw InputError(fileName_, line, context_, message);
}

void Lexer::fail(int line, const std::string& message) const {
    throw InputError(fileName_, line, context_, message);
}

const Token& Lexer::peek(std::size_t k) {
    while (ahead_.size() <= k) {
        if (!ahead_.empty() && ahead_.back().type == TokenType::End) {
            return ahead_.back();
        }
        ahead_.push_back(scan());
    }
    return ahead_[k];
}

Token Lexer::next() {
    Token t;
    if (ahead_.empty()) {
        t = scan();
    } else {
        t = std::move(ahead_.front());
        ahead_.pop_front();
    }
    if (t.type != TokenType::End) {
        lastLine_ = t.line;
        lastEnd_ = t.end;
    }
    return t;
}

void Lexer::skipSpaceAndComments() {
    while (pos_ < text_.size()) {
        const char c = text_[pos_];
        if (c == '\n') {
            ++lineNo_;
            ++pos_;
        } else if (isSpaceChar(c)) {
            ++pos_;
        } else if (c == '/' && at(pos_ + 1) == '/') {
            while (pos_ < text_.size() && text_[pos_] != '\n') {
                ++pos_;
            }
        } else if (c == '/' && at(pos_ + 1) == '*') {
            const int start = lineNo_;
            pos_ += 2;
            bool closed = false;
            while (pos_ < text_.size()) {
                if (text_[pos_] == '*' && at(pos_ + 1) == '/') {
                    pos_ += 2;
                    closed = true;
                    break;
                }
                if (text_[pos_] == '\n') {
                    ++lineNo_;
                }
                ++pos_;
            }
            if (!closed) {
                // Named without the keyword: a comment belongs to no entry.
                throw InputError(fileName_, start, "",
                                 "unterminated comment '/*' (end of file reached)");
            }
        } else {
            return;
        }
    }
}

Token Lexer::scan() {
    Token t = scanToken();
    t.end = pos_;
    return t;
}

void Lexer::checkText(char c, int line) const {
    // Outside comments every byte is text, so no keyword holds a control character (the
    // tree splits no key: see childPath in DictionaryImpl.hpp).
    if (isControlChar(c)) {
        throw InputError(fileName_, line, context_,
                         "control character " + hexCode(c) + " in the input (not a text file?)");
    }
}

Token Lexer::scanToken() {
    skipSpaceAndComments();
    Token t;
    t.line = lineNo_;
    if (pos_ >= text_.size()) {
        t.type = TokenType::End;
        return t;
    }
    const char c = text_[pos_];
    checkWordByte(t.line, "");

    if (isPunctChar(c)) {
        t.type = TokenType::Punct;
        t.text = std::string(1, c);
        ++pos_;
        return t;
    }

    if (c == '"') {
        t.type = TokenType::String;
        ++pos_;
        while (true) {
            if (pos_ >= text_.size() || text_[pos_] == '\n') {
                fail(t.line, "unterminated string: no closing '\"' on the line where it starts");
            }
            const char s = text_[pos_];
            checkText(s, t.line);
            if (s == '"') {
                ++pos_;
                break;
            }
            if (s == '\\' && pos_ + 1 < text_.size()) {
                const char e = text_[pos_ + 1];
                if (e == '"' || e == '\\') {
                    t.text += e;
                    pos_ += 2;
                    continue;
                }
                if (e == '\n') { // line continuation
                    ++lineNo_;
                    pos_ += 2;
                    continue;
                }
            }
            t.text += s;
            ++pos_;
        }
        return t;
    }

    if (c == '$') {
        t.type = TokenType::Variable;
        ++pos_;
        if (at(pos_) == '{') {
            const std::size_t close = text_.find('}', pos_);
            const std::size_t newline = text_.find('\n', pos_);
            if (close == std::string::npos || close > newline) {
                fail(t.line, "unterminated '${' (no closing '}' on the same line)");
            }
            t.text = text_.substr(pos_ + 1, close - pos_ - 1);
            pos_ = close + 1;
        } else {
            while (pos_ < text_.size() && !isSpaceChar(text_[pos_]) && !isPunctChar(text_[pos_]) &&
                   text_[pos_] != '"' &&
                   !(text_[pos_] == '/' && (at(pos_ + 1) == '/' || at(pos_ + 1) == '*'))) {
                checkWordByte(t.line, t.text);
                t.text += text_[pos_++];
            }
        }
        if (t.text.empty()) {
            fail(t.line, "'$' without a macro name");
        }
        return t;
    }

    if (c == '#') {
        if (at(pos_ + 1) == '{') {
            t.type = TokenType::Verbatim;
            const std::size_t close = text_.find("#}", pos_ + 2);
            if (close == std::string::npos) {
                fail(t.line, "unterminated '#{' block (end of file reached)");
            }
            t.text = text_.substr(pos_ + 2, close - pos_ - 2);
            for (char x : t.text) {
                lineNo_ += x == '\n' ? 1 : 0;
            }
            pos_ = close + 2;
            return t;
        }
        t.type = TokenType::Directive;
        t.text.assign(1, '#');
        ++pos_;
        while (pos_ < text_.size() && isLetter(text_[pos_])) {
            t.text += text_[pos_++];
        }
        if (pos_ < text_.size() && static_cast<unsigned char>(text_[pos_]) >= 0x80) {
            checkWordByte(t.line, t.text);
        }
        if (t.text.size() == 1) {
            fail(t.line, "'#' without a directive name");
        }
        if (isLineDirective(t.text)) {
            // The arguments may use parentheses over several lines; keep them balanced.
            int depth = 0;
            while (pos_ < text_.size()) {
                const char r = text_[pos_];
                if (r == '\n') {
                    if (depth <= 0) {
                        break;
                    }
                    ++lineNo_;
                }
                depth += r == '(' ? 1 : (r == ')' ? -1 : 0);
                t.rest += r;
                ++pos_;
            }
        }
        return t;
    }

    // A word. Words that start with a letter may hold balanced parentheses, as OpenFOAM's
    // do (div(phi,U), mag(U)); numbers stop at '(' so that 2(0.1 0.2) is a sized list.
    t.type = TokenType::Word;
    const bool parensAllowed = isLetter(c);
    int depth = 0;
    while (pos_ < text_.size()) {
        const char w = text_[pos_];
        if (isSpaceChar(w) || w == '"' || w == ';' || w == '{' || w == '}' || w == '[' || w == ']') {
            break;
        }
        if (w == '/' && (at(pos_ + 1) == '/' || at(pos_ + 1) == '*')) {
            break;
        }
        checkWordByte(t.line, t.text);
        if (w == '(') {
            if (!parensAllowed) {
                break;
            }
            ++depth;
        } else if (w == ')') {
            if (depth == 0) {
                break;
            }
            --depth;
        }
        t.text += w;
        ++pos_;
    }
    if (depth != 0) {
        fail(t.line, "unbalanced '(' in word '" + t.text + "'");
    }
    return t;
}

} // namespace wcsph::io::detail
