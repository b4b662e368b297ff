/// \file Macros.cpp
/// \brief $macro expansion, as OpenFOAM does it: while reading, from the entries read so far.
///
/// $name (searched from the current scope outwards), $sub.name, $sub/name, ${sub/name},
/// $..name (one more '.' per level up), $:name or $/name (top level). `key $sub;` copies a
/// sub-dictionary; `$sub;` merges its entries, which later entries may override.

#include "io/dictionary/Parser.hpp"

namespace wcsph::io::detail {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::string cur;
    for (char c : s) {
        if (c == sep) {
            parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    parts.push_back(cur);
    return parts;
}

/// Follow parts[first..] down from 'node' through sub-dictionaries.
const Tree* descend(const Tree* node, const std::vector<std::string>& parts, std::size_t first) {
    for (std::size_t i = first; i < parts.size() && node; ++i) {
        if (!node->data().isDict || parts[i].empty()) {
            return nullptr;
        }
        node = findChild(*node, parts[i]);
    }
    return node;
}

/// Look 'name' up in scopes[0..last], innermost first; a scoped name (a.b or a/b) finds its
/// first component that way and descends from there.
const Tree* lookupFrom(const Scopes& scopes, std::size_t last, const std::string& name) {
    if (name.empty()) {
        return nullptr;
    }
    for (std::size_t i = last + 1; i-- > 0;) {
        if (const Tree* n = findChild(*scopes[i], name)) {
            return n;
        }
    }
    const char sep = name.find('/') != std::string::npos ? '/' : '.';
    const std::vector<std::string> parts = split(name, sep);
    if (parts.size() < 2) {
        return nullptr;
    }
    std::size_t level = last;
    std::size_t first = 0;
    // "../x" (slash form) climbs one scope per "..".
    while (sep == '/' && first < parts.size() && parts[first] == "..") {
        level = level > 0 ? level - 1 : 0;
        ++first;
    }
    if (first == parts.size()) {
        return nullptr;
    }
    if (first > 0) {
        return descend(scopes[level], parts, first);
    }
    for (std::size_t i = level + 1; i-- > 0;) {
        if (const Tree* n = findChild(*scopes[i], parts[0])) {
            if (const Tree* d = descend(n, parts, 1)) {
                return d;
            }
        }
    }
    return nullptr;
}

const Tree* resolve(const Scopes& scopes, const std::string& name) {
    if (name.empty() || scopes.empty()) {
        return nullptr;
    }
    if (name[0] == ':' || name[0] == '/') { // from the top level
        return lookupFrom(scopes, 0, name.substr(1));
    }
    if (name[0] == '.') { // $.x this scope, $..x parent, $...x grandparent ...
        std::size_t dots = 0;
        while (dots < name.size() && name[dots] == '.') {
            ++dots;
        }
        const std::size_t up = dots - 1;
        const std::size_t level = up < scopes.size() ? scopes.size() - 1 - up : 0;
        return lookupFrom(scopes, level, name.substr(dots));
    }
    return lookupFrom(scopes, scopes.size() - 1, name);
}

} // namespace


std::vector<Token> Parser::expand(const std::vector<Token>& raw, const Scopes& scopes,
                                  const std::string& key) {
    std::vector<Token> out;
    out.reserve(raw.size());
    for (const Token& t : raw) {
        if (t.type != TokenType::Variable) {
            out.push_back(t);
            continue;
        }
        const Tree* from = resolve(scopes, t.text);
        if (!from) {
            fail(t.line, key, "macro '$" + t.text + "' is not defined");
        }
        if (from->data().isDict) {
            fail(t.line, key,
                 "macro '$" + t.text +
                     "' names a sub-dictionary: use it alone ('" + key + " $" + t.text +
                     ";') or as '$" + t.text + ";'");
        }
        charge(from->data().tokens.size(), t.line, key);
        for (Token e : from->data().tokens) {
            e.line = t.line;
            out.push_back(std::move(e));
        }
    }
    return out;
}

bool Parser::copyDict(Tree& dict, const Scopes& scopes, int depth, const Token& key,
                      const std::vector<Token>& raw) {
    if (raw.size() != 1 || raw[0].type != TokenType::Variable) {
        return false;
    }
    const Tree* from = resolve(scopes, raw[0].text);
    if (!from || !from->data().isDict) {
        return false; // a primitive macro: expand() takes it
    }
    charge(countTokens(*from), key.line, key.text);
    checkDepth(depth + 1 + treeDepth(*from), key.line, key.text);
    Tree copy = *from;
    copy.data().file = file_;
    copy.data().line = key.line;
    copy.data().inherited = false;
    putChild(dict, key.text, std::move(copy));
    return true;
}

void Parser::mergeDict(Tree& dict, const Scopes& scopes, int depth) {
    const Token var = lex_.next();
    const Token& semi = lex_.peek();
    if (!semi.isPunct(';')) {
        fail(var.line, "",
             "missing ';' after '$" + var.text + "' (found " + semi.quoted() +
                 (semi.type == TokenType::End ? "" : " on line " + std::to_string(semi.line)) +
                 ")");
    }
    lex_.next();
    const Tree* from = resolve(scopes, var.text);
    if (!from) {
        fail(var.line, "", "macro '$" + var.text + "' is not defined");
    }
    if (!from->data().isDict) {
        fail(var.line, "",
             "'$" + var.text + ";' merges a sub-dictionary, but '" + var.text +
                 "' is a primitive entry");
    }
    charge(countTokens(*from), var.line, "");
    checkDepth(depth + treeDepth(*from), var.line, "");
    // A copy first: an entry of 'from' may replace 'from' itself (`a { a 1; } $a;`).
    Tree entries = *from;
    for (auto& [key, node] : entries) {
        node.data().inherited = true;
        putChild(dict, key, std::move(node));
    }
}

} // namespace wcsph::io::detail
