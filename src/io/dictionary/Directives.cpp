/// \file Directives.cpp
/// \brief The '#' lines of a dictionary: #include and its variants, #remove, #inputMode.
///
/// #include "file" reads the file (relative to the including one; $VAR, <case>, <system>,
/// <constant> expanded) into the current scope; #sinclude / #includeIfPresent are silent
/// when it is missing; #includeEtc searches $WCSPH_PROJECT_DIR/etc, then $WM_PROJECT_DIR/etc.
/// #includeFunc lines are OpenFOAM's function objects and are ignored. File names in
/// messages are kept as written or as relative as the including file's name (never made
/// absolute): errors name the path the user gave.

#include "io/dictionary/Parser.hpp"

#include "io/format/RegularFile.hpp"
#include "io/format/TextBytes.hpp"

#include <cctype>
#include <cstdlib>
#include <iterator>

#include <sys/stat.h>

namespace wcsph::io::detail {

namespace fs = std::filesystem;

namespace {

std::string envOrEmpty(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string();
}

/// The user's opt-in to includes outside the case and the project's etc/.
bool outsideIncludesAllowed() {
    const std::string v = envOrEmpty("WCSPH_ALLOW_OUTSIDE_INCLUDES");
    return v == "1" || v == "yes" || v == "true" || v == "on";
}

/// The environment variables an include path may use (any other is refused by name, its
/// value never printed).
bool documentedVariable(const std::string& var) {
    return var == "FOAM_CASE" || var == "WCSPH_PROJECT_DIR" || var == "WM_PROJECT_DIR";
}

/// 'p' lies inside 'root' (both canonical, or made so).
bool isUnder(const fs::path& p, const fs::path& root) {
    if (root.empty()) {
        return false;
    }
    auto r = root.begin();
    auto q = p.begin();
    for (; r != root.end(); ++r, ++q) {
        if (r->empty() && std::next(r) == root.end()) {
            break; // a trailing '/' of the root
        }
        if (q == p.end() || *q != *r) {
            return false;
        }
    }
    return true;
}

fs::path canonicalOrEmpty(const fs::path& p) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return ec ? fs::path() : c;
}

} // namespace

std::vector<fs::path> projectEtcDirs() {
    std::vector<fs::path> dirs;
    for (const char* var : {"WCSPH_PROJECT_DIR", "WM_PROJECT_DIR"}) {
        const std::string root = envOrEmpty(var);
        if (!root.empty()) {
            dirs.push_back(fs::path(root) / "etc");
        }
    }
    // The executable's own project: bin/<app> or build/applications/<kind>/<app>/<app>
    // lie a few levels below the folder that holds etc/caseDicts.
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        fs::path d = exe.parent_path();
        for (int up = 0; up < 6 && !d.empty() && d != d.root_path(); ++up, d = d.parent_path()) {
            if (fs::is_directory(d / "etc" / "caseDicts", ec)) {
                dirs.push_back(d / "etc");
                break;
            }
        }
    }
    return dirs;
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
        remove(dict, dir);
        return;
    }
    fail(dir.line, "",
         "directive '" + name +
             "' is not supported (supported: #include #sinclude #includeEtc #includeFunc "
             "#inputMode #remove)");
}

void Parser::remove(Tree& dict, const Token& dir) {
    const std::string& name = dir.text;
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
        dict.erase(k);
    }
}

fs::path Parser::includePath(const Token& dir, const std::string& name) const {
    // Expand OpenFOAM's <case>, <system>, <constant> tags and the documented variables
    // $FOAM_CASE, $WCSPH_PROJECT_DIR, $WM_PROJECT_DIR (also as ${...}). Any other variable
    // is refused by name: its value (a secret, a home folder) is never read into a path
    // nor printed, unless WCSPH_ALLOW_OUTSIDE_INCLUDES=1.
    const std::string key = dir.text + " \"" + io::printable(name) + "\"";
    std::string s;
    for (std::size_t i = 0; i < name.size();) {
        if (name[i] == '$') {
            std::string var;
            std::size_t j = i + 1;
            if (j < name.size() && name[j] == '{') {
                const std::size_t close = name.find('}', j);
                if (close == std::string::npos) {
                    fail(dir.line, key, "unterminated '${' in the file name");
                }
                var = name.substr(j + 1, close - j - 1);
                j = close + 1;
            } else {
                while (j < name.size() && (std::isalnum(static_cast<unsigned char>(name[j])) ||
                                           name[j] == '_')) {
                    var += name[j++];
                }
            }
            if (!documentedVariable(var) && !outsideIncludesAllowed()) {
                fail(dir.line, key,
                     "environment variables are not expanded in include paths: '$" +
                         io::printable(var) +
                         "' is not one of $FOAM_CASE, $WCSPH_PROJECT_DIR, $WM_PROJECT_DIR (use "
                         "<case>, <system>, <constant> or a path relative to the file; "
                         "WCSPH_ALLOW_OUTSIDE_INCLUDES=1 lifts the restriction)");
            }
            std::string value = envOrEmpty(var.c_str());
            if (var == "FOAM_CASE" && value.empty()) {
                value = ctx_.caseDir.string();
            }
            if (value.empty()) {
                fail(dir.line, key,
                     "environment variable '" + io::printable(var) + "' is not set");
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

bool Parser::insideCase(const fs::path& path) const {
    const fs::path c = canonicalOrEmpty(path);
    return !c.empty() && isUnder(c, canonicalOrEmpty(ctx_.caseDir));
}

void Parser::checkConfined(const Token& dir, const std::string& name,
                           const fs::path& path) const {
    if (insideCase(path) || outsideIncludesAllowed()) {
        return;
    }
    const fs::path c = canonicalOrEmpty(path);
    for (const fs::path& etc : projectEtcDirs()) {
        const fs::path e = canonicalOrEmpty(etc);
        if (!c.empty() && isUnder(c, e)) {
            return;
        }
    }
    const std::string key = dir.text + " \"" + io::printable(name) + "\"";
    fail(dir.line, key,
         std::string("outside the case: includes are confined to the case and the project's etc/ "
             "(WCSPH_ALLOW_OUTSIDE_INCLUDES=1 lifts the restriction)"));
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
        std::error_code ec;
        for (const fs::path& etcDir : projectEtcDirs()) {
            if (fs::is_regular_file(etcDir / fileTok.text, ec)) {
                path = etcDir / fileTok.text;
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
    // Confined before anything else is said about the file: not even whether it exists.
    checkConfined(dir, fileTok.text, path);

    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        if (optional) {
            return;
        }
        std::string why;
        struct stat st {};
        if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
            why = S_ISDIR(st.st_mode) ? ": is a directory"
                                      : ": not a regular file (" + io::fileKindName(st.st_mode) + ")";
        }
        fail(dir.line, name, "cannot open file '" + path.string() + "'" + why);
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
    const bool outside = !insideCase(path) && !etc;
    try {
        Lexer sub(text, path.string());
        Parser parser(ctx_, sub, depth);
        parser.parseEntries(dict, scopes, depth, 0, "");
    } catch (const InputError& e) {
        if (!outside) {
            throw;
        }
        // An error in a file outside the case (allowed by WCSPH_ALLOW_OUTSIDE_INCLUDES)
        // names the file and line only: its text is not echoed into the case's log.
        throw InputError(e.file(), e.line(), "",
                         "error in a file outside the case, included from " + file_ + ":" +
                             std::to_string(dir.line) + " (its text is not shown)");
    }
    ctx_.includeStack.pop_back();
}

} // namespace wcsph::io::detail
