/// \file Parser.cpp
/// \brief Recursive-descent parser of OpenFOAM dictionary syntax into a detail::Tree.
///
/// Macros ($name, $sub.name, $sub/name, ${sub/name}, $..name, $:top.name) are expanded while
/// reading, from the entries read so far, as OpenFOAM does. #include reads the file relative to
/// the including one into the current scope. The value rule (see Dictionary.hpp) makes a
/// missing ';' between entries an error instead of a silent merge.

#include "io/dictionary/DictionaryImpl.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace wcsph::io::detail {

namespace fs = std::filesystem;

const Tree* findChild(const Tree& tree, const std::string& key) {
    const auto it = tree.find(key);
    return it == tree.not_found() ? nullptr : &it->second;
}

Tree* findChild(Tree& tree, const std::string& key) {
    const auto it = tree.find(key);
    return it == tree.not_found() ? nullptr : &it->second;
}

bool readFileText(const std::string& path, std::string& text, const std::string& file,
                  int line, const std::string& key) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return false;
    }
    // Read in chunks up to the limit: a size reported by the file system (or none, for
    // /proc files) is not trusted.
    text.clear();
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, static_cast<std::size_t>(in.gcount()));
        if (text.size() > maxFileSize) {
            throw InputError(file, line, key,
                             "file '" + path + "' is larger than " +
                                 std::to_string(maxFileSize >> 20) + " MiB");
        }
    }
    // A binary file given for a dictionary (a field file, an image, a copy gone wrong)
    // would otherwise be reported through its raw bytes, garbage on the terminal: name the
    // first control character instead. Tabs, form feeds and CR (DOS files) are text.
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') ||
            c == 0x7f) {
            static const char* hex = "0123456789abcdef";
            const std::string code = std::string("0x") + hex[c >> 4] + hex[c & 15];
            const auto end = text.begin() + static_cast<std::ptrdiff_t>(i);
            const int at = 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
            throw InputError(path, at, "",
                             "not a text file (control character " + code + " at byte " +
                                 std::to_string(i) + "): expected an OpenFOAM dictionary");
        }
    }
    return true;
}

namespace {

/// Levels of dictionary nesting below 'tree' (0 for a primitive entry).
int treeDepth(const Tree& tree) {
    int depth = 0;
    for (const auto& child : tree) {
        depth = std::max(depth, 1 + treeDepth(child.second));
    }
    return depth;
}

using Scopes = std::vector<const Tree*>;

/// State shared by the parser of a file and the parsers of the files it includes.
struct Context {
    std::size_t tokens = 0;
    std::vector<fs::path> includeStack;
    fs::path caseDir;
};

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

std::size_t countTokens(const Tree& tree) {
    std::size_t n = tree.data().tokens.size() + 1;
    for (const auto& child : tree) {
        n += countTokens(child.second);
    }
    return n;
}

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

std::string envOrEmpty(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string();
}

class Parser {
public:
    /// includeDepth: nesting depth of the scope an included file is read into (-1: not included).
    Parser(Context& ctx, Lexer& lex, int includeDepth)
        : ctx_(ctx), lex_(lex), file_(lex.fileName()), includeDepth_(includeDepth) {}

    /// Entries up to the end of input (closeLine == 0) or up to the '}' opened on closeLine.
    void parseEntries(Tree& dict, Scopes& scopes, int depth, int closeLine,
                      const std::string& openKey);

    /// A value's tokens up to ';' (not consumed when stopAtEnd), checked against the value
    /// rule, macros not yet expanded.
    std::vector<Token> readValue(const Token& key, int depth);

private:
    [[noreturn]] void fail(int line, const std::string& key, const std::string& message) const {
        throw InputError(file_, line, key, message);
    }

    void readList(std::vector<Token>& out, const std::string& key, int depth);
    void readDimensions(std::vector<Token>& out, const std::string& key);
    std::vector<Token> expand(const std::vector<Token>& raw, const Scopes& scopes,
                              const std::string& key);
    void insert(Tree& dict, const std::string& key, Tree&& node);
    void mergeDict(Tree& dict, const Tree& from);
    void directive(Tree& dict, Scopes& scopes, int depth);
    void include(Tree& dict, Scopes& scopes, int depth, const Token& dir);
    fs::path includePath(const Token& dir, const std::string& name) const;
    /// Copies of deep sub-dictionaries must not nest deeper than the parser reads.
    void checkDepth(int depth, int line, const std::string& key) const {
        if (depth > maxNestingDepth) {
            fail(line, key, "nesting deeper than " + std::to_string(maxNestingDepth) + " levels");
        }
    }
    void charge(std::size_t n, int line, const std::string& key) {
        ctx_.tokens += n;
        if (ctx_.tokens > maxExpandedTokens) {
            fail(line, key,
                 "input too large after macro expansion (more than " +
                     std::to_string(maxExpandedTokens) + " tokens)");
        }
    }

    Context& ctx_;
    Lexer& lex_;
    std::string file_;
    int includeDepth_;
};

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
            const Token var = lex_.next();
            const Token& semi = lex_.peek();
            if (!semi.isPunct(';')) {
                fail(var.line, "",
                     "missing ';' after '$" + var.text + "' (found " + semi.quoted() +
                         (semi.type == TokenType::End ? "" : " on line " +
                                                                 std::to_string(semi.line)) +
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
            mergeDict(dict, *from);
            continue;
        }

        // keyword (a word or a quoted string; quoted regex keys are kept as plain keys)
        const Token key = lex_.next();
        if (key.text.empty()) {
            fail(key.line, "", "empty keyword");
        }
        lex_.setContext(key.text);
        if (const Tree* old = findChild(dict, key.text); old && !old->data().inherited) {
            const Entry& first = old->data();
            fail(key.line, "",
                 "duplicate keyword '" + key.text + "' (first defined " +
                     (first.file == file_ ? "on line " + std::to_string(first.line)
                                          : "at " + first.file + ":" +
                                                std::to_string(first.line)) +
                     ")");
        }
        charge(1, key.line, key.text);

        if (lex_.peek().isPunct('{')) {
            const Token open = lex_.next();
            if (depth + 1 > maxNestingDepth) {
                fail(open.line, key.text,
                     "nesting deeper than " + std::to_string(maxNestingDepth) + " levels");
            }
            Tree child;
            child.data().isDict = true;
            child.data().file = file_;
            child.data().line = key.line;
            scopes.push_back(&child);
            parseEntries(child, scopes, depth + 1, open.line, key.text);
            scopes.pop_back();
            // An included file's own FoamFile header describes that file only.
            if (!(depth == includeDepth_ && key.text == "FoamFile")) {
                insert(dict, key.text, std::move(child));
            }
            afterClose = true;
            continue;
        }

        const std::vector<Token> raw = readValue(key, depth);
        if (raw.size() == 1 && raw[0].type == TokenType::Variable) {
            // key $sub;  copies a whole sub-dictionary
            const Tree* from = resolve(scopes, raw[0].text);
            if (from && from->data().isDict) {
                charge(countTokens(*from), key.line, key.text);
                checkDepth(depth + 1 + treeDepth(*from), key.line, key.text);
                Tree copy = *from;
                copy.data().file = file_;
                copy.data().line = key.line;
                copy.data().inherited = false;
                insert(dict, key.text, std::move(copy));
                continue;
            }
        }
        Tree node;
        node.data().tokens = expand(raw, scopes, key.text);
        node.data().file = file_;
        node.data().line = key.line;
        insert(dict, key.text, std::move(node));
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
        if (depth + static_cast<int>(open.size()) > maxNestingDepth) {
            fail(open.back().line, key,
                 "nesting deeper than " + std::to_string(maxNestingDepth) + " levels");
        }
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

void Parser::insert(Tree& dict, const std::string& key, Tree&& node) {
    if (Tree* old = findChild(dict, key)) {
        old->swap(node); // overriding an inherited entry keeps its place
        return;
    }
    auto it = dict.push_back(Tree::value_type(key, Tree()));
    it->second.swap(node);
}

void Parser::mergeDict(Tree& dict, const Tree& from) {
    std::vector<Tree::value_type> copies(from.begin(), from.end());
    for (auto& [key, node] : copies) {
        node.data().inherited = true;
        insert(dict, key, std::move(node));
    }
}

void Parser::directive(Tree& dict, Scopes& scopes, int depth) {
    const Token dir = lex_.next();
    const std::string& name = dir.text;
    if (name == "#include" || name == "#sinclude" || name == "#includeIfPresent" ||
        name == "#includeEtc" || name == "#sincludeEtc") {
        include(dict, scopes, depth, dir);
        return;
    }
    if (name == "#includeFunc" || name == "#includeFunctionObject" || name == "#includeModel") {
        return; // function objects are OpenFOAM's business; the line is ignored
    }
    if (name == "#inputMode") {
        const Token& mode = lex_.peek();
        if (mode.type != TokenType::Word || mode.line != dir.line) {
            fail(dir.line, name, "expected a mode word after '#inputMode'");
        }
        lex_.next();
        return;
    }
    if (name == "#remove") {
        std::vector<std::string> keys;
        const Token& t = lex_.peek();
        if ((t.type == TokenType::Word || t.type == TokenType::String) && t.line == dir.line) {
            keys.push_back(lex_.next().text);
        } else if (t.isPunct('(') && t.line == dir.line) {
            lex_.next();
            while (true) {
                const Token& k = lex_.peek();
                if (k.isPunct(')')) {
                    lex_.next();
                    break;
                }
                if (k.type != TokenType::Word && k.type != TokenType::String) {
                    fail(k.line, name, "expected keywords to remove, found " + k.quoted());
                }
                keys.push_back(lex_.next().text);
            }
        } else {
            fail(dir.line, name, "expected a keyword or a list of keywords after '#remove'");
        }
        for (const std::string& k : keys) {
            const auto it = dict.find(k);
            if (it != dict.not_found()) {
                dict.erase(dict.to_iterator(it));
            }
        }
        return;
    }
    fail(dir.line, "",
         "directive '" + name +
             "' is not supported (supported: #include #sinclude #includeEtc #includeFunc "
             "#inputMode #remove)");
}

fs::path Parser::includePath(const Token& dir, const std::string& name) const {
    // Expand $VAR / ${VAR} and OpenFOAM's <case>, <system>, <constant> tags.
    std::string s;
    for (std::size_t i = 0; i < name.size();) {
        if (name[i] == '$') {
            std::string var;
            std::size_t j = i + 1;
            if (j < name.size() && name[j] == '{') {
                const std::size_t close = name.find('}', j);
                if (close == std::string::npos) {
                    fail(dir.line, dir.text, "unterminated '${' in file name '" + name + "'");
                }
                var = name.substr(j + 1, close - j - 1);
                j = close + 1;
            } else {
                while (j < name.size() && (std::isalnum(static_cast<unsigned char>(name[j])) ||
                                           name[j] == '_')) {
                    var += name[j++];
                }
            }
            std::string value = envOrEmpty(var.c_str());
            if (var == "FOAM_CASE" && value.empty()) {
                value = ctx_.caseDir.string();
            }
            if (value.empty()) {
                fail(dir.line, dir.text,
                     "environment variable '" + var + "' in file name '" + name +
                         "' is not set");
            }
            s += value;
            i = j;
        } else {
            s += name[i++];
        }
    }
    auto tag = [&](const std::string& t, const fs::path& p) {
        if (s.rfind(t, 0) == 0) {
            s = (p / s.substr(t.size() + (s.size() > t.size() && s[t.size()] == '/'))).string();
        }
    };
    tag("<case>", ctx_.caseDir);
    tag("<system>", ctx_.caseDir / "system");
    tag("<constant>", ctx_.caseDir / "constant");
    fs::path p(s);
    if (p.is_relative()) {
        p = fs::path(file_).parent_path() / p;
    }
    return p.lexically_normal();
}

void Parser::include(Tree& dict, Scopes& scopes, int depth, const Token& dir) {
    const std::string& name = dir.text;
    const bool optional = name == "#sinclude" || name == "#includeIfPresent" ||
                          name == "#sincludeEtc";
    const bool etc = name == "#includeEtc" || name == "#sincludeEtc";
    const Token& arg = lex_.peek();
    if ((arg.type != TokenType::String && arg.type != TokenType::Word) ||
        arg.line != dir.line) {
        fail(dir.line, name, "expected a file name in quotes after '" + name + "'");
    }
    const Token fileTok = lex_.next();
    if (lex_.peek().isPunct(';') && lex_.peek().line == dir.line) {
        lex_.next(); // tolerated: #include "file";
    }

    fs::path path;
    if (etc) {
        // Project etc/ first, then OpenFOAM's, as #includeEtc searches the etc folders.
        for (const char* var : {"WCSPH_PROJECT_DIR", "WM_PROJECT_DIR"}) {
            const std::string root = envOrEmpty(var);
            if (!root.empty() && fs::is_regular_file(fs::path(root) / "etc" / fileTok.text)) {
                path = fs::path(root) / "etc" / fileTok.text;
                break;
            }
        }
        if (path.empty()) {
            if (optional) {
                return;
            }
            fail(dir.line, name,
                 "cannot find '" + fileTok.text +
                     "' in $WCSPH_PROJECT_DIR/etc or $WM_PROJECT_DIR/etc");
        }
    } else {
        path = includePath(dir, fileTok.text);
    }

    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        if (optional) {
            return;
        }
        fail(dir.line, name, "cannot open file '" + path.string() + "'");
    }
    const fs::path canonical = fs::weakly_canonical(path, ec);
    for (const fs::path& p : ctx_.includeStack) {
        if (p == canonical) {
            fail(dir.line, name, "recursive include of '" + path.string() + "'");
        }
    }
    if (static_cast<int>(ctx_.includeStack.size()) >= maxIncludeDepth) {
        fail(dir.line, name,
             "includes nested deeper than " + std::to_string(maxIncludeDepth) + " files");
    }
    std::string text;
    if (!readFileText(path.string(), text, file_, dir.line, name)) {
        fail(dir.line, name, "cannot open file '" + path.string() + "'");
    }

    ctx_.includeStack.push_back(canonical);
    Lexer sub(text, path.string());
    Parser parser(ctx_, sub, depth);
    parser.parseEntries(dict, scopes, depth, 0, "");
    ctx_.includeStack.pop_back();
}

} // namespace

void parseInto(Tree& root, const std::string& text, const std::string& fileName) {
    Context ctx;
    const fs::path file(fileName);
    std::error_code ec;
    ctx.includeStack.push_back(fs::weakly_canonical(file, ec));
    // The case folder: the parent of system/ or constant/, else the file's own folder.
    const fs::path dir = file.parent_path();
    const std::string leaf = dir.filename().string();
    ctx.caseDir = (leaf == "system" || leaf == "constant") ? dir.parent_path() : dir;
    if (ctx.caseDir.empty()) {
        ctx.caseDir = ".";
    }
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
