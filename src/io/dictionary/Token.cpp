#include "io/dictionary/Token.hpp"

#include "core/Error.hpp"

#include <cctype>
#include <cstring>

namespace wcsph::io::detail {

namespace {

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

bool isPunctChar(char c) {
    return c == ';' || c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']';
}

bool isLetter(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
}

/// Directives whose arguments run to the end of the line and are not OpenFOAM tokens
/// (function-object calls such as `#includeFunc singleGraph(start=(0 0 0), end=(1 0 0))`).
bool isLineDirective(const std::string& name) {
    return name == "#includeFunc" || name == "#includeFunctionObject" ||
           name == "#includeModel";
}

} // namespace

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
        if (isSpace(c) || isPunctChar(c) || c == '"' || c == '\0') {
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

Lexer::Lexer(const std::string& text, std::string fileName)
    : text_(text), fileName_(std::move(fileName)) {}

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
    }
    return t;
}

void Lexer::skipSpaceAndComments() {
    while (pos_ < text_.size()) {
        const char c = text_[pos_];
        if (c == '\n') {
            ++lineNo_;
            ++pos_;
        } else if (isSpace(c)) {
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
    skipSpaceAndComments();
    Token t;
    t.line = lineNo_;
    if (pos_ >= text_.size()) {
        t.type = TokenType::End;
        return t;
    }
    const char c = text_[pos_];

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
            while (pos_ < text_.size() && !isSpace(text_[pos_]) && !isPunctChar(text_[pos_]) &&
                   text_[pos_] != '"' &&
                   !(text_[pos_] == '/' && (at(pos_ + 1) == '/' || at(pos_ + 1) == '*'))) {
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
        if (isSpace(w) || w == '"' || w == ';' || w == '{' || w == '}' || w == '[' || w == ']') {
            break;
        }
        if (w == '/' && (at(pos_ + 1) == '/' || at(pos_ + 1) == '*')) {
            break;
        }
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
