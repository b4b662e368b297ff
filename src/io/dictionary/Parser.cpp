/// \file Parser.cpp
/// \brief Recursive-descent parser of OpenFOAM dictionary syntax into a detail::Tree:
/// keywords, sub-dictionaries, values, lists and dimension sets.
///
/// The value rule (see Dictionary.hpp) makes a missing ';' between entries an error instead
/// of a silent merge. Macros are expanded in Macros.cpp, directives read in Directives.cpp.

#include "io/dictionary/Parser.hpp"

#include <algorithm>

namespace wcsph::io::detail {

namespace fs = std::filesystem;

Context makeContext(const std::string& fileName) {
    Context ctx;
    const fs::path file(fileName);
    std::error_code ec;
    ctx.includeStack.push_back(fs::weakly_canonical(file, ec));
    // The case folder: the parent of system/ or constant/, else the file's own folder.
    const fs::path dir = file.parent_path();
    const std::string leaf = dir.filename().string();
    ctx.caseDir = (leaf == "system" || leaf == "constant") ? dir.parent_path() : dir;
    if (leaf == "uniform") { // <time>/uniform/time: the case is two levels up
        ctx.caseDir = dir.parent_path().parent_path();
    }
    if (ctx.caseDir.empty()) {
        ctx.caseDir = ".";
    }
    return ctx;
}

int treeDepth(const Tree& tree) {
    int depth = 0;
    for (const auto& child : tree) {
        depth = std::max(depth, 1 + treeDepth(child.second));
    }
    return depth;
}

std::size_t countTokens(const Tree& tree) {
    std::size_t n = tree.data().tokens.size() + 1;
    for (const auto& child : tree) {
        n += countTokens(child.second);
    }
    return n;
}

void Parser::checkDepth(int depth, int line, const std::string& key) const {
    if (depth > maxNestingDepth) {
        fail(line, key, "nesting deeper than " + std::to_string(maxNestingDepth) + " levels");
    }
}

void Parser::charge(std::size_t n, int line, const std::string& key) {
    ctx_.tokens += n;
    if (ctx_.tokens > maxExpandedTokens) {
        fail(line, key,
             "input too large after macro expansion (more than " +
                 std::to_string(maxExpandedTokens) + " tokens)");
    }
}

void Parser::parseEntries(Tree& dict, Scopes& scopes, int depth, int closeLine,
                          const std::string& openKey) {
    bool afterClose = false; // a ';' right after '}' is tolerated (a common habit)
    while (true) {
        lex_.setContext("");
        const Token& t = lex_.peek();
        if (t.type == TokenType::End) {
            if (closeLine > 0) {
                fail(closeLine, "",
                     "unterminated '{' opened for '" + openKey + "' (end of file reached)");
            }
            return;
        }
        if (t.isPunct('}')) {
            if (closeLine > 0) {
                lex_.next();
                return;
            }
            fail(t.line, "", "unexpected '}' (no '{' to close)");
        }
        if (t.isPunct(';')) {
            if (afterClose) {
                lex_.next();
                afterClose = false;
                continue;
            }
            fail(t.line, "", "unexpected ';' (no keyword before it)");
        }
        afterClose = false;
        if (t.type == TokenType::Punct) {
            fail(t.line, "", "unexpected '" + t.text + "' (expected a keyword)");
        }
        if (t.type == TokenType::Verbatim) {
            fail(t.line, "", "unexpected '#{' block (expected a keyword)");
        }
        if (t.type == TokenType::Directive) {
            directive(dict, scopes, depth);
            continue;
        }
        if (t.type == TokenType::Variable) {
            mergeDict(dict, scopes, depth);
            continue;
        }

        // keyword (a word or a quoted string; quoted regex keys are kept as plain keys)
        const Token key = lex_.next();
        if (key.text.empty()) {
            fail(key.line, "", "empty keyword");
        }
        lex_.setContext(key.text);
        checkDuplicate(dict, key);
        charge(1, key.line, key.text);
        if (lex_.peek().isPunct('{')) {
            readSubDict(dict, scopes, depth, key);
            afterClose = true;
            continue;
        }
        const std::vector<Token> raw = readValue(key, depth);
        if (copyDict(dict, scopes, depth, key, raw)) {
            continue;
        }
        Tree node;
        node.data().tokens = expand(raw, scopes, key.text);
        node.data().file = file_;
        node.data().line = key.line;
        putChild(dict, key.text, std::move(node));
    }
}

void Parser::checkDuplicate(const Tree& dict, const Token& key) const {
    const Tree* old = findChild(dict, key.text);
    if (!old || old->data().inherited) {
        return;
    }
    const Entry& first = old->data();
    fail(key.line, "",
         "duplicate keyword '" + key.text + "' (first defined " +
             (first.file == file_ ? "on line " + std::to_string(first.line)
                                  : "at " + first.file + ":" + std::to_string(first.line)) +
             ")");
}

void Parser::readSubDict(Tree& dict, Scopes& scopes, int depth, const Token& key) {
    const Token open = lex_.next();
    checkDepth(depth + 1, open.line, key.text);
    Tree child;
    child.data().isDict = true;
    child.data().file = file_;
    child.data().line = key.line;
    scopes.push_back(&child);
    parseEntries(child, scopes, depth + 1, open.line, key.text);
    scopes.pop_back();
    // An included file's own FoamFile header describes that file only.
    if (!(depth == includeDepth_ && key.text == "FoamFile")) {
        putChild(dict, key.text, std::move(child));
    }
}

std::vector<Token> Parser::readValue(const Token& key, int depth) {
    std::vector<Token> out;
    int prevEnd = key.line;
    bool haveItem = false;
    auto missing = [&](const Token& found) {
        const std::string what = haveItem ? "missing ';' after value" : "missing value or ';'";
        if (found.type == TokenType::End) {
            fail(prevEnd, key.text, what + " (end of file reached)");
        }
        fail(prevEnd, key.text,
             what + " (found " + found.quoted() + " on line " + std::to_string(found.line) + ")");
    };
    while (true) {
        const Token& t = lex_.peek();
        if (t.isPunct(';')) {
            lex_.next();
            return out;
        }
        if (t.type == TokenType::End || t.isPunct('}')) {
            missing(t);
        }
        // A size prefix N may stand on its own line before its list, as OpenFOAM writes
        // long lists; any other item must start on the line where the previous one ends.
        const bool sized = isUnsignedInteger(t) && lex_.peek(1).isPunct('(');
        if (t.line != prevEnd && !t.isPunct('(') && !sized) {
            missing(t);
        }
        if (sized) {
            out.push_back(lex_.next());
            readList(out, key.text, depth);
        } else if (t.isPunct('(')) {
            readList(out, key.text, depth);
        } else if (t.isPunct('[')) {
            readDimensions(out, key.text);
        } else if (t.type == TokenType::Punct) {
            if (t.isPunct('{')) {
                fail(t.line, key.text,
                     "unexpected '{' after the value (missing ';' before the sub-dictionary?)");
            }
            fail(t.line, key.text, "unexpected '" + t.text + "' in the value");
        } else if (t.type == TokenType::Directive) {
            fail(t.line, key.text, "directive '" + t.text + "' is not allowed in a value");
        } else {
            Token tok = lex_.next();
            prevEnd = tok.line;
            if (tok.type == TokenType::Verbatim) {
                for (char c : tok.text) {
                    prevEnd += c == '\n' ? 1 : 0;
                }
            }
            out.push_back(std::move(tok));
            haveItem = true;
            continue;
        }
        prevEnd = lex_.line();
        haveItem = true;
    }
}

void Parser::readList(std::vector<Token>& out, const std::string& key, int depth) {
    // Brackets open inside this list; '{' '}' hold dictionary-like list elements.
    std::vector<Token> open;
    open.push_back(lex_.next());
    out.push_back(open.back());
    while (!open.empty()) {
        checkDepth(depth + static_cast<int>(open.size()), open.back().line, key);
        const Token& top = open.back();
        const Token& t = lex_.peek();
        const char want = top.isPunct('(') ? ')' : '}';
        if (t.type == TokenType::End) {
            fail(top.line, key, "unterminated '" + top.text + "' (end of file reached)");
        }
        if (t.type == TokenType::Directive) {
            fail(t.line, key, "directive '" + t.text + "' is not allowed in a list");
        }
        if (t.isPunct(';') && want == ')') {
            fail(t.line, key,
                 "missing ')' for the '(' opened on line " + std::to_string(top.line) +
                     " (found ';')");
        }
        if ((t.isPunct(')') || t.isPunct('}')) && !t.isPunct(want)) {
            fail(t.line, key,
                 "unexpected '" + t.text + "' (the '" + top.text + "' opened on line " +
                     std::to_string(top.line) + " is still open)");
        }
        if (t.isPunct('[')) {
            readDimensions(out, key);
            continue;
        }
        if (t.isPunct(']')) {
            fail(t.line, key, "unexpected ']' in a list");
        }
        Token tok = lex_.next();
        charge(1, tok.line, key);
        if (tok.isPunct('(') || tok.isPunct('{')) {
            open.push_back(tok);
        } else if (tok.isPunct(want)) {
            open.pop_back();
        }
        out.push_back(std::move(tok));
    }
}

void Parser::readDimensions(std::vector<Token>& out, const std::string& key) {
    const Token open = lex_.next();
    out.push_back(open);
    while (true) {
        const Token& t = lex_.peek();
        if (t.isPunct(']')) {
            out.push_back(lex_.next());
            return;
        }
        if (t.type != TokenType::Word) {
            fail(open.line, key,
                 "unterminated '[' of dimensions (found " + t.quoted() +
                     (t.type == TokenType::End ? "" : " on line " + std::to_string(t.line)) +
                     ")");
        }
        charge(1, t.line, key);
        out.push_back(lex_.next());
    }
}

void parseInto(Tree& root, const std::string& text, const std::string& fileName) {
    Context ctx = makeContext(fileName);
    root.data().isDict = true;
    root.data().file = fileName;
    Lexer lex(text, fileName);
    Parser parser(ctx, lex, -1);
    Scopes scopes{&root};
    parser.parseEntries(root, scopes, 0, 0, "");
}

std::vector<Token> parseValueText(const std::string& text, const std::string& fileName,
                                  const std::string& key) {
    Lexer lex(text, fileName);
    lex.setContext(key);
    std::vector<Token> out;
    int depth = 0;
    while (true) {
        Token t = lex.next();
        if (t.type == TokenType::End) {
            break;
        }
        auto bad = [&](const std::string& why) {
            throw InputError(fileName, 0, key, "invalid value '" + text + "': " + why);
        };
        if (t.type == TokenType::Variable || t.type == TokenType::Directive) {
            bad("macros and directives are not allowed here");
        }
        if (t.isPunct(';') || t.isPunct('{') || t.isPunct('}')) {
            bad("'" + t.text + "' is not allowed in a value");
        }
        if (t.isPunct('(') || t.isPunct('[')) {
            if (++depth > maxNestingDepth) {
                bad("nesting too deep");
            }
        } else if (t.isPunct(')') || t.isPunct(']')) {
            if (--depth < 0) {
                bad("unbalanced '" + t.text + "'");
            }
        }
        out.push_back(std::move(t));
    }
    if (depth != 0) {
        throw InputError(fileName, 0, key, "invalid value '" + text + "': unbalanced brackets");
    }
    return out;
}

} // namespace wcsph::io::detail
