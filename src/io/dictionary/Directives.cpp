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

#include <cctype>
#include <cstdlib>

namespace wcsph::io::detail {

namespace fs = std::filesystem;

namespace {

std::string envOrEmpty(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string();
}

} // namespace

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

} // namespace wcsph::io::detail
